/* LD_PRELOAD'ed into the processes of the ASan test run (the asan test preset sets it up):
 * keeps Mesa's DRI driver mapped until the process exits, where eglTerminate (or SDL closing
 * libGL) would dlclose it. Why: Mesa's driver keeps process-lifetime allocations behind its own
 * static pointers (on Debian 12, Mesa 22.3's rtasm executable-memory heap: two 56-byte blocks
 * behind `exec_heap` in src/gallium/auxiliary/rtasm/rtasm_execmem.c, never freed). Once the
 * driver is unmapped LeakSanitizer no longer sees those pointers, reports the blocks as leaked
 * and, the module being gone, cannot name a frame of the stack, so no rule in lsan.supp can
 * match them. With the driver still mapped they are reachable and nothing is reported;
 * lsan.supp's header has the whole investigation.
 *
 * Only handles of libraries named *_dri.so in a dri/ folder are affected: they are made
 * RTLD_NODELETE (glibc lets dlopen(RTLD_NOLOAD | RTLD_NODELETE) promote a loaded library) and
 * then closed as usual, so reference counts stay honest. Every other dlclose is passed through.
 * Plain C without sanitizers, so it can be preloaded into any process ctest starts (xvfb-run,
 * Xvfb, cmake -P) as well as the sanitized tests. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <string.h>

static int is_dri_driver(const char* path) {
  if (!path) return 0;
  const size_t n = strlen(path);
  static const char suffix[] = "_dri.so";
  const size_t s = sizeof suffix - 1;
  return n > s && strcmp(path + n - s, suffix) == 0 && strstr(path, "/dri/") != NULL;
}

int dlclose(void* handle) {
  static int (*real_dlclose)(void*) = NULL;
  if (!real_dlclose) real_dlclose = (int (*)(void*))dlsym(RTLD_NEXT, "dlclose");
  struct link_map* map = NULL;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map && is_dri_driver(map->l_name)) {
    /* takes one more reference and marks it never to be unloaded; give that reference back */
    void* again = dlopen(map->l_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
    if (again) real_dlclose(again);
  }
  return real_dlclose(handle);
}
