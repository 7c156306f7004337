# Every dependency is a Debian package; a missing one stops configuration with the package
# to install (ci/bootstrap installs them all).
function(hydro_require package debian)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "${package} not found: install the Debian package '${debian}' "
                        "(or run ci/bootstrap, which installs every dependency)")
  endif()
endfunction()

hydro_require(Eigen3 libeigen3-dev NO_MODULE)
hydro_require(GSL libgsl-dev)
hydro_require(HDF5 libhdf5-dev COMPONENTS C)
hydro_require(GTest libgtest-dev)
hydro_require(benchmark libbenchmark-dev)
hydro_require(OpenMP "g++ (libgomp)" COMPONENTS CXX)
hydro_require(nlohmann_json nlohmann-json3-dev)
hydro_require(toml11 libtoml11-dev)
hydro_require(CLI11 libcli11-dev)

# MPI is optional: with it `mpirun -n R verify ...` farms a sweep over ranks; without it
# verify runs alone, exactly as with MPI and one rank.
find_package(MPI COMPONENTS CXX QUIET)
option(HYDRO_MPI "verify farms sweeps over MPI ranks (default: on when MPI is found)"
       ${MPI_CXX_FOUND})
if(HYDRO_MPI)
  hydro_require(MPI "libopenmpi-dev" COMPONENTS CXX)
endif()

# The Python that runs the report generator must import matplotlib, numpy and h5py; the
# python3 first on PATH may lack them (Debian's packages install for /usr/bin/python3).
if(DEFINED ENV{HYDRO_PYTHON})
  set(HYDRO_PYTHON_DEFAULT "$ENV{HYDRO_PYTHON}")
else()
  set(HYDRO_PYTHON_DEFAULT "")
  foreach(candidate /usr/bin/python3 python3)
    find_program(_py NAMES ${candidate} NO_CACHE)
    if(_py)
      execute_process(COMMAND ${_py} -c "import matplotlib, numpy, h5py"
                      RESULT_VARIABLE _py_ok OUTPUT_QUIET ERROR_QUIET)
      if(_py_ok EQUAL 0)
        set(HYDRO_PYTHON_DEFAULT "${_py}")
        break()
      endif()
    endif()
    unset(_py)
  endforeach()
endif()
set(HYDRO_PYTHON "${HYDRO_PYTHON_DEFAULT}" CACHE FILEPATH "Python with matplotlib, numpy, h5py")
if(HYDRO_PYTHON)
  message(STATUS "Report generator Python: ${HYDRO_PYTHON}")
else()
  message(WARNING "No Python importing matplotlib, numpy and h5py: reports are skipped. "
                  "Install python3-matplotlib python3-h5py python3-numpy.")
endif()
