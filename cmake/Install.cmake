# `cmake --install`: the pivot command, the libraries with their headers and a CMake package
# (find_package(Pivot) gives Pivot::planner and Pivot::render), the assets and reference
# scenes, the Python module and the docs; `cpack` makes a Debian package of the same.
include(CMakePackageConfigHelpers)

install(TARGETS pivot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(pivot_planner PROPERTIES EXPORT_NAME planner)
set_target_properties(pivot_render PROPERTIES EXPORT_NAME render)
install(TARGETS pivot_planner pivot_render EXPORT PivotTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY planner/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pivot
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY render/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pivot/render
        FILES_MATCHING PATTERN "*.h")
install(EXPORT PivotTargets NAMESPACE Pivot:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pivot)
configure_package_config_file(cmake/PivotConfig.cmake.in
  ${PROJECT_BINARY_DIR}/PivotConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pivot)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/PivotConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/PivotConfig.cmake ${PROJECT_BINARY_DIR}/PivotConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pivot)

# The data the command finds beside itself (<prefix>/share/pivot): scenes name the robot as
# assets/..., found in the folders above them.
install(DIRECTORY assets scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/pivot)
install(DIRECTORY docs examples DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(PIVOT_PYTHON)
  # <prefix>/lib/python3.11/dist-packages is on Debian's python3 path for both /usr/local (a
  # cmake --install) and /usr (the package).
  set(PIVOT_PYTHON_INSTALL_DIR
      lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
      CACHE STRING "where the Python module goes, relative to the install prefix")
  install(TARGETS pivot_python LIBRARY DESTINATION ${PIVOT_PYTHON_INSTALL_DIR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pivot)
set(CPACK_PACKAGE_VENDOR "Pivot")
set(CPACK_PACKAGE_CONTACT "Pivot <pivot@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Regrasp planning for pivoting manipulation by a humanoid robot")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' packages from what the binaries link (dpkg-shlibdeps), and what the
# Python module imports.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3-numpy, libegl-mesa0, libgl1-mesa-dri")
include(CPack)
