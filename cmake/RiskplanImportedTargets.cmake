# Imported targets for dependencies whose upstream CMake support is missing or broken on Debian 12.
# Used by cmake/RiskplanDependencies.cmake at build time and installed beside riskplanConfig.cmake,
# so a consumer of the installed package gets the same target names the exported targets link.
# Both macros are idempotent and never stop the configuration: the caller checks
# octomap_FOUND / BULLET_FOUND and reports what to install.

# riskplan::octomap: liboctomap + liboctomath with their include directory. Debian's 1.9.7 ships
# /usr/share/octomap/octomap-config.cmake with un-namespaced targets `octomap` and `octomath`;
# newer upstreams namespace them (octomap::octomap); very old ones give only variables.
macro(riskplan_find_octomap)
  if(TARGET riskplan::octomap)
    set(octomap_FOUND TRUE)
  else()
    find_package(octomap QUIET)
    if(octomap_FOUND)
      add_library(riskplan::octomap INTERFACE IMPORTED)
      if(TARGET octomap::octomap)
        target_link_libraries(riskplan::octomap INTERFACE octomap::octomap)
      elseif(TARGET octomap AND TARGET octomath)
        target_link_libraries(riskplan::octomap INTERFACE octomap octomath)
      else()
        set_target_properties(riskplan::octomap PROPERTIES
          INTERFACE_INCLUDE_DIRECTORIES "${OCTOMAP_INCLUDE_DIRS}"
          INTERFACE_LINK_LIBRARIES "${OCTOMAP_LIBRARIES}")
      endif()
    endif()
  endif()
endmacro()

# PkgConfig::BULLET, aliased as riskplan::bullet. Debian's BulletConfig.cmake gives include
# directories relative to nothing, so it is not used; pkg-config's bullet.pc is correct
# (design.md section 5). Exported targets name PkgConfig::BULLET (CMake resolves the alias).
macro(riskplan_find_bullet)
  if(NOT TARGET PkgConfig::BULLET)
    find_package(PkgConfig QUIET)
    if(PKG_CONFIG_FOUND)
      pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
    endif()
  endif()
  if(TARGET PkgConfig::BULLET)
    set(BULLET_FOUND TRUE)
    if(NOT TARGET riskplan::bullet)
      add_library(riskplan::bullet ALIAS PkgConfig::BULLET)
    endif()
  endif()
endmacro()
