# Tests of sim/safety: the regions, strikes of the ISO/TS 15066 body regions and the largest
# safe speed.
mrms_add_test(safety_tests regions_test.cc strike_check_test.cc vmax_search_test.cc LIBS mrms_safety)
