<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for foidd and foid in containers on one container network (docker compose,
     or `podman network create`): the container's own interface, no multicast (container
     networks seldom forward it), discovery by unicast to the daemon's service name. The image
     sets CYCLONEDDS_URI to this file (/etc/foid/cyclonedds.xml); mount another one over it to
     name other peers.

     A client sends its participant announcements (SPDP) to "foidd" on the ports of
     participant indices 0..MaxAutoParticipantIndex; foidd answers each client it hears from,
     so the clients need not be listed. foidd takes index 0 in its container and a
     `foid health` run there by the HEALTHCHECK index 1. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="foidd"/>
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
