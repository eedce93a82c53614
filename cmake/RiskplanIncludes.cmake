# Every header is included with the riskplan/ prefix, in the build tree as after an install:
#   #include "riskplan/planners/best_first_search.h"
# The build tree's include/riskplan/<module> is a symbolic link to the module's source folder, so
# the sources are not copied and an edited header is seen at once; an install puts the headers in
# <prefix>/include/riskplan/<module> (cmake/RiskplanInstall.cmake).
set(RISKPLAN_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)

# The link include/riskplan/<folder> -> <source>/<folder>, then the include folders of target.
function(riskplan_module_includes target folder)
  set(link ${RISKPLAN_BUILD_INCLUDE_DIR}/riskplan/${folder})
  if(NOT IS_SYMLINK ${link})
    file(MAKE_DIRECTORY ${RISKPLAN_BUILD_INCLUDE_DIR}/riskplan)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${link} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${RISKPLAN_BUILD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
