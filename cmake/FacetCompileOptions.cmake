# Compile options shared by every facet target: facet_target_options(<target>).
# -ffp-contract=off everywhere: no fused multiply-add, so float results do not
# depend on which CPU or compiler contracted an expression.
function(facet_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
  if(FACET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_compile_options(-ffp-contract=off)

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build. Any undefined
# behaviour aborts (no recovery), so a test cannot pass over it. FacetInstall.cmake
# puts the link flags into the installed package, since a program linking these
# static libraries needs the sanitizer runtimes too.
set(FACET_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
if(FACET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(${FACET_SANITIZER_LINK_FLAGS})
endif()
