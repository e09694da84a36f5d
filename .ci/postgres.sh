# A throw-away PostgreSQL server on loopback for the multi-machine study test.
# Source this file, then: pg_start (exports HANDOPT_TEST_POSTGRES_URL) ... pg_stop.
# Installs Debian's postgresql package only when no server binaries are found.

_pg_bindir() {
    local d
    for d in /usr/lib/postgresql/*/bin; do
        if [ -x "$d/pg_ctl" ] && [ -x "$d/initdb" ]; then echo "$d"; fi
    done | sort -V | tail -n 1
}

pg_start() {
    local bindir port
    bindir="$(_pg_bindir)"
    if [ -z "$bindir" ]; then
        echo "postgres: no server found, installing Debian's postgresql package" >&2
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends postgresql >/dev/null
        bindir="$(_pg_bindir)"
    fi
    if [ -z "$bindir" ]; then
        echo "postgres: no pg_ctl/initdb under /usr/lib/postgresql after the install" >&2
        return 1
    fi
    # the server refuses to run as root: run it as the package's postgres user
    local -a as=()
    if [ "$(id -u)" = 0 ]; then
        id postgres >/dev/null 2>&1 || useradd --system --no-create-home postgres
        as=(runuser -u postgres --)
    fi
    PG_DATA="$(mktemp -d /tmp/handopt-pg.XXXXXX)"
    if [ "$(id -u)" = 0 ]; then chown postgres "$PG_DATA"; fi
    port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
    "${as[@]}" "$bindir/initdb" -D "$PG_DATA/db" -U handopt -A trust --no-sync --no-instructions >"$PG_DATA/initdb.log"
    "${as[@]}" "$bindir/pg_ctl" -D "$PG_DATA/db" -l "$PG_DATA/server.log" -w -t 60 \
        -o "-c listen_addresses=127.0.0.1 -p $port -k $PG_DATA -c fsync=off -c max_connections=200" start >/dev/null
    PG_CTL="$bindir/pg_ctl"
    PG_AS="${as[*]}"
    "$bindir/createdb" -h 127.0.0.1 -p "$port" -U handopt handopt_test
    export HANDOPT_TEST_POSTGRES_URL="postgresql://handopt@127.0.0.1:$port/handopt_test"
    echo "postgres: $("$bindir/postgres" --version) on 127.0.0.1:$port ($HANDOPT_TEST_POSTGRES_URL)" >&2
}

pg_stop() {
    if [ -n "${PG_DATA:-}" ] && [ -d "$PG_DATA/db" ]; then
        # shellcheck disable=SC2086  # PG_AS is empty or "runuser -u postgres --"
        $PG_AS "$PG_CTL" -D "$PG_DATA/db" -m fast -w stop >/dev/null 2>&1 || true
        rm -rf "$PG_DATA"
    fi
    PG_DATA=""
}
