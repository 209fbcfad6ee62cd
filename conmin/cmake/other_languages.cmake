# What conmin's targets need to be consumed from projects in other languages and kept free of
# build paths:
#   conmin_link_cxx_runtime(<target>)  the C++ runtime libraries on the link line of consumers
#       that do not link with the C++ compiler (a C or Fortran program: operator new, std::locale)
#   conmin_map_source_paths(<target>)  no source or build path in the compiled objects
#   conmin_share_with_parent()         add_subdirectory(conmin) from a project without C++: the
#       C++ compiler's features and Threads::Threads are made visible to the parent's targets
# and the values the package configuration file records (CONMIN_THREADS_LINK).

# The C++ compiler's own libraries (stdc++ and m for GCC), less the C runtime every linker adds.
set(CONMIN_CXX_RUNTIME "")
foreach(lib IN LISTS CMAKE_CXX_IMPLICIT_LINK_LIBRARIES)
  if(NOT lib MATCHES "^(c|gcc|gcc_s|gcc_eh)$")
    list(APPEND CONMIN_CXX_RUNTIME ${lib})
  endif()
endforeach()
# How Threads::Threads links here ("-pthread", or nothing where libc has the threads), for a
# consumer in which FindThreads cannot run (no C or C++ enabled).
set(CONMIN_THREADS_LINK "${CMAKE_THREAD_LIBS_INIT}")

function(conmin_link_cxx_runtime target)
  target_link_libraries(${target} INTERFACE "$<$<NOT:$<LINK_LANGUAGE:CXX>>:${CONMIN_CXX_RUNTIME}>")
endfunction()

function(conmin_map_source_paths target)
  # __FILE__ and debug information: the checkout as conmin/, the build tree as build/.
  set(maps -ffile-prefix-map=${conmin_SOURCE_DIR}/=conmin/ -ffile-prefix-map=${CMAKE_BINARY_DIR}/=build/)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:${maps}>
    $<$<COMPILE_LANG_AND_ID:Fortran,GNU>:${maps}>)
  # gfortran writes the source name into its I/O statements and runtime checks, which the map
  # does not reach: give it the sources as relative paths (cmake/relative_source.sh).
  if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU" AND CMAKE_HOST_UNIX)
    set_property(TARGET ${target} PROPERTY Fortran_COMPILER_LAUNCHER
      ${conmin_SOURCE_DIR}/cmake/relative_source.sh ${conmin_SOURCE_DIR} ${CMAKE_Fortran_COMPILER_LAUNCHER})
  endif()
endfunction()

macro(conmin_share_with_parent)
  get_directory_property(conmin_parent PARENT_DIRECTORY)
  if(conmin_parent)
    foreach(v CMAKE_CXX_COMPILE_FEATURES CMAKE_CXX98_COMPILE_FEATURES CMAKE_CXX11_COMPILE_FEATURES
        CMAKE_CXX14_COMPILE_FEATURES CMAKE_CXX17_COMPILE_FEATURES CMAKE_CXX20_COMPILE_FEATURES
        CMAKE_CXX23_COMPILE_FEATURES)
      if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
        continue()
      endif()
      set(${v} "${${v}}" PARENT_SCOPE)
    endforeach()
    # Threads::Threads was found in this directory: the parent's targets link it too.
    if(NOT CONMIN_THREADS_FROM_PARENT)
      set_target_properties(Threads::Threads PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endif()
endmacro()
