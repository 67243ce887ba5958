<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vType id="careless_ped" vClass="pedestrian" maxSpeed="0.8" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="100" jmCrossingGap="0" />
  <vehicle id="ego" type="ego_type" depart="1.0" departLane="best" departSpeed="0">
    <route edges="WM ME" />
  </vehicle>
  <personFlow id="ped" type="careless_ped" begin="10" end="120" period="5" departPos="247">
    <walk from="WM" to="MW" arrivalPos="240" />
  </personFlow>
  <personFlow id="ped2" type="careless_ped" begin="12" end="120" period="5" departPos="197">
    <walk from="EM" to="ME" arrivalPos="10" />
  </personFlow>
</routes>