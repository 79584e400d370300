# The robot's own estimate: the log-odds mapper and scan matching. Reads
# scans, never the truth.
hphs_object_library(hphs_mapping
  mapper.cc
  scan_matcher.cc)
target_link_libraries(hphs_mapping PUBLIC hphs_core PRIVATE Eigen3::Eigen)
