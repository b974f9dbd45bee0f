# The paper's HPA pipeline: sampler and fast kernel, performance grid, row-sweep boundary,
# smoothing, the HPA frame. Built on workcell::robot; reads and writes no files.
workcell_add_library(hpa
  src/boundary.cc
  src/capability_agreement.cc
  src/binning_lanes.cc
  src/capability_map.cc
  src/chain_record.cc
  src/fast_kernel.cc
  src/fast_kernel_lanes.cc
  src/grid.cc
  src/hpa_frame.cc
  src/hpa.cc
  src/polygon.cc
  src/sampler.cc
  src/smoothing.cc)
target_link_libraries(workcell_hpa PUBLIC workcell::robot PRIVATE Threads::Threads)

# The fast kernel's translation unit alone gets the vectorising flags (no -ffast-math anywhere;
# -fno-math-errno lets sqrt be one vector instruction: IEEE results, errno unused).
option(WORKCELL_NATIVE "Compile the fast sampling kernel for this machine's CPU (-march=native)" ON)
set(workcell_kernel_flags -O3 -fopenmp-simd -fno-math-errno)
if(WORKCELL_NATIVE)
  list(APPEND workcell_kernel_flags -march=native)
endif()
set_source_files_properties(src/fast_kernel_lanes.cc PROPERTIES COMPILE_OPTIONS "${workcell_kernel_flags}")
# The capability map's binning of a block, the same flags and two more: -ffp-contract=off (no
# fused multiply-add, so a lane rounds exactly as DirectionBins::Bin does on the baseline CPU:
# the same bins, the same map bytes, on every x86-64) and -fno-trapping-math (the selects may
# compute a division or square root whose lane is discarded; results stay IEEE, no trap is
# ever enabled), without which GCC keeps the loop scalar.
set_source_files_properties(src/binning_lanes.cc PROPERTIES COMPILE_OPTIONS
  "${workcell_kernel_flags};-ffp-contract=off;-fno-trapping-math")
