// A shared library that is not a pack: the host must skip it with a message.
extern "C" __attribute__((visibility("default"))) int some_unrelated_function() { return 42; }
