#!/usr/bin/env python3
"""A stand-in for Chromium that speaks just enough of the DevTools protocol on fd 3 (commands
in) and fd 4 (replies out), NUL-ended JSON, for protocol_test.sh to check how shadekit's
browser backend copes with a browser that misbehaves. FAKE_CHROMIUM_MODE picks how:
  ok      draws nothing, answers every job with zeros of the right size
  warn    as ok, but a WebGL warning reaches the page's log before each job's reply
  console as ok, but the page calls console.error before each job's reply
  hang    never answers a job (the browser backend must time out and kill it)
  hang1   as hang in the first fake started (by FAKE_CHROMIUM_PIDFILE), as ok in later ones
  crash   exits when a job arrives
  short   answers a job with too few floats
  throw   the page throws on each job
  nowebgl sk_info says there is no WebGL
  mute    never answers anything (not even the first command)
FAKE_CHROMIUM_PIDFILE: where to write its pid (so the test can check it was ended).
"""
import base64, json, os, sys, time

mode = os.environ.get("FAKE_CHROMIUM_MODE", "ok")
if os.environ.get("FAKE_CHROMIUM_PIDFILE"):
    with open(os.environ["FAKE_CHROMIUM_PIDFILE"], "a") as f:
        f.write(f"{os.getpid()}\n")
if not any(a == "--remote-debugging-pipe" for a in sys.argv):
    sys.exit("fake_chromium: expected --remote-debugging-pipe")
inbox = b""

def send(msg):
    os.write(4, json.dumps(msg).encode() + b"\0")

def reply(cmd, result):
    m = {"id": cmd["id"], "result": result}
    if "sessionId" in cmd:
        m["sessionId"] = cmd["sessionId"]
    send(m)

def value(cmd, v):
    reply(cmd, {"result": {"type": "object", "value": v}})

while True:
    chunk = os.read(3, 1 << 20)
    if not chunk:
        sys.exit(0)
    inbox += chunk
    while b"\0" in inbox:
        raw, inbox = inbox.split(b"\0", 1)
        cmd = json.loads(raw)
        if mode == "mute":
            continue
        method = cmd.get("method")
        if method == "Target.createTarget":
            reply(cmd, {"targetId": "T1"})
        elif method == "Target.attachToTarget":
            reply(cmd, {"sessionId": "S1"})
        elif method != "Runtime.evaluate":
            reply(cmd, {})
        else:
            expr = cmd["params"]["expression"]
            if expr.startswith("sk_info("):
                if mode == "nowebgl":
                    value(cmd, {"error": "this browser gives no WebGL 2 context"})
                else:
                    value(cmd, {"error": "", "version": "WebGL 2.0 (fake)", "renderer": "fake renderer",
                                "agent": "Mozilla/5.0 HeadlessChrome/1.2.3.4 Safari/537.36"})
            elif expr.startswith("sk_run("):
                job = json.loads(expr[len("sk_run("):-1])
                n = job["width"] * job["height"] * 4
                first = len(open(os.environ.get("FAKE_CHROMIUM_PIDFILE", "/dev/null")).read().split()) <= 1
                if mode == "hang" or (mode == "hang1" and first):
                    time.sleep(3600)
                if mode == "crash":
                    os._exit(3)
                if mode == "warn":
                    send({"method": "Log.entryAdded", "sessionId": "S1", "params": {"entry": {
                        "source": "rendering", "level": "warning",
                        "text": "WebGL: INVALID_OPERATION: drawArrays: no valid shader program in use"}}})
                if mode == "console":
                    send({"method": "Runtime.consoleAPICalled", "sessionId": "S1", "params": {
                        "type": "error", "args": [{"type": "string", "value": "something broke"}]}})
                if mode == "throw":
                    reply(cmd, {"result": {"type": "object"}, "exceptionDetails": {
                        "text": "Uncaught", "exception": {"description": "TypeError: sk_run is not a function"}}})
                    continue
                floats = n - 4 if mode == "short" else n
                # 0.5 everywhere: a value shadekit eval prints as 0.5
                data = b"\x00\x00\x00\x3f" * floats
                value(cmd, {"ok": True, "error": "", "output": base64.b64encode(data).decode()})
            else:  # the runner script itself
                value(cmd, None)
