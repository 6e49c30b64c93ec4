#!/usr/bin/env python3
"""The layering the build must keep: the ROS-free libraries include no ROS header and link no ROS library.

  tools/check_layering.py [SRC_DIR] [--libs DEVEL_LIB_DIR]

SRC_DIR (default catkin_ws/src) holds the packages. A package's ROS-free libraries are the targets its
CMakeLists.txt builds with add_library(${PROJECT_NAME}_core ...) or add_library(${PROJECT_NAME} ...). Every
source of those, and every header of the workspace they include (followed through the packages' include/
directories), must include no ROS header: ros/, rosbag/, tf2_ros/, actionlib/, xmlrpcpp and message
packages (*_msgs/, *_srvs/). Their target_link_libraries name their dependencies one by one, never
${catkin_LIBRARIES} (every package found, roscpp among them). With --libs, each such library built there must not link roscpp (ldd).
Prints one line per violation, "file:line: ... (via a.cpp -> b.h)", and exits 1 if there is any.
"""
import os
import re
import subprocess
import sys

ROS_INCLUDE = re.compile(
    r"^(ros|rosbag|rosconsole|roscpp|tf2_ros|actionlib|actionlib_msgs|xmlrpcpp|XmlRpc[A-Za-z]*\.h|nodelet|pluginlib|"
    r"[a-z0-9_]+_msgs|[a-z0-9_]+_srvs)(/|$)")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
ADD_LIBRARY = re.compile(r"add_library\(\s*(\$\{PROJECT_NAME\}(?:_core)?)\s+([^)]*)\)", re.S)
LINK = re.compile(r"target_link_libraries\(\s*(\$\{PROJECT_NAME\}(?:_core)?)\s+([^)]*)\)", re.S)
ROS_LIBRARIES = re.compile(r"\blib(roscpp|rosconsole|roscpp_serialization|xmlrpcpp)\.so")


def cmake_text(package_dir):
    """The package's CMakeLists.txt without its comments ("" if it has none)."""
    cmake = os.path.join(package_dir, "CMakeLists.txt")
    if not os.path.exists(cmake):
        return ""
    with open(cmake) as f:
        return re.sub(r"#[^\n]*", "", f.read())


def ros_free_libraries(package_dir):
    """(library name suffix, [source paths]) of the package's ROS-free libraries."""
    libraries = []
    for target, body in ADD_LIBRARY.findall(cmake_text(package_dir)):
        sources = [os.path.join(package_dir, token) for token in body.split() if token.endswith((".cpp", ".cc", ".h"))]
        libraries.append((target.replace("${PROJECT_NAME}", ""), sources))
    return libraries


def catch_all_links(package_dir, package):
    """The ROS-free libraries of the package that link ${catkin_LIBRARIES} instead of naming their dependencies."""
    ros_free = {suffix for suffix, _ in ros_free_libraries(package_dir)}
    return ["%s/CMakeLists.txt: %s, a ROS-free library, links ${catkin_LIBRARIES} (roscpp with every package found): "
            "name its dependencies, ${<package>_LIBRARIES}" % (package, package + suffix)
            for target, body in LINK.findall(cmake_text(package_dir))
            for suffix in [target.replace("${PROJECT_NAME}", "")]
            if suffix in ros_free and "${catkin_LIBRARIES}" in body.split()]


def header_path(include, include_dirs, including_file):
    """The workspace file an include names, or None (a system or ROS header)."""
    local = os.path.join(os.path.dirname(including_file), include)
    if os.path.exists(local):
        return os.path.normpath(local)
    for directory in include_dirs:
        candidate = os.path.join(directory, include)
        if os.path.exists(candidate):
            return os.path.normpath(candidate)
    return None


def violations_of(source, include_dirs):
    """ROS includes reachable from source through workspace headers: (file, line, include, chain)."""
    found, seen, stack = [], set(), [(source, [source])]
    while stack:
        path, chain = stack.pop()
        if path in seen:
            continue
        seen.add(path)
        with open(path, errors="replace") as f:
            for number, line in enumerate(f, 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                include = match.group(1)
                if ROS_INCLUDE.match(include):
                    found.append((path, number, include, chain))
                    continue
                header = header_path(include, include_dirs, path)
                if header:
                    stack.append((header, chain + [header]))
    return found


def check_sources(src_dir):
    packages = sorted(d for d in os.listdir(src_dir) if os.path.isdir(os.path.join(src_dir, d)))
    include_dirs = [os.path.join(src_dir, p, "include") for p in packages
                    if os.path.isdir(os.path.join(src_dir, p, "include"))]
    problems, libraries = [], []
    for package in packages:
        problems += catch_all_links(os.path.join(src_dir, package), package)
        for suffix, sources in ros_free_libraries(os.path.join(src_dir, package)):
            libraries.append(package + suffix)
            for source in sources:
                for path, number, include, chain in violations_of(source, include_dirs):
                    via = " -> ".join(os.path.relpath(p, src_dir) for p in chain)
                    problems.append("%s:%d: %s, a ROS-free library, includes the ROS header <%s> (via %s)" %
                                    (os.path.relpath(path, src_dir), number, package + suffix, include, via))
    return problems, libraries


def check_links(lib_dir, libraries):
    problems = []
    for library in libraries:
        path = os.path.join(lib_dir, "lib%s.so" % library)
        if not os.path.exists(path):
            continue
        linked = subprocess.run(["ldd", path], capture_output=True, text=True).stdout
        for name in sorted(set(ROS_LIBRARIES.findall(linked))):
            problems.append("%s: %s, a ROS-free library, links lib%s.so" % (path, library, name))
    return problems


def main(argv):
    args = list(argv)
    lib_dir = None
    if "--libs" in args:
        i = args.index("--libs")
        lib_dir = args[i + 1]
        del args[i:i + 2]
    src_dir = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "catkin_ws", "src")
    problems, libraries = check_sources(src_dir)
    if lib_dir:
        problems += check_links(lib_dir, libraries)
    for problem in problems:
        print(problem)
    if problems:
        print("check_layering: %d violation(s): keep ROS in the nodes' files, out of the cores" % len(problems))
        return 1
    print("check_layering: %d ROS-free libraries, no ROS include or library" % len(libraries))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
