# Sourced by .ci/run: installs what the test command needs and is missing (Debian packages).
need=()
command -v java >/dev/null || need+=(openjdk-17-jdk-headless)
command -v javac >/dev/null || need+=(openjdk-17-jdk-headless)
command -v mvn >/dev/null || need+=(maven)
command -v python3 >/dev/null || need+=(python3)
python3 -c 'import ensurepip, venv' 2>/dev/null || need+=(python3-venv)
# node and npm: the TypeScript MCAP interop tests (run-tests installs their packages with npm ci)
command -v node >/dev/null || need+=(nodejs)
command -v npm >/dev/null || need+=(npm)
# Mosquitto (the broker) and its clients (mosquitto_sub, mosquitto_pub): the shared-space tests run
# against a real broker; without it they skip with a message. The broker lives in /usr/sbin.
command -v mosquitto >/dev/null || [ -x /usr/sbin/mosquitto ] || need+=(mosquitto)
command -v mosquitto_sub >/dev/null || need+=(mosquitto-clients)
if [ ${#need[@]} -gt 0 ]; then
  echo ".ci/run: installing ${need[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq "${need[@]}"
fi
java -version 2>&1 | sed -n 1p   # sed reads everything: head would close the pipe early (pipefail)
mvn -v 2>&1 | sed -n 1p
python3 --version
node --version 2>&1 | sed -n 1p
{ command -v mosquitto || echo /usr/sbin/mosquitto; } | xargs -I{} sh -c '{} -h 2>&1 | sed -n 1p'
# The reference data (../shared) is optional: tests that need it skip with a message when it is absent.
[ -d ../shared ] || echo ".ci/run: ../shared is absent; data-driven tests will be skipped" >&2
