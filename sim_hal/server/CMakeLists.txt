# The simulator link over Cyclone DDS (dvlc-world <-> dvlcd, hal: sim): the
# wire codec, the link, and the hal:: adapters a daemon drives its agent with
# (RemoteClock, RemotePoseSource, RemoteLidar, RemoteCamera, RemoteFlight,
# RemoteBase, RemoteArm). Only hal/ and sim_hal/ here, never onboard/.
dvlc_library(NAME dvlc_sim_server PUBLIC_DEPS dvlc_hal PRIVATE_DEPS ZLIB::ZLIB)
dvlc_idl_c(NAME dvlc_sim_idl IDL ${CMAKE_CURRENT_SOURCE_DIR}/idl/dvlc_sim.idl)
target_link_libraries(dvlc_sim_server PRIVATE dvlc_sim_idl CycloneDDS::ddsc)
