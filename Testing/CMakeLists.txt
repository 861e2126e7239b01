find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core (no MPI launcher needed).
add_subdirectory(Cxx)
# MPI tests of the headless renderer, each at an explicit rank count (OSMesa).
if (NOT PARAVIZ_CORE_ONLY)
  add_subdirectory(MPI)
endif ()
# The readers' VTK-free text tests; with the plugin, the reader and partition tests (VTK).
add_subdirectory(Data)
if (PARAVIZ_BUILD_PLUGIN)
  # pvbatch / pvserver / GUI tests of the plugin.
  add_subdirectory(Python)
  # In situ: paraviz-lammps against LAMMPS's own dumps (needs liblammps-dev and pvbatch).
  if (PARAVIZ_HAVE_INSITU AND PARAVIZ_PVBATCH)
    add_subdirectory(InSitu)
  endif ()
endif ()

# One C++ style for every file (.clang-format: ParaView's, Allman braces, 100 columns): fails on
# any C++ file of the tree that clang-format would change. Format with
# `git ls-files '*.cxx' '*.h' | xargs clang-format -i` (or `git clang-format` for a change).
find_program(PARAVIZ_CLANG_FORMAT NAMES clang-format clang-format-14)
if (PARAVIZ_CLANG_FORMAT)
  file(GLOB_RECURSE _paraviz_cxx_files LIST_DIRECTORIES false CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/src/*.cxx" "${PROJECT_SOURCE_DIR}/src/*.h"
    "${PROJECT_SOURCE_DIR}/VTKModule/*.cxx" "${PROJECT_SOURCE_DIR}/VTKModule/*.h"
    "${PROJECT_SOURCE_DIR}/Testing/*.cxx" "${PROJECT_SOURCE_DIR}/Testing/*.h"
    "${PROJECT_SOURCE_DIR}/Benchmarks/*.cxx" "${PROJECT_SOURCE_DIR}/Benchmarks/*.h"
    "${PROJECT_SOURCE_DIR}/InSitu/*.cxx" "${PROJECT_SOURCE_DIR}/InSitu/*.h"
    "${PROJECT_SOURCE_DIR}/Plugin/*.cxx" "${PROJECT_SOURCE_DIR}/Plugin/*.h")
  add_test(NAME paraviz_clang_format
    COMMAND "${PARAVIZ_CLANG_FORMAT}" --dry-run --Werror ${_paraviz_cxx_files})
  set_tests_properties(paraviz_clang_format PROPERTIES TIMEOUT 300 LABELS "style")
else ()
  message(STATUS "paraviz_clang_format: clang-format not found; the style test is not added")
endif ()

