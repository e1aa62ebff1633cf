# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package: built with CPack, its files and runtime dependencies checked.
if(DEXTRA_BUILD_GUI)
    add_test(NAME package_contents
             COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-package.sh ${CMAKE_BINARY_DIR})
    dextra_scaled_timeout(_package_timeout 300)
    set_tests_properties(package_contents PROPERTIES TIMEOUT ${_package_timeout} RUN_SERIAL TRUE)
endif()

# The desktop file and the AppStream metainfo validate.
add_test(NAME desktop_files_valid
         COMMAND sh -c "desktop-file-validate \"$0\" && appstreamcli validate --no-net --pedantic \"$1\""
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.desktop
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.metainfo.xml)

# Everything the build and the tests use comes from a package packaging/dev.sh installs (or one
# those depend on): a package installed by hand on this machine would otherwise go unnoticed
# until a fresh machine fails. The build's CMake packages and tools are read from its cache;
# these are the programs, run-time plugins and fonts the tests use besides.
set(DEXTRA_TEST_PROGRAMS bash sh dpkg-deb dpkg-shlibdeps file desktop-file-validate appstreamcli fc-list)
set(DEXTRA_TEST_FILES)
foreach(tool moc rcc uic lupdate lrelease)
    if(TARGET Qt6::${tool})
        list(APPEND DEXTRA_TEST_PROGRAMS $<TARGET_FILE:Qt6::${tool}>)
    endif()
endforeach()
if(DEXTRA_BUILD_GUI)
    # Loaded by name at run time: the widget tests' platform and the window icon's SVG engine.
    foreach(plugin platforms/libqoffscreen.so iconengines/libqsvgicon.so)
        list(APPEND DEXTRA_TEST_FILES --file ${QT6_INSTALL_PREFIX}/${QT6_INSTALL_PLUGINS}/${plugin})
    endforeach()
    # tst_language renders the Chinese interface.
    list(APPEND DEXTRA_TEST_FILES --font zh-cn)
endif()
add_test(NAME dependencies_complete
         COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-dependencies.sh ${CMAKE_BINARY_DIR}
                 ${DEXTRA_TEST_FILES} ${DEXTRA_TEST_PROGRAMS})
set_tests_properties(dependencies_complete PROPERTIES TIMEOUT 60)
