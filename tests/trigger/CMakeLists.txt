# include/uuvtrack/trigger/: the event-trigger gate and its policies (label `trigger`).
uuvtrack_add_test(NAME test_trigger
  SOURCES test_trigger.cpp
  LABELS trigger)
