# Policy sandbox: runs generated control code under `python3 -I -S -c <this text>`.
#
# Protocol (one JSON object per line). The host first sends
#   {"mode": "check"|"run", "code": str, "seed": int, "limits": {"cpu": s, "memory_mib": m},
#    "skills": [{"name": str, "part": bool, "flag": str|null, "default": bool}, ...]}
# "skills" is the host's table of the skill API: the skill functions are made from it, so
# both sides always agree on which skills exist and what they take. "check" answers {"issues": [...]} and exits. "run" answers {"issues": [...]} when the
# code is rejected, else {"ready": true}, then runs it: each skill call is
#   {"call": name, "args": {...}, "line": n}  -> host {"result": bool} or {"cancel": true}
# and log()/print() lines are {"log": text, "line": n}. The run ends with {"done": true},
# {"error": text, "kind": ..., "line": n} or {"cancelled": true}.
#
# Containment is layered: a static allow-list (no imports, no attribute access, no dunder
# names, only known callables), a restricted __builtins__, resource limits, and a private
# copy of the pipes so policy code cannot reach the channel.

import ast
import faulthandler
import json
import keyword
import os
import random as _random_module
import reprlib
import resource
import signal
import sys

POLICY_FILE = "<policy>"
# The API's own helpers (random, log) and the few Python built-ins a policy may call.
HELPERS = ("random", "log", "range", "len", "min", "max", "abs", "print")
MAX_SKILLS = 32
MAX_NAME = 40
NAME_CHARS = frozenset("abcdefghijklmnopqrstuvwxyz0123456789_")
MAX_ISSUES = 50
MAX_TEXT = 4000
RECURSION_LIMIT = 200
# Deepest nesting of statements and expressions a policy may have: far beyond any real policy,
# far below what the recursive parts of ast and the compiler can walk.
MAX_NESTING = 100
MAX_OPEN_FILES = 16

# Node types a policy may contain; everything else is rejected with its line.
ALLOWED_NODES = (
    ast.Module, ast.Expr, ast.Assign, ast.AugAssign, ast.AnnAssign, ast.For, ast.While,
    ast.If, ast.Pass, ast.Break, ast.Continue, ast.Return, ast.FunctionDef, ast.Delete,
    ast.Assert, ast.BoolOp, ast.BinOp, ast.UnaryOp, ast.IfExp, ast.Compare, ast.Call,
    ast.Constant, ast.Name, ast.List, ast.Tuple, ast.Dict, ast.Set, ast.Subscript,
    ast.Slice, ast.JoinedStr, ast.FormattedValue, ast.ListComp, ast.SetComp, ast.DictComp,
    ast.GeneratorExp, ast.comprehension, ast.NamedExpr, ast.arguments, ast.arg,
    ast.keyword, ast.expr_context, ast.operator, ast.boolop, ast.cmpop, ast.unaryop,
)

# Clearer words for the constructs people (and models) most often try.
REJECTED_WORDS = {
    "Import": "import is not allowed",
    "ImportFrom": "import is not allowed",
    "Attribute": "attribute access ('.') is not allowed",
    "ClassDef": "class definitions are not allowed",
    "Lambda": "lambda is not allowed; use def",
    "Try": "try/except is not allowed",
    "TryStar": "try/except* is not allowed",
    "Raise": "raise is not allowed",
    "With": "with is not allowed",
    "AsyncWith": "async with is not allowed",
    "Global": "global is not allowed",
    "Nonlocal": "nonlocal is not allowed",
    "AsyncFunctionDef": "async functions are not allowed",
    "AsyncFor": "async for is not allowed",
    "Await": "await is not allowed",
    "Yield": "yield is not allowed",
    "YieldFrom": "yield is not allowed",
    "Starred": "starred expressions (*x) are not allowed",
    "Match": "match is not allowed",
}


def _short(text, limit=MAX_TEXT):
    text = str(text)
    return text if len(text) <= limit else text[:limit] + "..."


# Values a policy built may be nested hundreds deep or hold millions of items: shown bounded.
_BOUNDED = reprlib.Repr()
_BOUNDED.maxlevel = 6
_BOUNDED.maxstring = 200
_BOUNDED.maxother = 200


def _describe(exc):
    """'Kind: message' of an exception the policy raised, bounded in size and never raising:
    a message may be a 120-million-character string, a KeyError's key a tuple 400 deep, and
    formatting either must not bring the runner down."""
    name = type(exc).__name__  # a built-in exception: policies cannot define classes
    try:
        args = exc.args
        if isinstance(exc, KeyError) and len(args) == 1:
            detail = _BOUNDED.repr(args[0])
        elif len(args) == 1 and type(args[0]) is str:
            detail = args[0][:MAX_TEXT + 1]
        elif all(type(a) in (bool, float, type(None)) or (type(a) is str and len(a) <= MAX_TEXT)
                 or (type(a) is int and a.bit_length() < 1000) for a in args):
            detail = str(exc)
        else:
            detail = _BOUNDED.repr(args[0] if len(args) == 1 else args)
        detail = _clean_text(_short(detail))
    except BaseException:  # RecursionError, MemoryError, the CPU-limit signal, anything
        detail = "(its message could not be shown)"
    return name + (": " + detail if detail else "")


def _deepest_line(code):
    """The line where brackets or chained unary operators nest deepest: the line to name when
    the parser itself gives up on nesting without saying where."""
    best_line, best, depth, run, line = 1, -1, 0, 0, 1
    for ch in code:
        if ch == "\n":
            line += 1
            run = 0
            continue
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth = max(0, depth - 1)
        if ch in "-+~":
            run += 1
        elif ch not in " \t":
            run = 0
        if depth + run > best:
            best, best_line = depth + run, line
    return best_line


def _is_dunder_name(name):
    return isinstance(name, str) and name.startswith("__")


def _api_name(value):
    return (isinstance(value, str) and 0 < len(value) <= MAX_NAME and "a" <= value[0] <= "z"
            and set(value) <= NAME_CHARS and not keyword.iskeyword(value))


def read_skill_table(table):
    """The host's skill table as a tuple of (name, takes_part, flag, flag_default); raises
    ValueError when it is malformed. Only plain lower-case names pass, none of them a helper
    or a keyword, so the table can never make a special or built-in name callable."""
    if not isinstance(table, list) or not 0 < len(table) <= MAX_SKILLS:
        raise ValueError("the skill table must list 1 to %d skills" % MAX_SKILLS)
    skills = []
    taken = set(HELPERS)
    for entry in table:
        if not isinstance(entry, dict):
            raise ValueError("a skill table entry is not an object")
        name = entry.get("name")
        takes_part = entry.get("part", False)
        flag = entry.get("flag")
        default = entry.get("default", True)
        if not _api_name(name) or name in taken:
            raise ValueError("bad or repeated skill name %r" % _short(name, 60))
        if not isinstance(takes_part, bool) or not isinstance(default, bool):
            raise ValueError("skill %s: 'part' and 'default' must be true or false" % name)
        if flag is not None and (not _api_name(flag) or flag == "part"):
            raise ValueError("skill %s: bad flag name %r" % (name, _short(flag, 60)))
        taken.add(name)
        skills.append((name, takes_part, flag, default))
    return tuple(skills)


def check_source(code, skill_names):
    """Returns (issues, tree); tree is None when the code must not run. `skill_names` are
    the skills of the host's table."""
    issues = []

    def add(line, message):
        issues.append({"line": int(line or 0), "message": message})

    if code.startswith("\ufeff"):  # a byte-order mark, which some editors write first
        code = code[1:]
    try:
        tree = ast.parse(code, filename=POLICY_FILE, mode="exec")
    except SyntaxError as e:
        add(e.lineno, "syntax error: " + _short(e.msg, 300))
        return issues, None
    except (RecursionError, MemoryError):
        add(_deepest_line(code), "the code is too deeply nested or too large to parse")
        return issues, None
    except ValueError as e:  # e.g. null bytes in the source
        add(0, "cannot parse the code: " + _short(e, 300))
        return issues, None

    defined = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
    callable_names = set(skill_names) | set(HELPERS) | defined
    allowed_text = ", ".join(tuple(skill_names) + HELPERS)

    # Iterative walk that remembers the nearest enclosing line for nodes without one, and how
    # deep each node is: what nests deeper is refused here, before the recursive walks below
    # (ast.fix_missing_locations, the compiler) would overflow on it.
    stack = [(tree, 0, 0)]
    too_deep = False
    while stack:
        node, line, depth = stack.pop()
        line = getattr(node, "lineno", None) or line
        kind = type(node).__name__
        if depth > MAX_NESTING:
            if not too_deep:  # once: every branch below would say the same
                add(line, "the code is too deeply nested: more than %d levels of statements and "
                          "expressions" % MAX_NESTING)
            too_deep = True
            continue
        if not isinstance(node, ALLOWED_NODES):
            add(line, REJECTED_WORDS.get(kind, "'%s' is not allowed" % kind))
            continue  # its children would only repeat the same offence
        if isinstance(node, ast.Name) and _is_dunder_name(node.id):
            add(line, "names starting with '__' are not allowed: %s" % node.id)
        elif isinstance(node, ast.arg) and _is_dunder_name(node.arg):
            add(line, "names starting with '__' are not allowed: %s" % node.arg)
        elif isinstance(node, ast.FunctionDef):
            if _is_dunder_name(node.name):
                add(line, "names starting with '__' are not allowed: %s" % node.name)
            if node.decorator_list:
                add(line, "decorators are not allowed")
            if node.args.vararg or node.args.kwarg:
                add(line, "*args and **kwargs parameters are not allowed")
        elif isinstance(node, ast.keyword):
            if node.arg is None:
                add(line, "**kwargs unpacking is not allowed")
            elif _is_dunder_name(node.arg):
                add(line, "names starting with '__' are not allowed: %s" % node.arg)
        elif isinstance(node, ast.Dict) and any(k is None for k in node.keys):
            add(line, "**dict unpacking is not allowed")
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            v = node.value
            if len(v) >= 4 and v.startswith("__") and v.endswith("__"):
                add(line, "strings that look like special names are not allowed: %r" % _short(v, 60))
        elif isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name):
                add(line, "only direct calls of named functions are allowed")
            elif node.func.id not in callable_names and not _is_dunder_name(node.func.id):
                add(line, "call of '%s' is not allowed (allowed: %s and functions defined "
                          "with def)" % (node.func.id, allowed_text))
        for child in ast.iter_child_nodes(node):
            stack.append((child, line, depth + 1))

    if issues:
        issues.sort(key=lambda i: i["line"])
        if len(issues) > MAX_ISSUES:
            more = len(issues) - MAX_ISSUES
            issues = issues[:MAX_ISSUES] + [{"line": 0, "message": "%d more issues" % more}]
        return issues, None

    _strip_annotations(tree)
    try:
        compile(tree, POLICY_FILE, "exec")
    except SyntaxError as e:  # e.g. 'return' outside function, found only by the compiler
        return [{"line": int(e.lineno or 0), "message": "syntax error: " + _short(e.msg, 300)}], None
    except (ValueError, RecursionError, MemoryError) as e:
        return [{"line": 0, "message": "cannot compile the code: " + _short(e, 300)}], None
    return [], tree


def _strip_annotations(tree):
    # Annotations would be evaluated against the restricted builtins (`int` is not
    # there), so they are dropped rather than rejected.
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            node.returns = None
            a = node.args
            for p in a.posonlyargs + a.args + a.kwonlyargs:
                p.annotation = None
        elif isinstance(node, ast.arg):
            node.annotation = None
    for node in ast.walk(tree):
        for field, value in ast.iter_fields(node):
            if isinstance(value, list):
                for i, item in enumerate(value):
                    if isinstance(item, ast.AnnAssign):
                        value[i] = _plain_assign(item)
    ast.fix_missing_locations(tree)


def _plain_assign(node):
    if node.value is None:
        return ast.copy_location(ast.Pass(), node)
    return ast.copy_location(ast.Assign(targets=[node.target], value=node.value), node)


_state = {"sending": False, "cpu_exceeded": False}


class _Cancelled(BaseException):
    pass


class _CpuLimit(BaseException):
    pass


class _ChannelClosed(BaseException):
    pass


def _make_channel():
    """Moves the pipes to private descriptors and points fds 0/1 elsewhere, so nothing
    the policy might reach (sys.stdout, a C-level write to fd 1) touches the channel."""
    in_fd = os.dup(0)
    out_fd = os.dup(1)
    null_fd = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null_fd, 0)
    os.close(null_fd)
    os.dup2(2, 1)
    reader = open(in_fd, "rb", buffering=65536, closefd=True)
    sys.stdin = sys.__stdin__ = None
    sys.stdout = sys.__stdout__ = sys.stderr

    def send(obj):
        data = (json.dumps(obj, ensure_ascii=False) + "\n").encode("utf-8")
        view = memoryview(data)
        _state["sending"] = True  # a CPU-limit signal must not cut a message in half
        try:
            while view:
                n = os.write(out_fd, view)
                view = view[n:]
        finally:
            _state["sending"] = False
        if _state["cpu_exceeded"]:
            _state["cpu_exceeded"] = False
            raise _CpuLimit()

    def receive():
        line = reader.readline()
        if not line:
            raise _ChannelClosed()
        return json.loads(line)

    return send, receive


def _clean_text(value):
    # Lone surrogates would make the JSON unreadable to the host.
    return str(value).encode("utf-8", "replace").decode("utf-8")


def _policy_line():
    f = sys._getframe(1)
    while f is not None and f.f_code.co_filename != POLICY_FILE:
        f = f.f_back
    return f.f_lineno if f is not None else 0


def _error_line(exc):
    line = 0
    tb = exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == POLICY_FILE:
            line = tb.tb_lineno
        tb = tb.tb_next
    return line


def _bind(fn, params, args, kwargs):
    """The values a call gives the named `params` (all optional), checked as Python checks
    a def's arguments."""
    if len(args) > len(params):
        raise TypeError("%s() takes %d positional argument%s but %d %s given"
                        % (fn, len(params), "" if len(params) == 1 else "s", len(args),
                           "was" if len(args) == 1 else "were"))
    values = dict(zip(params, args))
    for key, value in kwargs.items():
        if key not in params:
            raise TypeError("%s() got an unexpected keyword argument '%s'" % (fn, _short(key, 60)))
        if key in values:
            raise TypeError("%s() got multiple values for argument '%s'" % (fn, key))
        values[key] = value
    return values


def _make_api(send, receive, seed, skills):
    rng = _random_module.Random(seed)

    def call(name, args):
        send({"call": name, "args": args, "line": _policy_line()})
        reply = receive()
        if reply.get("cancel"):
            raise _Cancelled()
        if "result" not in reply:
            raise _ChannelClosed()
        return bool(reply["result"])

    def text_arg(fn, value):
        if value is None:
            return {}
        if not isinstance(value, str):
            raise TypeError("%s(part=...) expects text or None, got %s" % (fn, type(value).__name__))
        return {"part": _clean_text(_short(value, 500))}

    def flag_arg(fn, key, value):
        if not isinstance(value, bool):
            raise TypeError("%s(%s=...) expects True or False, got %s" % (fn, key, type(value).__name__))
        return {key: value}

    def make_skill(name, takes_part, flag, default):
        # e.g. grasp_part(part=None), rotate_part(clockwise=True), release_part()
        params = (("part",) if takes_part else ()) + ((flag,) if flag else ())

        def skill(*args, **kwargs):
            values = _bind(name, params, args, kwargs)
            sent = {}
            if takes_part:
                sent.update(text_arg(name, values.get("part")))
            if flag:
                sent.update(flag_arg(name, flag, values.get(flag, default)))
            return call(name, sent)

        skill.__name__ = skill.__qualname__ = name
        return skill

    def random():
        return rng.random()

    def log(message=""):
        send({"log": _clean_text(message), "line": _policy_line()})

    def print_(*values, sep=" ", end="\n", file=None, flush=False):
        if sep is None:
            sep = " "
        if not isinstance(sep, str):
            raise TypeError("print(sep=...) expects text")
        send({"log": _clean_text(sep.join(str(v) for v in values)), "line": _policy_line()})

    api = {name: make_skill(name, takes_part, flag, default)
           for name, takes_part, flag, default in skills}
    api.update({
        "random": random, "log": log, "print": print_,
        "range": range, "len": len, "min": min, "max": max, "abs": abs,
    })
    return api


def _apply_limits(limits):
    def lower(which, soft, hard):
        cur_soft, cur_hard = resource.getrlimit(which)
        if cur_hard != resource.RLIM_INFINITY:
            hard = min(hard, cur_hard)
            soft = min(soft, hard)
        resource.setrlimit(which, (soft, hard))

    cpu = int(limits.get("cpu", 0) or 0)
    if cpu > 0:
        lower(resource.RLIMIT_CPU, cpu, cpu + 1)  # soft: SIGXCPU below; hard: SIGKILL
    mem = int(limits.get("memory_mib", 0) or 0)
    if mem > 0:
        lower(resource.RLIMIT_AS, mem * 1024 * 1024, mem * 1024 * 1024)
    lower(resource.RLIMIT_FSIZE, 0, 0)
    lower(resource.RLIMIT_NOFILE, MAX_OPEN_FILES, MAX_OPEN_FILES)
    try:
        lower(resource.RLIMIT_NPROC, 0, 0)  # best effort: may be refused for root
    except (ValueError, OSError):
        pass


def _on_cpu_limit(signum, frame):
    if _state["sending"]:
        _state["cpu_exceeded"] = True  # raised by send() once the message is complete
        return
    raise _CpuLimit()


def _run(send, receive, message, tree, skills):
    limits = message.get("limits") or {}
    code = compile(tree, POLICY_FILE, "exec")
    api = _make_api(send, receive, message.get("seed", 0), skills)
    scope = {"__builtins__": api}
    # Set only now: the compiler itself counts against a low recursion limit.
    sys.setrecursionlimit(RECURSION_LIMIT)
    send({"ready": True})
    try:
        exec(code, scope)
    except _Cancelled:
        send({"cancelled": True})
        return 0
    except _ChannelClosed:
        return 3
    except _CpuLimit as e:
        send({"error": "CPU time limit of %s s exceeded" % limits.get("cpu"), "kind": "CpuLimit",
              "line": _error_line(e)})
        return 0
    except MemoryError as e:
        line = _error_line(e)
        e = None  # drop the traceback (and what it holds) before building the reply
        send({"error": "MemoryError: out of memory (limit %s MiB)" % limits.get("memory_mib"),
              "kind": "MemoryError", "line": line})
        return 0
    except RecursionError as e:
        send({"error": "RecursionError: maximum recursion depth exceeded", "kind": "RecursionError",
              "line": _error_line(e)})
        return 0
    except BaseException as e:
        line, kind, text = _error_line(e), type(e).__name__, _describe(e)
        e = None  # the exception may hold a huge value: let it go before replying
        send({"error": text, "kind": kind, "line": line})
        return 0
    send({"done": True})
    return 0


def main():
    send, receive = _make_channel()
    # A crash of the interpreter itself (a C stack overflow on a deeply nested value) then
    # leaves a traceback naming the policy line on stderr, which the host reports.
    faulthandler.enable(file=sys.stderr, all_threads=False)
    # The host asks with SIGUSR1 where a policy it is about to stop is (a compute or wall-clock
    # timeout, a cancel): the stack goes to stderr from the signal handler itself, so even a
    # policy inside one long C call (a huge power, a string doubling) answers.
    faulthandler.register(signal.SIGUSR1, file=sys.stderr, all_threads=False, chain=False)
    try:
        message = receive()
    except (_ChannelClosed, ValueError):
        return 2
    # Limits apply to the check too: parsing hostile text must not exhaust the machine.
    signal.signal(signal.SIGXCPU, _on_cpu_limit)
    # Each SIGXCPU also leaves the stack on stderr: when the hard limit's SIGKILL follows (a
    # C call the Python handler cannot interrupt), the host still learns the policy's line.
    faulthandler.register(signal.SIGXCPU, file=sys.stderr, all_threads=False, chain=True)
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes fail with EFBIG instead of killing
    try:
        _apply_limits(message.get("limits") or {})
    except (ValueError, OSError) as e:
        send({"fatal": "cannot apply the sandbox limits: %s" % e})
        return 4
    try:
        skills = read_skill_table(message.get("skills"))
    except ValueError as e:
        send({"fatal": _clean_text(_short("malformed skill table from the host: %s" % e))})
        return 4
    code = str(message.get("code", ""))
    try:
        issues, tree = check_source(code, [s[0] for s in skills])
    except _CpuLimit:
        issues, tree = [{"line": 0, "message": "checking the code took too long"}], None
    except (RecursionError, MemoryError):
        issues, tree = [{"line": _deepest_line(code),
                         "message": "the code is too deeply nested or too large to check"}], None
    except BaseException as e:  # whatever the text did to the checker, it is the text's fault
        issues, tree = [{"line": 0, "message": "cannot check the code: " + _describe(e)}], None
    if message.get("mode") != "run" or issues:
        send({"issues": issues})
        return 0
    try:
        return _run(send, receive, message, tree, skills)
    except (_ChannelClosed, BrokenPipeError):
        return 3
    except BaseException as e:  # a fault of the sandbox itself, never of the policy
        text = _describe(e)
        e = None
        send({"fatal": text})
        return 4


if __name__ == "__main__":
    os._exit(main())
