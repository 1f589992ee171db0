# common: the small shared kernel (errors, parameters, RNG streams, HDF5).
add_library(gr_common
  ini_file.cpp
  params.cpp
  hdf5_file.cpp
  case_info.cpp
  file_seal.cpp
)
target_include_directories(gr_common PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
# HDF5 stays behind common/hdf5_file.hpp: nothing else includes <hdf5.h>.
target_include_directories(gr_common SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(gr_common PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(gr_common PRIVATE ${HDF5_DEFINITIONS})
add_dependencies(gr_common gr_version)
