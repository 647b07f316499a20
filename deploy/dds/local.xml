<?xml version="1.0" encoding="UTF-8"?>
<!-- Participant profile "local" (the default of every program and the only one tests use):
     shared memory between processes of this host, plus UDPv4 bound to 127.0.0.1 only, so that
     no discovery or data packet leaves the loopback interface. The built-in transports (UDP on
     every interface) are off. QoS of readers and writers is set in code (ICD table). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_local_shm</transport_id>
        <type>SHM</type>
        <!-- Each listening port queues 4096 messages (Fast DDS's default: 512, a tenth of a
             second of 5,000 aircraft reporting at 1 Hz) in a 4 MB segment (default 512 KB):
             a listener thread held up on a loaded machine must not drop track reports. -->
        <segment_size>4194304</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>atc_local_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="local">
      <rtps>
        <name>atc</name>
        <userTransports>
          <transport_id>atc_local_shm</transport_id>
          <transport_id>atc_local_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
