# quality: the hex metrics, validity, topology checks and quality reports.
# Verdict itself (verdict_api.hpp) is linked only by the tests and benchmarks
# that compare with it: the library evaluates the metrics itself.
femesh_layer(quality
  check_hex_topology.cpp
  hex_element_quality.cpp
  hex_quality.cpp
  histogram_svg.cpp
  quality_format.cpp
  quality_histogram.cpp
  quality_report.cpp
  quality_report_html.cpp
  report_page.cpp
  worst_elements.cpp)
