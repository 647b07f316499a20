<?xml version="1.0" encoding="UTF-8"?>
<!-- Participant profile "local-udp": UDPv4 bound to 127.0.0.1 only, no shared memory. For
     talking to another DDS implementation on this host (Cyclone DDS: tests/interop), for
     comparing transports, and for processes of different users (shared-memory segments carry
     their creator's permissions in Fast DDS 2.9.1). Nothing leaves the loopback interface. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_local_udp_only</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="local-udp">
      <rtps>
        <name>atc</name>
        <userTransports>
          <transport_id>atc_local_udp_only</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
