// LD_PRELOAD probe for lavapipe (llvmpipe, Mesa 22.3, LLVM 15): logs each
// LLVM module llvmpipe makes (one a shader variant, whether its machine code
// then comes from Mesa's shader cache or not) and each optimisation run (a
// cache miss: real LLVM work), with its duration. Used by
// scripts/count-shader-compiles.sh; see BENCHMARKS.md, "A first run as fast
// as the second". The ICD is dlopened with RTLD_LOCAL, so the real functions
// are looked up in libLLVM itself, not with RTLD_NEXT.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <time.h>

typedef void* Ref;

static void* llvm(void) {
    static void* h;
    if (!h) h = dlopen("libLLVM-15.so.1", RTLD_LAZY | RTLD_NOLOAD);
    if (!h) h = dlopen("libLLVM-15.so.1", RTLD_LAZY);
    return h;
}

static double nowMs(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

Ref LLVMModuleCreateWithNameInContext(const char* name, Ref ctx) {
    static Ref (*real)(const char*, Ref);
    if (!real) real = (Ref(*)(const char*, Ref))dlsym(llvm(), "LLVMModuleCreateWithNameInContext");
    fprintf(stderr, "\n[llvm] module %s\n", name);
    return real(name, ctx);
}

Ref LLVMRunPasses(Ref m, const char* passes, Ref tm, Ref options) {
    static Ref (*real)(Ref, const char*, Ref, Ref);
    if (!real) real = (Ref(*)(Ref, const char*, Ref, Ref))dlsym(llvm(), "LLVMRunPasses");
    const double t0 = nowMs();
    Ref e = real(m, passes, tm, options);
    fprintf(stderr, "\n[llvm] optimise %.1f ms\n", nowMs() - t0);
    return e;
}
