# Sourced by the Slurm scripts. wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.2 s
# until it succeeds; after SECONDS calls the sourcing script's `fail` naming WHAT.
wait_for() {
  local limit=$1 what=$2 start=$SECONDS
  shift 2
  until "$@"; do
    ((SECONDS - start < limit)) || fail "$what: not within $limit s"
    sleep 0.2
  done
}
