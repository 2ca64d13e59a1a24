/* What every C test host shares, whichever FMI version it speaks (host_support.h for FMI 2,
 * platform_host3.c for FMI 3): loading the library on POSIX and Windows, CHECK, and the last
 * logged message. Single translation unit per host: everything here is static. */
#ifndef BEARING_FMU_HOST_COMMON_H
#define BEARING_FMU_HOST_COMMON_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) {
    FARPROC f = GetProcAddress(lib, name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
static void close_library(library_t lib) { FreeLibrary(lib); }
static const char *library_error(void) { return "LoadLibraryA failed"; }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static void close_library(library_t lib) { dlclose(lib); }
static const char *library_error(void) { return dlerror(); }
#endif

static int checks = 0;
static int failures = 0;
static char last_message[4096];
static int messages = 0;

#define CHECK(cond)                                                                 \
    do {                                                                            \
        checks++;                                                                   \
        if (!(cond)) {                                                              \
            failures++;                                                             \
            fprintf(stderr, "%s:%d: CHECK failed: %s (last log: %s)\n", __FILE__,   \
                    __LINE__, #cond, last_message);                                 \
        }                                                                           \
    } while (0)

static int logged(const char *needle) { return strstr(last_message, needle) != NULL; }

#endif
