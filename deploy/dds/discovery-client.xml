<?xml version="1.0" encoding="UTF-8"?>
<!-- Participant profile "discovery-client": for deployments only (networks without multicast);
     never the default and never used by a test. The participant discovers others through a
     Fast DDS discovery server instead of multicast. Start the server first, e.g.
       fastdds discovery -i 0 -l 192.0.2.10 -p 11911
     and replace 192.0.2.10 below with its address (the GUID prefix is the one `fastdds
     discovery -i 0` uses). First matching takes about 1 s instead of ~10 ms. Other vendors
     cannot use a discovery server. Choose it with `--profile discovery-client`. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_client_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="discovery-client">
      <rtps>
        <name>atc</name>
        <userTransports>
          <transport_id>atc_client_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>192.0.2.10</address>
                      <port>11911</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
