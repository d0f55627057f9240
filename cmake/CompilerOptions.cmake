# SPDX-License-Identifier: GPL-2.0-or-later
# Warning and sanitizer flags for vservo's own targets (never for third-party code).
function(vservo_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(VSERVO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# __FILE__ (in asserts such as CV_Assert) relative to the tree, so that the installed
# binaries name no path of this machine. The build tree's include links come last: the
# last matching map wins, and they lie inside the source tree.
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=
                    -fmacro-prefix-map=${PROJECT_BINARY_DIR}/include/=)

# libFuzzer needs coverage instrumentation in every library the targets call.
if(VSERVO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VSERVO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
