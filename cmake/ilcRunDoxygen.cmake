# cmake -DDOXYGEN=... -DDOXYFILE=... -DWARNINGS=... -P ilcRunDoxygen.cmake: runs Doxygen, whose
# warnings go to the file WARNINGS (the Doxyfile's WARN_LOGFILE), and fails when it failed or
# warned, printing the warnings.
file(REMOVE ${WARNINGS})
execute_process(COMMAND ${DOXYGEN} ${DOXYFILE} RESULT_VARIABLE rc)
set(log "")
if(EXISTS ${WARNINGS})
  file(READ ${WARNINGS} log)
endif()
if(NOT log STREQUAL "")
  string(REGEX MATCHALL "[^\n]*: (warning|error): " found "${log}")
  list(LENGTH found count)
  message("${log}")
  message(FATAL_ERROR "Doxygen: ${count} warning(s), listed above and in ${WARNINGS}")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "Doxygen failed (exit ${rc})")
endif()
