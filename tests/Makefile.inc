## Test suites (included from the top Makefile.am).
TESTS =
check_PROGRAMS =
