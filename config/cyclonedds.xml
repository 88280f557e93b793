<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS for the dvlc team on ONE host (loopback): CI, dvlc launch, the
  integration tests. Every dvlcd (and dvlc-world) on this machine finds the
  others by unicast to 127.0.0.1: each process takes the first free
  participant index (ports 7400 + 250*domain + 10 + 2*index), and discovery
  probes indices 0..MaxAutoParticipantIndex, so up to 32 processes per domain.
  Use it with  CYCLONEDDS_URI=file:///path/config/cyclonedds.xml  or give the
  path to DdsTeamLink (DdsTeamLinkConfig::cyclone_config).
  For separate robots use cyclonedds-hosts.xml.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- loopback has a 64 kB MTU: fewer fragments for map deltas -->
      <MaxMessageSize>65000B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <!-- A teammate that stops announcing itself is dropped after 2 s
           (writer liveliness, 1 s, is set per writer by the link). -->
      <LeaseDuration>2s</LeaseDuration>
      <SPDPInterval>500ms</SPDPInterval>
    </Discovery>
    <!-- Message loss for tests: add, e.g. in CYCLONEDDS_URI or the link's config list,
         <Internal><Test><XmitLossiness>100</XmitLossiness></Test></Internal>
         (outgoing packets dropped per thousand). -->
    <Tracing>
      <!-- none | severe | error | warning | info | config | fine | finest -->
      <Verbosity>none</Verbosity>
      <OutputFile>cyclonedds.log</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
