/**
 * @file app.h
 * Entry point of an app (src/modules/interface/app.h): run in task "APP"
 * after system start; it must never return.
 */
#ifndef PB_HOST_APP_H
#define PB_HOST_APP_H

void appMain(void);

#endif /* PB_HOST_APP_H */
