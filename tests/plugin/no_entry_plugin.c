/* A shared library without HeaveSim's entry point. */
int some_other_function(void) { return 42; }
