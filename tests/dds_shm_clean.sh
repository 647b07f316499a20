#!/bin/sh
# Removes Fast DDS shared-memory files (/dev/shm/fastrtps_*, sem.fastrtps_*) that no live process holds.
# A file is held when a process has it open (/proc/PID/fd) or mapped (/proc/PID/maps); such files
# belong to a running participant (ours or anybody's) and are left alone. Used as the ctest
# fixture `dds_shm` before and after the DDS tests.
set -u

shm=${ATC_SHM_DIR:-/dev/shm}
held=$(mktemp)
trap 'rm -f "$held"' EXIT

{
  find /proc/[0-9]*/fd -lname "$shm/*" -printf '%l\n' 2>/dev/null
  grep -ho "$shm/[^ ]*" /proc/[0-9]*/maps 2>/dev/null
} | sed 's/ (deleted)$//' | sort -u > "$held"

removed=0
kept=0
for f in "$shm"/fastrtps_* "$shm"/sem.fastrtps_*; do
  [ -e "$f" ] || continue
  if grep -qxF "$f" "$held"; then
    kept=$((kept + 1))
  else
    rm -f "$f" && removed=$((removed + 1))
  fi
done
echo "dds_shm_clean: removed $removed stale file(s), kept $kept held by live processes"
