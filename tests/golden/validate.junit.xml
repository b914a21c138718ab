<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="hexa-check" tests="3" failures="1" errors="1">
  <testsuite name="hexa-check validate" tests="3" failures="1" errors="1" time="0">
    <testcase classname="hexa-check" name="tests/data/golden_safe.yaml" file="tests/data/golden_safe.yaml" time="0">
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_index.yaml" file="tests/data/golden_index.yaml" time="0">
      <failure message="1 unsafe segment(s); first at line 8: index" type="unsafe">tests/data/golden_index.yaml:8: index: 0.279-0.485 s: I falls to 0.0232 m at t = 0.384 s (stop threshold 0.029 m); latest safe trip at t = 0.278 s (stop 21 ms, 0.3 mm)</failure>
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_error.yaml" file="tests/data/golden_error.yaml" time="0">
      <error message="tests/data/golden_error.yaml:8: segments[0].linear: unknown key 'sped'; did you mean 'speed'?" type="input"/>
    </testcase>
  </testsuite>
</testsuites>
