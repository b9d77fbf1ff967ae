// Preloaded into the sanitizer run only: dlclose does nothing, so libraries stay mapped
// until exit. LeakSanitizer runs at exit and can name (and the suppressions file match)
// only libraries that are still mapped; Mesa unloads its driver at eglTerminate, and its
// allocations would otherwise be reported as "<unknown module>", which nothing can match.
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
