<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <vType id="car" vClass="passenger" />
    <vType id="bus_bus" vClass="bus" />
    <vType id="truck_truck" vClass="truck" />
    <vType id="moto_motorcycle" vClass="motorcycle" />
    <vehicle id="car0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus0" type="bus_bus" depart="0.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck0" type="truck_truck" depart="0.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_a5 a5_a4" />
    </vehicle>
    <vehicle id="moto0" type="moto_motorcycle" depart="0.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1" type="car" depart="1.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6" />
    </vehicle>
    <vehicle id="car2" type="car" depart="2.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car3" type="car" depart="3.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car4" type="car" depart="4.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car5" type="car" depart="5.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5" />
    </vehicle>
    <vehicle id="car6" type="car" depart="6.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car7" type="car" depart="7.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car8" type="car" depart="8.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="car9" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car10" type="car" depart="10.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car11" type="car" depart="11.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car12" type="car" depart="12.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car13" type="car" depart="13.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car14" type="car" depart="14.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car15" type="car" depart="15.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="truck1" type="truck_truck" depart="15.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto1" type="moto_motorcycle" depart="15.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car16" type="car" depart="16.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car17" type="car" depart="17.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car18" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car19" type="car" depart="19.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car20" type="car" depart="20.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car21" type="car" depart="21.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car22" type="car" depart="22.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7 s7_s6" />
    </vehicle>
    <vehicle id="car23" type="car" depart="23.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car24" type="car" depart="24.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car25" type="car" depart="25.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="bus1" type="bus_bus" depart="25.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4" />
    </vehicle>
    <vehicle id="car26" type="car" depart="26.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car27" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car28" type="car" depart="28.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_a3" />
    </vehicle>
    <vehicle id="car29" type="car" depart="29.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car30" type="car" depart="30.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck2" type="truck_truck" depart="30.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto2" type="moto_motorcycle" depart="30.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s1 s1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car31" type="car" depart="31.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car32" type="car" depart="32.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car33" type="car" depart="33.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_n7" />
    </vehicle>
    <vehicle id="car34" type="car" depart="34.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car35" type="car" depart="35.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car36" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car37" type="car" depart="37.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car38" type="car" depart="38.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_s4 s4_s3 s3_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car39" type="car" depart="39.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car40" type="car" depart="40.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car41" type="car" depart="41.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car42" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car43" type="car" depart="43.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car44" type="car" depart="44.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car45" type="car" depart="45.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="truck3" type="truck_truck" depart="45.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="moto3" type="moto_motorcycle" depart="45.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_s3 s3_a3 a3_a2" />
    </vehicle>
    <vehicle id="car46" type="car" depart="46.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car47" type="car" depart="47.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car48" type="car" depart="48.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car49" type="car" depart="49.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car50" type="car" depart="50.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="bus2" type="bus_bus" depart="50.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4" />
    </vehicle>
    <vehicle id="car51" type="car" depart="51.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car52" type="car" depart="52.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_a4 a4_a5" />
    </vehicle>
    <vehicle id="car53" type="car" depart="53.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car54" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car55" type="car" depart="55.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car56" type="car" depart="56.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car57" type="car" depart="57.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car58" type="car" depart="58.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5" />
    </vehicle>
    <vehicle id="car59" type="car" depart="59.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car60" type="car" depart="60.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="truck4" type="truck_truck" depart="60.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="moto4" type="moto_motorcycle" depart="60.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car61" type="car" depart="61.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7 s7_s6 s6_a6" />
    </vehicle>
    <vehicle id="car62" type="car" depart="62.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car63" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car64" type="car" depart="64.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car65" type="car" depart="65.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car66" type="car" depart="66.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car67" type="car" depart="67.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_n6" />
    </vehicle>
    <vehicle id="car68" type="car" depart="68.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car69" type="car" depart="69.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car70" type="car" depart="70.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car71" type="car" depart="71.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car72" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car73" type="car" depart="73.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car74" type="car" depart="74.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car75" type="car" depart="75.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_n5" />
    </vehicle>
    <vehicle id="bus3" type="bus_bus" depart="75.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck5" type="truck_truck" depart="75.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="moto5" type="moto_motorcycle" depart="75.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car76" type="car" depart="76.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car77" type="car" depart="77.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car78" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car79" type="car" depart="79.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car80" type="car" depart="80.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car81" type="car" depart="81.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car82" type="car" depart="82.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car83" type="car" depart="83.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car84" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car85" type="car" depart="85.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car86" type="car" depart="86.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car87" type="car" depart="87.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car88" type="car" depart="88.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4" />
    </vehicle>
    <vehicle id="car89" type="car" depart="89.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car90" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="truck6" type="truck_truck" depart="90.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto6" type="moto_motorcycle" depart="90.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6 s6_a6 a6_a7" />
    </vehicle>
    <vehicle id="car91" type="car" depart="91.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car92" type="car" depart="92.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car93" type="car" depart="93.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car94" type="car" depart="94.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="car95" type="car" depart="95.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n6 n6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car96" type="car" depart="96.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_n8 n8_n7 n7_n6" />
    </vehicle>
    <vehicle id="car97" type="car" depart="97.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car98" type="car" depart="98.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car99" type="car" depart="99.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car100" type="car" depart="100.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n6 n6_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="bus4" type="bus_bus" depart="100.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car101" type="car" depart="101.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6" />
    </vehicle>
    <vehicle id="car102" type="car" depart="102.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car103" type="car" depart="103.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car104" type="car" depart="104.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car105" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="truck7" type="truck_truck" depart="105.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="moto7" type="moto_motorcycle" depart="105.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2" />
    </vehicle>
    <vehicle id="car106" type="car" depart="106.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car107" type="car" depart="107.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car108" type="car" depart="108.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="car109" type="car" depart="109.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car110" type="car" depart="110.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car111" type="car" depart="111.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car112" type="car" depart="112.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car113" type="car" depart="113.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car114" type="car" depart="114.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7 s7_a7" />
    </vehicle>
    <vehicle id="car115" type="car" depart="115.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car116" type="car" depart="116.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car117" type="car" depart="117.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car118" type="car" depart="118.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car119" type="car" depart="119.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s3 s3_a3 a3_a2" />
    </vehicle>
    <vehicle id="car120" type="car" depart="120.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="truck8" type="truck_truck" depart="120.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="moto8" type="moto_motorcycle" depart="120.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car121" type="car" depart="121.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car122" type="car" depart="122.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_s5 s5_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car123" type="car" depart="123.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car124" type="car" depart="124.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car125" type="car" depart="125.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="bus5" type="bus_bus" depart="125.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car126" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car127" type="car" depart="127.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_s2 s2_s3 s3_a3" />
    </vehicle>
    <vehicle id="car128" type="car" depart="128.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car129" type="car" depart="129.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car130" type="car" depart="130.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car131" type="car" depart="131.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car132" type="car" depart="132.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car133" type="car" depart="133.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car134" type="car" depart="134.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car135" type="car" depart="135.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="truck9" type="truck_truck" depart="135.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="moto9" type="moto_motorcycle" depart="135.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_a2 a2_a1" />
    </vehicle>
    <vehicle id="car136" type="car" depart="136.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car137" type="car" depart="137.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car138" type="car" depart="138.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n6 n6_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car139" type="car" depart="139.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car140" type="car" depart="140.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car141" type="car" depart="141.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car142" type="car" depart="142.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car143" type="car" depart="143.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car144" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car145" type="car" depart="145.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car146" type="car" depart="146.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car147" type="car" depart="147.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car148" type="car" depart="148.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car149" type="car" depart="149.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car150" type="car" depart="150.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="bus6" type="bus_bus" depart="150.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck10" type="truck_truck" depart="150.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="moto10" type="moto_motorcycle" depart="150.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car151" type="car" depart="151.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car152" type="car" depart="152.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car153" type="car" depart="153.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4" />
    </vehicle>
    <vehicle id="car154" type="car" depart="154.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car155" type="car" depart="155.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car156" type="car" depart="156.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car157" type="car" depart="157.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car158" type="car" depart="158.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car159" type="car" depart="159.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car160" type="car" depart="160.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car161" type="car" depart="161.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car162" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car163" type="car" depart="163.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car164" type="car" depart="164.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car165" type="car" depart="165.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck11" type="truck_truck" depart="165.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto11" type="moto_motorcycle" depart="165.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car166" type="car" depart="166.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car167" type="car" depart="167.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car168" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2" />
    </vehicle>
    <vehicle id="car169" type="car" depart="169.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car170" type="car" depart="170.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car171" type="car" depart="171.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car172" type="car" depart="172.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car173" type="car" depart="173.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car174" type="car" depart="174.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car175" type="car" depart="175.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_s4" />
    </vehicle>
    <vehicle id="bus7" type="bus_bus" depart="175.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car176" type="car" depart="176.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car177" type="car" depart="177.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car178" type="car" depart="178.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car179" type="car" depart="179.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car180" type="car" depart="180.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="truck12" type="truck_truck" depart="180.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="moto12" type="moto_motorcycle" depart="180.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car181" type="car" depart="181.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car182" type="car" depart="182.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_n1" />
    </vehicle>
    <vehicle id="car183" type="car" depart="183.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car184" type="car" depart="184.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car185" type="car" depart="185.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car186" type="car" depart="186.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car187" type="car" depart="187.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car188" type="car" depart="188.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car189" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car190" type="car" depart="190.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car191" type="car" depart="191.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car192" type="car" depart="192.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car193" type="car" depart="193.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car194" type="car" depart="194.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car195" type="car" depart="195.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck13" type="truck_truck" depart="195.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto13" type="moto_motorcycle" depart="195.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car196" type="car" depart="196.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car197" type="car" depart="197.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car198" type="car" depart="198.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car199" type="car" depart="199.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3" />
    </vehicle>
    <vehicle id="car200" type="car" depart="200.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="bus8" type="bus_bus" depart="200.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car201" type="car" depart="201.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_s1 s1_a1 a1_a0" />
    </vehicle>
    <vehicle id="car202" type="car" depart="202.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car203" type="car" depart="203.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car204" type="car" depart="204.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car205" type="car" depart="205.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car206" type="car" depart="206.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car207" type="car" depart="207.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car208" type="car" depart="208.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car209" type="car" depart="209.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car210" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="truck14" type="truck_truck" depart="210.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto14" type="moto_motorcycle" depart="210.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car211" type="car" depart="211.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car212" type="car" depart="212.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car213" type="car" depart="213.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car214" type="car" depart="214.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car215" type="car" depart="215.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car216" type="car" depart="216.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car217" type="car" depart="217.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car218" type="car" depart="218.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1" />
    </vehicle>
    <vehicle id="car219" type="car" depart="219.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car220" type="car" depart="220.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car221" type="car" depart="221.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_a2 a2_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="car222" type="car" depart="222.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car223" type="car" depart="223.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5" />
    </vehicle>
    <vehicle id="car224" type="car" depart="224.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car225" type="car" depart="225.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="bus9" type="bus_bus" depart="225.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="truck15" type="truck_truck" depart="225.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="moto15" type="moto_motorcycle" depart="225.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car226" type="car" depart="226.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car227" type="car" depart="227.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car228" type="car" depart="228.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car229" type="car" depart="229.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car230" type="car" depart="230.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car231" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car232" type="car" depart="232.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car233" type="car" depart="233.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car234" type="car" depart="234.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car235" type="car" depart="235.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car236" type="car" depart="236.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car237" type="car" depart="237.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car238" type="car" depart="238.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car239" type="car" depart="239.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car240" type="car" depart="240.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck16" type="truck_truck" depart="240.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="moto16" type="moto_motorcycle" depart="240.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car241" type="car" depart="241.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car242" type="car" depart="242.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car243" type="car" depart="243.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5" />
    </vehicle>
    <vehicle id="car244" type="car" depart="244.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car245" type="car" depart="245.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_s5 s5_a5" />
    </vehicle>
    <vehicle id="car246" type="car" depart="246.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="car247" type="car" depart="247.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car248" type="car" depart="248.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car249" type="car" depart="249.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6" />
    </vehicle>
    <vehicle id="car250" type="car" depart="250.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_a6 a6_s6 s6_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="bus10" type="bus_bus" depart="250.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car251" type="car" depart="251.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car252" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car253" type="car" depart="253.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car254" type="car" depart="254.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car255" type="car" depart="255.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="truck17" type="truck_truck" depart="255.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="moto17" type="moto_motorcycle" depart="255.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car256" type="car" depart="256.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car257" type="car" depart="257.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6 n6_a6 a6_s6 s6_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car258" type="car" depart="258.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car259" type="car" depart="259.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_n8" />
    </vehicle>
    <vehicle id="car260" type="car" depart="260.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4" />
    </vehicle>
    <vehicle id="car261" type="car" depart="261.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4" />
    </vehicle>
    <vehicle id="car262" type="car" depart="262.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car263" type="car" depart="263.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car264" type="car" depart="264.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car265" type="car" depart="265.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car266" type="car" depart="266.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car267" type="car" depart="267.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car268" type="car" depart="268.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car269" type="car" depart="269.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3" />
    </vehicle>
    <vehicle id="car270" type="car" depart="270.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="truck18" type="truck_truck" depart="270.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto18" type="moto_motorcycle" depart="270.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car271" type="car" depart="271.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car272" type="car" depart="272.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_n8 n8_n7 n7_n6 n6_a6" />
    </vehicle>
    <vehicle id="car273" type="car" depart="273.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car274" type="car" depart="274.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car275" type="car" depart="275.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="bus11" type="bus_bus" depart="275.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car276" type="car" depart="276.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car277" type="car" depart="277.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car278" type="car" depart="278.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car279" type="car" depart="279.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car280" type="car" depart="280.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car281" type="car" depart="281.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car282" type="car" depart="282.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car283" type="car" depart="283.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car284" type="car" depart="284.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car285" type="car" depart="285.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="truck19" type="truck_truck" depart="285.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto19" type="moto_motorcycle" depart="285.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car286" type="car" depart="286.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_n8" />
    </vehicle>
    <vehicle id="car287" type="car" depart="287.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car288" type="car" depart="288.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car289" type="car" depart="289.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car290" type="car" depart="290.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car291" type="car" depart="291.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car292" type="car" depart="292.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car293" type="car" depart="293.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car294" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car295" type="car" depart="295.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car296" type="car" depart="296.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car297" type="car" depart="297.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car298" type="car" depart="298.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2" />
    </vehicle>
    <vehicle id="car299" type="car" depart="299.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_n8" />
    </vehicle>
    <vehicle id="car300" type="car" depart="300.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="bus12" type="bus_bus" depart="300.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck20" type="truck_truck" depart="300.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0" />
    </vehicle>
    <vehicle id="moto20" type="moto_motorcycle" depart="300.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car301" type="car" depart="301.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4" />
    </vehicle>
    <vehicle id="car302" type="car" depart="302.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car303" type="car" depart="303.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car304" type="car" depart="304.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1" />
    </vehicle>
    <vehicle id="car305" type="car" depart="305.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car306" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car307" type="car" depart="307.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car308" type="car" depart="308.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car309" type="car" depart="309.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car310" type="car" depart="310.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car311" type="car" depart="311.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car312" type="car" depart="312.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car313" type="car" depart="313.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6" />
    </vehicle>
    <vehicle id="car314" type="car" depart="314.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car315" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="truck21" type="truck_truck" depart="315.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="moto21" type="moto_motorcycle" depart="315.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car316" type="car" depart="316.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car317" type="car" depart="317.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car318" type="car" depart="318.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_n7 n7_n6 n6_a6" />
    </vehicle>
    <vehicle id="car319" type="car" depart="319.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_n8 n8_a8 a8_s8" />
    </vehicle>
    <vehicle id="car320" type="car" depart="320.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car321" type="car" depart="321.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car322" type="car" depart="322.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3" />
    </vehicle>
    <vehicle id="car323" type="car" depart="323.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car324" type="car" depart="324.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car325" type="car" depart="325.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="bus13" type="bus_bus" depart="325.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car326" type="car" depart="326.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car327" type="car" depart="327.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car328" type="car" depart="328.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8" />
    </vehicle>
    <vehicle id="car329" type="car" depart="329.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car330" type="car" depart="330.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="truck22" type="truck_truck" depart="330.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="moto22" type="moto_motorcycle" depart="330.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car331" type="car" depart="331.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car332" type="car" depart="332.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car333" type="car" depart="333.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car334" type="car" depart="334.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car335" type="car" depart="335.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_a7 a7_a8" />
    </vehicle>
    <vehicle id="car336" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car337" type="car" depart="337.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car338" type="car" depart="338.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="car339" type="car" depart="339.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car340" type="car" depart="340.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car341" type="car" depart="341.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car342" type="car" depart="342.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car343" type="car" depart="343.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car344" type="car" depart="344.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car345" type="car" depart="345.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_n0" />
    </vehicle>
    <vehicle id="truck23" type="truck_truck" depart="345.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="moto23" type="moto_motorcycle" depart="345.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car346" type="car" depart="346.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car347" type="car" depart="347.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car348" type="car" depart="348.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car349" type="car" depart="349.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car350" type="car" depart="350.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="bus14" type="bus_bus" depart="350.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car351" type="car" depart="351.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car352" type="car" depart="352.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car353" type="car" depart="353.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car354" type="car" depart="354.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6 n6_n5 n5_a5" />
    </vehicle>
    <vehicle id="car355" type="car" depart="355.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car356" type="car" depart="356.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car357" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car358" type="car" depart="358.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car359" type="car" depart="359.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car360" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="truck24" type="truck_truck" depart="360.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="moto24" type="moto_motorcycle" depart="360.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car361" type="car" depart="361.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car362" type="car" depart="362.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car363" type="car" depart="363.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car364" type="car" depart="364.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car365" type="car" depart="365.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car366" type="car" depart="366.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car367" type="car" depart="367.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car368" type="car" depart="368.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car369" type="car" depart="369.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car370" type="car" depart="370.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car371" type="car" depart="371.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car372" type="car" depart="372.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_a4" />
    </vehicle>
    <vehicle id="car373" type="car" depart="373.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car374" type="car" depart="374.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car375" type="car" depart="375.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s4 s4_a4" />
    </vehicle>
    <vehicle id="bus15" type="bus_bus" depart="375.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="truck25" type="truck_truck" depart="375.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto25" type="moto_motorcycle" depart="375.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car376" type="car" depart="376.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car377" type="car" depart="377.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car378" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car379" type="car" depart="379.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car380" type="car" depart="380.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_s7" />
    </vehicle>
    <vehicle id="car381" type="car" depart="381.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car382" type="car" depart="382.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car383" type="car" depart="383.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car384" type="car" depart="384.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car385" type="car" depart="385.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2" />
    </vehicle>
    <vehicle id="car386" type="car" depart="386.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car387" type="car" depart="387.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car388" type="car" depart="388.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="car389" type="car" depart="389.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car390" type="car" depart="390.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck26" type="truck_truck" depart="390.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="moto26" type="moto_motorcycle" depart="390.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car391" type="car" depart="391.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car392" type="car" depart="392.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car393" type="car" depart="393.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car394" type="car" depart="394.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car395" type="car" depart="395.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car396" type="car" depart="396.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car397" type="car" depart="397.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car398" type="car" depart="398.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car399" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car400" type="car" depart="400.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="bus16" type="bus_bus" depart="400.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car401" type="car" depart="401.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car402" type="car" depart="402.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car403" type="car" depart="403.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car404" type="car" depart="404.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car405" type="car" depart="405.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="truck27" type="truck_truck" depart="405.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="moto27" type="moto_motorcycle" depart="405.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car406" type="car" depart="406.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car407" type="car" depart="407.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car408" type="car" depart="408.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car409" type="car" depart="409.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car410" type="car" depart="410.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car411" type="car" depart="411.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3" />
    </vehicle>
    <vehicle id="car412" type="car" depart="412.00" departLane="best" departSpeed="max">
        <route edges="n2_n1 n1_a1 a1_a2 a2_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car413" type="car" depart="413.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car414" type="car" depart="414.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car415" type="car" depart="415.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car416" type="car" depart="416.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car417" type="car" depart="417.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car418" type="car" depart="418.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car419" type="car" depart="419.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car420" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="truck28" type="truck_truck" depart="420.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_a3 a3_a4" />
    </vehicle>
    <vehicle id="moto28" type="moto_motorcycle" depart="420.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car421" type="car" depart="421.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car422" type="car" depart="422.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car423" type="car" depart="423.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_s4 s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car424" type="car" depart="424.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car425" type="car" depart="425.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_a4 a4_s4 s4_s5 s5_s6 s6_s7" />
    </vehicle>
    <vehicle id="bus17" type="bus_bus" depart="425.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car426" type="car" depart="426.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car427" type="car" depart="427.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car428" type="car" depart="428.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car429" type="car" depart="429.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car430" type="car" depart="430.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_a5" />
    </vehicle>
    <vehicle id="car431" type="car" depart="431.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car432" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car433" type="car" depart="433.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car434" type="car" depart="434.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car435" type="car" depart="435.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="truck29" type="truck_truck" depart="435.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="moto29" type="moto_motorcycle" depart="435.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car436" type="car" depart="436.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car437" type="car" depart="437.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car438" type="car" depart="438.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car439" type="car" depart="439.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car440" type="car" depart="440.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car441" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car442" type="car" depart="442.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4" />
    </vehicle>
    <vehicle id="car443" type="car" depart="443.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car444" type="car" depart="444.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4" />
    </vehicle>
    <vehicle id="car445" type="car" depart="445.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car446" type="car" depart="446.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car447" type="car" depart="447.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car448" type="car" depart="448.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car449" type="car" depart="449.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car450" type="car" depart="450.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="bus18" type="bus_bus" depart="450.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="truck30" type="truck_truck" depart="450.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="moto30" type="moto_motorcycle" depart="450.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car451" type="car" depart="451.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car452" type="car" depart="452.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car453" type="car" depart="453.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car454" type="car" depart="454.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car455" type="car" depart="455.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car456" type="car" depart="456.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car457" type="car" depart="457.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car458" type="car" depart="458.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car459" type="car" depart="459.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_a6" />
    </vehicle>
    <vehicle id="car460" type="car" depart="460.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car461" type="car" depart="461.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car462" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car463" type="car" depart="463.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car464" type="car" depart="464.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car465" type="car" depart="465.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="truck31" type="truck_truck" depart="465.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="moto31" type="moto_motorcycle" depart="465.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car466" type="car" depart="466.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car467" type="car" depart="467.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car468" type="car" depart="468.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car469" type="car" depart="469.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car470" type="car" depart="470.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car471" type="car" depart="471.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="car472" type="car" depart="472.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car473" type="car" depart="473.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car474" type="car" depart="474.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car475" type="car" depart="475.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_n2 n2_n3 n3_a3 a3_a2" />
    </vehicle>
    <vehicle id="bus19" type="bus_bus" depart="475.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car476" type="car" depart="476.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car477" type="car" depart="477.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car478" type="car" depart="478.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car479" type="car" depart="479.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car480" type="car" depart="480.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="truck32" type="truck_truck" depart="480.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto32" type="moto_motorcycle" depart="480.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car481" type="car" depart="481.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car482" type="car" depart="482.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car483" type="car" depart="483.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car484" type="car" depart="484.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car485" type="car" depart="485.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car486" type="car" depart="486.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car487" type="car" depart="487.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_n6 n6_n5 n5_a5 a5_a6" />
    </vehicle>
    <vehicle id="car488" type="car" depart="488.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car489" type="car" depart="489.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car490" type="car" depart="490.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car491" type="car" depart="491.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car492" type="car" depart="492.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car493" type="car" depart="493.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car494" type="car" depart="494.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car495" type="car" depart="495.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="truck33" type="truck_truck" depart="495.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_n5" />
    </vehicle>
    <vehicle id="moto33" type="moto_motorcycle" depart="495.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car496" type="car" depart="496.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car497" type="car" depart="497.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car498" type="car" depart="498.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car499" type="car" depart="499.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car500" type="car" depart="500.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="bus20" type="bus_bus" depart="500.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car501" type="car" depart="501.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car502" type="car" depart="502.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car503" type="car" depart="503.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car504" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_n0" />
    </vehicle>
    <vehicle id="car505" type="car" depart="505.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car506" type="car" depart="506.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car507" type="car" depart="507.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car508" type="car" depart="508.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car509" type="car" depart="509.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car510" type="car" depart="510.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck34" type="truck_truck" depart="510.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto34" type="moto_motorcycle" depart="510.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car511" type="car" depart="511.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car512" type="car" depart="512.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5" />
    </vehicle>
    <vehicle id="car513" type="car" depart="513.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car514" type="car" depart="514.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n0 n0_a0 a0_aW" />
    </vehicle>
    <vehicle id="car515" type="car" depart="515.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car516" type="car" depart="516.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car517" type="car" depart="517.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car518" type="car" depart="518.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car519" type="car" depart="519.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car520" type="car" depart="520.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car521" type="car" depart="521.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car522" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car523" type="car" depart="523.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car524" type="car" depart="524.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car525" type="car" depart="525.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6" />
    </vehicle>
    <vehicle id="bus21" type="bus_bus" depart="525.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck35" type="truck_truck" depart="525.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="moto35" type="moto_motorcycle" depart="525.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car526" type="car" depart="526.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car527" type="car" depart="527.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car528" type="car" depart="528.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car529" type="car" depart="529.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car530" type="car" depart="530.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car531" type="car" depart="531.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car532" type="car" depart="532.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car533" type="car" depart="533.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car534" type="car" depart="534.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car535" type="car" depart="535.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car536" type="car" depart="536.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car537" type="car" depart="537.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car538" type="car" depart="538.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="car539" type="car" depart="539.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car540" type="car" depart="540.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck36" type="truck_truck" depart="540.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1 a1_a2" />
    </vehicle>
    <vehicle id="moto36" type="moto_motorcycle" depart="540.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car541" type="car" depart="541.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s4 s4_a4" />
    </vehicle>
    <vehicle id="car542" type="car" depart="542.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car543" type="car" depart="543.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car544" type="car" depart="544.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car545" type="car" depart="545.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car546" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car547" type="car" depart="547.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4" />
    </vehicle>
    <vehicle id="car548" type="car" depart="548.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car549" type="car" depart="549.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car550" type="car" depart="550.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="bus22" type="bus_bus" depart="550.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car551" type="car" depart="551.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car552" type="car" depart="552.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car553" type="car" depart="553.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car554" type="car" depart="554.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car555" type="car" depart="555.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="truck37" type="truck_truck" depart="555.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="moto37" type="moto_motorcycle" depart="555.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car556" type="car" depart="556.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car557" type="car" depart="557.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car558" type="car" depart="558.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car559" type="car" depart="559.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car560" type="car" depart="560.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car561" type="car" depart="561.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car562" type="car" depart="562.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car563" type="car" depart="563.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car564" type="car" depart="564.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car565" type="car" depart="565.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car566" type="car" depart="566.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car567" type="car" depart="567.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car568" type="car" depart="568.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car569" type="car" depart="569.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car570" type="car" depart="570.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_a3" />
    </vehicle>
    <vehicle id="truck38" type="truck_truck" depart="570.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="moto38" type="moto_motorcycle" depart="570.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car571" type="car" depart="571.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4" />
    </vehicle>
    <vehicle id="car572" type="car" depart="572.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="car573" type="car" depart="573.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car574" type="car" depart="574.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car575" type="car" depart="575.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="bus23" type="bus_bus" depart="575.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_n8 n8_n7 n7_n6 n6_a6" />
    </vehicle>
    <vehicle id="car576" type="car" depart="576.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car577" type="car" depart="577.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_n4 n4_a4" />
    </vehicle>
    <vehicle id="car578" type="car" depart="578.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car579" type="car" depart="579.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car580" type="car" depart="580.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car581" type="car" depart="581.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car582" type="car" depart="582.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car583" type="car" depart="583.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car584" type="car" depart="584.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car585" type="car" depart="585.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="truck39" type="truck_truck" depart="585.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="moto39" type="moto_motorcycle" depart="585.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car586" type="car" depart="586.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car587" type="car" depart="587.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car588" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car589" type="car" depart="589.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3" />
    </vehicle>
    <vehicle id="car590" type="car" depart="590.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car591" type="car" depart="591.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car592" type="car" depart="592.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car593" type="car" depart="593.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car594" type="car" depart="594.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car595" type="car" depart="595.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car596" type="car" depart="596.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car597" type="car" depart="597.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4" />
    </vehicle>
    <vehicle id="car598" type="car" depart="598.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_n4 n4_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car599" type="car" depart="599.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_a1" />
    </vehicle>
    <vehicle id="car600" type="car" depart="600.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="bus24" type="bus_bus" depart="600.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="truck40" type="truck_truck" depart="600.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="moto40" type="moto_motorcycle" depart="600.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_n2 n2_a2" />
    </vehicle>
    <vehicle id="car601" type="car" depart="601.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car602" type="car" depart="602.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car603" type="car" depart="603.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car604" type="car" depart="604.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car605" type="car" depart="605.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car606" type="car" depart="606.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car607" type="car" depart="607.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car608" type="car" depart="608.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car609" type="car" depart="609.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car610" type="car" depart="610.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car611" type="car" depart="611.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="car612" type="car" depart="612.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car613" type="car" depart="613.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car614" type="car" depart="614.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car615" type="car" depart="615.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="truck41" type="truck_truck" depart="615.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto41" type="moto_motorcycle" depart="615.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car616" type="car" depart="616.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car617" type="car" depart="617.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car618" type="car" depart="618.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car619" type="car" depart="619.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car620" type="car" depart="620.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car621" type="car" depart="621.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car622" type="car" depart="622.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car623" type="car" depart="623.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car624" type="car" depart="624.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_n8 n8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car625" type="car" depart="625.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_s5" />
    </vehicle>
    <vehicle id="bus25" type="bus_bus" depart="625.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car626" type="car" depart="626.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car627" type="car" depart="627.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car628" type="car" depart="628.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car629" type="car" depart="629.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car630" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="truck42" type="truck_truck" depart="630.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="moto42" type="moto_motorcycle" depart="630.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car631" type="car" depart="631.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car632" type="car" depart="632.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car633" type="car" depart="633.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car634" type="car" depart="634.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6 n6_n5 n5_a5" />
    </vehicle>
    <vehicle id="car635" type="car" depart="635.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car636" type="car" depart="636.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car637" type="car" depart="637.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car638" type="car" depart="638.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car639" type="car" depart="639.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car640" type="car" depart="640.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car641" type="car" depart="641.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car642" type="car" depart="642.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car643" type="car" depart="643.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car644" type="car" depart="644.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car645" type="car" depart="645.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck43" type="truck_truck" depart="645.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto43" type="moto_motorcycle" depart="645.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car646" type="car" depart="646.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car647" type="car" depart="647.00" departLane="best" departSpeed="max">
        <route edges="n2_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car648" type="car" depart="648.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car649" type="car" depart="649.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car650" type="car" depart="650.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus26" type="bus_bus" depart="650.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car651" type="car" depart="651.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car652" type="car" depart="652.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car653" type="car" depart="653.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car654" type="car" depart="654.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car655" type="car" depart="655.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car656" type="car" depart="656.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car657" type="car" depart="657.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car658" type="car" depart="658.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7" />
    </vehicle>
    <vehicle id="car659" type="car" depart="659.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car660" type="car" depart="660.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="truck44" type="truck_truck" depart="660.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto44" type="moto_motorcycle" depart="660.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car661" type="car" depart="661.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car662" type="car" depart="662.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car663" type="car" depart="663.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car664" type="car" depart="664.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car665" type="car" depart="665.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car666" type="car" depart="666.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="car667" type="car" depart="667.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2" />
    </vehicle>
    <vehicle id="car668" type="car" depart="668.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car669" type="car" depart="669.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car670" type="car" depart="670.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car671" type="car" depart="671.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car672" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car673" type="car" depart="673.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car674" type="car" depart="674.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="car675" type="car" depart="675.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="bus27" type="bus_bus" depart="675.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="truck45" type="truck_truck" depart="675.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="moto45" type="moto_motorcycle" depart="675.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_a1" />
    </vehicle>
    <vehicle id="car676" type="car" depart="676.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_n1" />
    </vehicle>
    <vehicle id="car677" type="car" depart="677.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car678" type="car" depart="678.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car679" type="car" depart="679.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car680" type="car" depart="680.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_s8 s8_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car681" type="car" depart="681.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n7 n7_n8 n8_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car682" type="car" depart="682.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car683" type="car" depart="683.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_a2 a2_a3 a3_a4" />
    </vehicle>
    <vehicle id="car684" type="car" depart="684.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_s0 s0_s1 s1_s2" />
    </vehicle>
    <vehicle id="car685" type="car" depart="685.00" departLane="best" departSpeed="max">
        <route edges="n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car686" type="car" depart="686.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car687" type="car" depart="687.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car688" type="car" depart="688.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car689" type="car" depart="689.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4" />
    </vehicle>
    <vehicle id="car690" type="car" depart="690.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_a4 a4_a5" />
    </vehicle>
    <vehicle id="truck46" type="truck_truck" depart="690.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto46" type="moto_motorcycle" depart="690.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car691" type="car" depart="691.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car692" type="car" depart="692.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car693" type="car" depart="693.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car694" type="car" depart="694.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car695" type="car" depart="695.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car696" type="car" depart="696.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car697" type="car" depart="697.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car698" type="car" depart="698.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3" />
    </vehicle>
    <vehicle id="car699" type="car" depart="699.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car700" type="car" depart="700.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s1 s1_a1 a1_a0" />
    </vehicle>
    <vehicle id="bus28" type="bus_bus" depart="700.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car701" type="car" depart="701.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_n8 n8_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car702" type="car" depart="702.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_s2 s2_a2" />
    </vehicle>
    <vehicle id="car703" type="car" depart="703.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car704" type="car" depart="704.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car705" type="car" depart="705.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck47" type="truck_truck" depart="705.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="moto47" type="moto_motorcycle" depart="705.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car706" type="car" depart="706.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_n7" />
    </vehicle>
    <vehicle id="car707" type="car" depart="707.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car708" type="car" depart="708.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car709" type="car" depart="709.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car710" type="car" depart="710.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car711" type="car" depart="711.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car712" type="car" depart="712.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car713" type="car" depart="713.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car714" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car715" type="car" depart="715.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_a6 a6_a7" />
    </vehicle>
    <vehicle id="car716" type="car" depart="716.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car717" type="car" depart="717.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6 n6_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car718" type="car" depart="718.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_a2 a2_n2 n2_n3 n3_n4 n4_a4" />
    </vehicle>
    <vehicle id="car719" type="car" depart="719.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car720" type="car" depart="720.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="truck48" type="truck_truck" depart="720.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="moto48" type="moto_motorcycle" depart="720.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car721" type="car" depart="721.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car722" type="car" depart="722.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_s5" />
    </vehicle>
    <vehicle id="car723" type="car" depart="723.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car724" type="car" depart="724.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car725" type="car" depart="725.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="bus29" type="bus_bus" depart="725.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car726" type="car" depart="726.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car727" type="car" depart="727.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car728" type="car" depart="728.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car729" type="car" depart="729.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car730" type="car" depart="730.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car731" type="car" depart="731.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car732" type="car" depart="732.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car733" type="car" depart="733.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car734" type="car" depart="734.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car735" type="car" depart="735.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck49" type="truck_truck" depart="735.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="moto49" type="moto_motorcycle" depart="735.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car736" type="car" depart="736.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car737" type="car" depart="737.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car738" type="car" depart="738.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car739" type="car" depart="739.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car740" type="car" depart="740.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car741" type="car" depart="741.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_s0 s0_a0 a0_aW" />
    </vehicle>
    <vehicle id="car742" type="car" depart="742.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car743" type="car" depart="743.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car744" type="car" depart="744.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car745" type="car" depart="745.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4" />
    </vehicle>
    <vehicle id="car746" type="car" depart="746.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a3" />
    </vehicle>
    <vehicle id="car747" type="car" depart="747.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car748" type="car" depart="748.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car749" type="car" depart="749.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car750" type="car" depart="750.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="bus30" type="bus_bus" depart="750.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="truck50" type="truck_truck" depart="750.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_s4 s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="moto50" type="moto_motorcycle" depart="750.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car751" type="car" depart="751.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car752" type="car" depart="752.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car753" type="car" depart="753.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car754" type="car" depart="754.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car755" type="car" depart="755.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car756" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_s4 s4_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car757" type="car" depart="757.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_n5" />
    </vehicle>
    <vehicle id="car758" type="car" depart="758.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car759" type="car" depart="759.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car760" type="car" depart="760.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car761" type="car" depart="761.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car762" type="car" depart="762.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car763" type="car" depart="763.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car764" type="car" depart="764.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car765" type="car" depart="765.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck51" type="truck_truck" depart="765.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="moto51" type="moto_motorcycle" depart="765.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car766" type="car" depart="766.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car767" type="car" depart="767.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3" />
    </vehicle>
    <vehicle id="car768" type="car" depart="768.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car769" type="car" depart="769.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car770" type="car" depart="770.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car771" type="car" depart="771.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5" />
    </vehicle>
    <vehicle id="car772" type="car" depart="772.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car773" type="car" depart="773.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car774" type="car" depart="774.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car775" type="car" depart="775.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="bus31" type="bus_bus" depart="775.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car776" type="car" depart="776.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car777" type="car" depart="777.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car778" type="car" depart="778.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car779" type="car" depart="779.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car780" type="car" depart="780.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="truck52" type="truck_truck" depart="780.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto52" type="moto_motorcycle" depart="780.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car781" type="car" depart="781.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car782" type="car" depart="782.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car783" type="car" depart="783.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car784" type="car" depart="784.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car785" type="car" depart="785.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car786" type="car" depart="786.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car787" type="car" depart="787.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car788" type="car" depart="788.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car789" type="car" depart="789.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_a5" />
    </vehicle>
    <vehicle id="car790" type="car" depart="790.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a5 a5_n5" />
    </vehicle>
    <vehicle id="car791" type="car" depart="791.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_s7" />
    </vehicle>
    <vehicle id="car792" type="car" depart="792.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car793" type="car" depart="793.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car794" type="car" depart="794.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car795" type="car" depart="795.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck53" type="truck_truck" depart="795.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto53" type="moto_motorcycle" depart="795.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car796" type="car" depart="796.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car797" type="car" depart="797.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_n3 n3_a3 a3_s3" />
    </vehicle>
    <vehicle id="car798" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car799" type="car" depart="799.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="car800" type="car" depart="800.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="bus32" type="bus_bus" depart="800.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car801" type="car" depart="801.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car802" type="car" depart="802.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car803" type="car" depart="803.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car804" type="car" depart="804.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car805" type="car" depart="805.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_s3 s3_a3 a3_a2" />
    </vehicle>
    <vehicle id="car806" type="car" depart="806.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car807" type="car" depart="807.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car808" type="car" depart="808.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car809" type="car" depart="809.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car810" type="car" depart="810.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="truck54" type="truck_truck" depart="810.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto54" type="moto_motorcycle" depart="810.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car811" type="car" depart="811.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car812" type="car" depart="812.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car813" type="car" depart="813.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car814" type="car" depart="814.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car815" type="car" depart="815.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car816" type="car" depart="816.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car817" type="car" depart="817.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_a3 a3_a2" />
    </vehicle>
    <vehicle id="car818" type="car" depart="818.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car819" type="car" depart="819.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car820" type="car" depart="820.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car821" type="car" depart="821.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car822" type="car" depart="822.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car823" type="car" depart="823.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car824" type="car" depart="824.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car825" type="car" depart="825.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="bus33" type="bus_bus" depart="825.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7" />
    </vehicle>
    <vehicle id="truck55" type="truck_truck" depart="825.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="moto55" type="moto_motorcycle" depart="825.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car826" type="car" depart="826.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car827" type="car" depart="827.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car828" type="car" depart="828.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_n2 n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car829" type="car" depart="829.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car830" type="car" depart="830.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car831" type="car" depart="831.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car832" type="car" depart="832.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car833" type="car" depart="833.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car834" type="car" depart="834.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car835" type="car" depart="835.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car836" type="car" depart="836.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_n7 n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car837" type="car" depart="837.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car838" type="car" depart="838.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car839" type="car" depart="839.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car840" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck56" type="truck_truck" depart="840.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="moto56" type="moto_motorcycle" depart="840.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car841" type="car" depart="841.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car842" type="car" depart="842.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car843" type="car" depart="843.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7 s7_s6" />
    </vehicle>
    <vehicle id="car844" type="car" depart="844.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car845" type="car" depart="845.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car846" type="car" depart="846.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car847" type="car" depart="847.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s2 s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car848" type="car" depart="848.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car849" type="car" depart="849.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car850" type="car" depart="850.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_s4 s4_s5 s5_s6 s6_s7 s7_a7 a7_a6" />
    </vehicle>
    <vehicle id="bus34" type="bus_bus" depart="850.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car851" type="car" depart="851.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car852" type="car" depart="852.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car853" type="car" depart="853.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car854" type="car" depart="854.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car855" type="car" depart="855.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck57" type="truck_truck" depart="855.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="moto57" type="moto_motorcycle" depart="855.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car856" type="car" depart="856.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car857" type="car" depart="857.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car858" type="car" depart="858.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car859" type="car" depart="859.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car860" type="car" depart="860.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n4" />
    </vehicle>
    <vehicle id="car861" type="car" depart="861.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car862" type="car" depart="862.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car863" type="car" depart="863.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car864" type="car" depart="864.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car865" type="car" depart="865.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_s6 s6_s5 s5_a5" />
    </vehicle>
    <vehicle id="car866" type="car" depart="866.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_s2" />
    </vehicle>
    <vehicle id="car867" type="car" depart="867.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car868" type="car" depart="868.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car869" type="car" depart="869.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5" />
    </vehicle>
    <vehicle id="car870" type="car" depart="870.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="truck58" type="truck_truck" depart="870.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="moto58" type="moto_motorcycle" depart="870.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3" />
    </vehicle>
    <vehicle id="car871" type="car" depart="871.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="car872" type="car" depart="872.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car873" type="car" depart="873.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car874" type="car" depart="874.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car875" type="car" depart="875.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="bus35" type="bus_bus" depart="875.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car876" type="car" depart="876.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car877" type="car" depart="877.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car878" type="car" depart="878.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car879" type="car" depart="879.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car880" type="car" depart="880.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car881" type="car" depart="881.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car882" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car883" type="car" depart="883.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car884" type="car" depart="884.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car885" type="car" depart="885.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck59" type="truck_truck" depart="885.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="moto59" type="moto_motorcycle" depart="885.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car886" type="car" depart="886.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car887" type="car" depart="887.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car888" type="car" depart="888.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car889" type="car" depart="889.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car890" type="car" depart="890.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car891" type="car" depart="891.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car892" type="car" depart="892.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car893" type="car" depart="893.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_s7 s7_a7" />
    </vehicle>
    <vehicle id="car894" type="car" depart="894.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_n3 n3_n2" />
    </vehicle>
    <vehicle id="car895" type="car" depart="895.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car896" type="car" depart="896.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car897" type="car" depart="897.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n0 n0_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car898" type="car" depart="898.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car899" type="car" depart="899.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car900" type="car" depart="900.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="bus36" type="bus_bus" depart="900.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="truck60" type="truck_truck" depart="900.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="moto60" type="moto_motorcycle" depart="900.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car901" type="car" depart="901.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car902" type="car" depart="902.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car903" type="car" depart="903.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car904" type="car" depart="904.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car905" type="car" depart="905.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_s3 s3_s2 s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car906" type="car" depart="906.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car907" type="car" depart="907.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car908" type="car" depart="908.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car909" type="car" depart="909.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car910" type="car" depart="910.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car911" type="car" depart="911.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car912" type="car" depart="912.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car913" type="car" depart="913.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car914" type="car" depart="914.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car915" type="car" depart="915.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="truck61" type="truck_truck" depart="915.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_a3 a3_a4" />
    </vehicle>
    <vehicle id="moto61" type="moto_motorcycle" depart="915.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car916" type="car" depart="916.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car917" type="car" depart="917.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_s5" />
    </vehicle>
    <vehicle id="car918" type="car" depart="918.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car919" type="car" depart="919.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car920" type="car" depart="920.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car921" type="car" depart="921.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car922" type="car" depart="922.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_s6" />
    </vehicle>
    <vehicle id="car923" type="car" depart="923.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car924" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car925" type="car" depart="925.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="bus37" type="bus_bus" depart="925.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car926" type="car" depart="926.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car927" type="car" depart="927.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car928" type="car" depart="928.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car929" type="car" depart="929.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car930" type="car" depart="930.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="truck62" type="truck_truck" depart="930.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto62" type="moto_motorcycle" depart="930.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car931" type="car" depart="931.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car932" type="car" depart="932.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car933" type="car" depart="933.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7" />
    </vehicle>
    <vehicle id="car934" type="car" depart="934.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car935" type="car" depart="935.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car936" type="car" depart="936.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car937" type="car" depart="937.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car938" type="car" depart="938.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car939" type="car" depart="939.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car940" type="car" depart="940.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car941" type="car" depart="941.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_n4" />
    </vehicle>
    <vehicle id="car942" type="car" depart="942.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car943" type="car" depart="943.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car944" type="car" depart="944.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car945" type="car" depart="945.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="truck63" type="truck_truck" depart="945.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_n5 n5_n4 n4_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="moto63" type="moto_motorcycle" depart="945.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car946" type="car" depart="946.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car947" type="car" depart="947.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car948" type="car" depart="948.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car949" type="car" depart="949.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car950" type="car" depart="950.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="bus38" type="bus_bus" depart="950.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car951" type="car" depart="951.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car952" type="car" depart="952.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car953" type="car" depart="953.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car954" type="car" depart="954.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car955" type="car" depart="955.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car956" type="car" depart="956.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car957" type="car" depart="957.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="car958" type="car" depart="958.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car959" type="car" depart="959.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car960" type="car" depart="960.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="truck64" type="truck_truck" depart="960.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="moto64" type="moto_motorcycle" depart="960.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car961" type="car" depart="961.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car962" type="car" depart="962.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car963" type="car" depart="963.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car964" type="car" depart="964.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car965" type="car" depart="965.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car966" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car967" type="car" depart="967.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car968" type="car" depart="968.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car969" type="car" depart="969.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car970" type="car" depart="970.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4" />
    </vehicle>
    <vehicle id="car971" type="car" depart="971.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_s3" />
    </vehicle>
    <vehicle id="car972" type="car" depart="972.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car973" type="car" depart="973.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car974" type="car" depart="974.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car975" type="car" depart="975.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="bus39" type="bus_bus" depart="975.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="truck65" type="truck_truck" depart="975.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4" />
    </vehicle>
    <vehicle id="moto65" type="moto_motorcycle" depart="975.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car976" type="car" depart="976.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_s5" />
    </vehicle>
    <vehicle id="car977" type="car" depart="977.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_n8" />
    </vehicle>
    <vehicle id="car978" type="car" depart="978.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car979" type="car" depart="979.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car980" type="car" depart="980.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car981" type="car" depart="981.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car982" type="car" depart="982.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car983" type="car" depart="983.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_a1" />
    </vehicle>
    <vehicle id="car984" type="car" depart="984.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6" />
    </vehicle>
    <vehicle id="car985" type="car" depart="985.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car986" type="car" depart="986.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car987" type="car" depart="987.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_n3 n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car988" type="car" depart="988.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car989" type="car" depart="989.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car990" type="car" depart="990.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck66" type="truck_truck" depart="990.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="moto66" type="moto_motorcycle" depart="990.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car991" type="car" depart="991.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_a1" />
    </vehicle>
    <vehicle id="car992" type="car" depart="992.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_s6 s6_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car993" type="car" depart="993.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8" />
    </vehicle>
    <vehicle id="car994" type="car" depart="994.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car995" type="car" depart="995.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car996" type="car" depart="996.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car997" type="car" depart="997.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car998" type="car" depart="998.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car999" type="car" depart="999.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1000" type="car" depart="1000.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="bus40" type="bus_bus" depart="1000.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1001" type="car" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1002" type="car" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1003" type="car" depart="1003.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1004" type="car" depart="1004.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1005" type="car" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="truck67" type="truck_truck" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto67" type="moto_motorcycle" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1006" type="car" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n4" />
    </vehicle>
    <vehicle id="car1007" type="car" depart="1007.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car1008" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1009" type="car" depart="1009.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1010" type="car" depart="1010.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1011" type="car" depart="1011.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_n5 n5_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1012" type="car" depart="1012.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car1013" type="car" depart="1013.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car1014" type="car" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_n4 n4_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car1015" type="car" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car1016" type="car" depart="1016.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1017" type="car" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1018" type="car" depart="1018.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car1019" type="car" depart="1019.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1020" type="car" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_a7 a7_a8" />
    </vehicle>
    <vehicle id="truck68" type="truck_truck" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="moto68" type="moto_motorcycle" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1021" type="car" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_s5 s5_s4 s4_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1022" type="car" depart="1022.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car1023" type="car" depart="1023.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1024" type="car" depart="1024.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1025" type="car" depart="1025.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus41" type="bus_bus" depart="1025.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1026" type="car" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1027" type="car" depart="1027.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1028" type="car" depart="1028.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_s4 s4_s5 s5_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1029" type="car" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6" />
    </vehicle>
    <vehicle id="car1030" type="car" depart="1030.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1031" type="car" depart="1031.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1032" type="car" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car1033" type="car" depart="1033.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1034" type="car" depart="1034.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1035" type="car" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="truck69" type="truck_truck" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="moto69" type="moto_motorcycle" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1036" type="car" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1037" type="car" depart="1037.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1038" type="car" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car1039" type="car" depart="1039.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1040" type="car" depart="1040.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1041" type="car" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1042" type="car" depart="1042.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car1043" type="car" depart="1043.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1044" type="car" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1045" type="car" depart="1045.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1046" type="car" depart="1046.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1047" type="car" depart="1047.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1048" type="car" depart="1048.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1049" type="car" depart="1049.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1050" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_s7 s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="bus42" type="bus_bus" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2" />
    </vehicle>
    <vehicle id="truck70" type="truck_truck" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto70" type="moto_motorcycle" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1051" type="car" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1052" type="car" depart="1052.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1053" type="car" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1054" type="car" depart="1054.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_a2 a2_s2" />
    </vehicle>
    <vehicle id="car1055" type="car" depart="1055.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1056" type="car" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1057" type="car" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1058" type="car" depart="1058.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1059" type="car" depart="1059.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1060" type="car" depart="1060.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1061" type="car" depart="1061.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1062" type="car" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1063" type="car" depart="1063.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1064" type="car" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car1065" type="car" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="truck71" type="truck_truck" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="moto71" type="moto_motorcycle" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1066" type="car" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1067" type="car" depart="1067.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1068" type="car" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_a7 a7_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1069" type="car" depart="1069.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1070" type="car" depart="1070.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1071" type="car" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1072" type="car" depart="1072.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1073" type="car" depart="1073.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car1074" type="car" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1075" type="car" depart="1075.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4" />
    </vehicle>
    <vehicle id="bus43" type="bus_bus" depart="1075.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1076" type="car" depart="1076.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1077" type="car" depart="1077.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1078" type="car" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1079" type="car" depart="1079.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1080" type="car" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="truck72" type="truck_truck" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="moto72" type="moto_motorcycle" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1081" type="car" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1082" type="car" depart="1082.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1083" type="car" depart="1083.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1084" type="car" depart="1084.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_s2 s2_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1085" type="car" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1086" type="car" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1087" type="car" depart="1087.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1088" type="car" depart="1088.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car1089" type="car" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1090" type="car" depart="1090.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1091" type="car" depart="1091.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1092" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1093" type="car" depart="1093.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car1094" type="car" depart="1094.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1095" type="car" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="truck73" type="truck_truck" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5" />
    </vehicle>
    <vehicle id="moto73" type="moto_motorcycle" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1096" type="car" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1097" type="car" depart="1097.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1098" type="car" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1099" type="car" depart="1099.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1100" type="car" depart="1100.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="bus44" type="bus_bus" depart="1100.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1101" type="car" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1102" type="car" depart="1102.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car1103" type="car" depart="1103.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1104" type="car" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1105" type="car" depart="1105.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1106" type="car" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1107" type="car" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1108" type="car" depart="1108.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1109" type="car" depart="1109.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1110" type="car" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="truck74" type="truck_truck" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="moto74" type="moto_motorcycle" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1111" type="car" depart="1111.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1112" type="car" depart="1112.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1113" type="car" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1114" type="car" depart="1114.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1115" type="car" depart="1115.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1116" type="car" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1117" type="car" depart="1117.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1118" type="car" depart="1118.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1119" type="car" depart="1119.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1120" type="car" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_s7" />
    </vehicle>
    <vehicle id="car1121" type="car" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1122" type="car" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1" />
    </vehicle>
    <vehicle id="car1123" type="car" depart="1123.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1124" type="car" depart="1124.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1125" type="car" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="bus45" type="bus_bus" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="truck75" type="truck_truck" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto75" type="moto_motorcycle" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car1126" type="car" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1127" type="car" depart="1127.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car1128" type="car" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1129" type="car" depart="1129.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1130" type="car" depart="1130.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_n6 n6_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1131" type="car" depart="1131.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1132" type="car" depart="1132.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1133" type="car" depart="1133.00" departLane="best" departSpeed="max">
        <route edges="n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1134" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1135" type="car" depart="1135.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1136" type="car" depart="1136.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1137" type="car" depart="1137.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car1138" type="car" depart="1138.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4" />
    </vehicle>
    <vehicle id="car1139" type="car" depart="1139.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1140" type="car" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck76" type="truck_truck" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="moto76" type="moto_motorcycle" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1141" type="car" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1142" type="car" depart="1142.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1143" type="car" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car1144" type="car" depart="1144.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1145" type="car" depart="1145.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1146" type="car" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1147" type="car" depart="1147.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1148" type="car" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1149" type="car" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car1150" type="car" depart="1150.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="bus46" type="bus_bus" depart="1150.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1151" type="car" depart="1151.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1152" type="car" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1153" type="car" depart="1153.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1154" type="car" depart="1154.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="car1155" type="car" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="truck77" type="truck_truck" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_s4" />
    </vehicle>
    <vehicle id="moto77" type="moto_motorcycle" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1156" type="car" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1157" type="car" depart="1157.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1158" type="car" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car1159" type="car" depart="1159.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car1160" type="car" depart="1160.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1161" type="car" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car1162" type="car" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car1163" type="car" depart="1163.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1164" type="car" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car1165" type="car" depart="1165.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car1166" type="car" depart="1166.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1167" type="car" depart="1167.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1168" type="car" depart="1168.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_s5 s5_s4 s4_s3 s3_s2 s2_s1" />
    </vehicle>
    <vehicle id="car1169" type="car" depart="1169.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1170" type="car" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="truck78" type="truck_truck" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="moto78" type="moto_motorcycle" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1171" type="car" depart="1171.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1172" type="car" depart="1172.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car1173" type="car" depart="1173.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1174" type="car" depart="1174.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1175" type="car" depart="1175.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus47" type="bus_bus" depart="1175.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_s3 s3_s2 s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1176" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1177" type="car" depart="1177.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1178" type="car" depart="1178.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1179" type="car" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_s7 s7_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1180" type="car" depart="1180.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1181" type="car" depart="1181.00" departLane="best" departSpeed="max">
        <route edges="a8_n8 n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1182" type="car" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car1183" type="car" depart="1183.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1184" type="car" depart="1184.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1185" type="car" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="truck79" type="truck_truck" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n3 n3_n4 n4_a4" />
    </vehicle>
    <vehicle id="moto79" type="moto_motorcycle" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1186" type="car" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car1187" type="car" depart="1187.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1188" type="car" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1189" type="car" depart="1189.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1190" type="car" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1191" type="car" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1192" type="car" depart="1192.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1" />
    </vehicle>
    <vehicle id="car1193" type="car" depart="1193.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1194" type="car" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1195" type="car" depart="1195.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1196" type="car" depart="1196.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1197" type="car" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1198" type="car" depart="1198.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1199" type="car" depart="1199.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1200" type="car" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s4 s4_s3 s3_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="bus48" type="bus_bus" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="truck80" type="truck_truck" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto80" type="moto_motorcycle" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1201" type="car" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1202" type="car" depart="1202.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1203" type="car" depart="1203.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1204" type="car" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1205" type="car" depart="1205.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1206" type="car" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1207" type="car" depart="1207.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1208" type="car" depart="1208.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1209" type="car" depart="1209.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1210" type="car" depart="1210.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1211" type="car" depart="1211.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1212" type="car" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1213" type="car" depart="1213.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1214" type="car" depart="1214.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1215" type="car" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="truck81" type="truck_truck" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="moto81" type="moto_motorcycle" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1216" type="car" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1217" type="car" depart="1217.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s5" />
    </vehicle>
    <vehicle id="car1218" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1219" type="car" depart="1219.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1220" type="car" depart="1220.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_a1" />
    </vehicle>
    <vehicle id="car1221" type="car" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1222" type="car" depart="1222.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1223" type="car" depart="1223.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1224" type="car" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s7 s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1225" type="car" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus49" type="bus_bus" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1226" type="car" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1227" type="car" depart="1227.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1228" type="car" depart="1228.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1229" type="car" depart="1229.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car1230" type="car" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="truck82" type="truck_truck" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="moto82" type="moto_motorcycle" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1231" type="car" depart="1231.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car1232" type="car" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1233" type="car" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1234" type="car" depart="1234.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1235" type="car" depart="1235.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1236" type="car" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1237" type="car" depart="1237.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1238" type="car" depart="1238.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1239" type="car" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1240" type="car" depart="1240.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car1241" type="car" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1242" type="car" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1243" type="car" depart="1243.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1244" type="car" depart="1244.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1245" type="car" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck83" type="truck_truck" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto83" type="moto_motorcycle" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1246" type="car" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1247" type="car" depart="1247.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1248" type="car" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1249" type="car" depart="1249.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1250" type="car" depart="1250.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="bus50" type="bus_bus" depart="1250.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1251" type="car" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car1252" type="car" depart="1252.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1253" type="car" depart="1253.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1254" type="car" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1255" type="car" depart="1255.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1256" type="car" depart="1256.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1257" type="car" depart="1257.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1258" type="car" depart="1258.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1259" type="car" depart="1259.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1260" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="truck84" type="truck_truck" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="moto84" type="moto_motorcycle" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5" />
    </vehicle>
    <vehicle id="car1261" type="car" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1262" type="car" depart="1262.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1263" type="car" depart="1263.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1264" type="car" depart="1264.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1265" type="car" depart="1265.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1266" type="car" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1267" type="car" depart="1267.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car1268" type="car" depart="1268.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1269" type="car" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1270" type="car" depart="1270.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car1271" type="car" depart="1271.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1272" type="car" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1273" type="car" depart="1273.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car1274" type="car" depart="1274.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1275" type="car" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="bus51" type="bus_bus" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="truck85" type="truck_truck" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto85" type="moto_motorcycle" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car1276" type="car" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1277" type="car" depart="1277.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1278" type="car" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car1279" type="car" depart="1279.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1280" type="car" depart="1280.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1281" type="car" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="car1282" type="car" depart="1282.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car1283" type="car" depart="1283.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car1284" type="car" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1285" type="car" depart="1285.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1286" type="car" depart="1286.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1287" type="car" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1288" type="car" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1289" type="car" depart="1289.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1290" type="car" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="truck86" type="truck_truck" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n4" />
    </vehicle>
    <vehicle id="moto86" type="moto_motorcycle" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1291" type="car" depart="1291.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1292" type="car" depart="1292.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_n3 n3_n4 n4_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car1293" type="car" depart="1293.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car1294" type="car" depart="1294.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1295" type="car" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1296" type="car" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1297" type="car" depart="1297.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1298" type="car" depart="1298.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1299" type="car" depart="1299.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1300" type="car" depart="1300.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="bus52" type="bus_bus" depart="1300.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1301" type="car" depart="1301.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1302" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1303" type="car" depart="1303.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1304" type="car" depart="1304.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1305" type="car" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="truck87" type="truck_truck" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="moto87" type="moto_motorcycle" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1306" type="car" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_n5 n5_n6 n6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1307" type="car" depart="1307.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1308" type="car" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2 n2_n1" />
    </vehicle>
    <vehicle id="car1309" type="car" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1310" type="car" depart="1310.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1311" type="car" depart="1311.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1312" type="car" depart="1312.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1313" type="car" depart="1313.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1314" type="car" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1315" type="car" depart="1315.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1316" type="car" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car1317" type="car" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1318" type="car" depart="1318.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_s8 s8_s7 s7_s6 s6_s5" />
    </vehicle>
    <vehicle id="car1319" type="car" depart="1319.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1320" type="car" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="truck88" type="truck_truck" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="moto88" type="moto_motorcycle" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1321" type="car" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1322" type="car" depart="1322.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1323" type="car" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car1324" type="car" depart="1324.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3 a3_a4" />
    </vehicle>
    <vehicle id="car1325" type="car" depart="1325.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="bus53" type="bus_bus" depart="1325.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1326" type="car" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1327" type="car" depart="1327.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1328" type="car" depart="1328.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1329" type="car" depart="1329.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car1330" type="car" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_n1" />
    </vehicle>
    <vehicle id="car1331" type="car" depart="1331.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1332" type="car" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1333" type="car" depart="1333.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1334" type="car" depart="1334.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1335" type="car" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_n2 n2_n3 n3_a3" />
    </vehicle>
    <vehicle id="truck89" type="truck_truck" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="moto89" type="moto_motorcycle" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1336" type="car" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1337" type="car" depart="1337.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1338" type="car" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1339" type="car" depart="1339.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1340" type="car" depart="1340.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="car1341" type="car" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8" />
    </vehicle>
    <vehicle id="car1342" type="car" depart="1342.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1343" type="car" depart="1343.00" departLane="best" departSpeed="max">
        <route edges="s8_s7 s7_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car1344" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_n6 n6_n5 n5_a5" />
    </vehicle>
    <vehicle id="car1345" type="car" depart="1345.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1346" type="car" depart="1346.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1347" type="car" depart="1347.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1348" type="car" depart="1348.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1349" type="car" depart="1349.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1350" type="car" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="bus54" type="bus_bus" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_s5" />
    </vehicle>
    <vehicle id="truck90" type="truck_truck" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="moto90" type="moto_motorcycle" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1351" type="car" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_a6 a6_a7 a7_a8 a8_s8" />
    </vehicle>
    <vehicle id="car1352" type="car" depart="1352.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1353" type="car" depart="1353.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car1354" type="car" depart="1354.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car1355" type="car" depart="1355.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1356" type="car" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1357" type="car" depart="1357.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1358" type="car" depart="1358.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1359" type="car" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car1360" type="car" depart="1360.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1361" type="car" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1362" type="car" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1363" type="car" depart="1363.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1364" type="car" depart="1364.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1365" type="car" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck91" type="truck_truck" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto91" type="moto_motorcycle" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car1366" type="car" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1367" type="car" depart="1367.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1368" type="car" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1369" type="car" depart="1369.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_a2 a2_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1370" type="car" depart="1370.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1371" type="car" depart="1371.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1372" type="car" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1373" type="car" depart="1373.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1374" type="car" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1375" type="car" depart="1375.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="bus55" type="bus_bus" depart="1375.00" departLane="best" departSpeed="max">
        <route edges="n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1376" type="car" depart="1376.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1377" type="car" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1378" type="car" depart="1378.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1379" type="car" depart="1379.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1380" type="car" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_n0 n0_n1 n1_nn1" />
    </vehicle>
    <vehicle id="truck92" type="truck_truck" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="moto92" type="moto_motorcycle" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1381" type="car" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1382" type="car" depart="1382.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2" />
    </vehicle>
    <vehicle id="car1383" type="car" depart="1383.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1384" type="car" depart="1384.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1385" type="car" depart="1385.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1386" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1387" type="car" depart="1387.00" departLane="best" departSpeed="max">
        <route edges="a5_a6 a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1388" type="car" depart="1388.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1389" type="car" depart="1389.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1390" type="car" depart="1390.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1391" type="car" depart="1391.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1392" type="car" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1393" type="car" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car1394" type="car" depart="1394.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1395" type="car" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck93" type="truck_truck" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="moto93" type="moto_motorcycle" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1396" type="car" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car1397" type="car" depart="1397.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car1398" type="car" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n5 n5_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car1399" type="car" depart="1399.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1400" type="car" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="bus56" type="bus_bus" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1401" type="car" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1402" type="car" depart="1402.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car1403" type="car" depart="1403.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1404" type="car" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1405" type="car" depart="1405.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1406" type="car" depart="1406.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car1407" type="car" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="car1408" type="car" depart="1408.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1409" type="car" depart="1409.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1410" type="car" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="truck94" type="truck_truck" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="moto94" type="moto_motorcycle" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1411" type="car" depart="1411.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1412" type="car" depart="1412.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1413" type="car" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_s2 s2_a2" />
    </vehicle>
    <vehicle id="car1414" type="car" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1415" type="car" depart="1415.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1416" type="car" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1417" type="car" depart="1417.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1418" type="car" depart="1418.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1419" type="car" depart="1419.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1420" type="car" depart="1420.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1421" type="car" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1422" type="car" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1423" type="car" depart="1423.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1424" type="car" depart="1424.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1425" type="car" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="bus57" type="bus_bus" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="truck95" type="truck_truck" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="moto95" type="moto_motorcycle" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car1426" type="car" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1427" type="car" depart="1427.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1428" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1429" type="car" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4" />
    </vehicle>
    <vehicle id="car1430" type="car" depart="1430.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1431" type="car" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car1432" type="car" depart="1432.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="car1433" type="car" depart="1433.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1434" type="car" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1435" type="car" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car1436" type="car" depart="1436.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car1437" type="car" depart="1437.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1438" type="car" depart="1438.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1439" type="car" depart="1439.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1440" type="car" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="truck96" type="truck_truck" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="moto96" type="moto_motorcycle" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_a4 a4_s4 s4_s5 s5_s6 s6_a6" />
    </vehicle>
    <vehicle id="car1441" type="car" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1442" type="car" depart="1442.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1443" type="car" depart="1443.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_a6" />
    </vehicle>
    <vehicle id="car1444" type="car" depart="1444.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1445" type="car" depart="1445.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1446" type="car" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1447" type="car" depart="1447.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1448" type="car" depart="1448.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1449" type="car" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1450" type="car" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="bus58" type="bus_bus" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1451" type="car" depart="1451.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1452" type="car" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1453" type="car" depart="1453.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1454" type="car" depart="1454.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1455" type="car" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="truck97" type="truck_truck" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto97" type="moto_motorcycle" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1456" type="car" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1457" type="car" depart="1457.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_a4 a4_a3" />
    </vehicle>
    <vehicle id="car1458" type="car" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1459" type="car" depart="1459.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1460" type="car" depart="1460.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1461" type="car" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1462" type="car" depart="1462.00" departLane="best" departSpeed="max">
        <route edges="n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2 a2_a3" />
    </vehicle>
    <vehicle id="car1463" type="car" depart="1463.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1464" type="car" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1465" type="car" depart="1465.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1466" type="car" depart="1466.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1467" type="car" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1468" type="car" depart="1468.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4" />
    </vehicle>
    <vehicle id="car1469" type="car" depart="1469.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_s7 s7_s6 s6_s5" />
    </vehicle>
    <vehicle id="car1470" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck98" type="truck_truck" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_s4" />
    </vehicle>
    <vehicle id="moto98" type="moto_motorcycle" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1471" type="car" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1" />
    </vehicle>
    <vehicle id="car1472" type="car" depart="1472.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1473" type="car" depart="1473.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1474" type="car" depart="1474.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1475" type="car" depart="1475.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="bus59" type="bus_bus" depart="1475.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1476" type="car" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_a0" />
    </vehicle>
    <vehicle id="car1477" type="car" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1478" type="car" depart="1478.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1479" type="car" depart="1479.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1480" type="car" depart="1480.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1481" type="car" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1482" type="car" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1483" type="car" depart="1483.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1484" type="car" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="car1485" type="car" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="truck99" type="truck_truck" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4 s4_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="moto99" type="moto_motorcycle" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1486" type="car" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1487" type="car" depart="1487.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1488" type="car" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1489" type="car" depart="1489.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1490" type="car" depart="1490.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1491" type="car" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1492" type="car" depart="1492.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1493" type="car" depart="1493.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1494" type="car" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car1495" type="car" depart="1495.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car1496" type="car" depart="1496.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1497" type="car" depart="1497.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1498" type="car" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1499" type="car" depart="1499.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1500" type="car" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="bus60" type="bus_bus" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="truck100" type="truck_truck" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="moto100" type="moto_motorcycle" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1501" type="car" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="n4_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1502" type="car" depart="1502.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1503" type="car" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_a5 a5_s5 s5_s4" />
    </vehicle>
    <vehicle id="car1504" type="car" depart="1504.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_a3 a3_a2" />
    </vehicle>
    <vehicle id="car1505" type="car" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n0 n0_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1506" type="car" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1507" type="car" depart="1507.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1508" type="car" depart="1508.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1509" type="car" depart="1509.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1510" type="car" depart="1510.00" departLane="best" departSpeed="max">
        <route edges="n2_n1 n1_n0 n0_a0 a0_s0" />
    </vehicle>
    <vehicle id="car1511" type="car" depart="1511.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1512" type="car" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1513" type="car" depart="1513.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1514" type="car" depart="1514.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1515" type="car" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck101" type="truck_truck" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_s7" />
    </vehicle>
    <vehicle id="moto101" type="moto_motorcycle" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1516" type="car" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1517" type="car" depart="1517.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1518" type="car" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1519" type="car" depart="1519.00" departLane="best" departSpeed="max">
        <route edges="a5_a4 a4_s4 s4_s3 s3_s2 s2_a2" />
    </vehicle>
    <vehicle id="car1520" type="car" depart="1520.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1521" type="car" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_n5" />
    </vehicle>
    <vehicle id="car1522" type="car" depart="1522.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1523" type="car" depart="1523.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1524" type="car" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="s3_s4 s4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1525" type="car" depart="1525.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="bus61" type="bus_bus" depart="1525.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1526" type="car" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1527" type="car" depart="1527.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1528" type="car" depart="1528.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1529" type="car" depart="1529.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1530" type="car" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="truck102" type="truck_truck" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="moto102" type="moto_motorcycle" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6" />
    </vehicle>
    <vehicle id="car1531" type="car" depart="1531.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1532" type="car" depart="1532.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car1533" type="car" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1534" type="car" depart="1534.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_s5" />
    </vehicle>
    <vehicle id="car1535" type="car" depart="1535.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1536" type="car" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_s7 s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1537" type="car" depart="1537.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1538" type="car" depart="1538.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_a3 a3_n3" />
    </vehicle>
    <vehicle id="car1539" type="car" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1540" type="car" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1541" type="car" depart="1541.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car1542" type="car" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1543" type="car" depart="1543.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1544" type="car" depart="1544.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1545" type="car" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="truck103" type="truck_truck" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_ss2" />
    </vehicle>
    <vehicle id="moto103" type="moto_motorcycle" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1546" type="car" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_n5 n5_n6" />
    </vehicle>
    <vehicle id="car1547" type="car" depart="1547.00" departLane="best" departSpeed="max">
        <route edges="s2_s3 s3_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1548" type="car" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="car1549" type="car" depart="1549.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_n2" />
    </vehicle>
    <vehicle id="car1550" type="car" depart="1550.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="bus62" type="bus_bus" depart="1550.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1551" type="car" depart="1551.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1552" type="car" depart="1552.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_a4 a4_a3" />
    </vehicle>
    <vehicle id="car1553" type="car" depart="1553.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_a4 a4_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1554" type="car" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1555" type="car" depart="1555.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1556" type="car" depart="1556.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1557" type="car" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1558" type="car" depart="1558.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1559" type="car" depart="1559.00" departLane="best" departSpeed="max">
        <route edges="s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1560" type="car" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="s5_a5 a5_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="truck104" type="truck_truck" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="moto104" type="moto_motorcycle" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1561" type="car" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3 s3_s4" />
    </vehicle>
    <vehicle id="car1562" type="car" depart="1562.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1563" type="car" depart="1563.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1564" type="car" depart="1564.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1565" type="car" depart="1565.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1566" type="car" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1567" type="car" depart="1567.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1568" type="car" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="s3_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1569" type="car" depart="1569.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1570" type="car" depart="1570.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1571" type="car" depart="1571.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1572" type="car" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="a6_a7 a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1573" type="car" depart="1573.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1574" type="car" depart="1574.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1575" type="car" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="bus63" type="bus_bus" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="truck105" type="truck_truck" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="moto105" type="moto_motorcycle" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1576" type="car" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1577" type="car" depart="1577.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1578" type="car" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car1579" type="car" depart="1579.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1580" type="car" depart="1580.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_s3 s3_s2" />
    </vehicle>
    <vehicle id="car1581" type="car" depart="1581.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1582" type="car" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_a1 a1_a2" />
    </vehicle>
    <vehicle id="car1583" type="car" depart="1583.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1584" type="car" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car1585" type="car" depart="1585.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1586" type="car" depart="1586.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1587" type="car" depart="1587.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1588" type="car" depart="1588.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1589" type="car" depart="1589.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1590" type="car" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="truck106" type="truck_truck" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="moto106" type="moto_motorcycle" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1591" type="car" depart="1591.00" departLane="best" departSpeed="max">
        <route edges="n0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1592" type="car" depart="1592.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1593" type="car" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1594" type="car" depart="1594.00" departLane="best" departSpeed="max">
        <route edges="n3_a3 a3_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1595" type="car" depart="1595.00" departLane="best" departSpeed="max">
        <route edges="n6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0" />
    </vehicle>
    <vehicle id="car1596" type="car" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_n5" />
    </vehicle>
    <vehicle id="car1597" type="car" depart="1597.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_s7 s7_s8" />
    </vehicle>
    <vehicle id="car1598" type="car" depart="1598.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_s5 s5_s6 s6_s7 s7_s8 s8_a8" />
    </vehicle>
    <vehicle id="car1599" type="car" depart="1599.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1600" type="car" depart="1600.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="bus64" type="bus_bus" depart="1600.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1601" type="car" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1602" type="car" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1603" type="car" depart="1603.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1604" type="car" depart="1604.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s6" />
    </vehicle>
    <vehicle id="car1605" type="car" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n1 n1_a1" />
    </vehicle>
    <vehicle id="truck107" type="truck_truck" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="moto107" type="moto_motorcycle" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s4 s4_a4 a4_a3 a3_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1606" type="car" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="a3_a4 a4_s4 s4_s3 s3_a3 a3_a2 a2_a1 a1_a0 a0_s0" />
    </vehicle>
    <vehicle id="car1607" type="car" depart="1607.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car1608" type="car" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6" />
    </vehicle>
    <vehicle id="car1609" type="car" depart="1609.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1610" type="car" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1611" type="car" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1612" type="car" depart="1612.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1613" type="car" depart="1613.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1614" type="car" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1615" type="car" depart="1615.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1616" type="car" depart="1616.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_s0 s0_s1 s1_s2 s2_a2 a2_a1" />
    </vehicle>
    <vehicle id="car1617" type="car" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1618" type="car" depart="1618.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1619" type="car" depart="1619.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1620" type="car" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s3 s3_a3 a3_n3 n3_n2 n2_a2" />
    </vehicle>
    <vehicle id="truck108" type="truck_truck" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_s2 s2_s1 s1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="moto108" type="moto_motorcycle" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1621" type="car" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1622" type="car" depart="1622.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car1623" type="car" depart="1623.00" departLane="best" departSpeed="max">
        <route edges="s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1624" type="car" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s3" />
    </vehicle>
    <vehicle id="car1625" type="car" depart="1625.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="bus65" type="bus_bus" depart="1625.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1626" type="car" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car1627" type="car" depart="1627.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1628" type="car" depart="1628.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_a8 a8_n8" />
    </vehicle>
    <vehicle id="car1629" type="car" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_a1 a1_a2 a2_n2 n2_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1630" type="car" depart="1630.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1631" type="car" depart="1631.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1632" type="car" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="a6_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1633" type="car" depart="1633.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1634" type="car" depart="1634.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1635" type="car" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2" />
    </vehicle>
    <vehicle id="truck109" type="truck_truck" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="a0_s0 s0_s1 s1_s2 s2_s3" />
    </vehicle>
    <vehicle id="moto109" type="moto_motorcycle" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1636" type="car" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n2 n2_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car1637" type="car" depart="1637.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1638" type="car" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="a4_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1639" type="car" depart="1639.00" departLane="best" departSpeed="max">
        <route edges="a3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1640" type="car" depart="1640.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0 n0_a0" />
    </vehicle>
    <vehicle id="car1641" type="car" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1642" type="car" depart="1642.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1643" type="car" depart="1643.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_n4" />
    </vehicle>
    <vehicle id="car1644" type="car" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7" />
    </vehicle>
    <vehicle id="car1645" type="car" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1646" type="car" depart="1646.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1647" type="car" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1648" type="car" depart="1648.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8" />
    </vehicle>
    <vehicle id="car1649" type="car" depart="1649.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1650" type="car" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="bus66" type="bus_bus" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="truck110" type="truck_truck" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2" />
    </vehicle>
    <vehicle id="moto110" type="moto_motorcycle" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_n2" />
    </vehicle>
    <vehicle id="car1651" type="car" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1652" type="car" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1653" type="car" depart="1653.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s1 s1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1654" type="car" depart="1654.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1655" type="car" depart="1655.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1656" type="car" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1657" type="car" depart="1657.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1658" type="car" depart="1658.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_n4 n4_a4" />
    </vehicle>
    <vehicle id="car1659" type="car" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1660" type="car" depart="1660.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="car1661" type="car" depart="1661.00" departLane="best" departSpeed="max">
        <route edges="s4_s3 s3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1662" type="car" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="s1_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1663" type="car" depart="1663.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1664" type="car" depart="1664.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1665" type="car" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="truck111" type="truck_truck" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="s7_s6 s6_s5 s5_s4 s4_s3 s3_a3" />
    </vehicle>
    <vehicle id="moto111" type="moto_motorcycle" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1666" type="car" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1667" type="car" depart="1667.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1668" type="car" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1669" type="car" depart="1669.00" departLane="best" departSpeed="max">
        <route edges="a7_s7 s7_s6 s6_s5 s5_s4 s4_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1670" type="car" depart="1670.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_n3 n3_n2 n2_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1671" type="car" depart="1671.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1672" type="car" depart="1672.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1673" type="car" depart="1673.00" departLane="best" departSpeed="max">
        <route edges="n7_n6 n6_n5 n5_n4 n4_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1674" type="car" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1675" type="car" depart="1675.00" departLane="best" departSpeed="max">
        <route edges="n0_n1 n1_a1 a1_s1 s1_s0" />
    </vehicle>
    <vehicle id="bus67" type="bus_bus" depart="1675.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1676" type="car" depart="1676.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1677" type="car" depart="1677.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1678" type="car" depart="1678.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1679" type="car" depart="1679.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1680" type="car" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="s0_s1 s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck112" type="truck_truck" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="n5_n6 n6_a6 a6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="moto112" type="moto_motorcycle" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1681" type="car" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1682" type="car" depart="1682.00" departLane="best" departSpeed="max">
        <route edges="n2_a2 a2_a3 a3_a4 a4_s4 s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1683" type="car" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1684" type="car" depart="1684.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s1 s1_s0 s0_a0" />
    </vehicle>
    <vehicle id="car1685" type="car" depart="1685.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_a6 a6_s6 s6_s7 s7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1686" type="car" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="car1687" type="car" depart="1687.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3" />
    </vehicle>
    <vehicle id="car1688" type="car" depart="1688.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_a6 a6_a5 a5_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1689" type="car" depart="1689.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1690" type="car" depart="1690.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1691" type="car" depart="1691.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_n8 n8_a8" />
    </vehicle>
    <vehicle id="car1692" type="car" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="a1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1693" type="car" depart="1693.00" departLane="best" departSpeed="max">
        <route edges="a2_a1 a1_n1 n1_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7" />
    </vehicle>
    <vehicle id="car1694" type="car" depart="1694.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n6 n6_n7" />
    </vehicle>
    <vehicle id="car1695" type="car" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="truck113" type="truck_truck" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto113" type="moto_motorcycle" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1696" type="car" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_n2 n2_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1697" type="car" depart="1697.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_s5 s5_s6" />
    </vehicle>
    <vehicle id="car1698" type="car" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1699" type="car" depart="1699.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_s5 s5_s4 s4_a4" />
    </vehicle>
    <vehicle id="car1700" type="car" depart="1700.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6" />
    </vehicle>
    <vehicle id="bus68" type="bus_bus" depart="1700.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1701" type="car" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8 s8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1702" type="car" depart="1702.00" departLane="best" departSpeed="max">
        <route edges="s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1703" type="car" depart="1703.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1704" type="car" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_n6" />
    </vehicle>
    <vehicle id="car1705" type="car" depart="1705.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3" />
    </vehicle>
    <vehicle id="car1706" type="car" depart="1706.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1707" type="car" depart="1707.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car1708" type="car" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="a4_s4 s4_s5 s5_s6 s6_a6 a6_n6 n6_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1709" type="car" depart="1709.00" departLane="best" departSpeed="max">
        <route edges="ss0_s0 s0_s1 s1_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1710" type="car" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="truck114" type="truck_truck" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="moto114" type="moto_motorcycle" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_s3" />
    </vehicle>
    <vehicle id="car1711" type="car" depart="1711.00" departLane="best" departSpeed="max">
        <route edges="a1_s1 s1_s2 s2_s3 s3_s4 s4_a4 a4_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1712" type="car" depart="1712.00" departLane="best" departSpeed="max">
        <route edges="a8_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_s3" />
    </vehicle>
    <vehicle id="car1713" type="car" depart="1713.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1714" type="car" depart="1714.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1715" type="car" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="s5_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1716" type="car" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1717" type="car" depart="1717.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1718" type="car" depart="1718.00" departLane="best" departSpeed="max">
        <route edges="a6_s6 s6_s5 s5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1719" type="car" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="s7_a7 a7_n7 n7_n6" />
    </vehicle>
    <vehicle id="car1720" type="car" depart="1720.00" departLane="best" departSpeed="max">
        <route edges="a4_a5 a5_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1721" type="car" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1722" type="car" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n4 n4_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_s1" />
    </vehicle>
    <vehicle id="car1723" type="car" depart="1723.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_s6 s6_s5 s5_a5" />
    </vehicle>
    <vehicle id="car1724" type="car" depart="1724.00" departLane="best" departSpeed="max">
        <route edges="n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1725" type="car" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="bus69" type="bus_bus" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_s1" />
    </vehicle>
    <vehicle id="truck115" type="truck_truck" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6 s6_s7 s7_s8 s8_ss8" />
    </vehicle>
    <vehicle id="moto115" type="moto_motorcycle" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1726" type="car" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="s5_s4 s4_a4 a4_n4 n4_n3 n3_a3" />
    </vehicle>
    <vehicle id="car1727" type="car" depart="1727.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n5" />
    </vehicle>
    <vehicle id="car1728" type="car" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_n6 n6_n5" />
    </vehicle>
    <vehicle id="car1729" type="car" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="n1_n0 n0_a0 a0_s0 s0_s1 s1_s2" />
    </vehicle>
    <vehicle id="car1730" type="car" depart="1730.00" departLane="best" departSpeed="max">
        <route edges="n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1731" type="car" depart="1731.00" departLane="best" departSpeed="max">
        <route edges="a5_s5 s5_s6 s6_a6 a6_a7" />
    </vehicle>
    <vehicle id="car1732" type="car" depart="1732.00" departLane="best" departSpeed="max">
        <route edges="n4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n0" />
    </vehicle>
    <vehicle id="car1733" type="car" depart="1733.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1734" type="car" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_n4" />
    </vehicle>
    <vehicle id="car1735" type="car" depart="1735.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1736" type="car" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1737" type="car" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="a2_a3 a3_a4 a4_a5 a5_a6 a6_n6" />
    </vehicle>
    <vehicle id="car1738" type="car" depart="1738.00" departLane="best" departSpeed="max">
        <route edges="a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1739" type="car" depart="1739.00" departLane="best" departSpeed="max">
        <route edges="n3_n2 n2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1740" type="car" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_nn5" />
    </vehicle>
    <vehicle id="truck116" type="truck_truck" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n2 n2_a2 a2_s2" />
    </vehicle>
    <vehicle id="moto116" type="moto_motorcycle" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="a1_a0 a0_n0 n0_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1741" type="car" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="s3_s2 s2_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1742" type="car" depart="1742.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1743" type="car" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="s0_a0 a0_a1 a1_a2 a2_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1744" type="car" depart="1744.00" departLane="best" departSpeed="max">
        <route edges="a7_a8 a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1745" type="car" depart="1745.00" departLane="best" departSpeed="max">
        <route edges="s7_s8 s8_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1746" type="car" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_n7 n7_nn7" />
    </vehicle>
    <vehicle id="car1747" type="car" depart="1747.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1748" type="car" depart="1748.00" departLane="best" departSpeed="max">
        <route edges="a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1749" type="car" depart="1749.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_a0 a0_a1" />
    </vehicle>
    <vehicle id="car1750" type="car" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="a5_n5 n5_n6 n6_a6 a6_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="bus70" type="bus_bus" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1751" type="car" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="s6_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1752" type="car" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="n3_n4 n4_n5 n5_n6 n6_n7 n7_n8" />
    </vehicle>
    <vehicle id="car1753" type="car" depart="1753.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1754" type="car" depart="1754.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1755" type="car" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_n2" />
    </vehicle>
    <vehicle id="truck117" type="truck_truck" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_s6 s6_ss6" />
    </vehicle>
    <vehicle id="moto117" type="moto_motorcycle" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1756" type="car" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1757" type="car" depart="1757.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_s5" />
    </vehicle>
    <vehicle id="car1758" type="car" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_n6 n6_n7 n7_a7" />
    </vehicle>
    <vehicle id="car1759" type="car" depart="1759.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_n2 n2_n3" />
    </vehicle>
    <vehicle id="car1760" type="car" depart="1760.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s2 s2_s1 s1_a1 a1_n1" />
    </vehicle>
    <vehicle id="car1761" type="car" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="aW_a0 a0_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_s7 s7_s8" />
    </vehicle>
    <vehicle id="car1762" type="car" depart="1762.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1763" type="car" depart="1763.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_a1" />
    </vehicle>
    <vehicle id="car1764" type="car" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_a8 a8_a7 a7_a6 a6_n6 n6_n7" />
    </vehicle>
    <vehicle id="car1765" type="car" depart="1765.00" departLane="best" departSpeed="max">
        <route edges="s6_s5 s5_s4 s4_s3 s3_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1766" type="car" depart="1766.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1767" type="car" depart="1767.00" departLane="best" departSpeed="max">
        <route edges="a2_n2 n2_n3 n3_a3 a3_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_n8 n8_n7" />
    </vehicle>
    <vehicle id="car1768" type="car" depart="1768.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1769" type="car" depart="1769.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1770" type="car" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="truck118" type="truck_truck" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6" />
    </vehicle>
    <vehicle id="moto118" type="moto_motorcycle" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="a8_s8 s8_s7 s7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_n3 n3_nn3" />
    </vehicle>
    <vehicle id="car1771" type="car" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="aE_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1" />
    </vehicle>
    <vehicle id="car1772" type="car" depart="1772.00" departLane="best" departSpeed="max">
        <route edges="s1_s2 s2_s3 s3_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1773" type="car" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="a2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car1774" type="car" depart="1774.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_n1 n1_nn1" />
    </vehicle>
    <vehicle id="car1775" type="car" depart="1775.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="bus71" type="bus_bus" depart="1775.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_s4 s4_ss4" />
    </vehicle>
    <vehicle id="car1776" type="car" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="ss6_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1777" type="car" depart="1777.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car1778" type="car" depart="1778.00" departLane="best" departSpeed="max">
        <route edges="a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1779" type="car" depart="1779.00" departLane="best" departSpeed="max">
        <route edges="ss2_s2 s2_s3 s3_s4 s4_s5 s5_s6 s6_a6 a6_a5" />
    </vehicle>
    <vehicle id="car1780" type="car" depart="1780.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n6 n6_n5 n5_n4 n4_a4 a4_a5" />
    </vehicle>
    <vehicle id="car1781" type="car" depart="1781.00" departLane="best" departSpeed="max">
        <route edges="a3_s3 s3_s4 s4_s5 s5_s6 s6_ss6" />
    </vehicle>
    <vehicle id="car1782" type="car" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_s2 s2_ss2" />
    </vehicle>
    <vehicle id="car1783" type="car" depart="1783.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_a3 a3_a2 a2_a1 a1_a0 a0_aW" />
    </vehicle>
    <vehicle id="car1784" type="car" depart="1784.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1785" type="car" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_s5 s5_s6" />
    </vehicle>
    <vehicle id="truck119" type="truck_truck" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="s8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="moto119" type="moto_motorcycle" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="n4_n5 n5_a5 a5_a6 a6_s6 s6_s7 s7_a7" />
    </vehicle>
    <vehicle id="car1786" type="car" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="n8_n7 n7_a7 a7_a8 a8_s8 s8_ss8" />
    </vehicle>
    <vehicle id="car1787" type="car" depart="1787.00" departLane="best" departSpeed="max">
        <route edges="ss4_s4 s4_a4 a4_a5 a5_a6 a6_a7 a7_a8 a8_aE" />
    </vehicle>
    <vehicle id="car1788" type="car" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="n7_n8 n8_a8 a8_a7 a7_a6 a6_a5 a5_n5 n5_nn5" />
    </vehicle>
    <vehicle id="car1789" type="car" depart="1789.00" departLane="best" departSpeed="max">
        <route edges="nn1_n1 n1_n2 n2_a2" />
    </vehicle>
    <vehicle id="car1790" type="car" depart="1790.00" departLane="best" departSpeed="max">
        <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_n4 n4_n5 n5_a5 a5_a4" />
    </vehicle>
    <vehicle id="car1791" type="car" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="ss8_s8 s8_s7 s7_s6 s6_s5 s5_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1792" type="car" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="n6_n7 n7_a7 a7_a6 a6_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_s0 s0_ss0" />
    </vehicle>
    <vehicle id="car1793" type="car" depart="1793.00" departLane="best" departSpeed="max">
        <route edges="a0_n0 n0_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_a6 a6_a7" />
    </vehicle>
    <vehicle id="car1794" type="car" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="nn5_n5 n5_a5 a5_a4 a4_a3 a3_a2 a2_a1 a1_a0 a0_n0 n0_n1" />
    </vehicle>
    <vehicle id="car1795" type="car" depart="1795.00" departLane="best" departSpeed="max">
        <route edges="nn7_n7 n7_n8 n8_a8 a8_a7" />
    </vehicle>
    <vehicle id="car1796" type="car" depart="1796.00" departLane="best" departSpeed="max">
        <route edges="nn3_n3 n3_n4 n4_n5 n5_n6 n6_n7 n7_a7 a7_a6" />
    </vehicle>
    <vehicle id="car1797" type="car" depart="1797.00" departLane="best" departSpeed="max">
        <route edges="n2_n1 n1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n4" />
    </vehicle>
    <vehicle id="car1798" type="car" depart="1798.00" departLane="best" departSpeed="max">
        <route edges="a7_n7 n7_n6 n6_n5 n5_n4 n4_a4 a4_s4 s4_s3 s3_s2 s2_s1 s1_s0" />
    </vehicle>
    <vehicle id="car1799" type="car" depart="1799.00" departLane="best" departSpeed="max">
        <route edges="n2_n3 n3_n4 n4_a4 a4_s4 s4_s5 s5_a5" />
    </vehicle>
</routes>