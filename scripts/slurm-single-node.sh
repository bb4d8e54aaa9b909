#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine (Debian slurm-wlm + munge), for the Slurm end-to-end test
# (tests/test_slurm_e2e.py) and for trying profiles/slurm without a cluster. Needs root; the packages come
# from ./install.sh.
#
#   scripts/slurm-single-node.sh start    # write /etc/slurm/slurm.conf, start munged, slurmctld, slurmd; wait for the node
#   scripts/slurm-single-node.sh status   # exit 0 if the controller answers and the node is up
#   scripts/slurm-single-node.sh stop     # stop the three daemons (by their pid files), remove the slurm.conf it wrote
#
# The configuration is the one that works without systemd and without cgroup delegation (containers, gVisor):
# proctrack/linuxproc, task/none, no cgroup plugin, SlurmUser/SlurmdUser root, one node with the CPUs and memory
# `slurmd -C` reports, one default partition. There is no slurmdbd: accounting_storage/none, so the Snakemake
# plugin queries job states with squeue (MinJobAge keeps finished jobs listed for an hour), and
# jobcomp/filetxt writes one line per finished job to $JOBCOMP_LOG — the test's proof that jobs ran under Slurm.
set -euo pipefail

PARTITION="${SLURM_SINGLE_NODE_PARTITION:-single}"
CONF=/etc/slurm/slurm.conf
MARKER="# written by radius-fall-fe scripts/slurm-single-node.sh"
STATE=/var/spool/slurm-single-node
LOGS=/var/log/slurm-single-node
RUN=/run/slurm-single-node
JOBCOMP_LOG="$LOGS/jobcomp.log"

die() {
    echo "slurm-single-node: $*" >&2
    exit 1
}

is_up() {
    # controller answers and the node is usable (idle, mixed or allocated; not down/drained/unknown)
    timeout 10 scontrol ping 2>/dev/null | grep -q "is UP" || return 1
    timeout 10 sinfo -h -p "$PARTITION" -o "%T" 2>/dev/null | grep -Eq "^(idle|mixed|allocated|completing)"
}

alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_conf() {
    if [ -f "$CONF" ] && ! grep -qF "$MARKER" "$CONF"; then
        die "$CONF exists and was not written by this script; refusing to overwrite a site configuration"
    fi
    local node cpus mem
    node="$(hostname -s)"
    # the machine's real CPUs and memory, as slurmd itself detects them
    cpus="$(slurmd -C | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' | head -1)"
    mem="$(slurmd -C | sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' | head -1)"
    [ -n "$cpus" ] && [ -n "$mem" ] || die "slurmd -C did not report CPUs and RealMemory"
    mkdir -p /etc/slurm
    cat >"$CONF.new" <<EOF
$MARKER
ClusterName=singlenode
SlurmctldHost=$node(127.0.0.1)
AuthType=auth/munge
CryptoType=crypto/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=$LOGS/slurmctld.log
SlurmdLogFile=$LOGS/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# no cgroups: processes tracked through /proc, no task binding
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$JOBCOMP_LOG
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
# finished jobs stay in squeue --states=all for an hour (the plugin's squeue status queries need >= 2 min)
MinJobAge=3600
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
    # exit status 0: the configuration changed
    if cmp -s "$CONF.new" "$CONF"; then
        rm "$CONF.new"
        return 1
    fi
    mv "$CONF.new" "$CONF"
}

start_munge() {
    # Debian's munge package creates the key on install; make one if it is missing
    if [ ! -s /etc/munge/munge.key ]; then
        mungekey --create --keyfile=/etc/munge/munge.key
    fi
    chown munge:munge /etc/munge /etc/munge/munge.key
    chmod 0700 /etc/munge
    chmod 0400 /etc/munge/munge.key
    mkdir -p /run/munge /var/lib/munge /var/log/munge
    chown munge:munge /run/munge /var/lib/munge /var/log/munge
    chmod 0755 /run/munge
    chmod 0700 /var/lib/munge /var/log/munge
    if ! alive /run/munge/munged.pid; then
        runuser -u munge -- /usr/sbin/munged
    fi
    for _ in $(seq 50); do
        munge -n </dev/null | unmunge >/dev/null 2>&1 && return 0
        sleep 0.2
    done
    die "munged does not answer (see /var/log/munge/munged.log)"
}

start() {
    [ "$(id -u)" -eq 0 ] || die "must run as root (it writes $CONF and starts the Slurm daemons)"
    command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null ||
        die "slurm-wlm and munge are not installed (./install.sh installs them)"
    local changed=0
    write_conf && changed=1
    mkdir -p "$STATE/ctld" "$STATE/d" "$LOGS" "$RUN"
    start_munge
    # daemons already running with an older slurm.conf re-read it
    if [ "$changed" -eq 1 ] && alive "$RUN/slurmctld.pid"; then
        scontrol reconfigure
    fi
    alive "$RUN/slurmctld.pid" || slurmctld
    alive "$RUN/slurmd.pid" || slurmd
    for _ in $(seq 120); do
        if is_up; then
            echo "slurm-single-node: up — $(sinfo -h -o '%P %D node(s) %c CPUs %m MB %T')"
            return 0
        fi
        # a node that registered as down (e.g. after an unclean stop) is returned to service
        if sinfo -h -o "%T" 2>/dev/null | grep -Eq "^(down|drained|draining)"; then
            scontrol update nodename="$(hostname -s)" state=resume 2>/dev/null || true
        fi
        sleep 0.5
    done
    tail -n 20 "$LOGS/slurmctld.log" "$LOGS/slurmd.log" >&2 || true
    die "the node did not come up within 60 s (logs above)"
}

stop() {
    local pidfile
    for pidfile in "$RUN/slurmd.pid" "$RUN/slurmctld.pid" /run/munge/munged.pid; do
        if alive "$pidfile"; then
            kill "$(cat "$pidfile")"
            for _ in $(seq 50); do
                alive "$pidfile" || break
                sleep 0.2
            done
        fi
    done
    # A client configuration whose controller is gone makes every scontrol wait for it, and the Snakemake Slurm
    # plugin runs one whenever it is imported, local runs included (docs/cluster.md): only ours is removed.
    if [ -f "$CONF" ] && grep -qF "$MARKER" "$CONF"; then
        rm -f "$CONF"
    fi
}

case "${1:-}" in
start) start ;;
stop) stop ;;
status) is_up ;;
*) die "usage: $0 start|stop|status" ;;
esac
