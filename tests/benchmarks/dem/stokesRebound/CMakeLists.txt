# The Stokes-number rebound study (doc/dem.md section 1.10): a plain executable, not a ctest
# test. run.sh builds it, runs it and plots doc/figures/stokesRebound.png.
add_executable(stokesRebound stokesRebound.cpp)
target_link_libraries(stokesRebound PRIVATE ccdmDem)
target_compile_options(stokesRebound PRIVATE -Wall -Wextra)
