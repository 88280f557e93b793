#!/usr/bin/env bash
# Builds the reply-parser fuzz target with clang's libFuzzer (ASan + UBSan)
# from the few sources it needs, outside the CMake build (which may use gcc),
# and runs it for a while on a working copy of the corpus.
#   run_libfuzzer.sh CLANGXX SOURCE_DIR WORK_DIR SECONDS
set -euo pipefail
cxx=$1
src=$2
work=$3
seconds=${4:-20}
mkdir -p "$work/obj" "$work/corpus"
sources=(
  tests/fuzz/reply_parser_fuzz.cpp
  onboard/reasoning/reply_validator.cpp onboard/reasoning/request_reader.cpp onboard/reasoning/task_language.cpp
  onboard/reasoning/contracts.cpp onboard/reasoning/prompt_type.cpp onboard/reasoning/bbox_format.cpp
  onboard/reasoning/chat_protocol.cpp onboard/reasoning/image_codec.cpp onboard/reasoning/json_schemas.cpp
  hal/object_vocabulary.cpp
)
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -I "$src")
launcher=()
command -v ccache >/dev/null && launcher=(ccache)
objs=()
for s in "${sources[@]}"; do
  o="$work/obj/$(echo "$s" | tr / _).o"
  if [ ! -f "$o" ] || [ "$src/$s" -nt "$o" ] || [ -n "$(find "$src/onboard/reasoning" "$src/hal" "$src/tests/unit/backends" -name '*.hpp' -newer "$o" 2>/dev/null | head -1)" ]; then
    echo "libfuzzer: compiling $s"
    "${launcher[@]}" "$cxx" "${flags[@]}" -c "$src/$s" -o "$o"
  fi
  objs+=("$o")
done
bin="$work/reply_parser_libfuzzer"
"$cxx" -fsanitize=fuzzer,address,undefined "${objs[@]}" -o "$bin" -lpng -lz
cp -n "$src"/tests/fuzz/corpus/reply/* "$work/corpus/" 2>/dev/null || true
echo "libfuzzer: running $bin for ${seconds}s"
exec "$bin" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/corpus"
