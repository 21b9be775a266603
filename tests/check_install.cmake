# Installs the build into a fresh temporary prefix and runs the installed binary:
# cmake --install BUILD --prefix PREFIX, then PREFIX/bin/knotbench --version and info, and
# the man page, the completions and the docs where they belong.
# -DBUILD=<build dir> -DPREFIX=<an empty folder to install into>
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}${err}")
endif()
foreach(f bin/knotbench share/man/man1/knotbench.1 share/bash-completion/completions/knotbench
          share/zsh/site-functions/_knotbench share/doc/knotbench/README.md share/doc/knotbench/cli.md)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# The installed binary runs from anywhere: from the prefix, in another folder.
execute_process(COMMAND "${PREFIX}/bin/knotbench" --version WORKING_DIRECTORY "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^knotbench [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)\n$")
  message(FATAL_ERROR "installed knotbench --version: exit ${rc}, '${out}' ${err}")
endif()
execute_process(COMMAND "${PREFIX}/bin/knotbench" info overhand WORKING_DIRECTORY "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "name: +3_1")
  message(FATAL_ERROR "installed knotbench info overhand: exit ${rc}:\n${out}${err}")
endif()
# The man page and the completions know every command the binary lists.
execute_process(COMMAND "${PREFIX}/bin/knotbench" --help OUTPUT_VARIABLE help)
file(READ "${PREFIX}/share/man/man1/knotbench.1" man)
file(READ "${PREFIX}/share/bash-completion/completions/knotbench" bash)
file(READ "${PREFIX}/share/zsh/site-functions/_knotbench" zsh)
string(REGEX MATCHALL "\n  [a-z]+ " commands "${help}")
list(LENGTH commands n)
if(n LESS 10)
  message(FATAL_ERROR "knotbench --help lists only ${n} commands:\n${help}")
endif()
foreach(c ${commands})
  string(STRIP "${c}" c)
  if(NOT man MATCHES "\n\\.SS ${c}\n" OR NOT bash MATCHES "\n    ${c}\\) opts=" OR NOT zsh MATCHES "\n    ${c}\\)\n")
    message(FATAL_ERROR "command ${c} is missing from the man page or a completion")
  endif()
endforeach()
file(REMOVE_RECURSE "${PREFIX}")
