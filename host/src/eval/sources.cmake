# Source files of host/src/eval: CPU evaluation (the double-precision reference and the fast,
# vectorised and threaded evaluator).
set(AREA_SOURCES evaluate.cpp evaluate_fast.cpp evaluate_attributes.cpp displace.cpp)
set(AREA_DEPS Threads::Threads)
