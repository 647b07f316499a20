<?xml version="1.0" encoding="UTF-8"?>
<!-- Participant profile "multihost": for deployments across several hosts only; never the
     default and never used by a test. Shared memory between processes of one host plus UDPv4
     on every interface, with multicast discovery (SPDP) on the standard DDS ports, so any
     participant of the same domain on the site network is found. Restrict the interfaces in a
     copy of this file (an <interfaceWhiteList> with the operational network's address) where
     the host has more than one network. Choose it with `--profile multihost`. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_multihost_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>atc_multihost_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="multihost">
      <rtps>
        <name>atc</name>
        <userTransports>
          <transport_id>atc_multihost_shm</transport_id>
          <transport_id>atc_multihost_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
