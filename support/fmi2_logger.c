/*
 * A C-variadic fmi2CallbackLogger for the Rust tests and the packager's demonstration.
 *
 * Stable Rust cannot define a variadic function, and calling a fixed-arity function through the
 * variadic fmi2CallbackLogger type is undefined behaviour, so the variadic end lives here: it
 * formats the message with the caller's arguments and hands the finished text to Rust.
 */

#include <stdarg.h>
#include <stdio.h>

/* The few FMI 2.0 types needed, as in fmi2TypesPlatform.h and fmi2FunctionTypes.h. */
typedef void *fmi2ComponentEnvironment;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;

/* Implemented in Rust by whoever links this file: receives the formatted message. */
extern void fmi2_log_message(void *env, const char *instance, int status, const char *category,
                             const char *text);

/* Longer messages are truncated: a log line is never worth an allocation inside a callback. */
#define FMI2_LOG_BUFFER 4096

void fmi2_forwarding_logger(fmi2ComponentEnvironment env, fmi2String instanceName,
                            fmi2Status status, fmi2String category, fmi2String message, ...) {
    char text[FMI2_LOG_BUFFER];
    va_list args;
    text[0] = '\0';
    if (message != NULL) {
        va_start(args, message);
        vsnprintf(text, sizeof text, message, args);
        va_end(args);
    }
    fmi2_log_message(env, instanceName, (int)status, category, text);
}
