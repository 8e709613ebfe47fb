<?xml version="1.0" encoding="UTF-8"?>
<!-- hanav's default Cyclone DDS configuration: loopback only (interface lo, no multicast, peers
     discovered on localhost by participant index). The same text is built into hanav
     (hanav::dds::kLoopbackConfig), so hanav needs no file; give this file to the other processes
     that should see hanav's topics, e.g. ROS 2 tools: CYCLONEDDS_URI=file://$PWD/configs/dds/loopback.xml
     (docs/ros2.md). Verified recipe: ecosystem.md §3.4. -->
<CycloneDDS>
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer Address="localhost"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
