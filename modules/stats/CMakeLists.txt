# Order statistics, below every module that needs them: the estimators (pdr) must not depend on
# the evaluation (eval) for a median.
spinpdr_add_module(stats
  SOURCES
    src/order.cpp)
