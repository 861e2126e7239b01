# paraviz_insitu_options: the command line of paraviz-lammps and the split of a LAMMPS input
# (InSituOptions.h). No VTK, no LAMMPS, no MPI; Testing/Cxx/TestInSituOptions.cxx tests it, the
# driver (InSitu/) links it.
add_library(paraviz_insitu_options STATIC InSituOptions.cxx)
target_include_directories(paraviz_insitu_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(paraviz_insitu_options PUBLIC paraviz_atomtext)
target_compile_options(paraviz_insitu_options PRIVATE -Wall -Wextra)
