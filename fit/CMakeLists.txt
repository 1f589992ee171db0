# fit: GSL Levenberg-Marquardt curve fits, the collapse analysis, and the
# Rheology type that continuum/ uses (depends on common only).
find_package(GSL REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(gr_fit
  least_squares.cpp
  rheology.cpp
  collapse.cpp
  fields_input.cpp
  local_rheology_fit.cpp
  rheology_fit.cpp
)
target_link_libraries(gr_fit PUBLIC gr_common PRIVATE gr_coarsegrain GSL::gsl nlohmann_json::nlohmann_json)

add_executable(fit apps/fit.cpp)
target_link_libraries(fit PRIVATE gr_fit fmt::fmt)
target_link_libraries(fit PRIVATE CLI11::CLI11)
