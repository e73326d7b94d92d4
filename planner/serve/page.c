/* page.c: placeholder, replaced below */
#include "serve_internal.h"
const char serve_page_html[] = "<!DOCTYPE html><title>lockplan</title>";
