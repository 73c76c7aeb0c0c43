<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for foidd and foid on several machines (docs/service.md "Several machines"): each
     machine's own interface, chosen by its address, no multicast (routed and cloud networks
     seldom carry it), discovery by unicast to the listed peers. One file for every machine:
     Cyclone DDS expands ${FOID_DDS_ADDRESS} from the environment, so each machine sets that
     to its own address and CYCLONEDDS_URI to this file.

     List the daemons' machines under Peers (a client's announcements reach them, and a daemon
     answers each client it hears from, so clients need not be listed; listing every machine
     does no harm). The addresses below are those of the network-namespace recipe in docs/service.md
     (10.77.0.1 runs foidd, 10.77.0.2 a client): put your machines' there.

     Firewall: UDP only. On DDS domain d, participant index i (auto: 0..MaxAutoParticipantIndex
     in the order the processes of one machine start) listens on the unicast ports
     7410 + 250 d + 2 i (discovery) and 7411 + 250 d + 2 i (data), so with the 10 indices
     below open UDP 7410-7429 for domain 0, 7660-7679 for domain 1, 7410 + 250 d .. 7429 + 250 d
     in general, between the machines. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="${FOID_DDS_ADDRESS}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="10.77.0.1"/>
        <Peer address="10.77.0.2"/>
      </Peers>
    </Discovery>
    <Internal>
      <Watermarks>
        <!-- As in examples/cyclonedds-local.xml: several multi-MiB replies may be in flight
             without holding up the next one (the default is 500 kB). -->
        <WhcHigh>64MiB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
