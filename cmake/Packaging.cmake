# find_package(icub_twin) support: installs the libraries, their headers and a config file.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

install(TARGETS icub_common perception recognition sim datasets scenarios EXPORT icub_twinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY common/include/ perception/include/ recognition/include/ sim/include/
                  datasets/include/ scenarios/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT icub_twinTargets NAMESPACE icub_twin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_twin)
configure_package_config_file(cmake/icub_twinConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/icub_twinConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_twin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/icub_twinConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/icub_twinConfig.cmake cmake/ImportedTargets.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/icub_twinConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/icub_twin)
