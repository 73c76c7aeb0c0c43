<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for foidd and foid on one machine: loopback only, unicast discovery (works
     where lo has no multicast). Use it with
       export CYCLONEDDS_URI=file://$PWD/examples/cyclonedds-local.xml
     For daemon and clients on several machines, name the network interface and list the
     peers instead (docs/service.md "Several machines"). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- lo's MTU is 64 KiB: large fragments carry multi-MiB results in few datagrams. -->
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <Watermarks>
        <!-- Lets several replies of up to 16 MiB be in flight without blocking the next
             reply for its acknowledgement (the default is 500 kB). -->
        <WhcHigh>64MiB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
