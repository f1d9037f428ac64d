# writes OUTPUT from TEMPLATE with the commit of SOURCE_DIR's HEAD (run at every build by the
# tcva_build_info target; configure_file leaves OUTPUT untouched when the
# commit is unchanged, so a build without a new commit recompiles nothing)
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE TCVA_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TCVA_GIT_COMMIT)
  set(TCVA_GIT_COMMIT unknown)
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
