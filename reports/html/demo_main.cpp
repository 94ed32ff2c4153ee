// report_demo OUT_DIR: the demonstration report on synthetic clouds (reports/html/demo.hpp).
#include <exception>
#include <iostream>

#include "reports/html/demo.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: report_demo OUT_DIR\n";
    return 2;
  }
  try {
    bathbench::report::write_demo_report(argv[1]);
    std::cout << argv[1] << "/report.html\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
