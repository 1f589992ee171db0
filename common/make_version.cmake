# Run at every build (target gr_version): stamps `git describe` into
# generated/common/version.hpp, rewriting it only when the string changed, so
# that outputs carry the version of the binary that wrote them.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE GR_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT GR_GIT_DESCRIBE)
  set(GR_GIT_DESCRIBE "unknown")
endif()
set(PROJECT_VERSION ${VERSION})
configure_file(${SRC}/common/version.hpp.in ${OUT} @ONLY)
