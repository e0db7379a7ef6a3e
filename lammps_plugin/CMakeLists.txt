cmake_minimum_required(VERSION 3.20)
project(tunica_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# LAMMPS from the PyPI wheel: its relocatable config lives in <site-packages>/lammps/cmake, and
# MPI (MPICH wheel) has mpi.h in <prefix>/include and libmpi.so in <prefix>/lib.
find_package(Python COMPONENTS Interpreter REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import importlib.util,os; s=importlib.util.find_spec('lammps'); print(os.path.dirname(s.origin))"
  OUTPUT_VARIABLE LAMMPS_PYDIR OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import importlib.metadata as m; f=[p for p in m.files('mpich') if str(p).endswith('libmpi.so')][0]; print(f.locate().resolve().parent)"
  OUTPUT_VARIABLE MPICH_LIBDIR OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT LAMMPS_PYDIR OR NOT EXISTS "${LAMMPS_PYDIR}/include/lammps/pair.h")
  message(FATAL_ERROR "LAMMPS Python wheel with headers not found (pip install 'lammps[mpi]')")
endif()
if(NOT MPICH_LIBDIR)
  message(FATAL_ERROR "MPICH wheel not found (pip install mpich)")
endif()
get_filename_component(MPICH_PREFIX "${MPICH_LIBDIR}" DIRECTORY)
message(STATUS "LAMMPS wheel: ${LAMMPS_PYDIR}; MPICH: ${MPICH_PREFIX}")

add_library(tunicaplugin MODULE
  src/tunica_plugin.cpp src/pair_tunica.cpp src/bond_tunica_wlc.cpp
  src/compute_tunica_wlc.cpp src/compute_tunica_stiffness.cpp src/fix_tunica_contacts.cpp src/tunica_frame.cpp
  src/tunica_command.cpp src/fix_tunica_run.cpp)
# LAMMPS loads only files named *plugin.so from LAMMPS_PLUGIN_PATH. Only the registration
# function is exported, so a second build loaded into the same process cannot mix with this one
set_target_properties(tunicaplugin PROPERTIES PREFIX "" SUFFIX ".so"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(tunicaplugin PRIVATE
  "${LAMMPS_PYDIR}/include/lammps" "${MPICH_PREFIX}/include")
target_compile_definitions(tunicaplugin PRIVATE LAMMPS_SMALLBIG)
# -Wno-psabi: the GCC vectors of pair_tunica.cpp (DeferredEnergy) are passed only inside the plugin
target_compile_options(tunicaplugin PRIVATE -O3 -Wall -Wextra -Wno-unused-parameter -Wno-psabi)
# link the wheel's liblammps and libmpi, found next to the installed package at run time:
# <prefix>/lib/pythonX.Y/site-packages/{tunica,lammps} and <prefix>/lib/libmpi.so.12
target_link_libraries(tunicaplugin PRIVATE "${LAMMPS_PYDIR}/liblammps.so.0" "${MPICH_LIBDIR}/libmpi.so")
set_target_properties(tunicaplugin PROPERTIES
  BUILD_RPATH "${LAMMPS_PYDIR};${MPICH_LIBDIR}"
  INSTALL_RPATH "$ORIGIN/../lammps;$ORIGIN/../../..")

# the force laws alone, with a C interface, for the tests
add_library(tunicalaws SHARED src/tunica_capi.cpp)
set_target_properties(tunicalaws PROPERTIES PREFIX "lib" SUFFIX ".so")
target_compile_options(tunicalaws PRIVATE -O2 -Wall -Wextra)

install(TARGETS tunicaplugin tunicalaws LIBRARY DESTINATION tunica)
# the decks and include files ship with the package, next to the plugin (tunica_inputs)
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/../inputs/" DESTINATION tunica/inputs)
