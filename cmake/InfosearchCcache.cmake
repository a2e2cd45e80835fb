# ccache refuses ("could not use precompiled header") every compilation that uses a precompiled header unless its
# sloppiness includes pch_defines and time_macros (ccache's manual, "Precompiled headers"). When the compiler launcher
# is ccache, it runs with those two added to the sloppiness the user's configuration already has, so a developer's
# rebuilds still hit the cache. CI builds without ccache are not affected.
foreach(_infosearch_lang C CXX)
  set(_infosearch_launcher "${CMAKE_${_infosearch_lang}_COMPILER_LAUNCHER}")
  if(NOT CMAKE_DISABLE_PRECOMPILE_HEADERS AND _infosearch_launcher MATCHES "(^|/)ccache$")
    execute_process(COMMAND ${_infosearch_launcher} --get-config sloppiness
      OUTPUT_VARIABLE _infosearch_sloppiness OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    string(REPLACE " " "" _infosearch_sloppiness "${_infosearch_sloppiness}")
    foreach(_infosearch_needed pch_defines time_macros)
      if(NOT _infosearch_sloppiness MATCHES "(^|,)${_infosearch_needed}(,|$)")
        string(APPEND _infosearch_sloppiness ",${_infosearch_needed}")
      endif()
    endforeach()
    string(REGEX REPLACE "^," "" _infosearch_sloppiness "${_infosearch_sloppiness}")
    # A normal variable: it shadows the cache entry for this configure only, so reconfiguring never wraps twice.
    set(CMAKE_${_infosearch_lang}_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=${_infosearch_sloppiness} ${_infosearch_launcher})
  endif()
endforeach()
