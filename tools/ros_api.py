#!/usr/bin/env python3
"""Each package README's table of its node's ROS API, written from the code and the config yaml.

  tools/ros_api.py          rewrite the section between <!-- ros_api:begin --> and <!-- ros_api:end -->
  tools/ros_api.py --check  exit 1 if a README's section is not what the code says (make test's check "ros_api")

Topics, services and actions are read from the node's sources (advertise, subscribe, advertiseService,
serviceClient, SimpleActionServer/Client constructions; a subscription's type from its callback's
signature), parameters from config/default.yaml (every one with its default and comment: the yaml is
held to the params struct by each package's params test, so this table is too). A name the code builds at
run time (a parameter's value) shows as the expression that gives it.
"""
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
SRC = os.path.join(ROOT, "catkin_ws", "src")
BEGIN, END = "<!-- ros_api:begin -->", "<!-- ros_api:end -->"

ADVERTISE = re.compile(r'advertise<([\w:]+)>\(\s*([^,]+?)\s*,')
SUBSCRIBE = re.compile(r'subscribe\(\s*([^,]+?)\s*,\s*\d+\s*,\s*&(\w+)::(\w+)')
SUBSCRIBE_TYPED = re.compile(r'subscribe<([\w:]+)>\(\s*([^,]+?)\s*,\s*\d+')
SERVICE = re.compile(r'advertiseService\(\s*([^,]+?)\s*,\s*&(\w+)::(\w+)')
CLIENT = re.compile(r'serviceClient<([\w:]+)>\(\s*([^,)]+?)\s*[,)]')
ACTION_USING = re.compile(r'using\s+(\w+)\s*=\s*actionlib::SimpleAction(Server|Client)<([\w:]+)>')
ACTION_MAKE = re.compile(r'make_unique<(\w+)>\(\s*\w+\s*,\s*("[^"]+")')
ACTION_MEMBER = re.compile(r'(\w+)_\(\s*\w+\s*,\s*("[^"]+")\s*,\s*false\)')
MEMBER_DECL = re.compile(r'^\s*(\w+)\s+(\w+)_;', re.M)
YAML_LINE = re.compile(r'^([A-Za-z_][\w]*)\s*:\s*(.*?)\s*(?:#\s*(.*))?$')


def read(path):
    with open(path, errors="replace") as f:
        return f.read()


def sources(package):
    """The node's files: every source and header of the package but its tests, benchmarks and fuzzers."""
    out = []
    for sub in ("src", "include"):
        for dirpath, _, files in os.walk(os.path.join(SRC, package, sub)):
            out += [os.path.join(dirpath, f) for f in sorted(files) if f.endswith((".cpp", ".h"))]
    return out


def name_of(expression):
    expression = expression.strip()
    return "`%s`" % expression.strip('"') if expression.startswith('"') else "`%s` (a parameter)" % expression


def callback_type(texts, method):
    # const T&, const T::ConstPtr&, or const ros::MessageEvent<const T>& (for the connection header).
    pattern = re.compile(r'\b%s\(\s*const\s+(?:ros::MessageEvent<\s*const\s+)?([\w:]+?)(?:::ConstPtr)?\s*>?\s*&'
                         % re.escape(method))
    for text in texts:
        match = pattern.search(text)
        if match:
            return match.group(1)
    return "?"


def api(package):
    files = sources(package)
    texts = [read(f) for f in files]
    cpp = "\n".join(t for f, t in zip(files, texts) if f.endswith(".cpp"))
    rows = []
    for msg, name in ADVERTISE.findall(cpp):
        rows.append(("publishes", name_of(name), msg))
    for name, _, method in SUBSCRIBE.findall(cpp):
        rows.append(("subscribes", name_of(name), callback_type(texts, method)))
    for msg, name in SUBSCRIBE_TYPED.findall(cpp):
        rows.append(("subscribes", name_of(name), msg))
    for name, _, method in SERVICE.findall(cpp):
        request = re.compile(r'\b%s\(\s*([\w:]+)::Request\s*&' % re.escape(method))
        found = [m.group(1) for m in (request.search(t) for t in texts) if m]
        rows.append(("service", name_of(name), found[0] if found else "?"))
    for srv, name in CLIENT.findall(cpp):
        rows.append(("calls service", name_of(name), srv))
    usings = {}
    for text in texts:
        for alias, kind, action in ACTION_USING.findall(text):
            usings[alias] = (kind, action)
    members = {}
    for text in texts:
        for alias, member in MEMBER_DECL.findall(text):
            members[member] = alias
    for alias, name in ACTION_MAKE.findall(cpp):
        if alias in usings:
            kind, action = usings[alias]
            rows.append(("action server" if kind == "Server" else "action client", name_of(name),
                         action.replace("Action", "")))
    for member, name in ACTION_MEMBER.findall(cpp):
        alias = members.get(member)
        if alias in usings:
            kind, action = usings[alias]
            rows.append(("action server" if kind == "Server" else "action client", name_of(name),
                         action.replace("Action", "")))
    seen, unique = set(), []
    for row in rows:
        if row not in seen:
            seen.add(row)
            unique.append(row)
    return unique


VISIT = re.compile(r'visit\("(\w+)",\s*p\.([\w.]+)\)')


def field_default(texts, field):
    """The initializer of a struct field (its last name), and the comment after it, from the headers."""
    name = field.split(".")[-1]
    pattern = re.compile(r'^((?:\s*///[^\n]*\n)*)\s*([\w:<>]+)\s+%s\s*(?:=\s*([^;]+))?;\s*(?:///<\s*(.*))?$'
                         % re.escape(name), re.M)
    for text in texts:
        match = pattern.search(text)
        if match:
            above, type_name, value, after = match.groups()
            if value is None:
                value = '""' if type_name == "std::string" else "(none)"
            comment = (after or " ".join(l.strip().lstrip("/").strip() for l in above.splitlines() if l.strip()))
            return value.strip(), comment.strip()
    return "", ""


def parameters(package):
    """config/default.yaml's parameters in its order, then those the node reads (its visitFields) that the yaml
    leaves to the launch files, with the struct's default."""
    out, named = [], set()
    path = os.path.join(SRC, package, "config", "default.yaml")
    if os.path.exists(path):
        for line in read(path).splitlines():
            match = YAML_LINE.match(line)
            if match:
                name, value, comment = match.groups()
                out.append((name, value, (comment or "").replace("|", "/")))
                named.add(name)
    headers = [read(f) for f in sources(package) if f.endswith(".h")]
    for text in headers:
        for name, field in VISIT.findall(text):
            if name in named:
                continue
            named.add(name)
            value, comment = field_default([text] + headers, field)  # the struct next to its visitFields first
            out.append((name, value or "(none)", (comment or "set by the launch files").replace("|", "/")))
    return out


def section(package):
    rows = api(package)
    params = parameters(package)
    if not rows and not params:
        return None
    lines = [BEGIN, "## ROS API", "",
             "Written by `tools/ros_api.py` from the node's code and `config/default.yaml` (`make test` checks it is "
             "current); names are relative to the node's namespace unless absolute.", ""]
    if rows:
        lines += ["| what | name | type |", "|---|---|---|"]
        lines += ["| %s | %s | `%s` |" % row for row in rows]
        lines.append("")
    if params:
        lines += ["| parameter (`~`) | default | meaning |", "|---|---|---|"]
        lines += ["| `%s` | `%s` | %s |" % p for p in params]
        lines.append("")
    lines.append(END)
    return "\n".join(lines)


def update(readme, text):
    old = read(readme)
    if BEGIN in old and END in old:
        start, end = old.index(BEGIN), old.index(END) + len(END)
        return old[:start] + text + old[end:]
    return old.rstrip("\n") + "\n\n" + text + "\n"


def main(argv):
    check = "--check" in argv
    stale = []
    for package in sorted(os.listdir(SRC)):
        readme = os.path.join(SRC, package, "README.md")
        if not os.path.isfile(readme):
            continue
        text = section(package)
        if text is None:
            continue
        new = update(readme, text)
        if new != read(readme):
            stale.append(os.path.relpath(readme, ROOT))
            if not check:
                with open(readme, "w") as f:
                    f.write(new)
    if check and stale:
        print("ros_api: not current (run tools/ros_api.py): " + ", ".join(stale))
        return 1
    print("ros_api: %s" % ("%d README(s) rewritten" % len(stale) if not check else "every README current"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
