"""Client-server test of the Projected Tetrahedra plugin.

    pvpython ParaViewPTClientServer.py --plugin PLUGIN.so --pvserver PVSERVER \
        --pvpython PVPYTHON -T TEMPDIR

Starts a pvserver on a free localhost port for each case below, runs this
script again as its pvpython client (--client CASE --port PORT), and checks
what each case does:

  both    the plugin loaded as README says, on the server and on the client
          (LoadPlugin(path, remote=True) and remote=False): the mode is
          listed, a tetrahedralized Wavelet shown as Volume with it renders
          (the image is not background), the server's vtkPTVolumeMapper drew
          (its read-only properties, pulled from the server), and nothing is
          printed as an error or warning on either side;
  server  the plugin on the server only: no crash; ParaView prints "Could
          not create object of type: vtkSMPTVolumeModeDomain" (the client
          half of the plugin is missing), the mode is not listed, and
          ParaView's plugin check says it must be loaded on the client too;
  client  the plugin on the client only: no crash; the mode is not listed
          (the server's proxy definitions do not have it), and ParaView's
          plugin check says it must be loaded on the server too.

ParaView 5.11 accepts any string for SelectMapper, and the server's
representation falls back to VTK's projected tetra for a name it does not
know, silently: in the one-side cases setting our mode "works" and draws
VTK's mode. The test records that (known ParaView behaviour, README).
Each case's client and server output is printed. Fails (a Python exception,
exit status 1) when a check fails.
"""
import argparse
import os
import re
import socket
import subprocess
import time

from ptparaviewtest import check, finish, screenshot_foreground, volume_view

PT_MODE = "Projected Tetrahedra (Shirley-Tuchman)"
PLUGIN_NAME = "ProjectedTetrahedra"
CASES = ("both", "server", "client")

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--pvserver")
parser.add_argument("--pvpython")
parser.add_argument("-T", dest="tempdir")
parser.add_argument("--client", choices=CASES)
parser.add_argument("--port", type=int)
parser.add_argument("--timeout", type=float, default=120.0)
args = parser.parse_args()


# --------------------------------------------------------------------------
# Client: one case, against a running pvserver. Prints "RESULT key=value"
# lines for the driver.
def result(key, value):
    print("RESULT %s=%s" % (key, value), flush=True)


def plugin_status(side):
    """ParaView's own check of REQUIRED_ON_SERVER / REQUIRED_ON_CLIENT."""
    from paraview import servermanager

    pm = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    session = servermanager.ActiveConnection.Session
    satisfied = pm.FulfillPluginRequirements(session, True)  # only check, load nothing
    info = pm.GetLocalInformation() if side == "local" else pm.GetRemoteInformation(session)
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == PLUGIN_NAME:
            return satisfied, info.GetPluginStatusMessage(i) or ""
    return satisfied, "(not loaded on this side)"


def run_client():
    from paraview.simple import Connect, LoadPlugin, Tetrahedralize, Wavelet

    Connect("localhost", args.port)
    if args.client in ("both", "server"):
        LoadPlugin(args.plugin, remote=True, ns=globals())
    if args.client in ("both", "client"):
        LoadPlugin(args.plugin, remote=False, ns=globals())

    satisfied, message = plugin_status("remote" if args.client == "server" else "local")
    result("requirements_satisfied", int(bool(satisfied)))
    result("plugin_status", message)

    tets = Tetrahedralize(Input=Wavelet(WholeExtent=[-8, 7, -8, 7, -8, 7]))
    view, display, modes = volume_view(tets, "POINTS", PT_MODE)
    result("listed", int(PT_MODE in modes))
    image = os.path.join(args.tempdir, "ParaViewPTClientServer_%s.png" % args.client)
    result("foreground", screenshot_foreground(view, image))
    result("has_mapper_properties", int(display.GetProperty("LastOrderingUsed") is not None))
    if display.GetProperty("LastOrderingUsed") is not None:
        display.UpdatePropertyInformation()
        result("server_tetrahedra", display.GetPropertyValue("NumberOfTetrahedra"))
        result("server_ordering", display.GetPropertyValue("LastOrderingUsed"))
    result("finished", 1)


# --------------------------------------------------------------------------
# Driver.
def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def indent(text, prefix):
    return "".join(prefix + line + "\n" for line in text.splitlines())


def run_case(case):
    port = free_port()
    server = subprocess.Popen([args.pvserver, "--server-port=%d" % port],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    server_lines, client = [], None
    try:
        # pvserver prints its URL once it listens; connecting earlier fails.
        deadline = time.time() + args.timeout
        while time.time() < deadline:
            line = server.stdout.readline()
            if not line:
                break
            server_lines.append(line)
            if "Accepting connection" in line:
                break
        if not check(any("Accepting connection" in l for l in server_lines),
                     "%s: pvserver listens on localhost:%d" % (case, port)):
            return {}, "".join(server_lines), ""
        client = subprocess.run([args.pvpython, os.path.abspath(__file__), "--plugin", args.plugin,
                                 "--client", case, "--port", str(port), "-T", args.tempdir],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                timeout=args.timeout)
    finally:
        # The client's disconnection normally ends pvserver; make sure.
        try:
            out, _ = server.communicate(timeout=30 if client else 1)
        except subprocess.TimeoutExpired:
            server.kill()
            out, _ = server.communicate()
        server_lines.append(out or "")
    server_out = "".join(server_lines)
    print("--- %s: client (exit status %d)" % (case, client.returncode))
    print(indent(client.stdout, "    c| "), end="")
    print("--- %s: server (exit status %s)" % (case, server.returncode))
    print(indent(server_out, "    s| "), end="")
    results = dict(re.findall(r"^RESULT (\w+)=(.*)$", client.stdout, re.M))
    check(client.returncode == 0, "%s: the client exits normally (status %d; 134 is SIGABRT)"
          % (case, client.returncode))
    check(results.get("finished") == "1", "%s: the client ran to the end" % case)
    return results, server_out, client.stdout


def errors_in(text):
    return [l for l in text.splitlines() if re.search(r"ERR\||WARN\||Traceback", l)]


def run_driver():
    if not (args.pvserver and args.pvpython and args.tempdir):
        parser.error("--pvserver, --pvpython and -T are needed without --client")
    os.makedirs(args.tempdir, exist_ok=True)

    results, server_out, client_out = run_case("both")
    check(results.get("listed") == "1", "both: Select Mapper lists '%s'" % PT_MODE)
    check(results.get("requirements_satisfied") == "1",
          "both: ParaView's plugin check is satisfied (status '%s')" % results.get("plugin_status"))
    fg = float(results.get("foreground", "0"))
    check(fg > 0.02, "both: the image shows the volume (%.1f%% not background)" % (100 * fg))
    tets = int(results.get("server_tetrahedra", "0") or 0)
    check(tets > 0, "both: the server's vtkPTVolumeMapper drew %d tetrahedra" % tets)
    check(results.get("server_ordering") not in (None, ""),
          "both: last ordering used read from the server: %s" % results.get("server_ordering"))
    check(not errors_in(server_out) and not errors_in(client_out),
          "both: no error or warning printed on either side %s"
          % (errors_in(server_out) + errors_in(client_out)))

    results, server_out, client_out = run_case("server")
    check("Could not create object of type: vtkSMPTVolumeModeDomain" in client_out,
          "server only: the client says it cannot create vtkSMPTVolumeModeDomain")
    check(results.get("listed") == "0", "server only: the mode is not listed")
    check(results.get("requirements_satisfied") == "0" and "client" in results.get("plugin_status", ""),
          "server only: ParaView's plugin check fails: '%s'" % results.get("plugin_status"))
    check(not errors_in(server_out), "server only: nothing printed as an error on the server")
    check(results.get("server_tetrahedra") == "0",
          "server only: our mapper was never registered (it drew %s tetrahedra): "
          "the server drew VTK's default mode" % results.get("server_tetrahedra"))

    results, server_out, client_out = run_case("client")
    check(results.get("listed") == "0", "client only: the mode is not listed")
    check(results.get("requirements_satisfied") == "0" and "server" in results.get("plugin_status", ""),
          "client only: ParaView's plugin check fails: '%s'" % results.get("plugin_status"))
    check(not errors_in(server_out) and not errors_in(client_out),
          "client only: no error printed (ParaView 5.11 falls back to VTK's mode silently)")

    finish()


if args.client:
    run_client()
else:
    run_driver()
