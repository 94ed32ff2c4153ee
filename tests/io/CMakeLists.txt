# Tests of datasets/io (PCD, PLY, LZF, atomic files) and datasets/recorded.
bathbench_test(test_io_cloud SOURCES test_cloud_io.cpp test_lzf.cpp LIBS bathbench_io)
