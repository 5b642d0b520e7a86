#pragma once
/// \file
/// The SUNDIALS calls whose form differs between 6.x and 7.x, in one place; everything else
/// the plant calls is the same in both. The build accepts SUNDIALS >= 6.0 and < 8 (checked
/// here and by find_package in src/CMakeLists.txt; Debian 12 ships 6.4.1). What 7.0 changed
/// for us:
///  - SUNContext_Create takes a SUNComm (SUN_COMM_NULL without MPI) instead of a void* (NULL);
///  - CVodeSetErrHandlerFn is gone: errors go to the context's stack of SUNErrHandlerFn
///    (whose default, SUNLogErrHandlerFn, prints to stderr), and warnings go to the logger
///    only;
///  - `realtype` is gone (6.x has both): the code uses `sunrealtype`.
/// Host-only.
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>

#if !defined(SUNDIALS_VERSION_MAJOR) || SUNDIALS_VERSION_MAJOR < 6 || SUNDIALS_VERSION_MAJOR >= 8
#error "uuvtrack needs SUNDIALS >= 6.0 and < 8 (see src/plant/sundials_compat.hpp)"
#endif

namespace uuvtrack::sim::sundials {

static_assert(std::is_same_v<sunrealtype, double>,
              "the plant maps N_Vector data as double: SUNDIALS must use double precision");

/// Receives one SUNDIALS message: `error_code` < 0 for an error (CVODE's flag), > 0 for a
/// warning (6.x only), the module ("CVODE", ...), the function and the text.
using MessageFn = void (*)(int error_code, const char* module, const char* function,
                           const char* message, void* user);

/// SUNContext_Create without MPI.
inline int createContext(SUNContext* ctx) {
#if SUNDIALS_VERSION_MAJOR >= 7
  return SUNContext_Create(SUN_COMM_NULL, ctx);
#else
  return SUNContext_Create(nullptr, ctx);
#endif
}

#if SUNDIALS_VERSION_MAJOR >= 7
namespace detail {
template <MessageFn F>
void errTrampoline(int /*line*/, const char* function, const char* file, const char* message,
                   SUNErrCode error_code, void* user, SUNContext /*ctx*/) {
  // 7.x names the source file, not the module: CVODE's files are cvode*.c, ARKODE's arkode*.c.
  const char* module = (file && std::strstr(file, "cvode"))    ? "CVODE"
                       : (file && std::strstr(file, "arkode")) ? "ARKODE"
                                                               : "SUNDIALS";
  F(static_cast<int>(error_code), module, function, message, user);
}
}  // namespace detail
#else
namespace detail {
template <MessageFn F>
void errTrampoline(int error_code, const char* module, const char* function, char* message,
                   void* user) {
  F(error_code, module, function, message, user);
}
}  // namespace detail
#endif

/// Sends the messages of `ctx` / `cvode_mem` to F(..., user) instead of stderr. Returns a
/// SUNDIALS flag (< 0: failed).
template <MessageFn F>
int setMessageHandler(SUNContext ctx, void* cvode_mem, void* user) {
#if SUNDIALS_VERSION_MAJOR >= 7
  (void)cvode_mem;
  const int flag = SUNContext_ClearErrHandlers(ctx);  // drops the stderr logger
  if (flag < 0) return flag;
  return SUNContext_PushErrHandler(ctx, &detail::errTrampoline<F>, user);
#else
  (void)ctx;
  return CVodeSetErrHandlerFn(cvode_mem, &detail::errTrampoline<F>, user);
#endif
}

/// The same for an ERKStep memory.
template <MessageFn F>
int setErkMessageHandler(SUNContext ctx, void* erk_mem, void* user) {
#if SUNDIALS_VERSION_MAJOR >= 7
  (void)erk_mem;
  const int flag = SUNContext_ClearErrHandlers(ctx);
  if (flag < 0) return flag;
  return SUNContext_PushErrHandler(ctx, &detail::errTrampoline<F>, user);
#else
  (void)ctx;
  return ERKStepSetErrHandlerFn(erk_mem, &detail::errTrampoline<F>, user);
#endif
}

/// The name of an ARKODE return flag (7.x: ARKodeGetReturnFlagName).
inline std::string erkFlagName(int flag) {
#if SUNDIALS_VERSION_MAJOR >= 7 && SUNDIALS_VERSION_MINOR >= 1
  char* name = ARKodeGetReturnFlagName(flag);
#else
  char* name = ERKStepGetReturnFlagName(flag);
#endif
  std::string s = name ? name : ("flag " + std::to_string(flag));
  std::free(name);  // malloc'ed by SUNDIALS
  return s;
}

}  // namespace uuvtrack::sim::sundials
