# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package: built with CPack, its files and runtime dependencies checked.
if(DEXTRA_BUILD_GUI)
    add_test(NAME package_contents
             COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-package.sh ${CMAKE_BINARY_DIR})
    dextra_scaled_timeout(_package_timeout 300)
    set_tests_properties(package_contents PROPERTIES LABELS packaging TIMEOUT ${_package_timeout} RUN_SERIAL TRUE)
endif()

# The README's first command as a new user types it: `bash packaging/dev.sh run` installs what is
# missing, configures and builds the preset this tree was made with and starts the studio, which
# quits after its first painted frame. It fails when the script, the preset or the program's
# start breaks (a moved binary did once, and no unit test noticed). Serial: it runs the build.
set(DEXTRA_PRESET "" CACHE STRING "The CMake preset this build was configured with (set by CMakePresets.json)")
if(DEXTRA_BUILD_GUI AND DEXTRA_PRESET)
    add_test(NAME readme_run_command
             COMMAND env QT_QPA_PLATFORM=offscreen DEXTRA_PRESET=${DEXTRA_PRESET}
                     bash ${PROJECT_SOURCE_DIR}/packaging/dev.sh run --quit-after-paint)
    dextra_scaled_timeout(_run_timeout 300)
    set_tests_properties(readme_run_command PROPERTIES LABELS packaging TIMEOUT ${_run_timeout} RUN_SERIAL TRUE)
endif()

# The desktop file and the AppStream metainfo validate.
add_test(NAME desktop_files_valid
         COMMAND sh -c "desktop-file-validate \"$0\" && appstreamcli validate --no-net --pedantic \"$1\""
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.desktop
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.metainfo.xml)
set_tests_properties(desktop_files_valid PROPERTIES LABELS packaging)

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
set_tests_properties(dependencies_complete PROPERTIES LABELS packaging TIMEOUT 60)
