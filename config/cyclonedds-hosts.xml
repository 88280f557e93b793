<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS for the dvlc team on SEPARATE hosts (one dvlcd per robot, the
  operator laptop, dvlc-world on the simulation host). Multicast stays off
  (Wi-Fi multicast is slow and lossy); every host is listed as a unicast peer.

  How to fill it in:
   1. Interfaces: the robot's team network interface (ip -br addr), e.g.
      wlan0 or eth0; or replace name="..." by address="192.168.10.11".
   2. Peers: one <Peer address="..."/> per machine of the team, this one
      included (harmless), by IP address or host name. Add the operator
      laptop so that `dvlc mission` / `dvlc status` can join.
   3. Copy the same file to every robot; only Interfaces may differ.
  Ports: 7400 + 250*domain (discovery) and + 10 + 2*index (unicast); open
  them (UDP) in any firewall between the robots.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="wlan0"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- room for 16 participants on one host (daemon, tools, tests) -->
      <MaxAutoParticipantIndex>16</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.10.10"/>  <!-- robot 0 -->
        <Peer address="192.168.10.11"/>  <!-- robot 1 -->
        <Peer address="192.168.10.12"/>  <!-- robot 2 -->
        <Peer address="192.168.10.2"/>   <!-- operator laptop / dvlc-world -->
      </Peers>
      <!-- short lease: a silent robot is dropped after 3 s on a radio link -->
      <LeaseDuration>3s</LeaseDuration>
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Tracing>
      <!-- none | severe | error | warning | info | config | fine | finest -->
      <Verbosity>none</Verbosity>
      <OutputFile>/var/log/dvlc/cyclonedds.log</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
