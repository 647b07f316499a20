<?xml version="1.0" encoding="UTF-8"?>
<!-- Participant profile "local-shm": shared memory only, for a host whose DDS programs are all
     ours (Fast DDS) and run as one user: the gateway, the advisor and the recorder side by side.
     Fast DDS 2.9.1 sends each sample to a same-host reader of the `local` profile twice, over
     shared memory and over loopback UDP (BENCHMARKS.md, "datagram to track"); this profile sends
     it once. Nothing here reaches another vendor, a `local` or `local-udp` participant, or another
     host: every program of the host must use this profile. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_local_shm_only</transport_id>
        <type>SHM</type>
        <!-- As in local.xml: 4096 messages a port (a tenth of a second of 5,000 aircraft at 1 Hz,
             with room to spare) in a 4 MB segment. -->
        <segment_size>4194304</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="local-shm">
      <rtps>
        <name>atc</name>
        <userTransports>
          <transport_id>atc_local_shm_only</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
