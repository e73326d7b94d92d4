/* page.c: the page of GET / (planner/serve/page.html, embedded by CMake as
 * serve_page.h; the 3D view inside it is the HTML of POST /v1/draw, which
 * carries the project's viewer, planner/draw/viewer.js). */
#include "serve_internal.h"
#include "serve_page.h" /* generated: static const char serve_page_bytes[] */

const char* serve_page_html(void) {
  return serve_page_bytes;
}
