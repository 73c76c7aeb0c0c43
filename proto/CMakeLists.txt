# The wire types (generated C from foid.idl) and the RAII request-reply layer over the
# Cyclone DDS C API that foidd and foid share.
idlc_generate(TARGET foid_wire FILES foid.idl)
