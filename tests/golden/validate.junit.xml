<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="hexa-check" tests="3" failures="1" errors="1">
  <testsuite name="hexa-check validate" tests="3" failures="1" errors="1" time="0">
    <testcase classname="hexa-check" name="tests/data/golden_safe.yaml" file="tests/data/golden_safe.yaml" time="0">
      <properties>
        <property name="policy" value="robot builtin:hexa (sha256 ab6d0144f375); stop 0.029 m, release 0.031 m, margin 0 m; rate 1000 Hz; stops independent; reaction 1 ms (1 sample)"/>
        <property name="robot" value="builtin:hexa"/>
        <property name="robot_sha256" value="ab6d0144f3754b0668920a511f1f1111b43395bcb4080851926b4025d128a0b2"/>
        <property name="rate_hz" value="1000"/>
        <property name="stop_threshold_m" value="0.029"/>
        <property name="release_threshold_m" value="0.031"/>
        <property name="margin_m" value="0"/>
        <property name="stop_models" value="independent"/>
        <property name="reaction_time_s" value="0.001"/>
        <property name="config_file" value=""/>
      </properties>
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_index.yaml" file="tests/data/golden_index.yaml" time="0">
      <properties>
        <property name="policy" value="robot builtin:hexa (sha256 ab6d0144f375); stop 0.029 m, release 0.031 m, margin 0 m; rate 1000 Hz; stops independent; reaction 1 ms (1 sample)"/>
        <property name="robot" value="builtin:hexa"/>
        <property name="robot_sha256" value="ab6d0144f3754b0668920a511f1f1111b43395bcb4080851926b4025d128a0b2"/>
        <property name="rate_hz" value="1000"/>
        <property name="stop_threshold_m" value="0.029"/>
        <property name="release_threshold_m" value="0.031"/>
        <property name="margin_m" value="0"/>
        <property name="stop_models" value="independent"/>
        <property name="reaction_time_s" value="0.001"/>
        <property name="config_file" value=""/>
      </properties>
      <failure message="1 unsafe segment(s); first at line 8: index" type="unsafe">tests/data/golden_index.yaml:8: index: 0.278-0.484 s: I falls to 0.0232 m at t = 0.384 s (stop threshold 0.029 m); latest safe trip at t = 0.277 s (stop 22 ms, 0.3 mm)</failure>
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_error.yaml" file="tests/data/golden_error.yaml" time="0">
      <error message="tests/data/golden_error.yaml:8: segments[0].linear: unknown key 'sped'; did you mean 'speed'?" type="input"/>
    </testcase>
  </testsuite>
</testsuites>
