# Installs the systemd units with ExecStart pointing at the install prefix
# (run by `cmake --install`, so that --prefix and DESTDIR given then apply).
# Expects DVLC_SOURCE_DIR and DVLC_BINARY_DIR (set by install(CODE) in the root CMakeLists.txt).
set(DVLC_BINDIR "${CMAKE_INSTALL_PREFIX}/bin")
set(_out "${DVLC_BINARY_DIR}/systemd-install")
file(MAKE_DIRECTORY "${_out}")
foreach(_unit dvlcd.service dvlcd@.service dvlc-world.service)
  configure_file("${DVLC_SOURCE_DIR}/systemd/${_unit}" "${_out}/${_unit}" @ONLY)
  file(INSTALL "${_out}/${_unit}" DESTINATION "${CMAKE_INSTALL_PREFIX}/lib/systemd/system"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endforeach()
file(INSTALL "${DVLC_SOURCE_DIR}/systemd/can-link.conf.example" DESTINATION "${CMAKE_INSTALL_PREFIX}/share/dvlc/systemd")
