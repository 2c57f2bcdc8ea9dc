"""Geographic routes against GPSBabel and GDAL/OGR (tests/cli/geo_tests.cmake; docs/scenario-format.md,
"Geographic routes"): routes those tools write are read by trackline, and trackline's GeoJSON and GPX are
read back by them with the same coordinates (within 1 mm).

    python3 geo_interop.py CASE TRACKLINE GPSBABEL OGR2OGR OGRINFO SOURCE_DIR WORK

CASE: routes_in (gpsbabel and ogr2ogr write GPX routes and a track from a CSV and a GeoJSON route;
`trackline check` resolves each to the points of the same route given inline in degrees) or
outputs_out (ogrinfo, ogr2ogr and gpsbabel read the GeoJSON and GPX of `run` and `compare`; their
coordinates equal the files' to 1 mm, and the route's equal the scenario's waypoints in degrees).
Prints the largest differences it measured.
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

CASE, TRACKLINE, GPSBABEL, OGR2OGR, OGRINFO, SOURCE, WORK = sys.argv[1:8]
HARBOUR = os.path.join(SOURCE, "scenarios", "harbour-trondheim-otter.yaml")
# The harbour's waypoints [lat, lon] (scenarios/harbour-trondheim-otter.yaml).
WAYPOINTS = [(63.4480, 10.4100), (63.4560, 10.4000), (63.4620, 10.3700), (63.4580, 10.3400)]


def run(*command, code=0):
    done = subprocess.run(command, cwd=WORK, capture_output=True, text=True)
    if done.returncode != code:
        sys.exit(f"{' '.join(command)}: exit {done.returncode}, expected {code}\n{done.stdout}\n{done.stderr}")
    return done.stdout


def metres(a, b):
    """Distance [m] between two nearby [lat, lon] (a sphere of the WGS84 semi-major axis)."""
    r, rad = 6378137.0, math.pi / 180.0
    north = (a[0] - b[0]) * rad * r
    east = (a[1] - b[1]) * rad * r * math.cos(a[0] * rad)
    return math.hypot(north, east)


def worst(a, b, what):
    if len(a) != len(b):
        sys.exit(f"{what}: {len(a)} points against {len(b)}")
    d = max(metres(p, q) for p, q in zip(a, b))
    print(f"{what}: {len(a)} points, largest difference {d * 1e3:.6f} mm")
    if d > 1e-3:
        sys.exit(f"{what}: {d} m apart, more than 1 mm")
    return d


def resolved_points(scenario, *overrides):
    """The `points:` line of `trackline check` (the route in metres at the origin)."""
    out = run(TRACKLINE, "check", scenario, *[f"--set={o}" for o in overrides])
    line = next(l for l in out.splitlines() if l.startswith("  points:"))
    return line.split("#")[0].strip()


def scenario_with_file(route):
    """The harbour scenario with its points from `route` (in WORK)."""
    text = open(HARBOUR).read()
    text = re.sub(r"\n  frame: geodetic[^\n]*", "", text)
    text = re.sub(r"\n  points: [^\n]*", f"\n  file: {route}", text)
    path = os.path.join(WORK, f"with-{route}.yaml")
    open(path, "w").write(text)
    return path


def routes_in():
    inline = resolved_points(HARBOUR)
    with open(os.path.join(WORK, "waypoints.csv"), "w") as f:
        f.write("lat,lon,name\n" + "".join(f"{lat:.4f},{lon:.4f},WP{i}\n" for i, (lat, lon) in enumerate(WAYPOINTS)))
    # gpsbabel: the CSV's waypoints as a GPX route, and through KML (waypoints -> KML -> GPX route).
    run(GPSBABEL, "-i", "unicsv", "-f", "waypoints.csv", "-x", "transform,rte=wpt,del", "-o", "gpx", "-F", "gpsbabel.gpx")
    run(GPSBABEL, "-i", "unicsv", "-f", "waypoints.csv", "-o", "kml", "-F", "waypoints.kml")
    run(GPSBABEL, "-i", "kml", "-f", "waypoints.kml", "-x", "transform,rte=wpt,del", "-o", "gpx", "-F", "from-kml.gpx")
    # ogr2ogr: a GeoJSON LineString as a GPX route and as a GPX track (FORCE_GPX_TRACK).
    feature = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"name": "route"},
               "geometry": {"type": "LineString", "coordinates": [[lon, lat] for lat, lon in WAYPOINTS]}}]}
    json.dump(feature, open(os.path.join(WORK, "route.geojson"), "w"))
    run(OGR2OGR, "-f", "GPX", "ogr-route.gpx", "route.geojson", "-lco", "FORCE_GPX_ROUTE=YES")
    run(OGR2OGR, "-f", "GPX", "ogr-track.gpx", "route.geojson", "-lco", "FORCE_GPX_TRACK=YES")
    # The harbour route's shipped copies (scenarios/routes/).
    for shipped in ["trondheim-munkholmen.gpx", "trondheim-munkholmen.rtz"]:
        shutil.copy(os.path.join(SOURCE, "scenarios", "routes", shipped), WORK)
    for route in ["gpsbabel.gpx", "from-kml.gpx", "ogr-route.gpx", "ogr-track.gpx", "trondheim-munkholmen.gpx",
                  "trondheim-munkholmen.rtz"]:
        text = open(os.path.join(WORK, route)).read()
        if route.endswith(".gpx") and ("<trk>" in text) != (route == "ogr-track.gpx"):
            sys.exit(f"{route}: not the kind of GPX expected (route or track)\n{text}")
        got = resolved_points(scenario_with_file(route))
        if got != inline:
            sys.exit(f"{route}: trackline resolved\n  {got}\nthe inline route\n  {inline}")
        print(f"{route}: the same points as the inline route, bit for bit")


def ogr_csv(source, layer=None):
    """ogr2ogr's CSV of `source` (geometry as WKT), as rows."""
    out = os.path.join(WORK, "ogr.csv")
    if os.path.exists(out):
        os.remove(out)
    run(OGR2OGR, "-f", "CSV", out, source, *([layer] if layer else []), "-lco", "GEOMETRY=AS_WKT")
    return list(csv.DictReader(open(out)))


def wkt_line(text):
    """[lat, lon] of a WKT LINESTRING (x = lon, y = lat)."""
    inner = text[text.index("(") + 1:text.rindex(")")]
    return [(float(p.split()[1]), float(p.split()[0])) for p in inner.split(",")]


def outputs_out():
    run(TRACKLINE, "run", HARBOUR, "--set=simulation.duration=60", "--no-figures", "--out", "run")
    run(TRACKLINE, "compare", HARBOUR, "--controllers", "tlc,los-pid", "--set=simulation.duration=30", "--no-figures",
        "--out", "compare")
    manifest = json.load(open(os.path.join(WORK, "run", "manifest.json")))
    if not all(f'"{name}"' in json.dumps(manifest) for name in ["track.geojson", "track.gpx"]):
        sys.exit("run/manifest.json does not list track.geojson and track.gpx")
    for d, stem, tracks in [("run", "track", 1), ("compare", "tracks", 2)]:
        geojson = os.path.join(WORK, d, stem + ".geojson")
        gpx = os.path.join(WORK, d, stem + ".gpx")
        own = json.load(open(geojson))
        own_lines = {f["properties"]["name"]: [(c[1], c[0]) for c in f["geometry"]["coordinates"]]
                     for f in own["features"]}
        # The route in degrees is the scenario's, through M88 there and back.
        worst(own_lines["route"], WAYPOINTS, f"{d}: the GeoJSON route against the scenario's waypoints")
        run(OGRINFO, "-ro", "-al", "-so", geojson)
        rows = ogr_csv(geojson)
        if len(rows) != 1 + tracks:
            sys.exit(f"{geojson}: ogr2ogr read {len(rows)} features, expected {1 + tracks}")
        for row in rows:
            worst(wkt_line(row["WKT"]), own_lines[row["name"]], f"{d}: ogr2ogr's {row['name']} of {stem}.geojson")
        # The GPX: ogrinfo reads it, ogr2ogr gives the route's points and the track's, gpsbabel the track's.
        run(OGRINFO, "-ro", "-so", gpx)
        text = open(gpx).read()
        own_rte = [(float(a), float(b)) for a, b in re.findall(r'<rtept lat="([^"]+)" lon="([^"]+)"', text)]
        own_trk = [(float(a), float(b)) for a, b in re.findall(r'<trkpt lat="([^"]+)" lon="([^"]+)"', text)]
        worst(own_rte, own_lines["route"], f"{d}: the GPX route against the GeoJSON route")
        geo_tracks = [p for name, line in own_lines.items() if name != "route" for p in line]
        worst(own_trk, geo_tracks, f"{d}: the GPX tracks against the GeoJSON tracks")
        route_points = ogr_csv(gpx, "route_points")
        worst([(float(r["Y"]) if "Y" in r else wkt_point(r["WKT"])[0], float(r["X"]) if "X" in r else wkt_point(r["WKT"])[1])
               for r in route_points], own_rte, f"{d}: ogr2ogr's route_points of {stem}.gpx")
        track_points = ogr_csv(gpx, "track_points")
        worst([wkt_point(r["WKT"]) for r in track_points], own_trk, f"{d}: ogr2ogr's track_points of {stem}.gpx")
        times = [r["time"] for r in track_points[:2]]
        if not times[0].startswith("2000/01/01 00:00:00") or not times[1].startswith("2000/01/01 00:00:01"):
            sys.exit(f"{gpx}: the first track times are {times}, expected the epoch 2000-01-01T00:00:00Z + t")
        # gpsbabel reads it and writes it again as GPX (its CSV has 6 decimals, 0.1 m): the same points.
        out = os.path.join(WORK, d, "gpsbabel.gpx")
        run(GPSBABEL, "-r", "-t", "-i", "gpx", "-f", gpx, "-o", "gpx", "-F", out)
        again = open(out).read()
        babel_trk = [(float(a), float(b)) for a, b in re.findall(r'<trkpt lat="([^"]+)" lon="([^"]+)"', again)]
        babel_rte = [(float(a), float(b)) for a, b in re.findall(r'<rtept lat="([^"]+)" lon="([^"]+)"', again)]
        worst(babel_trk, own_trk, f"{d}: gpsbabel's track points of {stem}.gpx")
        worst(babel_rte, own_rte, f"{d}: gpsbabel's route points of {stem}.gpx")
        if "<time>2000-01-01T00:00:01Z</time>" not in again:
            sys.exit(f"{out}: gpsbabel read no time 2000-01-01T00:00:01Z (the epoch + 1 s)")


def wkt_point(text):
    """[lat, lon] of a WKT POINT."""
    x, y = text[text.index("(") + 1:text.rindex(")")].split()[:2]
    return (float(y), float(x))


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
{"routes_in": routes_in, "outputs_out": outputs_out}[CASE]()
