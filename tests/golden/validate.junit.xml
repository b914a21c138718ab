<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="hexa-check" tests="3" failures="1" errors="1" time="<s>">
  <testsuite name="hexa-check validate" tests="3" failures="1" errors="1" time="<s>">
    <testcase classname="hexa-check" name="tests/data/golden_safe.yaml" file="tests/data/golden_safe.yaml" time="<s>">
      <properties>
        <property name="policy" value="robot builtin:hexa (sha256 b0c16133ab0a); stop 0.029 m, release 0.031 m, margin 0 m; rate 1000 Hz; stops path+independent; reaction 1 ms (1 sample)"/>
        <property name="robot" value="builtin:hexa"/>
        <property name="robot_sha256" value="b0c16133ab0a31cd03f20a6cd6d54fdef38420e23d729b80cde0636c2f854a56"/>
        <property name="rate_hz" value="1000"/>
        <property name="stop_threshold_m" value="0.029"/>
        <property name="release_threshold_m" value="0.031"/>
        <property name="margin_m" value="0"/>
        <property name="stop_models" value="path+independent"/>
        <property name="reaction_time_s" value="0.001"/>
        <property name="config_file" value=""/>
      </properties>
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_index.yaml" file="tests/data/golden_index.yaml" time="<s>">
      <properties>
        <property name="policy" value="robot builtin:hexa (sha256 b0c16133ab0a); stop 0.029 m, release 0.031 m, margin 0 m; rate 1000 Hz; stops path+independent; reaction 1 ms (1 sample)"/>
        <property name="robot" value="builtin:hexa"/>
        <property name="robot_sha256" value="b0c16133ab0a31cd03f20a6cd6d54fdef38420e23d729b80cde0636c2f854a56"/>
        <property name="rate_hz" value="1000"/>
        <property name="stop_threshold_m" value="0.029"/>
        <property name="release_threshold_m" value="0.031"/>
        <property name="margin_m" value="0"/>
        <property name="stop_models" value="path+independent"/>
        <property name="reaction_time_s" value="0.001"/>
        <property name="config_file" value=""/>
      </properties>
      <failure message="1 unsafe segment(s); first at line 8: index" type="unsafe">tests/data/golden_index.yaml:8 (tilt in): index: 0.273-0.484 s: I falls to 0.0232 m at t = 0.384 s (stop threshold 0.029 m); latest safe trip at t = 0.272 s (stop 22 ms, 0.0 mm)</failure>
    </testcase>
    <testcase classname="hexa-check" name="tests/data/golden_error.yaml" file="tests/data/golden_error.yaml" time="<s>">
      <error message="tests/data/golden_error.yaml:8: segments[0].linear: unknown key 'sped'; did you mean 'speed'?" type="input"/>
    </testcase>
  </testsuite>
</testsuites>
