#!/usr/bin/env bash
# Builds one fuzz target with clang's libFuzzer (ASan + UBSan) from the few
# sources it needs, outside the CMake build (which may use gcc), and runs it
# for a while on a working copy of its seed corpus (tests/fuzz/corpus/<dir>).
#   run_libfuzzer.sh CLANGXX SOURCE_DIR WORK_DIR SECONDS [TARGET]
# TARGET: reply_parser (default), team_codec, auth_envelope, cannelloni,
# canopen, vlp16, scenario_loader, robot_config. `--list` prints them.
# Crashes are written to WORK_DIR/crash-* (and the run fails); keep such an
# input as a regression case in the target's corpus folder once fixed.
set -euo pipefail
targets="reply_parser team_codec auth_envelope cannelloni canopen vlp16 scenario_loader robot_config"
if [ "${1:-}" = "--list" ]; then echo "$targets"; exit 0; fi
cxx=$1
src=$2
work=$3
seconds=${4:-20}
target=${5:-reply_parser}
libs=()
defs=()
incs=()
# image_codec.cpp encodes JPEG with OpenCV (the two targets that take it).
opencv_libs=(-lopencv_imgcodecs -lopencv_imgproc -lopencv_core)
case "$target" in
  reply_parser)
    corpus=reply
    sources=(
      tests/fuzz/reply_parser_fuzz.cpp
      onboard/reasoning/reply_validator.cpp onboard/reasoning/request_reader.cpp onboard/reasoning/task_language.cpp
      onboard/reasoning/contracts.cpp onboard/reasoning/prompt_type.cpp onboard/reasoning/bbox_format.cpp
      onboard/reasoning/chat_protocol.cpp onboard/reasoning/image_codec.cpp onboard/reasoning/json_schemas.cpp
      hal/object_vocabulary.cpp)
    libs=(-lpng -lz "${opencv_libs[@]}")
    incs=(-I /usr/include/opencv4) ;;
  team_codec)
    corpus=team_codec
    sources=(tests/fuzz/team_codec_fuzz.cpp onboard/team/team_codec.cpp)
    libs=(-lz) ;;
  auth_envelope)
    corpus=auth_envelope
    sources=(tests/fuzz/auth_envelope_fuzz.cpp onboard/team/auth_envelope.cpp onboard/team/authenticated_team_link.cpp
             onboard/team/team_codec.cpp)
    libs=(-lcrypto -lz) ;;
  cannelloni)
    corpus=cannelloni
    sources=(tests/fuzz/cannelloni_fuzz.cpp drivers/can/cannelloni_codec.cpp) ;;
  canopen)
    corpus=canopen
    sources=(tests/fuzz/canopen_fuzz.cpp drivers/canopen/canopen_codec.cpp) ;;
  vlp16)
    corpus=vlp16
    sources=(tests/fuzz/vlp16_fuzz.cpp drivers/lidar/vlp16_codec.cpp) ;;
  scenario_loader)
    corpus=scenario_loader
    sources=(tests/fuzz/scenario_loader_fuzz.cpp sim_hal/world/scenario_loader.cpp sim_hal/world/scenario_validator.cpp
             sim_hal/world/scenario_writer.cpp sim_hal/world/scenario.cpp sim_hal/world/geometry.cpp
             hal/object_vocabulary.cpp)
    libs=(-lyaml-cpp -lfmt) ;;
  robot_config)
    corpus=robot_config
    sources=(tests/fuzz/robot_config_fuzz.cpp onboard/daemon/robot_config.cpp onboard/daemon/robot_config_agent.cpp
             onboard/daemon/robot_config_can.cpp onboard/daemon/config_reader.cpp onboard/daemon/agent_fields.cpp
             onboard/daemon/team_config.cpp drivers/canopen/can_config.cpp onboard/reasoning/prompt_library.cpp
             onboard/reasoning/prompt_type.cpp onboard/reasoning/contracts.cpp onboard/reasoning/bbox_format.cpp
             onboard/reasoning/task_language.cpp onboard/reasoning/image_codec.cpp onboard/team/auth_envelope.cpp
             onboard/daemon/robot_config_flight.cpp onboard/reasoning/chat_protocol.cpp
             onboard/reasoning/json_schemas.cpp onboard/reasoning/request_reader.cpp hal/object_vocabulary.cpp)
    libs=(-lyaml-cpp -lfmt -lcrypto -lpng -lz "${opencv_libs[@]}")
    incs=(-I /usr/include/opencv4)
    defs=(-DDVLC_SOURCE_DIR="\"$src\"") ;;
  *) echo "run_libfuzzer.sh: unknown target '$target' (targets: $targets)" >&2; exit 2 ;;
esac
mkdir -p "$work/obj" "$work/corpus"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -I "$src"
       -I /usr/include/eigen3 "${incs[@]}" "${defs[@]}")
launcher=()
command -v ccache >/dev/null && launcher=(ccache)
objs=()
for s in "${sources[@]}"; do
  o="$work/obj/$(echo "$s" | tr / _).o"
  # Rebuilt when the source or any project header is newer (ccache makes the
  # unchanged ones cheap).
  if [ ! -f "$o" ] || [ "$src/$s" -nt "$o" ] ||
     [ -n "$(find "$src/onboard" "$src/hal" "$src/drivers" "$src/sim_hal" "$src/tests/fuzz" "$src/tests/unit/backends" \
              -name '*.hpp' -newer "$o" 2>/dev/null | head -1)" ]; then
    echo "libfuzzer[$target]: compiling $s"
    "${launcher[@]}" "$cxx" "${flags[@]}" -c "$src/$s" -o "$o"
  fi
  objs+=("$o")
done
bin="$work/${target}_libfuzzer"
"$cxx" -fsanitize=fuzzer,address,undefined "${objs[@]}" -o "$bin" "${libs[@]}"
cp -n "$src/tests/fuzz/corpus/$corpus"/* "$work/corpus/" 2>/dev/null || true
echo "libfuzzer[$target]: running $bin for ${seconds}s"
exec "$bin" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/corpus"
