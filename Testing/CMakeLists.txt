find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core (no MPI launcher needed).
add_subdirectory(Cxx)
# MPI tests, each at an explicit rank count.
add_subdirectory(MPI)
# Reader and partition tests (VTK).
if (PARAVIZ_BUILD_PLUGIN)
  add_subdirectory(Data)
  # pvbatch / pvserver / GUI tests of the plugin.
  add_subdirectory(Python)
  # In situ: paraviz-lammps against LAMMPS's own dumps (needs liblammps-dev and pvbatch).
  if (PARAVIZ_HAVE_INSITU AND PARAVIZ_PVBATCH)
    add_subdirectory(InSitu)
  endif ()
endif ()
