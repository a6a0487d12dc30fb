# REPOSE_GIT_COMMIT: the commit the sources are checked out at (12 hex digits), "unknown" outside
# git or without it. The checkout's HEAD, the branch ref it names and packed-refs are configure
# dependencies, so a commit (or a checkout of another branch) reconfigures and the next build
# names it.
set(REPOSE_GIT_COMMIT unknown)
find_package(Git QUIET)

function(repose_git_path name out)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${name}
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  set(${out} ${path} PARENT_SCOPE)
endfunction()

if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE commit RESULT_VARIABLE commit_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(commit_rc EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
    set(REPOSE_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE head_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    set(watched HEAD packed-refs ${head_ref})
    foreach(name IN LISTS watched)
      repose_git_path(${name} file)
      if(file AND EXISTS ${file})
        set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
      endif()
    endforeach()
  endif()
endif()
message(STATUS "repose ${PROJECT_VERSION}, commit ${REPOSE_GIT_COMMIT}")
