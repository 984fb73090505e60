#!/usr/bin/env bash
# aipc stopped by SIGTERM or SIGINT while espeak-ng speaks (--speak): no temporary file is left
# beside the WAV, the child does not outlive aipc, and aipc ends by the signal.
#   interrupted_speak.sh AIPC SOURCE WORK
# A stand-in espeak-ng on PATH writes the start of a WAV, then waits to be stopped.
set -u
aipc=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work/bin"
cat > "$work/bin/espeak-ng" <<'STANDIN'
#!/usr/bin/env bash
out=""
while [ $# -gt 0 ]; do [ "$1" = -w ] && out=$2; shift; done
printf 'RIFF' > "$out"
cat > /dev/null
echo $$ > "$(dirname "$out")/espeak.pid"
exec sleep 60
STANDIN
chmod +x "$work/bin/espeak-ng"
status=0
for signal in TERM INT; do
  rm -f "$work/espeak.pid"
  PATH="$work/bin:$PATH" "$aipc" -I "$source" compile "$source/examples/replace-pcb.aip" --problem replace-board-7 \
    --agent crew-novice --target english --speak "$work/out.wav" > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do [ -s "$work/espeak.pid" ] && break; sleep 0.05; done
  if [ ! -s "$work/espeak.pid" ]; then echo "SIG$signal: the stand-in espeak-ng did not start"; kill -9 $pid; exit 1; fi
  child=$(cat "$work/espeak.pid")
  kill -s "$signal" $pid
  wait $pid
  code=$?
  sleep 0.2
  if kill -0 "$child" 2> /dev/null; then echo "SIG$signal: espeak-ng ($child) outlived aipc"; kill -9 "$child"; status=1; fi
  left=$(find "$work" -maxdepth 1 -name '.*tmp*' -o -maxdepth 1 -name 'out.wav*')
  if [ -n "$left" ]; then echo "SIG$signal: files left behind: $left"; status=1; fi
  expected=$((128 + $(kill -l "$signal")))
  if [ "$code" -ne "$expected" ]; then echo "SIG$signal: aipc exited $code, not $expected"; status=1; fi
done
exit $status
