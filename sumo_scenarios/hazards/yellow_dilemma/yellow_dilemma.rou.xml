<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vehicle id="ego" type="ego_type" depart="0.0" departLane="best" departSpeed="0">
    <route edges="WC CE" />
  </vehicle>
  <flow id="cross_ns" begin="28" end="600" period="3" departLane="best" departSpeed="max">
    <route edges="NC CS" />
  </flow>
  <flow id="cross_sn" begin="30" end="600" period="3" departLane="best" departSpeed="max">
    <route edges="SC CN" />
  </flow>
</routes>