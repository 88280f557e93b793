# Every third-party dependency is found here, once. Heavy ones (PCL, OpenCV,
# OctoMap, OMPL, Ceres) are linked PRIVATE by the few libraries that need them.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(CURL REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(httplib QUIET)
if(NOT httplib_FOUND)
  find_path(HTTPLIB_INCLUDE_DIR httplib.h REQUIRED)
  add_library(httplib::httplib INTERFACE IMPORTED)
  target_include_directories(httplib::httplib INTERFACE ${HTTPLIB_INCLUDE_DIR})
endif()

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(octomap REQUIRED)
add_library(dvlc_octomap INTERFACE)
target_include_directories(dvlc_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(dvlc_octomap INTERFACE ${OCTOMAP_LIBRARIES})
find_package(ompl REQUIRED)
add_library(dvlc_ompl INTERFACE)
target_include_directories(dvlc_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(dvlc_ompl INTERFACE ${OMPL_LIBRARIES})
find_package(Ceres REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common filters segmentation kdtree search)
add_library(dvlc_pcl INTERFACE)
target_include_directories(dvlc_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(dvlc_pcl INTERFACE ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES})
target_compile_definitions(dvlc_pcl INTERFACE ${PCL_DEFINITIONS})
# Cyclone DDS (Debian: cyclonedds-dev, cyclonedds-tools): the C API for the
# team link and idlc for its IDL types (IDL -> C through dvlc_idl_c below).
find_package(CycloneDDS REQUIRED)
find_program(DVLC_IDLC idlc REQUIRED DOC "Cyclone DDS IDL compiler (package cyclonedds-tools)")
# dvlc_idl_c(NAME <static lib> IDL <file.idl>): runs idlc into the binary dir
# and builds the generated C as a static library linked to CycloneDDS::ddsc.
function(dvlc_idl_c)
  cmake_parse_arguments(A "" "NAME;IDL" "" ${ARGN})
  get_filename_component(_idl ${A_IDL} ABSOLUTE)
  get_filename_component(_base ${_idl} NAME_WE)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/idl)
  add_custom_command(
    OUTPUT ${_out}/${_base}.c ${_out}/${_base}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}
    COMMAND ${DVLC_IDLC} -o ${_out} ${_idl}
    DEPENDS ${_idl}
    COMMENT "idlc ${_base}.idl"
    VERBATIM)
  add_library(${A_NAME} STATIC ${_out}/${_base}.c)
  target_include_directories(${A_NAME} SYSTEM PUBLIC ${_out})
  target_link_libraries(${A_NAME} PUBLIC CycloneDDS::ddsc)
endfunction()
