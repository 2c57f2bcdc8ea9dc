# The Otter USV on a route in Trondheimsfjorden, off Trondheim harbour, given in latitude and
# longitude (issue 25 requirement 2; docs/scenario-format.md, "Geographic routes"). The four
# waypoints lie in the open fjord north of Brattøra and around Munkholmen, the islet at
# 63°27'05" N 10°23'01" E (Wikipedia, "Munkholmen"). The waypoints were placed from that
# position and the fjord's outline, rounded; they were not checked against a nautical chart
# (the Norwegian Mapping Authority's, norgeskart.no, is the one to check them on): a sketch,
# NOT for navigation.
#   WP0 63.4480 N 10.4100 E  1 km north of the Brattøra quays
#   WP1 63.4560 N 10.4000 E  0.8 km east-north-east of Munkholmen
#   WP2 63.4620 N 10.3700 E  1 km north-west of Munkholmen
#   WP3 63.4580 N 10.3400 E  the fjord off Ilsvika, 2.5 km offshore
# scenarios/routes/trondheim-munkholmen.gpx and .rtz hold the same route (`path.file`).
#
#   trackline run scenarios/harbour-trondheim-otter.yaml --out out/trondheim
#   trackline compare scenarios/harbour-trondheim-otter.yaml --out out/trondheim-compare
#
# Format: docs/scenario-format.md.
name: harbour-trondheim-otter

vessel:
  type: otter                   # 2 m, 55 kg catamaran (docs/vessels.md)
# In a geodetic path's frame: initial.x the latitude, initial.y the longitude [deg]; heading
# north-west, towards WP1.
initial: {x: 63.4475, y: 10.4105, psi: -0.6, r: 0}

path:
  type: waypoints
  frame: geodetic               # the points are [latitude, longitude] in degrees (WGS84)
  origin: [63.4480, 10.4100]    # the tangent plane's origin (M88): WP0
  points: [[63.4480, 10.4100], [63.4560, 10.4000], [63.4620, 10.3700], [63.4580, 10.3400]]
  turn_radius: 50               # [m] fillets at the corners

controller:
  type: fdo-tlc
  k: 0.1                        # [1/m] look-ahead 10 m, as the Otter's other scenarios
  output: course
  omega_n: 1.5                  # [rad/s]
  zeta: 1
  fdo: {beta: 10}

simulation:
  duration: 4000                # [s] the 4.4 km route at the Otter's 1.3 m/s, and a margin
  step: 0.05                    # [s]
  stop: route_end

output:
  interval: 1                   # [s]
