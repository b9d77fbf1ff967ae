// A shared library that looks like a plugin by name but exports no entry point.
extern "C" int eyehand_something_else(void) { return 1; }
