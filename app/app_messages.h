/* app_messages.h -- everything the app prints on stderr begins with
 * "scene CMD: " (or "scene: " before a command is known): its own messages,
 * the library's errors, and the library's log lines. */
#ifndef APP_MESSAGES_H
#define APP_MESSAGES_H

#include <stdio.h>

/* The command named in the prefix ("render"); NULL: plain "scene: ". */
void app_set_command(const char *name);

/* One prefixed line on stderr (the newline is added). */
void app_message(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The stream to hand the library as its log: stderr, with the prefix at the
 * start of every line (falls back to stderr itself if it cannot be made). */
FILE *app_log(void);

#endif /* APP_MESSAGES_H */
