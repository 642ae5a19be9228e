# `cmake --install` puts headers, brougham_core, brougham_cli, the executable, the OpenImageIO
# plugin and a CMake package in place: find_package(brougham) then gives brougham::brougham_core
# and brougham::brougham_cli (the command line, include/brougham/cli/run.hpp).
include(CMakePackageConfigHelpers)

install(DIRECTORY include/brougham TYPE INCLUDE)
install(TARGETS brougham_core brougham_cli EXPORT broughamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS brougham RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS brougham_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/brougham)
install(EXPORT broughamTargets NAMESPACE brougham::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brougham)
configure_package_config_file(cmake/broughamConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/broughamConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brougham)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/broughamConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/broughamConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/broughamConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brougham)
