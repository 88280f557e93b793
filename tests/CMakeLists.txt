# tests/unit/<group>/, tests/integration/<group>/, tests/bench/<group>/: each
# group folder has a CMakeLists.txt of its own (dvlc_test / dvlc_bench).
foreach(_kind unit integration bench fuzz vcan)
  file(GLOB _groups LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_kind}/*)
  foreach(_g ${_groups})
    if(IS_DIRECTORY ${_g} AND EXISTS ${_g}/CMakeLists.txt)
      add_subdirectory(${_g})
    endif()
  endforeach()
endforeach()
