<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS on this machine only (DESIGN §6): every Augur process of the tests and the
  demo talks over the loopback interface, so nothing leaves the host, no firewall or
  multicast route matters, and two machines running the tests cannot hear each other.
  Use it with  CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds-loopback.xml  (the tests set
  it themselves). It applies to every domain id: the tests pick one of their own.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <!-- Id="any": the same settings whatever domain id a participant asks for. -->
  <Domain Id="any">
    <General>
      <Interfaces>
        <!-- Only the loopback interface; Cyclone picks no other. -->
        <NetworkInterface name="lo"/>
      </Interfaces>
      <!-- No multicast at all, for discovery or data: lo has no multicast route on many
           systems, and unicast to 127.0.0.1 reaches every local process. -->
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- Each participant on the host takes the first free index, which fixes its
           unicast discovery port, so its peers know where to find it without
           multicast. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Indices 0..19 are tried, and discovery is sent to each of their ports: room
           for the service, the publishers and the consoles of a demo, per domain id. -->
      <MaxAutoParticipantIndex>19</MaxAutoParticipantIndex>
      <Peers>
        <!-- SPDP (participant discovery) goes to localhost only. -->
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Tracing>
      <!-- Warnings and errors only, on the process's stderr: a misconfiguration shows,
           normal operation is silent. -->
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
    <Internal>
      <!-- A reliable writer asks its readers for acknowledgements this often while it
           has unacknowledged samples (Cyclone's default is 100 ms). The publishers wait
           for acknowledgements every 60 samples so a KEEP_LAST 64 history never drops
           one a reader has not got (augur-plant publish); on loopback a round trip is
           well under a millisecond, so asking every 5 ms lets an accelerated flight
           run at thousands of samples a second instead of ~400. -->
      <HeartbeatInterval min="1ms" minsched="1ms">5ms</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
