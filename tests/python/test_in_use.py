"""Python cannot reach C++ state that is not there or not its own: objects made without
__init__, a Data stepped from inside its own run, a Data or a Python controller used by
two threads at once. Each case runs in a child interpreter: a crash fails the test."""

import textwrap

from child import require_clean_exit, run_child


def test_objects_made_without_init_raise():
    out = require_clean_exit(run_child("""
        from heavesim._heavesim import ControlInput
        import heavesim._render
        model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 1, "control.controller": "none"})
        data = heavesim.Data(model)
        bare_model = heavesim.Model.__new__(heavesim.Model)
        bare_data = heavesim.Data.__new__(heavesim.Data)

        class Lazy(heavesim.Data):
            def __init__(self):  # never calls Data.__init__
                pass

        # every property and method of every bound class, on an instance without __init__
        calls = []
        for cls in (heavesim.Model, heavesim.Data, heavesim.Diagnostic, ControlInput, heavesim.BodyView,
                    heavesim.SiteView, heavesim.RopeView, heavesim.DriveView, heavesim.HeldCommand):
            bare = cls.__new__(cls)
            for name, attr in vars(cls).items():
                if isinstance(attr, property):
                    calls.append((f"{cls.__name__}.{name}", lambda b=bare, n=name: getattr(b, n)))
            if "__repr__" in vars(cls):
                calls.append((f"repr({cls.__name__})", lambda b=bare: repr(b)))
        calls += [
            ("Data.save", lambda: bare_data.save()),
            ("Data.restore", lambda: bare_data.restore(data.save())),
            ("Data.copy", lambda: bare_data.copy()),
            ("Data.sample", lambda: bare_data.sample()),
            ("Diagnostic.__str__", lambda: str(heavesim.Diagnostic.__new__(heavesim.Diagnostic))),
            ("Data(bare Model)", lambda: heavesim.Data(bare_model)),
            ("step(bare Model)", lambda: heavesim.step(bare_model, data, 1)),
            ("step(bare Data)", lambda: heavesim.step(model, bare_data, 1)),
            ("run(bare Model)", lambda: heavesim.run(bare_model)),
            ("run(bare Data)", lambda: heavesim.run(model, bare_data)),
            ("ce_percent", lambda: heavesim.ce_percent(model, bare_data)),
            ("subclass without Data.__init__", lambda: Lazy().time_s),
            ("Data.body", lambda: bare_data.body("hull")),
            ("Data.site", lambda: bare_data.site("boom_tip")),
            ("reset(bare Data)", lambda: heavesim.reset(model, bare_data)),
            ("step_many(bare Data)", lambda: heavesim.step_many(model, [bare_data], 1)),
            ("Model(controller=bare HeldCommand)", lambda: heavesim.Model.from_yaml(
                CASE1, overrides={"duration_s": 1}, controller=heavesim.HeldCommand.__new__(heavesim.HeldCommand))),
            ("FrameRenderer.render", lambda: heavesim._render.FrameRenderer.__new__(
                heavesim._render.FrameRenderer).render(data)),
            ("set on a bare BodyView", lambda: setattr(heavesim.BodyView.__new__(heavesim.BodyView),
                                                       "position_m", [0, 0, 0])),
        ]
        assert len(calls) > 40, len(calls)
        for what, call in calls:
            try:
                call()
            except TypeError as e:
                # pybind11's own words for a subclass that skips Data.__init__
                assert "without __init__" in str(e) or "__init__() must be called" in str(e), (what, str(e))
            else:
                raise AssertionError(f"{what}: no exception")
        print("raised", len(calls))
        # the real objects still work beside them
        heavesim.step(model, data, 10)
        assert data.step_count == 10
    """))
    assert "raised" in out


# a controller that steps the Data of the run it is called for; recursion allowed
# far deeper than the C stack could take, so only HeaveSim's own check can stop it
REENTRANT = """
    sys.setrecursionlimit(100000)
    overrides = {"duration_s": 1, "control.controller": "pi"}
    calls = {"n": 0}
    def controller(inp):
        calls["n"] += 1
        heavesim.step(model, target(), 1)
        return 0.0
    model = heavesim.Model.from_yaml(CASE1, overrides=overrides, controller=controller)
    data = heavesim.Data(model)
    try:
        heavesim.step(model, data, 50)
    except RuntimeError as e:
        assert not isinstance(e, heavesim.NumericalFault), e
        print("raised after", calls["n"], "call:", e)
    else:
        print("no exception")
"""


def test_a_controller_stepping_its_own_data_raises():
    out = require_clean_exit(run_child("target = lambda: data\n" + textwrap.dedent(REENTRANT)))
    assert "raised after 1 call" in out and "re-entrant" in out, out


def test_a_controller_stepping_another_data_of_its_model_raises():
    # a new Data of the same Model: its controller is the one being called
    out = require_clean_exit(run_child("target = lambda: heavesim.Data(model)\n" + textwrap.dedent(REENTRANT)))
    assert "raised after 1 call" in out and "re-entrant" in out, out


def test_controllers_nesting_models_stop_at_a_bound():
    # each call compiles another Model with the same controller and steps it: a chain
    # that only a bound on nesting ends (at ~2000 deep the C stack would overflow)
    out = require_clean_exit(run_child("""
        sys.setrecursionlimit(100000)
        depth = {"n": 0, "max": 0}
        overrides = {"duration_s": 0.05, "control.controller": "pi"}
        def controller(inp):
            depth["n"] += 1
            depth["max"] = max(depth["max"], depth["n"])
            try:
                inner = heavesim.Model.from_yaml(CASE1, overrides=overrides, controller=controller)
                heavesim.step(inner, heavesim.Data(inner), 10)
            finally:
                depth["n"] -= 1
            return 0.0
        model = heavesim.Model.from_yaml(CASE1, overrides=overrides, controller=controller)
        try:
            heavesim.step(model, heavesim.Data(model), 10)
        except RuntimeError as e:
            print("raised at depth", depth["max"], ":", e)
    """))
    assert "raised at depth 8" in out and "nested" in out, out


def test_a_controller_that_catches_the_error_leaves_the_run_as_without_it():
    out = require_clean_exit(run_child("""
        overrides = {"duration_s": 1, "control.controller": "pi"}
        refused = {"n": 0, "calls": 0}
        def stepping(inp):
            refused["calls"] += 1
            try:
                heavesim.step(model, data, 1)
            except RuntimeError:
                refused["n"] += 1
            return 0.0
        model = heavesim.Model.from_yaml(CASE1, overrides=overrides, controller=stepping)
        data = heavesim.Data(model)
        cols = heavesim.run(model, data)
        plain = heavesim.run(heavesim.Model.from_yaml(CASE1, overrides=overrides, controller=lambda inp: 0.0))
        assert refused["n"] == refused["calls"] >= 100, refused  # every control period of 1 s at 100 Hz
        for name in cols:
            assert (cols[name] == plain[name]).all(), name
        print("same run")
    """))
    assert "same run" in out


def test_a_data_in_use_by_one_thread_raises_in_another():
    out = require_clean_exit(run_child("""
        import threading
        model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 1, "control.controller": "none"})
        data = heavesim.Data(model)
        steps = 300000  # ~1 s of stepping on one thread
        errors = []
        worker = threading.Thread(target=lambda: heavesim.step(model, data, steps))
        worker.start()
        seen = {"step": None, "read": None, "restore": None, "copy": None}
        blob = heavesim.Data(model).save()
        while worker.is_alive() and None in seen.values():
            for what, call in (("step", lambda: heavesim.step(model, data, 1)), ("read", lambda: data.time_s),
                               ("restore", lambda: data.restore(blob)), ("copy", lambda: data.copy())):
                if seen[what] is not None:
                    continue
                try:
                    call()
                except RuntimeError as e:
                    assert not isinstance(e, heavesim.NumericalFault), e
                    assert "another thread" in str(e), e
                    seen[what] = str(e)
        worker.join()
        assert None not in seen.values(), seen
        # the worker's run went on undisturbed: the state of one thread's steps
        alone = heavesim.Data(model)
        heavesim.step(model, alone, data.step_count)
        assert data.step_count >= steps and alone.sample() == data.sample()
        print("refused", sorted(seen))
    """))
    assert "refused ['copy', 'read', 'restore', 'step']" in out


def test_a_python_controller_is_used_by_one_thread_at_a_time():
    out = require_clean_exit(run_child("""
        import threading
        started = threading.Event()
        def controller(inp):
            started.set()
            return 0.0
        model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 30, "control.controller": "pi"},
                                         controller=controller)
        first, second = heavesim.Data(model), heavesim.Data(model)
        worker = threading.Thread(target=lambda: heavesim.step(model, first, model.total_steps))
        worker.start()
        started.wait()
        refused = []
        while worker.is_alive() and not refused:
            try:
                heavesim.step(model, second, 1)
            except RuntimeError as e:
                assert "another thread" in str(e) and "Python controller" in str(e), e
                refused.append(str(e))
        worker.join()
        assert refused
        print("refused:", refused[0])
    """))
    assert "refused:" in out
