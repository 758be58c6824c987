"""Isolation and limits for every process that runs a student's code.

``python -m course grade`` starts two processes per notebook, both through
:class:`Jailed`: the *cell runner* (:mod:`course.grading.runner`) and the *answer
collector* (:mod:`course.grading.collector`). Each one gets

* **limits**, sandboxed or not (POSIX ``setrlimit`` before ``exec``): address space
  (``--memory``, default 2 GiB), CPU seconds, a process count, a file size, no core
  dumps, and a wall clock kept by the grader;
* **its own session**, so no controlling terminal: its output goes to pipes the grader
  reads and caps, never to the grader's terminal;
* **a clean environment**: a private ``HOME``, IPython profile, Jupyter runtime and
  matplotlib config in a fresh temporary folder, none of the grader's variables, and
  no variable or host name that says "grader" (the secret seed, not secrecy about
  being graded, is what makes precomputed answers worthless: a process can always
  tell it is in a sandbox);
* **isolation** with bubblewrap (``--sandbox bwrap``, or ``auto`` when it works): new
  PID, network, IPC and UTS namespaces, and a new user namespace for an instructor who
  is not root; a root file system that holds only the system folders, Python and the
  ``course`` package, all read-only, plus the private folder (the notebook's copy)
  at ``/home/student`` (a sized tmpfs, ``Limits.disk``, holding read-only copies of
  the grader's files, so nothing the notebook writes reaches the instructor's disk), a
  small ``/tmp`` and a small ``/dev/shm`` (``Limits.shared_memory``). ``solutions/``, the other
  submissions, the grader's files and the reports are not in it; any of them that lies
  inside a bound folder is masked with an empty tmpfs. The sandbox dies with the grader.

When the grader runs as root, the student's processes run as a fresh unprivileged user
id (Linux does not count processes against root, and a user of its own can signal or
read nothing else); without the sandbox this needs Python and ``course`` readable by
other users, else the processes run as root and the report says so.

At the end :meth:`Jailed.kill` ends the process group, the PID namespace (bubblewrap)
and every process of the private user id, so nothing is left behind. Without the
sandbox, a process that started its own session can outlive the grader unless the
grader is root (documented limit).
"""

import dataclasses
import json
import os
import secrets
import shutil
import signal
import struct
import subprocess
import sys
import threading
import time

__all__ = ["Isolation", "Jailed", "Limits", "SANDBOX_CHOICES", "choose_isolation"]

SANDBOX_CHOICES = ("auto", "bwrap", "none")

#: Where the private folder appears inside the sandbox.
SANDBOX_HOME = "/home/student"

#: Bytes of a process's stderr kept for the report (the rest is read and dropped).
STDERR_KEPT = 4000

#: System folders bound read-only into the sandbox (the ones that exist).
SYSTEM_DIRS = ("/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32", "/etc")

_UID_RANGE = (2_000_000_000, 2_100_000_000)

_DROP_PRIVILEGES = (
    "import ctypes, os, sys\n"
    "uid = int(sys.argv[1])\n"
    "os.setgroups([]); os.setgid(uid); os.setuid(uid)\n"
    "ctypes.CDLL(None, use_errno=True).prctl(38, 1, 0, 0, 0)  # PR_SET_NO_NEW_PRIVS\n"
    "os.execv(sys.argv[3], sys.argv[3:])\n")


@dataclasses.dataclass(frozen=True)
class Limits:
    """Limits on each process that runs student code.

    Attributes
    ----------
    memory : int
        Bytes of address space (``RLIMIT_AS``).
    cpu : int
        CPU seconds per process (``RLIMIT_CPU``).
    processes : int
        Processes the student's code may have at once (``RLIMIT_NPROC``).
    file_size : int
        Bytes of the largest file it may write (``RLIMIT_FSIZE``), also the size of
        the sandbox's ``/tmp``.
    disk : int
        Bytes the private folder may hold in all (a sized tmpfs in the sandbox; without
        it the grader measures the folder while the process runs and stops it).
    shared_memory : int
        Bytes of the sandbox's ``/dev/shm`` (a sized tmpfs: ``RLIMIT_AS`` does not
        count shared memory).
    """

    memory: int = 2 << 30
    cpu: int = 600
    processes: int = 64
    file_size: int = 64 << 20
    disk: int = 256 << 20
    shared_memory: int = 16 << 20


@dataclasses.dataclass(frozen=True)
class Isolation:
    """How the student's processes run: ``mode`` is ``bwrap`` or ``none``; ``note`` says so."""

    mode: str
    note: str
    masks: tuple = ()

    @property
    def isolated(self):
        return self.mode == "bwrap"


def _is_root():
    return hasattr(os, "geteuid") and os.geteuid() == 0


def _python_paths():
    """Folders the grader's Python needs: prefixes, stdlib, site-packages, ``course``.

    Only these (not every ``sys.path`` entry: the sandboxed processes run ``python -I``,
    which ignores ``PYTHONPATH`` and the current folder).
    """
    import site
    import sysconfig

    import course

    paths = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix,
             os.path.dirname(os.path.abspath(course.__file__))}
    paths.update(sysconfig.get_paths().values())
    paths.update(getattr(site, "getsitepackages", lambda: [])())
    for exe in (sys.executable, os.path.realpath(sys.executable)):
        paths.add(os.path.dirname(os.path.dirname(exe)))
    real = {os.path.realpath(p) for p in paths if os.path.isdir(p)}
    real |= {os.path.abspath(p) for p in paths if os.path.isdir(p)}
    kept = []
    for path in sorted(real, key=len):
        if not any(path == k or path.startswith(k.rstrip("/") + "/") for k in kept):
            kept.append(path)
    return kept


def _under(path, roots):
    path = os.path.realpath(path)
    return any(path == r or path.startswith(r.rstrip("/") + "/") for r in roots)


def _reachable_by_others(paths):
    """True when every path and its parents let other users in (for a dropped user id)."""
    for path in paths:
        path = os.path.realpath(path)
        while True:
            try:
                mode = os.stat(path).st_mode
            except OSError:
                return False
            if not mode & 0o001:
                return False
            parent = os.path.dirname(path)
            if parent == path:
                break
            path = parent
    return True


_PROBES = {}


def _bwrap_probe(limits):
    """None when bubblewrap runs Python here, else the reason it does not."""
    if not sys.platform.startswith("linux"):
        return f"bubblewrap needs Linux (this is {sys.platform})"
    if shutil.which("bwrap") is None:
        return "bwrap is not installed (Debian package bubblewrap)"
    if "bwrap" not in _PROBES:
        import tempfile

        with tempfile.TemporaryDirectory(prefix="course-probe-") as tmp:
            isolation = Isolation("bwrap", "")
            job = Jailed(["-c", "print('sandbox ok')"], isolation, limits, tmp,
                         python_flags=("-I", "-S"))
            try:
                job.start(b"")
                out = job.read_all(deadline=time.monotonic() + 20)
                job.wait(5)
            finally:
                job.kill()
            ok = out.strip() == b"sandbox ok"
            _PROBES["bwrap"] = None if ok else (
                "bwrap did not run Python: " + (job.stderr_text().strip() or
                                                "no output")[:300])
    return _PROBES["bwrap"]


def choose_isolation(mode, limits, masks=()):
    """Return the :class:`Isolation` for ``--sandbox MODE``.

    Raises
    ------
    ValueError
        For ``mode="bwrap"`` where bubblewrap does not work, naming the reason.
    """
    if mode not in SANDBOX_CHOICES:
        raise ValueError(f"--sandbox must be one of {', '.join(SANDBOX_CHOICES)}, "
                         f"not {mode!r}")
    masks = tuple(os.path.realpath(m) for m in masks if os.path.exists(m))
    if mode == "none":
        return Isolation("none", "UNISOLATED: --sandbox none; limits only", masks)
    reason = _bwrap_probe(limits)
    if reason is None:
        return Isolation("bwrap", "isolated with bubblewrap", masks)
    if mode == "bwrap":
        raise ValueError(f"--sandbox bwrap: {reason}")
    return Isolation("none", f"UNISOLATED: {reason}; limits only", masks)


def _user_process_count(uid):
    count = 0
    try:
        names = os.listdir("/proc")
    except OSError:
        return 0
    for name in names:
        if name.isdigit():
            try:
                if os.stat(f"/proc/{name}").st_uid == uid:
                    count += 1
            except OSError:
                pass
    return count


def _uid_pids(uid):
    pids = []
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open(f"/proc/{name}/status", encoding="ascii", errors="replace") as f:
                    for line in f:
                        if line.startswith("State:") and line.split()[1] == "Z":
                            break  # a zombie holds nothing; its parent reaps it
                        if line.startswith("Uid:"):
                            if int(line.split()[1]) == uid:
                                pids.append(int(name))
                            break
            except (OSError, ValueError):
                pass
    return pids


def kill_uid(uid):
    """SIGKILL every process of ``uid`` (root only): ``kill(-1)`` from that user, repeated."""
    for _ in range(200):
        if not _uid_pids(uid):
            return True
        pid = os.fork()
        if pid == 0:
            try:
                os.setgid(uid)
                os.setuid(uid)
                os.kill(-1, signal.SIGKILL)
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        time.sleep(0.01)
    return not _uid_pids(uid)


class Jailed:
    """One student process: ``python -I ARGS`` under the limits and the isolation.

    The process reads ``stdin`` (written by a thread), writes its messages to stdout and
    its diagnostics to stderr; stderr is drained by a thread that keeps the first
    :data:`STDERR_KEPT` bytes.
    """

    def __init__(self, args, isolation, limits, workdir, *, python_flags=("-I",)):
        self.args = list(args)
        self.isolation = isolation
        self.limits = limits
        self.workdir = os.path.realpath(workdir)
        self.python_flags = tuple(python_flags)
        self.proc = None
        self.uid = None
        self.note = ""
        self._stderr = bytearray()
        self._threads = []
        self._disk_checked = 0.0

    # -- the command -----------------------------------------------------------------

    def _environment(self, home):
        env = {
            "PATH": os.pathsep.join([os.path.dirname(sys.executable), "/usr/local/bin",
                                     "/usr/bin", "/bin"]),
            "HOME": home, "USER": "student", "LOGNAME": "student", "LANG": "C.UTF-8",
            "PYTHONDONTWRITEBYTECODE": "1", "PYTHONIOENCODING": "utf-8",
            "MPLBACKEND": "Agg", "MPLCONFIGDIR": f"{home}/.config/matplotlib",
            "IPYTHONDIR": f"{home}/.ipython", "JUPYTER_CONFIG_DIR": f"{home}/.jupyter",
            "JUPYTER_DATA_DIR": f"{home}/.local/share/jupyter",
            "JUPYTER_RUNTIME_DIR": f"{home}/.local/share/jupyter/runtime",
            "XDG_CACHE_HOME": f"{home}/.cache", "XDG_CONFIG_HOME": f"{home}/.config",
            "TMPDIR": "/tmp" if self.isolation.isolated else f"{home}/tmp",
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
            "MALLOC_ARENA_MAX": "2"
        }
        return env

    def _bwrap_args(self):
        args = ["bwrap", "--die-with-parent", "--new-session", "--unshare-pid",
                "--unshare-net", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try",
                "--hostname", "localhost"]
        if not _is_root():
            args.append("--unshare-user")
        binds = [d for d in SYSTEM_DIRS if os.path.exists(d)]
        binds += [p for p in _python_paths() if not _under(p, binds)]
        # The private /tmp comes first, so that a Python or a course that lives under
        # /tmp (a virtual environment made there, say) is bound on top of it, not hidden.
        args += ["--perms", "1777", "--size", str(self.limits.file_size), "--tmpfs", "/tmp"]
        made = {"/", "/tmp"}
        for path in binds + [SANDBOX_HOME]:
            ancestors = []
            parent = os.path.dirname(path)
            while parent not in made and not _under(parent, binds):
                ancestors.append(parent)
                parent = os.path.dirname(parent)
            for folder in reversed(ancestors):  # mode 0755, so that any user id gets in
                args += ["--perms", "0755", "--dir", folder]
                made.add(folder)
            if path != SANDBOX_HOME:
                args += ["--ro-bind", path, path]
        # /dev of bubblewrap is an unsized tmpfs and shared memory escapes RLIMIT_AS, so
        # /dev/shm gets a small sized one; the private folder is a sized tmpfs too (the
        # instructor's disk never holds what the notebook writes), with the files the
        # grader put there bound into it read-only.
        args += ["--dev", "/dev", "--perms", "1777", "--size",
                 str(self.limits.shared_memory), "--tmpfs", "/dev/shm", "--proc", "/proc",
                 "--perms", "1777", "--size", str(self.limits.disk), "--tmpfs",
                 SANDBOX_HOME]
        for name in sorted(os.listdir(self.workdir)):
            source = os.path.join(self.workdir, name)
            if os.path.isfile(source) and not os.path.islink(source):
                args += ["--ro-bind", source, f"{SANDBOX_HOME}/{name}"]
        args += ["--chdir", SANDBOX_HOME]
        import course

        catalogue = os.path.join(os.path.dirname(os.path.realpath(course.__file__)),
                                 "grading", "catalogue")  # the public answer keys
        for mask in (*self.isolation.masks, catalogue):
            if _under(mask, binds) and os.path.isdir(mask):
                args += ["--tmpfs", mask]
            elif _under(mask, binds) and os.path.isfile(mask):
                args += ["--ro-bind", "/dev/null", mask]
        return args

    def command(self):
        """The argv, and the working folder and HOME the process sees."""
        inner = [sys.executable, *self.python_flags, *self.args]
        if self.uid is not None:
            inner = [sys.executable, "-I", "-S", "-c", _DROP_PRIVILEGES, str(self.uid),
                     "--", *inner]
        if self.isolation.isolated:
            return self._bwrap_args() + ["--", *inner], "/", SANDBOX_HOME
        return inner, self.workdir, self.workdir

    def _choose_uid(self):
        if not _is_root() or not hasattr(os, "fork"):
            return None
        if not self.isolation.isolated and not _reachable_by_others(
                [sys.executable, os.path.realpath(sys.executable), *_python_paths()]):
            self.note = ("ran as root: Python or course is not readable by other users, "
                         "so no private user id")
            return None
        return secrets.SystemRandom().randrange(*_UID_RANGE)

    def _preexec(self):
        try:
            import resource
        except ImportError:  # Windows: no limits but the wall clock
            return None
        limits = self.limits
        uid = self.uid
        nproc = None
        if uid is not None:
            nproc = limits.processes
        elif not _is_root() and hasattr(os, "getuid") and os.path.isdir("/proc"):
            nproc = _user_process_count(os.getuid()) + limits.processes

        def apply():
            def cap(which, value):
                try:
                    resource.setrlimit(which, (value, value))
                except (ValueError, OSError):
                    pass

            cap(resource.RLIMIT_AS, limits.memory)
            try:
                resource.setrlimit(resource.RLIMIT_CPU, (limits.cpu, limits.cpu + 5))
            except (ValueError, OSError):
                pass
            cap(resource.RLIMIT_FSIZE, limits.file_size)
            cap(resource.RLIMIT_CORE, 0)
            if nproc is not None and hasattr(resource, "RLIMIT_NPROC"):
                cap(resource.RLIMIT_NPROC, nproc)

        return apply

    # -- running ---------------------------------------------------------------------

    def start(self, stdin_bytes):
        self.uid = self._choose_uid()
        if self.uid is not None:
            os.chown(self.workdir, self.uid, self.uid)
            for root, dirs, files in os.walk(self.workdir):
                for name in dirs + files:
                    os.lchown(os.path.join(root, name), self.uid, self.uid)
        argv, cwd, home = self.command()
        if not self.isolation.isolated:
            os.makedirs(os.path.join(self.workdir, "tmp"), exist_ok=True)
            if self.uid is not None:
                os.chown(os.path.join(self.workdir, "tmp"), self.uid, self.uid)
        self.proc = subprocess.Popen(
            argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            cwd=cwd, env=self._environment(home), preexec_fn=self._preexec(),
            start_new_session=True, close_fds=True)
        writer = threading.Thread(target=self._feed, args=(stdin_bytes,), daemon=True)
        drainer = threading.Thread(target=self._drain, daemon=True)
        self._threads = [writer, drainer]
        writer.start()
        drainer.start()

    def _feed(self, data):
        try:
            self.proc.stdin.write(data)
        except (BrokenPipeError, OSError, ValueError):
            pass
        finally:
            try:
                self.proc.stdin.close()
            except (BrokenPipeError, OSError):
                pass

    def _drain(self):
        stream = self.proc.stderr
        try:
            while True:
                chunk = stream.read1(1 << 16) if hasattr(stream, "read1") else \
                    stream.read(1 << 16)
                if not chunk:
                    break
                room = STDERR_KEPT - len(self._stderr)
                if room > 0:
                    self._stderr += chunk[:room]
        except (OSError, ValueError):
            pass

    def over_disk(self):
        """True when the private folder holds over ``limits.disk`` bytes.

        Only without the sandbox (in it the folder is a sized tmpfs); measured at most
        twice a second, so a fast writer can go past the limit by what it writes in that
        time (bounded by ``RLIMIT_FSIZE`` per file).
        """
        now = time.monotonic()
        if self.isolation.isolated or self.proc is None or now < self._disk_checked + 0.5:
            return False
        self._disk_checked = now
        total = 0
        for root, dirs, files in os.walk(self.workdir):
            for name in files + dirs:
                try:
                    total += os.lstat(os.path.join(root, name)).st_blocks * 512
                except OSError:
                    pass
            if total > self.limits.disk:
                return True
        return False

    def stderr_text(self, wait=0.0):
        """What the process wrote to stderr (capped); ``wait`` seconds for the reader to
        take in the last of it when the process has just ended."""
        if wait and len(self._threads) > 1:
            self._threads[1].join(wait)
        return bytes(self._stderr).decode("utf-8", "replace")

    def read_all(self, deadline, limit=1 << 20):
        """Read stdout until EOF, the deadline or ``limit`` bytes (for the probe)."""
        reader = FrameReader(self.proc.stdout.fileno(), limit, limit)
        while time.monotonic() < deadline and not reader.eof and len(reader.buffer) < limit:
            reader.fill(deadline)
        return bytes(reader.buffer)

    def wait(self, timeout):
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            return None

    def kill(self):
        """End the process, its group, its PID namespace and its private user's processes."""
        if self.proc is None:
            return
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError, AttributeError, OSError):
            pass
        try:
            self.proc.kill()
        except OSError:
            pass
        self.proc.wait()
        if self.uid is not None:
            kill_uid(self.uid)
        for stream in (self.proc.stdout, self.proc.stderr):
            try:
                stream.close()
            except OSError:
                pass
        for thread in self._threads:
            thread.join(2)


class FrameReader:
    """Length-prefixed JSON messages from a pipe, with a cap on each and on the total.

    A thread reads the pipe (portable: no ``select`` on pipes) and stops at the cap.
    With ``max_values``, a frame over ``max_frame`` bytes, over ``max_values`` JSON
    values or nested over ``max_depth`` is skipped unparsed (its bytes are dropped as
    they come) and stands in the stream as a :class:`FrameReader.Refused`; without it,
    such a frame ends the stream.
    """

    class Refused:
        """A frame that was not parsed: too large (``reason`` says how)."""

        def __init__(self, reason):
            self.reason = reason

    def __init__(self, fd, max_total, max_frame, *, max_values=None, max_depth=128):
        import queue

        self.fd = fd
        self.max_total = max_total
        self.max_frame = max_frame
        self.max_values = max_values
        self.max_depth = max_depth
        self._skip = 0
        self.buffer = bytearray()
        self.eof = False
        self.overflow = False
        self._chunks = queue.Queue()
        self._empty = queue.Empty
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self):
        total = 0
        while True:
            try:
                chunk = os.read(self.fd, 1 << 16)
            except OSError:
                chunk = b""
            if not chunk:
                self._chunks.put(None)
                return
            total += len(chunk)
            if total > self.max_total:
                self._chunks.put(False)
                return
            self._chunks.put(chunk)

    def fill(self, deadline):
        """Wait (until the deadline, at most half a second) for more data."""
        timeout = max(0.0, min(deadline - time.monotonic(), 0.5))
        try:
            chunk = self._chunks.get(timeout=timeout)
        except self._empty:
            return
        if chunk is None:
            self.eof = True
        elif chunk is False:
            self.overflow = self.eof = True
        else:
            self.buffer += chunk

    def messages(self):
        """Yield the complete messages in the buffer; malformed data ends the stream."""
        from course.grading.bounded_json import TooLarge, loads

        while True:
            if self._skip:
                dropped = min(self._skip, len(self.buffer))
                del self.buffer[:dropped]
                self._skip -= dropped
                if self._skip:
                    return
            if len(self.buffer) < 4:
                return
            (size,) = struct.unpack("!I", self.buffer[:4])
            if size > self.max_frame:
                if self.max_values is None:
                    self.overflow = self.eof = True
                    return
                del self.buffer[:4]
                self._skip = size
                yield self.Refused(f"it is {size:,} bytes, over {self.max_frame:,}")
                continue
            if len(self.buffer) < 4 + size:
                return
            frame = bytes(self.buffer[4:4 + size])
            del self.buffer[:4 + size]
            try:
                if self.max_values is not None:
                    try:
                        message = loads(frame, max_values=self.max_values,
                                        max_depth=self.max_depth, what="it")
                    except TooLarge as exc:
                        yield self.Refused(str(exc))
                        continue
                else:
                    message = json.loads(frame.decode("utf-8"))
            except (ValueError, RecursionError, UnicodeDecodeError):
                self.overflow = self.eof = True
                return
            yield message


def write_frame(fd, message):
    """Write one length-prefixed JSON message (the student-side end of the channel)."""
    data = json.dumps(message).encode("utf-8")
    view = memoryview(struct.pack("!I", len(data)) + data)
    while view:
        written = os.write(fd, view)
        view = view[written:]
