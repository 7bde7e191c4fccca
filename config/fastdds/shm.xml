<?xml version="1.0" encoding="UTF-8" ?>
<!-- One host, the default: shared memory for data between processes on this machine (large plans
     cost a copy, not UDP fragments), and UDP on loopback for discovery and for peers that use
     loopback.xml. No multicast: discovery through the initial peer 127.0.0.1. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>momentum_shm</transport_id>
        <type>SHM</type>
        <!-- A 1,000-knot plan is about 1 MB: room for several in flight. -->
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <!-- An initial peer without a port stands for the ports of participant ids 0..N-1 on that
             host; the default N = 4 leaves a fifth process on the host undiscovered. -->
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="momentum_shm" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>momentum_shm</transport_id>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
