<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for foid's tests: loopback only, unicast discovery (lo has no multicast here).
     Each test process claims its own domain id (tests/proto/loopback_domain.h: the first free
     of 1..230 from 1 + pid % 230, held by a lock file), so parallel runs never meet;
     the id must stay <= 232 for the DDSI port numbers (7400 + 250 * domain + 2 * index + 11)
     to fit in 16 bits with up to MaxAutoParticipantIndex + 1 processes per domain. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- lo's MTU is 64 KiB: 62 kB fragments instead of the default 1344 B cut a 17 MiB
           body from ~13000 datagrams to ~290. -->
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>23</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <Watermarks>
        <!-- A reliable writer blocks every write (and unregister) while more than WhcHigh
             bytes are unacknowledged, for at most max_blocking_time (1 s). The default,
             500 kB, makes whatever follows a multi-MiB body wait for that body's
             acknowledgement; 64 MiB lets a few bodies of up to 17 MiB be in flight at once. -->
        <WhcHigh>64MiB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
