"""What the tests that train through the bridge template's toy robot share (tests/bridge_template and
tests/hardware/ros): loading the toy, its camera's floor marks for `infosearch-cli calibrate`, and the check that
every recorded trial is what the toy's physics give."""
import importlib.util

NAMES = ["l_x", "l_y", "r_x", "r_y", "w", "s"]
# The toy camera looks straight down, so the calibrated plane is the puck's top (2 cm) with no camera position.
CALIBRATE_PLANE = ["--plane-height", "0.02", "--origin", "0.45,-0.35"]


def load_toy(hooks_path, name="template_robot_hooks"):
    spec = importlib.util.spec_from_file_location(name, hooks_path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def write_floor_marks(path, toy):
    """Floor marks (x, y in m) and their pixels in the toy camera, as a lab measures them, in calibrate's CSV."""
    with open(path, "w") as f:
        f.write("u,v,x,y\n")
        for x in (0.6, 1.5, 2.4, 3.3):
            for y in (-1.0, -0.35, 0.3, 1.0):
                u, v = toy._toy.pixel(x, y)
                f.write("%r,%r,%r,%r\n" % (u, v, x, y))


def check_toy_outcomes(case, trials, toy):
    """Every trial is the toy's: its constraint or no_ik failure, or a success where its physics put the puck (within
    1 degree and 2 cm); at least one succeeded."""
    for t in trials:
        parameters = dict(zip(NAMES, t["params"]))
        if "safety_violation" in t["extras"]:
            case.assertEqual(t["status"], "constraint")
            continue
        reason, polar = toy._Toy.outcome(parameters)
        with case.subTest(trial=t["trial"]):
            if reason is not None:
                case.assertEqual(t["status"], reason)
                continue
            case.assertEqual(t["status"], "success", t)
            case.assertAlmostEqual(t["angle"], polar[0], delta=1.0)
            case.assertAlmostEqual(t["distance"], polar[1], delta=2.0)
    case.assertTrue(any(t["status"] == "success" for t in trials))
