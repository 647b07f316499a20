# DDS contract (filled in below).
