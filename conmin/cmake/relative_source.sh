#!/bin/sh
# Compiler launcher for GNU Fortran: relative_source.sh <source root> <compiler> <args...>
# gfortran records the source file's name, as given on its command line, in every I/O statement
# and runtime check ("At line 12 of file ..."), and -ffile-prefix-map does not reach those
# strings. CMake gives the source as an absolute path; this passes the arguments naming files
# under <source root> as paths relative to the working directory instead, so that no installed
# library holds the build machine's source path. Everything else is passed on unchanged.
root=$1
shift
[ $# -gt 0 ] || exit 2
compiler=$1
shift
for arg do
  shift
  case $arg in
    "$root"/*)
      if [ -f "$arg" ] && relative=$(realpath --relative-to=. "$arg" 2>/dev/null); then
        arg=$relative
      fi
      ;;
  esac
  set -- "$@" "$arg"
done
exec "$compiler" "$@"
