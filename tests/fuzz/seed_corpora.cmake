# Seed corpora of the fuzz targets, made from the files the project ships (reference/, examples/)
# so that no input is kept twice in the repository, plus the few hand-written seeds of
# tests/fuzz/seeds/<target>/ (formats no shipped file is written in: laminate notation, ranges).
#   cmake -DSOURCE=<checkout> -DDEST=<folder> -P tests/fuzz/seed_corpora.cmake
# writes DEST/<target>/<file> for every target. Rerunning replaces the folders.
cmake_minimum_required(VERSION 3.20)
if(NOT SOURCE OR NOT DEST)
  message(FATAL_ERROR "usage: cmake -DSOURCE=<checkout> -DDEST=<folder> -P seed_corpora.cmake")
endif()

set(targets conmin_problem conmin_expression plate_case bem_case case_file csv laminate range conmin_diff)
foreach(t IN LISTS targets)
  file(REMOVE_RECURSE ${DEST}/${t})
  file(MAKE_DIRECTORY ${DEST}/${t})
  file(GLOB own ${SOURCE}/tests/fuzz/seeds/${t}/*)
  if(own)
    file(COPY ${own} DESTINATION ${DEST}/${t})
  endif()
endforeach()

# Copies each file to DEST/<target>/ under a name made of its path (several are "problem.json").
function(seed target)
  foreach(f IN LISTS ARGN)
    file(RELATIVE_PATH rel ${SOURCE} ${f})
    string(REPLACE "/" "_" name ${rel})
    configure_file(${f} ${DEST}/${target}/${name} COPYONLY)
  endforeach()
endfunction()

# Writes `text` to DEST/<target>/<its SHA-1> (duplicates collapse).
function(seed_text target text)
  string(SHA1 name "${text}")
  file(WRITE ${DEST}/${target}/${name} "${text}")
endfunction()

# CONMIN problem files, and every expression in them on its own (the objective's, the
# constraints', their gradients').
file(GLOB problems ${SOURCE}/reference/conmin-legacy/*/problem.json ${SOURCE}/reference/examples/*.json
  ${SOURCE}/examples/*/*.json)
seed(conmin_problem ${problems})
# Calls `fn` with each entry of the array `key` of `json` (none if the key is absent).
function(for_each_json_item json key fn)
  string(JSON n ERROR_VARIABLE err LENGTH "${json}" ${key})
  if(NOT err AND n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON item GET "${json}" ${key} ${i})
      cmake_language(CALL ${fn} "${item}")
    endforeach()
  endif()
endfunction()
function(seed_expression text)
  seed_text(conmin_expression "${text}")
endfunction()
function(seed_expressions json)  # the block's "expression" and "gradient" entries
  string(JSON e ERROR_VARIABLE err GET "${json}" expression)
  if(NOT err)
    seed_expression("${e}")
  endif()
  for_each_json_item("${json}" gradient seed_expression)
endfunction()
foreach(p IN LISTS problems)
  file(READ ${p} text)
  string(JSON objective ERROR_VARIABLE err GET "${text}" objective)
  if(NOT err)
    seed_expressions("${objective}")
  endif()
  for_each_json_item("${text}" constraints seed_expressions)
endforeach()

seed(plate_case ${SOURCE}/reference/fe-benchmarks/plate-example.json)

file(GLOB cases ${SOURCE}/reference/cases/*.json)
seed(bem_case ${cases})
seed(case_file ${cases})
# The default case with the constrained study's "optimization" block and ply strengths: a case
# file of `propopt optimize` with design constraints.
file(READ ${SOURCE}/reference/cases/default.json default_case)
file(READ ${SOURCE}/reference/constrained-study.json study)
string(JSON optimization GET "${study}" optimization)
string(JSON strengths GET "${study}" material strengths)
string(JSON constrained SET "${default_case}" optimization "${optimization}")
string(JSON constrained SET "${constrained}" material strengths "${strengths}")
string(JSON constrained SET "${constrained}" optimization conmin "{\"ITMAX\": 40, \"DELFUN\": 1e-5}")
string(JSON constrained SET "${constrained}" optimization start_deg "[0, 0]")
seed_text(case_file "${constrained}")

file(GLOB tables ${SOURCE}/reference/propeller-4102/*.csv ${SOURCE}/reference/fe-benchmarks/*.csv
  ${SOURCE}/reference/paper-tables.csv)
seed(csv ${tables})

# conmin-diff: a legacy printout and its REAL*8 rerun, and the two call traces, as "A --8<-- B"
# (the pairs under 40 kB).
file(GLOB legacy LIST_DIRECTORIES true ${SOURCE}/reference/conmin-legacy/*)
foreach(dir IN LISTS legacy)
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(case ${dir} NAME)
  foreach(pair "legacy-output.txt;legacy-output.r8.txt" "calls.csv;calls.r8.csv")
    list(GET pair 0 a)
    list(GET pair 1 b)
    if(EXISTS ${dir}/${a} AND EXISTS ${dir}/${b})
      file(SIZE ${dir}/${a} sa)
      file(SIZE ${dir}/${b} sb)
      math(EXPR bytes "${sa} + ${sb}")
      if(bytes LESS 40000)  # the long runs' files make every execution slow and add little
        file(READ ${dir}/${a} ta)
        file(READ ${dir}/${b} tb)
        file(WRITE ${DEST}/conmin_diff/${case}_${a} "${ta}\n--8<--\n${tb}")
      endif()
    endif()
  endforeach()
endforeach()
