<?xml version="1.0" encoding="UTF-8"?>
<testsuites>
  <testsuite name="phongcheck" tests="5" failures="4" errors="0" skipped="0" time="0.018250000000000002">
    <testcase classname="phongcheck" name="1-normals" time="0.0087500000000000008" />
    <testcase classname="phongcheck" name="3-specular" time="0.0094999999999999998">
      <failure message="fail: scene offaxis: fail: 412 of 9120 pixels wrong: 409 off by more than 0.00392157; worst at (140, 97)" type="fail">scene offaxis: fail: 412 of 9120 pixels wrong: 409 off by more than 0.00392157; worst at (140, 97)
finding (likely, scene offaxis): the specular term is 2× the lecture's: explains 405 of the 412 failing pixels
finding (proven, scene offaxis): pow(rDotV, u_Kshiny) at f.frag:25: its base is negative
</failure>
    </testcase>
    <testcase classname="phongcheck" name="4-phong-diffuse" time="0">
      <failure message="invalid: the shaders do not compile or link (glslang)" type="invalid">the shaders do not compile or link (glslang)
ProjC.js:112:5: error: 'dif' : no such field in structure 'u_MatlSet' [glslang]
ProjC.js:118: warning: a warning without a column
</failure>
    </testcase>
    <testcase classname="phongcheck" name="5-emissive" time="0">
      <failure message="timeout: did not finish within 5 s (an endless or very long loop in a shader?); its worker was stopped" type="timeout">did not finish within 5 s (an endless or very long loop in a shader?); its worker was stopped
</failure>
    </testcase>
    <testcase classname="phongcheck" name="5-two-lights" time="0">
      <failure message="invalid: this step's shader sources cannot be used" type="invalid">this step's shader sources cannot be used
bad\x1B[31m�dir/n.frag:3:30: error: '\x01' : unexpected token [glslang]
</failure>
    </testcase>
  </testsuite>
</testsuites>
