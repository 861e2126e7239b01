# paraviz_atomtext: the text handling of the atom readers (line reader with offsets, line index,
# tokenizer, strict number parsing, key=value comments, the element table with covalent radii,
# the atom radius rules of AtomRadius.h, gzip-compressed text read with random access:
# GzipStream.h, the ranks' parallel index pass over plain text: LineScan.h, the read-ahead job of
# ReadAhead.h). No VTK, no MPI (zlib, threads); the VTK readers (VTKModule/IO) link it privately,
# Testing/Data/TestAtomText.cxx tests it.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
add_library(paraviz_atomtext STATIC AtomText.cxx AtomRadius.cxx GzipStream.cxx LineScan.cxx
  LAMMPSDump.cxx XYZIndex.cxx Elements.cxx ReadAhead.cxx)
target_link_libraries(paraviz_atomtext PRIVATE ZLIB::ZLIB PUBLIC Threads::Threads)
target_include_directories(paraviz_atomtext PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(paraviz_atomtext PRIVATE -Wall -Wextra)
add_library(ParaViz::atomtext ALIAS paraviz_atomtext)
