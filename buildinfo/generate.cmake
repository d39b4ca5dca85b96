# Writes BuildInfo.cpp (TEMPLATE -> OUT) with the version and the git commit of SOURCE_DIR.
# Run at every build (a custom target), it rewrites OUT only when a value changed, so a new
# commit relinks the tools and nothing else. The commit: COMMIT_OVERRIDE when given
# (-DOVERMPS_COMMIT=... at configure, for a source tree without .git); else `git rev-parse` when
# SOURCE_DIR is the top of a git work tree (not a folder inside some other repository), with
# "-dirty" when tracked files differ from it; else "unknown".
set(commit "unknown")
if(COMMIT_OVERRIDE)
  set(commit "${COMMIT_OVERRIDE}")
else()
  find_program(GIT git)
  if(GIT)
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --show-toplevel
                    OUTPUT_VARIABLE top RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(rc EQUAL 0)
      get_filename_component(top "${top}" REALPATH)
      get_filename_component(src "${SOURCE_DIR}" REALPATH)
    endif()
    if(rc EQUAL 0 AND top STREQUAL src)
      execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                      OUTPUT_VARIABLE head RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(rc EQUAL 0 AND head)
        set(commit "${head}")
        execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                        OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
        if(rc EQUAL 0 AND changes)
          set(commit "${commit}-dirty")
        endif()
      endif()
    endif()
  endif()
endif()
configure_file(${TEMPLATE} ${OUT} @ONLY)
