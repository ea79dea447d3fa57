# Run at every build (cmake -P): writes the version source with the commit the tree was built
# from; configure_file rewrites it only when the text changes, so an unchanged commit rebuilds
# nothing. Inputs: SOURCE_DIR, TEMPLATE, OUTPUT, VERSION.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE UAVTRACK_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR UAVTRACK_GIT_COMMIT STREQUAL "")
  set(UAVTRACK_GIT_COMMIT "unknown")  # a source tarball without .git
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT dirty STREQUAL "")
    string(APPEND UAVTRACK_GIT_COMMIT "-modified")
  endif()
endif()
set(UAVTRACK_VERSION "${VERSION}")
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
