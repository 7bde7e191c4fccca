<?xml version="1.0" encoding="UTF-8" ?>
<!-- For networks without multicast or with many hosts: every participant (daemons, controllers,
     clients) discovers the others through a Fast DDS Discovery Server instead of multicast.
     Start one with `fastdds discovery -i 0 -l 0.0.0.0 -p 11811` (Debian fastdds-tools) and put its
     address below (here: one on this host). Server id 0 has the GUID prefix below. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="momentum_discovery_client" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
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
