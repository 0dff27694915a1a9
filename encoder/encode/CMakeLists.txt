add_executable(wtex-encode wtex_encode_main.cpp)
target_link_libraries(wtex-encode PRIVATE wtex_encoder wtex_cli)

# With MPI (Debian: libopenmpi-dev), wtex-encode also runs as the processes
# of an mpirun or srun launch (docs/scale.md); without, it is the same
# single-process tool. WTEX_WITH_MPI=OFF builds it without MPI even when
# MPI is installed.
option(WTEX_WITH_MPI "build wtex-encode with MPI when MPI is found" ON)
if(WTEX_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(MPI_C_FOUND)
  target_sources(wtex-encode PRIVATE mpi_cluster.cpp)
  # The C API only: OpenMPI's and MPICH's headers otherwise pull in their
  # deprecated C++ bindings, which need a library we do not link.
  target_compile_definitions(wtex-encode PRIVATE WTEX_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(wtex-encode PRIVATE MPI::MPI_C)
endif()
set(WTEX_ENCODE_HAS_MPI ${MPI_C_FOUND} CACHE INTERNAL "wtex-encode is built with MPI")
