<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,710.00,710.00" origBoundary="0.00,0.00,710.00,710.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,107.20 98.05,104.75 97.00,103.00 96.80,102.88"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,107.20 98.40,92.80"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,107.20 98.95,103.35 99.04,103.20"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,102.88 95.25,101.95 92.80,101.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,103.20 100.60,100.60 103.35,98.95 107.20,98.40"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,101.60 104.75,101.95 103.00,103.00 102.88,103.20"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,101.60 92.80,101.60"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,101.60 103.35,101.05 103.20,100.96"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,103.20 101.95,104.75 101.60,107.20"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,100.96 100.60,99.40 98.95,96.65 98.40,92.80"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,92.80 101.95,95.25 103.00,97.00 103.20,97.12"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,92.80 101.60,107.20"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,92.80 101.05,96.65 100.96,96.80"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,97.12 104.75,98.05 107.20,98.40"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,96.80 99.40,99.40 96.65,101.05 92.80,101.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,98.40 95.25,98.05 97.00,97.00 97.12,96.80"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,98.40 107.20,98.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,98.40 96.65,98.95 96.80,99.04"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,96.80 98.05,95.25 98.40,92.80"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,99.04 99.40,100.60 101.05,103.35 101.60,107.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,105.20 96.80,105.20" outlineShape="103.30,107.20 96.70,107.20 96.69,105.98 96.36,104.98 95.80,104.20 95.02,103.64 94.69,103.53 96.80,103.20 103.20,103.20 105.31,103.53 104.98,103.64 104.20,104.20 103.64,104.98 103.31,105.98"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,96.80 105.20,103.20" outlineShape="107.20,96.70 107.20,103.30 105.98,103.31 104.98,103.64 104.20,104.20 103.64,104.98 103.53,105.31 103.20,103.20 103.20,96.80 103.53,94.69 103.64,95.02 104.20,95.80 104.98,96.36 105.98,96.69"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0bottom0 bottom0A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,94.80 103.20,94.80" outlineShape="96.70,92.80 103.30,92.80 103.31,94.02 103.64,95.02 104.20,95.80 104.98,96.36 105.31,96.47 103.20,96.80 96.80,96.80 94.69,96.47 95.02,96.36 95.80,95.80 96.36,95.02 96.69,94.02"/>
    </edge>
    <edge id=":A0_c3" function="crossing" crossingEdges="A0left0 left0A0">
        <lane id=":A0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,103.20 94.80,96.80" outlineShape="92.80,103.30 92.80,96.70 94.02,96.69 95.02,96.36 95.80,95.80 96.36,95.02 96.47,94.69 96.80,96.80 96.80,103.20 96.47,105.31 96.36,104.98 95.80,104.20 95.02,103.64 94.02,103.31"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,103.20 92.80,105.20 94.80,107.20 96.80,107.20 96.69,105.98 96.36,104.98 95.80,104.20 95.02,103.64 94.02,103.31"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,107.20 105.20,107.20 107.20,105.20 107.20,103.20 105.98,103.31 104.98,103.64 104.20,104.20 103.64,104.98 103.31,105.98"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,96.80 107.20,94.80 105.20,92.80 103.20,92.80 103.31,94.02 103.64,95.02 104.20,95.80 104.98,96.36 105.98,96.69"/>
    </edge>
    <edge id=":A0_w3" function="walkingarea">
        <lane id=":A0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,92.80 94.80,92.80 92.80,94.80 92.80,96.80 94.02,96.69 95.02,96.36 95.80,95.80 96.36,95.02 96.69,94.02"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,277.20 98.05,274.75 97.00,273.00 96.80,272.88"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,277.20 98.40,262.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,277.20 98.95,273.35 99.04,273.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,272.88 95.25,271.95 92.80,271.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,273.20 100.60,270.60 103.35,268.95 107.20,268.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,271.60 104.75,271.95 103.00,273.00 102.88,273.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,271.60 92.80,271.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,271.60 103.35,271.05 103.20,270.96"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,273.20 101.95,274.75 101.60,277.20"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,270.96 100.60,269.40 98.95,266.65 98.40,262.80"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,262.80 101.95,265.25 103.00,267.00 103.20,267.12"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,262.80 101.60,277.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,262.80 101.05,266.65 100.96,266.80"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,267.12 104.75,268.05 107.20,268.40"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,266.80 99.40,269.40 96.65,271.05 92.80,271.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,268.40 95.25,268.05 97.00,267.00 97.12,266.80"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,268.40 107.20,268.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,268.40 96.65,268.95 96.80,269.04"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,266.80 98.05,265.25 98.40,262.80"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,269.04 99.40,270.60 101.05,273.35 101.60,277.20"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,275.20 96.80,275.20" outlineShape="103.30,277.20 96.70,277.20 96.69,275.98 96.36,274.98 95.80,274.20 95.02,273.64 94.69,273.53 96.80,273.20 103.20,273.20 105.31,273.53 104.98,273.64 104.20,274.20 103.64,274.98 103.31,275.98"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,266.80 105.20,273.20" outlineShape="107.20,266.80 107.20,273.20 103.20,277.20 105.20,277.20 107.20,275.20 107.20,273.20 103.20,277.20 103.20,262.80 103.31,264.02 103.64,265.02 104.20,265.80 104.98,266.36 105.98,266.69"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,264.80 103.20,264.80" outlineShape="96.70,262.80 103.30,262.80 103.31,264.02 103.64,265.02 104.20,265.80 104.98,266.36 105.31,266.47 103.20,266.80 96.80,266.80 94.69,266.47 95.02,266.36 95.80,265.80 96.36,265.02 96.69,264.02"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1left1 left1A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,273.20 94.80,266.80" outlineShape="92.80,273.20 92.80,266.80 96.80,262.80 94.80,262.80 92.80,264.80 92.80,266.80 96.80,262.80 96.80,277.20 96.69,275.98 96.36,274.98 95.80,274.20 95.02,273.64 94.02,273.31"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,273.20 92.80,275.20 94.80,277.20 96.80,277.20 96.69,275.98 96.36,274.98 95.80,274.20 95.02,273.64 94.02,273.31"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,277.20 105.20,277.20 107.20,275.20 107.20,273.20 105.98,273.31 104.98,273.64 104.20,274.20 103.64,274.98 103.31,275.98"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,266.80 107.20,264.80 105.20,262.80 103.20,262.80 103.31,264.02 103.64,265.02 104.20,265.80 104.98,266.36 105.98,266.69"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,262.80 94.80,262.80 92.80,264.80 92.80,266.80 94.02,266.69 95.02,266.36 95.80,265.80 96.36,265.02 96.69,264.02"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,447.20 98.05,444.75 97.00,443.00 96.80,442.88"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,447.20 98.40,432.80"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,447.20 98.95,443.35 99.04,443.20"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,442.88 95.25,441.95 92.80,441.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,443.20 100.60,440.60 103.35,438.95 107.20,438.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,441.60 104.75,441.95 103.00,443.00 102.88,443.20"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,441.60 92.80,441.60"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,441.60 103.35,441.05 103.20,440.96"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,443.20 101.95,444.75 101.60,447.20"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,440.96 100.60,439.40 98.95,436.65 98.40,432.80"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,432.80 101.95,435.25 103.00,437.00 103.20,437.12"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,432.80 101.60,447.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,432.80 101.05,436.65 100.96,436.80"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,437.12 104.75,438.05 107.20,438.40"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,436.80 99.40,439.40 96.65,441.05 92.80,441.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,438.40 95.25,438.05 97.00,437.00 97.12,436.80"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,438.40 107.20,438.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,438.40 96.65,438.95 96.80,439.04"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,436.80 98.05,435.25 98.40,432.80"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,439.04 99.40,440.60 101.05,443.35 101.60,447.20"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,445.20 96.80,445.20" outlineShape="103.30,447.20 96.70,447.20 96.69,445.98 96.36,444.98 95.80,444.20 95.02,443.64 94.69,443.53 96.80,443.20 103.20,443.20 105.31,443.53 104.98,443.64 104.20,444.20 103.64,444.98 103.31,445.98"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,436.80 105.20,443.20" outlineShape="107.20,436.80 107.20,443.20 103.20,447.20 105.20,447.20 107.20,445.20 107.20,443.20 103.20,447.20 103.20,432.80 103.31,434.02 103.64,435.02 104.20,435.80 104.98,436.36 105.98,436.69"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,434.80 103.20,434.80" outlineShape="96.70,432.80 103.30,432.80 103.31,434.02 103.64,435.02 104.20,435.80 104.98,436.36 105.31,436.47 103.20,436.80 96.80,436.80 94.69,436.47 95.02,436.36 95.80,435.80 96.36,435.02 96.69,434.02"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2left2 left2A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,443.20 94.80,436.80" outlineShape="92.80,443.20 92.80,436.80 96.80,432.80 94.80,432.80 92.80,434.80 92.80,436.80 96.80,432.80 96.80,447.20 96.69,445.98 96.36,444.98 95.80,444.20 95.02,443.64 94.02,443.31"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,443.20 92.80,445.20 94.80,447.20 96.80,447.20 96.69,445.98 96.36,444.98 95.80,444.20 95.02,443.64 94.02,443.31"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,447.20 105.20,447.20 107.20,445.20 107.20,443.20 105.98,443.31 104.98,443.64 104.20,444.20 103.64,444.98 103.31,445.98"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,436.80 107.20,434.80 105.20,432.80 103.20,432.80 103.31,434.02 103.64,435.02 104.20,435.80 104.98,436.36 105.98,436.69"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,432.80 94.80,432.80 92.80,434.80 92.80,436.80 94.02,436.69 95.02,436.36 95.80,435.80 96.36,435.02 96.69,434.02"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="98.40,617.20 98.05,614.75 97.00,613.00 96.80,612.88"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="98.40,617.20 98.40,602.80"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="98.40,617.20 98.95,613.35 99.04,613.20"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="96.80,612.88 95.25,611.95 92.80,611.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="99.04,613.20 100.60,610.60 103.35,608.95 107.20,608.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="107.20,611.60 104.75,611.95 103.00,613.00 102.88,613.20"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="107.20,611.60 92.80,611.60"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="107.20,611.60 103.35,611.05 103.20,610.96"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="102.88,613.20 101.95,614.75 101.60,617.20"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="103.20,610.96 100.60,609.40 98.95,606.65 98.40,602.80"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="101.60,602.80 101.95,605.25 103.00,607.00 103.20,607.12"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="101.60,602.80 101.60,617.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="101.60,602.80 101.05,606.65 100.96,606.80"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="103.20,607.12 104.75,608.05 107.20,608.40"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="100.96,606.80 99.40,609.40 96.65,611.05 92.80,611.60"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="92.80,608.40 95.25,608.05 97.00,607.00 97.12,606.80"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="92.80,608.40 107.20,608.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="92.80,608.40 96.65,608.95 96.80,609.04"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="97.12,606.80 98.05,605.25 98.40,602.80"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="96.80,609.04 99.40,610.60 101.05,613.35 101.60,617.20"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3top0 top0A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,615.20 96.80,615.20" outlineShape="103.30,617.20 96.70,617.20 96.69,615.98 96.36,614.98 95.80,614.20 95.02,613.64 94.69,613.53 96.80,613.20 103.20,613.20 105.31,613.53 104.98,613.64 104.20,614.20 103.64,614.98 103.31,615.98"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.20,606.80 105.20,613.20" outlineShape="107.20,606.80 107.20,613.20 103.20,617.20 105.20,617.20 107.20,615.20 107.20,613.20 103.20,617.20 103.20,602.80 103.31,604.02 103.64,605.02 104.20,605.80 104.98,606.36 105.98,606.69"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,604.80 103.20,604.80" outlineShape="96.70,602.80 103.30,602.80 103.31,604.02 103.64,605.02 104.20,605.80 104.98,606.36 105.31,606.47 103.20,606.80 96.80,606.80 94.69,606.47 95.02,606.36 95.80,605.80 96.36,605.02 96.69,604.02"/>
    </edge>
    <edge id=":A3_c3" function="crossing" crossingEdges="A3left3 left3A3">
        <lane id=":A3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="94.80,613.20 94.80,606.80" outlineShape="92.80,613.20 92.80,606.80 96.80,602.80 94.80,602.80 92.80,604.80 92.80,606.80 96.80,602.80 96.80,617.20 96.69,615.98 96.36,614.98 95.80,614.20 95.02,613.64 94.02,613.31"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="92.80,613.20 92.80,615.20 94.80,617.20 96.80,617.20 96.69,615.98 96.36,614.98 95.80,614.20 95.02,613.64 94.02,613.31"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="103.20,617.20 105.20,617.20 107.20,615.20 107.20,613.20 105.98,613.31 104.98,613.64 104.20,614.20 103.64,614.98 103.31,615.98"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="107.20,606.80 107.20,604.80 105.20,602.80 103.20,602.80 103.31,604.02 103.64,605.02 104.20,605.80 104.98,606.36 105.98,606.69"/>
    </edge>
    <edge id=":A3_w3" function="walkingarea">
        <lane id=":A3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="96.80,602.80 94.80,602.80 92.80,604.80 92.80,606.80 94.02,606.69 95.02,606.36 95.80,605.80 96.36,605.02 96.69,604.02"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="268.40,107.20 268.05,104.75 267.00,103.00 266.80,102.88"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="268.40,107.20 268.40,92.80"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="268.40,107.20 268.95,103.35 269.04,103.20"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="266.80,102.88 265.25,101.95 262.80,101.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="269.04,103.20 270.60,100.60 273.35,98.95 277.20,98.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="277.20,101.60 274.75,101.95 273.00,103.00 272.88,103.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="277.20,101.60 262.80,101.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="277.20,101.60 273.35,101.05 273.20,100.96"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="272.88,103.20 271.95,104.75 271.60,107.20"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="273.20,100.96 270.60,99.40 268.95,96.65 268.40,92.80"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="271.60,92.80 271.95,95.25 273.00,97.00 273.20,97.12"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="271.60,92.80 271.60,107.20"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="271.60,92.80 271.05,96.65 270.96,96.80"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="273.20,97.12 274.75,98.05 277.20,98.40"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="270.96,96.80 269.40,99.40 266.65,101.05 262.80,101.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="262.80,98.40 265.25,98.05 267.00,97.00 267.12,96.80"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="262.80,98.40 277.20,98.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="262.80,98.40 266.65,98.95 266.80,99.04"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="267.12,96.80 268.05,95.25 268.40,92.80"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="266.80,99.04 269.40,100.60 271.05,103.35 271.60,107.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,105.20 266.80,105.20" outlineShape="273.20,107.20 266.80,107.20 262.80,103.20 262.80,105.20 264.80,107.20 266.80,107.20 262.80,103.20 277.20,103.20 275.98,103.31 274.98,103.64 274.20,104.20 273.64,104.98 273.31,105.98"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,96.80 275.20,103.20" outlineShape="277.20,96.70 277.20,103.30 275.98,103.31 274.98,103.64 274.20,104.20 273.64,104.98 273.53,105.31 273.20,103.20 273.20,96.80 273.53,94.69 273.64,95.02 274.20,95.80 274.98,96.36 275.98,96.69"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0bottom1 bottom1B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,94.80 273.20,94.80" outlineShape="266.80,92.80 273.20,92.80 277.20,96.80 277.20,94.80 275.20,92.80 273.20,92.80 277.20,96.80 262.80,96.80 264.02,96.69 265.02,96.36 265.80,95.80 266.36,95.02 266.69,94.02"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,103.20 264.80,96.80" outlineShape="262.80,103.30 262.80,96.70 264.02,96.69 265.02,96.36 265.80,95.80 266.36,95.02 266.47,94.69 266.80,96.80 266.80,103.20 266.47,105.31 266.36,104.98 265.80,104.20 265.02,103.64 264.02,103.31"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,103.20 262.80,105.20 264.80,107.20 266.80,107.20 266.69,105.98 266.36,104.98 265.80,104.20 265.02,103.64 264.02,103.31"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,107.20 275.20,107.20 277.20,105.20 277.20,103.20 275.98,103.31 274.98,103.64 274.20,104.20 273.64,104.98 273.31,105.98"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,96.80 277.20,94.80 275.20,92.80 273.20,92.80 273.31,94.02 273.64,95.02 274.20,95.80 274.98,96.36 275.98,96.69"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,92.80 264.80,92.80 262.80,94.80 262.80,96.80 264.02,96.69 265.02,96.36 265.80,95.80 266.36,95.02 266.69,94.02"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="268.40,277.20 268.05,274.75 267.00,273.00 266.80,272.88"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="268.40,277.20 268.40,262.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="268.40,277.20 268.95,273.35 269.04,273.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="266.80,272.88 265.25,271.95 262.80,271.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="269.04,273.20 270.60,270.60 273.35,268.95 277.20,268.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="277.20,271.60 274.75,271.95 273.00,273.00 272.88,273.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="277.20,271.60 262.80,271.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="277.20,271.60 273.35,271.05 273.20,270.96"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="272.88,273.20 271.95,274.75 271.60,277.20"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="273.20,270.96 270.60,269.40 268.95,266.65 268.40,262.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="271.60,262.80 271.95,265.25 273.00,267.00 273.20,267.12"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="271.60,262.80 271.60,277.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="271.60,262.80 271.05,266.65 270.96,266.80"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="273.20,267.12 274.75,268.05 277.20,268.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="270.96,266.80 269.40,269.40 266.65,271.05 262.80,271.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="262.80,268.40 265.25,268.05 267.00,267.00 267.12,266.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="262.80,268.40 277.20,268.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="262.80,268.40 266.65,268.95 266.80,269.04"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="267.12,266.80 268.05,265.25 268.40,262.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="266.80,269.04 269.40,270.60 271.05,273.35 271.60,277.20"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,275.20 266.80,275.20" outlineShape="273.20,277.20 266.80,277.20 262.80,273.20 262.80,275.20 264.80,277.20 266.80,277.20 262.80,273.20 277.20,273.20 275.98,273.31 274.98,273.64 274.20,274.20 273.64,274.98 273.31,275.98"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,266.80 275.20,273.20" outlineShape="277.20,266.80 277.20,273.20 273.20,277.20 275.20,277.20 277.20,275.20 277.20,273.20 273.20,277.20 273.20,262.80 273.31,264.02 273.64,265.02 274.20,265.80 274.98,266.36 275.98,266.69"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,264.80 273.20,264.80" outlineShape="266.80,262.80 273.20,262.80 277.20,266.80 277.20,264.80 275.20,262.80 273.20,262.80 277.20,266.80 262.80,266.80 264.02,266.69 265.02,266.36 265.80,265.80 266.36,265.02 266.69,264.02"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,273.20 264.80,266.80" outlineShape="262.80,273.20 262.80,266.80 266.80,262.80 264.80,262.80 262.80,264.80 262.80,266.80 266.80,262.80 266.80,277.20 266.69,275.98 266.36,274.98 265.80,274.20 265.02,273.64 264.02,273.31"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,273.20 262.80,275.20 264.80,277.20 266.80,277.20 266.69,275.98 266.36,274.98 265.80,274.20 265.02,273.64 264.02,273.31"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,277.20 275.20,277.20 277.20,275.20 277.20,273.20 275.98,273.31 274.98,273.64 274.20,274.20 273.64,274.98 273.31,275.98"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,266.80 277.20,264.80 275.20,262.80 273.20,262.80 273.31,264.02 273.64,265.02 274.20,265.80 274.98,266.36 275.98,266.69"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,262.80 264.80,262.80 262.80,264.80 262.80,266.80 264.02,266.69 265.02,266.36 265.80,265.80 266.36,265.02 266.69,264.02"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="268.40,447.20 268.05,444.75 267.00,443.00 266.80,442.88"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="268.40,447.20 268.40,432.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="268.40,447.20 268.95,443.35 269.04,443.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="266.80,442.88 265.25,441.95 262.80,441.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="269.04,443.20 270.60,440.60 273.35,438.95 277.20,438.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="277.20,441.60 274.75,441.95 273.00,443.00 272.88,443.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="277.20,441.60 262.80,441.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="277.20,441.60 273.35,441.05 273.20,440.96"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="272.88,443.20 271.95,444.75 271.60,447.20"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="273.20,440.96 270.60,439.40 268.95,436.65 268.40,432.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="271.60,432.80 271.95,435.25 273.00,437.00 273.20,437.12"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="271.60,432.80 271.60,447.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="271.60,432.80 271.05,436.65 270.96,436.80"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="273.20,437.12 274.75,438.05 277.20,438.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="270.96,436.80 269.40,439.40 266.65,441.05 262.80,441.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="262.80,438.40 265.25,438.05 267.00,437.00 267.12,436.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="262.80,438.40 277.20,438.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="262.80,438.40 266.65,438.95 266.80,439.04"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="267.12,436.80 268.05,435.25 268.40,432.80"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="266.80,439.04 269.40,440.60 271.05,443.35 271.60,447.20"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,445.20 266.80,445.20" outlineShape="273.20,447.20 266.80,447.20 262.80,443.20 262.80,445.20 264.80,447.20 266.80,447.20 262.80,443.20 277.20,443.20 275.98,443.31 274.98,443.64 274.20,444.20 273.64,444.98 273.31,445.98"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,436.80 275.20,443.20" outlineShape="277.20,436.80 277.20,443.20 273.20,447.20 275.20,447.20 277.20,445.20 277.20,443.20 273.20,447.20 273.20,432.80 273.31,434.02 273.64,435.02 274.20,435.80 274.98,436.36 275.98,436.69"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,434.80 273.20,434.80" outlineShape="266.80,432.80 273.20,432.80 277.20,436.80 277.20,434.80 275.20,432.80 273.20,432.80 277.20,436.80 262.80,436.80 264.02,436.69 265.02,436.36 265.80,435.80 266.36,435.02 266.69,434.02"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,443.20 264.80,436.80" outlineShape="262.80,443.20 262.80,436.80 266.80,432.80 264.80,432.80 262.80,434.80 262.80,436.80 266.80,432.80 266.80,447.20 266.69,445.98 266.36,444.98 265.80,444.20 265.02,443.64 264.02,443.31"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,443.20 262.80,445.20 264.80,447.20 266.80,447.20 266.69,445.98 266.36,444.98 265.80,444.20 265.02,443.64 264.02,443.31"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,447.20 275.20,447.20 277.20,445.20 277.20,443.20 275.98,443.31 274.98,443.64 274.20,444.20 273.64,444.98 273.31,445.98"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,436.80 277.20,434.80 275.20,432.80 273.20,432.80 273.31,434.02 273.64,435.02 274.20,435.80 274.98,436.36 275.98,436.69"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,432.80 264.80,432.80 262.80,434.80 262.80,436.80 264.02,436.69 265.02,436.36 265.80,435.80 266.36,435.02 266.69,434.02"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="268.40,617.20 268.05,614.75 267.00,613.00 266.80,612.88"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="268.40,617.20 268.40,602.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="268.40,617.20 268.95,613.35 269.04,613.20"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="266.80,612.88 265.25,611.95 262.80,611.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="269.04,613.20 270.60,610.60 273.35,608.95 277.20,608.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="277.20,611.60 274.75,611.95 273.00,613.00 272.88,613.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="277.20,611.60 262.80,611.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="277.20,611.60 273.35,611.05 273.20,610.96"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="272.88,613.20 271.95,614.75 271.60,617.20"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="273.20,610.96 270.60,609.40 268.95,606.65 268.40,602.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="271.60,602.80 271.95,605.25 273.00,607.00 273.20,607.12"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="271.60,602.80 271.60,617.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="271.60,602.80 271.05,606.65 270.96,606.80"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="273.20,607.12 274.75,608.05 277.20,608.40"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="270.96,606.80 269.40,609.40 266.65,611.05 262.80,611.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="262.80,608.40 265.25,608.05 267.00,607.00 267.12,606.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="262.80,608.40 277.20,608.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="262.80,608.40 266.65,608.95 266.80,609.04"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="267.12,606.80 268.05,605.25 268.40,602.80"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="266.80,609.04 269.40,610.60 271.05,613.35 271.60,617.20"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3top1 top1B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.20,615.20 266.80,615.20" outlineShape="273.20,617.20 266.80,617.20 262.80,613.20 262.80,615.20 264.80,617.20 266.80,617.20 262.80,613.20 277.20,613.20 275.98,613.31 274.98,613.64 274.20,614.20 273.64,614.98 273.31,615.98"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.20,606.80 275.20,613.20" outlineShape="277.20,606.80 277.20,613.20 273.20,617.20 275.20,617.20 277.20,615.20 277.20,613.20 273.20,617.20 273.20,602.80 273.31,604.02 273.64,605.02 274.20,605.80 274.98,606.36 275.98,606.69"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.80,604.80 273.20,604.80" outlineShape="266.80,602.80 273.20,602.80 277.20,606.80 277.20,604.80 275.20,602.80 273.20,602.80 277.20,606.80 262.80,606.80 264.02,606.69 265.02,606.36 265.80,605.80 266.36,605.02 266.69,604.02"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.80,613.20 264.80,606.80" outlineShape="262.80,613.20 262.80,606.80 266.80,602.80 264.80,602.80 262.80,604.80 262.80,606.80 266.80,602.80 266.80,617.20 266.69,615.98 266.36,614.98 265.80,614.20 265.02,613.64 264.02,613.31"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="262.80,613.20 262.80,615.20 264.80,617.20 266.80,617.20 266.69,615.98 266.36,614.98 265.80,614.20 265.02,613.64 264.02,613.31"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="273.20,617.20 275.20,617.20 277.20,615.20 277.20,613.20 275.98,613.31 274.98,613.64 274.20,614.20 273.64,614.98 273.31,615.98"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="277.20,606.80 277.20,604.80 275.20,602.80 273.20,602.80 273.31,604.02 273.64,605.02 274.20,605.80 274.98,606.36 275.98,606.69"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="266.80,602.80 264.80,602.80 262.80,604.80 262.80,606.80 264.02,606.69 265.02,606.36 265.80,605.80 266.36,605.02 266.69,604.02"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="438.40,107.20 438.05,104.75 437.00,103.00 436.80,102.88"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="438.40,107.20 438.40,92.80"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="438.40,107.20 438.95,103.35 439.04,103.20"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="436.80,102.88 435.25,101.95 432.80,101.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="439.04,103.20 440.60,100.60 443.35,98.95 447.20,98.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="447.20,101.60 444.75,101.95 443.00,103.00 442.88,103.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="447.20,101.60 432.80,101.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="447.20,101.60 443.35,101.05 443.20,100.96"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="442.88,103.20 441.95,104.75 441.60,107.20"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="443.20,100.96 440.60,99.40 438.95,96.65 438.40,92.80"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="441.60,92.80 441.95,95.25 443.00,97.00 443.20,97.12"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="441.60,92.80 441.60,107.20"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="441.60,92.80 441.05,96.65 440.96,96.80"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="443.20,97.12 444.75,98.05 447.20,98.40"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="440.96,96.80 439.40,99.40 436.65,101.05 432.80,101.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="432.80,98.40 435.25,98.05 437.00,97.00 437.12,96.80"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="432.80,98.40 447.20,98.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="432.80,98.40 436.65,98.95 436.80,99.04"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="437.12,96.80 438.05,95.25 438.40,92.80"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="436.80,99.04 439.40,100.60 441.05,103.35 441.60,107.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,105.20 436.80,105.20" outlineShape="443.20,107.20 436.80,107.20 432.80,103.20 432.80,105.20 434.80,107.20 436.80,107.20 432.80,103.20 447.20,103.20 445.98,103.31 444.98,103.64 444.20,104.20 443.64,104.98 443.31,105.98"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.20,96.80 445.20,103.20" outlineShape="447.20,96.70 447.20,103.30 445.98,103.31 444.98,103.64 444.20,104.20 443.64,104.98 443.53,105.31 443.20,103.20 443.20,96.80 443.53,94.69 443.64,95.02 444.20,95.80 444.98,96.36 445.98,96.69"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0bottom2 bottom2C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,94.80 443.20,94.80" outlineShape="436.80,92.80 443.20,92.80 447.20,96.80 447.20,94.80 445.20,92.80 443.20,92.80 447.20,96.80 432.80,96.80 434.02,96.69 435.02,96.36 435.80,95.80 436.36,95.02 436.69,94.02"/>
    </edge>
    <edge id=":C0_c3" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="434.80,103.20 434.80,96.80" outlineShape="432.80,103.30 432.80,96.70 434.02,96.69 435.02,96.36 435.80,95.80 436.36,95.02 436.47,94.69 436.80,96.80 436.80,103.20 436.47,105.31 436.36,104.98 435.80,104.20 435.02,103.64 434.02,103.31"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="432.80,103.20 432.80,105.20 434.80,107.20 436.80,107.20 436.69,105.98 436.36,104.98 435.80,104.20 435.02,103.64 434.02,103.31"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="443.20,107.20 445.20,107.20 447.20,105.20 447.20,103.20 445.98,103.31 444.98,103.64 444.20,104.20 443.64,104.98 443.31,105.98"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="447.20,96.80 447.20,94.80 445.20,92.80 443.20,92.80 443.31,94.02 443.64,95.02 444.20,95.80 444.98,96.36 445.98,96.69"/>
    </edge>
    <edge id=":C0_w3" function="walkingarea">
        <lane id=":C0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="436.80,92.80 434.80,92.80 432.80,94.80 432.80,96.80 434.02,96.69 435.02,96.36 435.80,95.80 436.36,95.02 436.69,94.02"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="438.40,277.20 438.05,274.75 437.00,273.00 436.80,272.88"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="438.40,277.20 438.40,262.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="438.40,277.20 438.95,273.35 439.04,273.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="436.80,272.88 435.25,271.95 432.80,271.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="439.04,273.20 440.60,270.60 443.35,268.95 447.20,268.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="447.20,271.60 444.75,271.95 443.00,273.00 442.88,273.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="447.20,271.60 432.80,271.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="447.20,271.60 443.35,271.05 443.20,270.96"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="442.88,273.20 441.95,274.75 441.60,277.20"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="443.20,270.96 440.60,269.40 438.95,266.65 438.40,262.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="441.60,262.80 441.95,265.25 443.00,267.00 443.20,267.12"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="441.60,262.80 441.60,277.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="441.60,262.80 441.05,266.65 440.96,266.80"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="443.20,267.12 444.75,268.05 447.20,268.40"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="440.96,266.80 439.40,269.40 436.65,271.05 432.80,271.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="432.80,268.40 435.25,268.05 437.00,267.00 437.12,266.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="432.80,268.40 447.20,268.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="432.80,268.40 436.65,268.95 436.80,269.04"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="437.12,266.80 438.05,265.25 438.40,262.80"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="436.80,269.04 439.40,270.60 441.05,273.35 441.60,277.20"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,275.20 436.80,275.20" outlineShape="443.20,277.20 436.80,277.20 432.80,273.20 432.80,275.20 434.80,277.20 436.80,277.20 432.80,273.20 447.20,273.20 445.98,273.31 444.98,273.64 444.20,274.20 443.64,274.98 443.31,275.98"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.20,266.80 445.20,273.20" outlineShape="447.20,266.80 447.20,273.20 443.20,277.20 445.20,277.20 447.20,275.20 447.20,273.20 443.20,277.20 443.20,262.80 443.31,264.02 443.64,265.02 444.20,265.80 444.98,266.36 445.98,266.69"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,264.80 443.20,264.80" outlineShape="436.80,262.80 443.20,262.80 447.20,266.80 447.20,264.80 445.20,262.80 443.20,262.80 447.20,266.80 432.80,266.80 434.02,266.69 435.02,266.36 435.80,265.80 436.36,265.02 436.69,264.02"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="434.80,273.20 434.80,266.80" outlineShape="432.80,273.20 432.80,266.80 436.80,262.80 434.80,262.80 432.80,264.80 432.80,266.80 436.80,262.80 436.80,277.20 436.69,275.98 436.36,274.98 435.80,274.20 435.02,273.64 434.02,273.31"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="432.80,273.20 432.80,275.20 434.80,277.20 436.80,277.20 436.69,275.98 436.36,274.98 435.80,274.20 435.02,273.64 434.02,273.31"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="443.20,277.20 445.20,277.20 447.20,275.20 447.20,273.20 445.98,273.31 444.98,273.64 444.20,274.20 443.64,274.98 443.31,275.98"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="447.20,266.80 447.20,264.80 445.20,262.80 443.20,262.80 443.31,264.02 443.64,265.02 444.20,265.80 444.98,266.36 445.98,266.69"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="436.80,262.80 434.80,262.80 432.80,264.80 432.80,266.80 434.02,266.69 435.02,266.36 435.80,265.80 436.36,265.02 436.69,264.02"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="438.40,447.20 438.05,444.75 437.00,443.00 436.80,442.88"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="438.40,447.20 438.40,432.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="438.40,447.20 438.95,443.35 439.04,443.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="436.80,442.88 435.25,441.95 432.80,441.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="439.04,443.20 440.60,440.60 443.35,438.95 447.20,438.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="447.20,441.60 444.75,441.95 443.00,443.00 442.88,443.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="447.20,441.60 432.80,441.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="447.20,441.60 443.35,441.05 443.20,440.96"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="442.88,443.20 441.95,444.75 441.60,447.20"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="443.20,440.96 440.60,439.40 438.95,436.65 438.40,432.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="441.60,432.80 441.95,435.25 443.00,437.00 443.20,437.12"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="441.60,432.80 441.60,447.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="441.60,432.80 441.05,436.65 440.96,436.80"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="443.20,437.12 444.75,438.05 447.20,438.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="440.96,436.80 439.40,439.40 436.65,441.05 432.80,441.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="432.80,438.40 435.25,438.05 437.00,437.00 437.12,436.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="432.80,438.40 447.20,438.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="432.80,438.40 436.65,438.95 436.80,439.04"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="437.12,436.80 438.05,435.25 438.40,432.80"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="436.80,439.04 439.40,440.60 441.05,443.35 441.60,447.20"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,445.20 436.80,445.20" outlineShape="443.20,447.20 436.80,447.20 432.80,443.20 432.80,445.20 434.80,447.20 436.80,447.20 432.80,443.20 447.20,443.20 445.98,443.31 444.98,443.64 444.20,444.20 443.64,444.98 443.31,445.98"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.20,436.80 445.20,443.20" outlineShape="447.20,436.80 447.20,443.20 443.20,447.20 445.20,447.20 447.20,445.20 447.20,443.20 443.20,447.20 443.20,432.80 443.31,434.02 443.64,435.02 444.20,435.80 444.98,436.36 445.98,436.69"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,434.80 443.20,434.80" outlineShape="436.80,432.80 443.20,432.80 447.20,436.80 447.20,434.80 445.20,432.80 443.20,432.80 447.20,436.80 432.80,436.80 434.02,436.69 435.02,436.36 435.80,435.80 436.36,435.02 436.69,434.02"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="434.80,443.20 434.80,436.80" outlineShape="432.80,443.20 432.80,436.80 436.80,432.80 434.80,432.80 432.80,434.80 432.80,436.80 436.80,432.80 436.80,447.20 436.69,445.98 436.36,444.98 435.80,444.20 435.02,443.64 434.02,443.31"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="432.80,443.20 432.80,445.20 434.80,447.20 436.80,447.20 436.69,445.98 436.36,444.98 435.80,444.20 435.02,443.64 434.02,443.31"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="443.20,447.20 445.20,447.20 447.20,445.20 447.20,443.20 445.98,443.31 444.98,443.64 444.20,444.20 443.64,444.98 443.31,445.98"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="447.20,436.80 447.20,434.80 445.20,432.80 443.20,432.80 443.31,434.02 443.64,435.02 444.20,435.80 444.98,436.36 445.98,436.69"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="436.80,432.80 434.80,432.80 432.80,434.80 432.80,436.80 434.02,436.69 435.02,436.36 435.80,435.80 436.36,435.02 436.69,434.02"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="438.40,617.20 438.05,614.75 437.00,613.00 436.80,612.88"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="438.40,617.20 438.40,602.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="438.40,617.20 438.95,613.35 439.04,613.20"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="436.80,612.88 435.25,611.95 432.80,611.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="439.04,613.20 440.60,610.60 443.35,608.95 447.20,608.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="447.20,611.60 444.75,611.95 443.00,613.00 442.88,613.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="447.20,611.60 432.80,611.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="447.20,611.60 443.35,611.05 443.20,610.96"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="442.88,613.20 441.95,614.75 441.60,617.20"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="443.20,610.96 440.60,609.40 438.95,606.65 438.40,602.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="441.60,602.80 441.95,605.25 443.00,607.00 443.20,607.12"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="441.60,602.80 441.60,617.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="441.60,602.80 441.05,606.65 440.96,606.80"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="443.20,607.12 444.75,608.05 447.20,608.40"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="440.96,606.80 439.40,609.40 436.65,611.05 432.80,611.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="432.80,608.40 435.25,608.05 437.00,607.00 437.12,606.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="432.80,608.40 447.20,608.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="432.80,608.40 436.65,608.95 436.80,609.04"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="437.12,606.80 438.05,605.25 438.40,602.80"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="436.80,609.04 439.40,610.60 441.05,613.35 441.60,617.20"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3top2 top2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,615.20 436.80,615.20" outlineShape="443.20,617.20 436.80,617.20 432.80,613.20 432.80,615.20 434.80,617.20 436.80,617.20 432.80,613.20 447.20,613.20 445.98,613.31 444.98,613.64 444.20,614.20 443.64,614.98 443.31,615.98"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="445.20,606.80 445.20,613.20" outlineShape="447.20,606.80 447.20,613.20 443.20,617.20 445.20,617.20 447.20,615.20 447.20,613.20 443.20,617.20 443.20,602.80 443.31,604.02 443.64,605.02 444.20,605.80 444.98,606.36 445.98,606.69"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,604.80 443.20,604.80" outlineShape="436.80,602.80 443.20,602.80 447.20,606.80 447.20,604.80 445.20,602.80 443.20,602.80 447.20,606.80 432.80,606.80 434.02,606.69 435.02,606.36 435.80,605.80 436.36,605.02 436.69,604.02"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="434.80,613.20 434.80,606.80" outlineShape="432.80,613.20 432.80,606.80 436.80,602.80 434.80,602.80 432.80,604.80 432.80,606.80 436.80,602.80 436.80,617.20 436.69,615.98 436.36,614.98 435.80,614.20 435.02,613.64 434.02,613.31"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="432.80,613.20 432.80,615.20 434.80,617.20 436.80,617.20 436.69,615.98 436.36,614.98 435.80,614.20 435.02,613.64 434.02,613.31"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="443.20,617.20 445.20,617.20 447.20,615.20 447.20,613.20 445.98,613.31 444.98,613.64 444.20,614.20 443.64,614.98 443.31,615.98"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="447.20,606.80 447.20,604.80 445.20,602.80 443.20,602.80 443.31,604.02 443.64,605.02 444.20,605.80 444.98,606.36 445.98,606.69"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="436.80,602.80 434.80,602.80 432.80,604.80 432.80,606.80 434.02,606.69 435.02,606.36 435.80,605.80 436.36,605.02 436.69,604.02"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="608.40,107.20 608.05,104.75 607.00,103.00 606.80,102.88"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="608.40,107.20 608.40,92.80"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="608.40,107.20 608.95,103.35 609.04,103.20"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="606.80,102.88 605.25,101.95 602.80,101.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="609.04,103.20 610.60,100.60 613.35,98.95 617.20,98.40"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="617.20,101.60 614.75,101.95 613.00,103.00 612.88,103.20"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="617.20,101.60 602.80,101.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="617.20,101.60 613.35,101.05 613.20,100.96"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="612.88,103.20 611.95,104.75 611.60,107.20"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="613.20,100.96 610.60,99.40 608.95,96.65 608.40,92.80"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="611.60,92.80 611.95,95.25 613.00,97.00 613.20,97.12"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="611.60,92.80 611.60,107.20"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="611.60,92.80 611.05,96.65 610.96,96.80"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="613.20,97.12 614.75,98.05 617.20,98.40"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="610.96,96.80 609.40,99.40 606.65,101.05 602.80,101.60"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="602.80,98.40 605.25,98.05 607.00,97.00 607.12,96.80"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="602.80,98.40 617.20,98.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="602.80,98.40 606.65,98.95 606.80,99.04"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="607.12,96.80 608.05,95.25 608.40,92.80"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="606.80,99.04 609.40,100.60 611.05,103.35 611.60,107.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="613.20,105.20 606.80,105.20" outlineShape="613.20,107.20 606.80,107.20 602.80,103.20 602.80,105.20 604.80,107.20 606.80,107.20 602.80,103.20 617.20,103.20 615.98,103.31 614.98,103.64 614.20,104.20 613.64,104.98 613.31,105.98"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0right0 right0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="615.20,96.80 615.20,103.20" outlineShape="617.20,96.70 617.20,103.30 615.98,103.31 614.98,103.64 614.20,104.20 613.64,104.98 613.53,105.31 613.20,103.20 613.20,96.80 613.53,94.69 613.64,95.02 614.20,95.80 614.98,96.36 615.98,96.69"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0bottom3 bottom3D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="606.80,94.80 613.20,94.80" outlineShape="606.80,92.80 613.20,92.80 617.20,96.80 617.20,94.80 615.20,92.80 613.20,92.80 617.20,96.80 602.80,96.80 604.02,96.69 605.02,96.36 605.80,95.80 606.36,95.02 606.69,94.02"/>
    </edge>
    <edge id=":D0_c3" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="604.80,103.20 604.80,96.80" outlineShape="602.80,103.30 602.80,96.70 604.02,96.69 605.02,96.36 605.80,95.80 606.36,95.02 606.47,94.69 606.80,96.80 606.80,103.20 606.47,105.31 606.36,104.98 605.80,104.20 605.02,103.64 604.02,103.31"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="602.80,103.20 602.80,105.20 604.80,107.20 606.80,107.20 606.69,105.98 606.36,104.98 605.80,104.20 605.02,103.64 604.02,103.31"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="613.20,107.20 615.20,107.20 617.20,105.20 617.20,103.20 615.98,103.31 614.98,103.64 614.20,104.20 613.64,104.98 613.31,105.98"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="617.20,96.80 617.20,94.80 615.20,92.80 613.20,92.80 613.31,94.02 613.64,95.02 614.20,95.80 614.98,96.36 615.98,96.69"/>
    </edge>
    <edge id=":D0_w3" function="walkingarea">
        <lane id=":D0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="606.80,92.80 604.80,92.80 602.80,94.80 602.80,96.80 604.02,96.69 605.02,96.36 605.80,95.80 606.36,95.02 606.69,94.02"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="608.40,277.20 608.05,274.75 607.00,273.00 606.80,272.88"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="608.40,277.20 608.40,262.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="608.40,277.20 608.95,273.35 609.04,273.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="606.80,272.88 605.25,271.95 602.80,271.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="609.04,273.20 610.60,270.60 613.35,268.95 617.20,268.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="617.20,271.60 614.75,271.95 613.00,273.00 612.88,273.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="617.20,271.60 602.80,271.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="617.20,271.60 613.35,271.05 613.20,270.96"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="612.88,273.20 611.95,274.75 611.60,277.20"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="613.20,270.96 610.60,269.40 608.95,266.65 608.40,262.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="611.60,262.80 611.95,265.25 613.00,267.00 613.20,267.12"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="611.60,262.80 611.60,277.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="611.60,262.80 611.05,266.65 610.96,266.80"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="613.20,267.12 614.75,268.05 617.20,268.40"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="610.96,266.80 609.40,269.40 606.65,271.05 602.80,271.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="602.80,268.40 605.25,268.05 607.00,267.00 607.12,266.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="602.80,268.40 617.20,268.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="602.80,268.40 606.65,268.95 606.80,269.04"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="607.12,266.80 608.05,265.25 608.40,262.80"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="606.80,269.04 609.40,270.60 611.05,273.35 611.60,277.20"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="613.20,275.20 606.80,275.20" outlineShape="613.20,277.20 606.80,277.20 602.80,273.20 602.80,275.20 604.80,277.20 606.80,277.20 602.80,273.20 617.20,273.20 615.98,273.31 614.98,273.64 614.20,274.20 613.64,274.98 613.31,275.98"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1right1 right1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="615.20,266.80 615.20,273.20" outlineShape="617.20,266.80 617.20,273.20 613.20,277.20 615.20,277.20 617.20,275.20 617.20,273.20 613.20,277.20 613.20,262.80 613.31,264.02 613.64,265.02 614.20,265.80 614.98,266.36 615.98,266.69"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="606.80,264.80 613.20,264.80" outlineShape="606.80,262.80 613.20,262.80 617.20,266.80 617.20,264.80 615.20,262.80 613.20,262.80 617.20,266.80 602.80,266.80 604.02,266.69 605.02,266.36 605.80,265.80 606.36,265.02 606.69,264.02"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="604.80,273.20 604.80,266.80" outlineShape="602.80,273.20 602.80,266.80 606.80,262.80 604.80,262.80 602.80,264.80 602.80,266.80 606.80,262.80 606.80,277.20 606.69,275.98 606.36,274.98 605.80,274.20 605.02,273.64 604.02,273.31"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="602.80,273.20 602.80,275.20 604.80,277.20 606.80,277.20 606.69,275.98 606.36,274.98 605.80,274.20 605.02,273.64 604.02,273.31"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="613.20,277.20 615.20,277.20 617.20,275.20 617.20,273.20 615.98,273.31 614.98,273.64 614.20,274.20 613.64,274.98 613.31,275.98"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="617.20,266.80 617.20,264.80 615.20,262.80 613.20,262.80 613.31,264.02 613.64,265.02 614.20,265.80 614.98,266.36 615.98,266.69"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="606.80,262.80 604.80,262.80 602.80,264.80 602.80,266.80 604.02,266.69 605.02,266.36 605.80,265.80 606.36,265.02 606.69,264.02"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="608.40,447.20 608.05,444.75 607.00,443.00 606.80,442.88"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="608.40,447.20 608.40,432.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="608.40,447.20 608.95,443.35 609.04,443.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="606.80,442.88 605.25,441.95 602.80,441.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="609.04,443.20 610.60,440.60 613.35,438.95 617.20,438.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="617.20,441.60 614.75,441.95 613.00,443.00 612.88,443.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="617.20,441.60 602.80,441.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="617.20,441.60 613.35,441.05 613.20,440.96"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="612.88,443.20 611.95,444.75 611.60,447.20"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="613.20,440.96 610.60,439.40 608.95,436.65 608.40,432.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="611.60,432.80 611.95,435.25 613.00,437.00 613.20,437.12"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="611.60,432.80 611.60,447.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="611.60,432.80 611.05,436.65 610.96,436.80"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="613.20,437.12 614.75,438.05 617.20,438.40"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="610.96,436.80 609.40,439.40 606.65,441.05 602.80,441.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="602.80,438.40 605.25,438.05 607.00,437.00 607.12,436.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="602.80,438.40 617.20,438.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="602.80,438.40 606.65,438.95 606.80,439.04"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="607.12,436.80 608.05,435.25 608.40,432.80"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="606.80,439.04 609.40,440.60 611.05,443.35 611.60,447.20"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="613.20,445.20 606.80,445.20" outlineShape="613.20,447.20 606.80,447.20 602.80,443.20 602.80,445.20 604.80,447.20 606.80,447.20 602.80,443.20 617.20,443.20 615.98,443.31 614.98,443.64 614.20,444.20 613.64,444.98 613.31,445.98"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2right2 right2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="615.20,436.80 615.20,443.20" outlineShape="617.20,436.80 617.20,443.20 613.20,447.20 615.20,447.20 617.20,445.20 617.20,443.20 613.20,447.20 613.20,432.80 613.31,434.02 613.64,435.02 614.20,435.80 614.98,436.36 615.98,436.69"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="606.80,434.80 613.20,434.80" outlineShape="606.80,432.80 613.20,432.80 617.20,436.80 617.20,434.80 615.20,432.80 613.20,432.80 617.20,436.80 602.80,436.80 604.02,436.69 605.02,436.36 605.80,435.80 606.36,435.02 606.69,434.02"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="604.80,443.20 604.80,436.80" outlineShape="602.80,443.20 602.80,436.80 606.80,432.80 604.80,432.80 602.80,434.80 602.80,436.80 606.80,432.80 606.80,447.20 606.69,445.98 606.36,444.98 605.80,444.20 605.02,443.64 604.02,443.31"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="602.80,443.20 602.80,445.20 604.80,447.20 606.80,447.20 606.69,445.98 606.36,444.98 605.80,444.20 605.02,443.64 604.02,443.31"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="613.20,447.20 615.20,447.20 617.20,445.20 617.20,443.20 615.98,443.31 614.98,443.64 614.20,444.20 613.64,444.98 613.31,445.98"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="617.20,436.80 617.20,434.80 615.20,432.80 613.20,432.80 613.31,434.02 613.64,435.02 614.20,435.80 614.98,436.36 615.98,436.69"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="606.80,432.80 604.80,432.80 602.80,434.80 602.80,436.80 604.02,436.69 605.02,436.36 605.80,435.80 606.36,435.02 606.69,434.02"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="608.40,617.20 608.05,614.75 607.00,613.00 606.80,612.88"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="608.40,617.20 608.40,602.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="608.40,617.20 608.95,613.35 609.04,613.20"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="606.80,612.88 605.25,611.95 602.80,611.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="609.04,613.20 610.60,610.60 613.35,608.95 617.20,608.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="617.20,611.60 614.75,611.95 613.00,613.00 612.88,613.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="617.20,611.60 602.80,611.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="617.20,611.60 613.35,611.05 613.20,610.96"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="612.88,613.20 611.95,614.75 611.60,617.20"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="613.20,610.96 610.60,609.40 608.95,606.65 608.40,602.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="611.60,602.80 611.95,605.25 613.00,607.00 613.20,607.12"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="611.60,602.80 611.60,617.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="611.60,602.80 611.05,606.65 610.96,606.80"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="613.20,607.12 614.75,608.05 617.20,608.40"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="610.96,606.80 609.40,609.40 606.65,611.05 602.80,611.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="602.80,608.40 605.25,608.05 607.00,607.00 607.12,606.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="602.80,608.40 617.20,608.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="602.80,608.40 606.65,608.95 606.80,609.04"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="607.12,606.80 608.05,605.25 608.40,602.80"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="606.80,609.04 609.40,610.60 611.05,613.35 611.60,617.20"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3top3 top3D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="613.20,615.20 606.80,615.20" outlineShape="613.20,617.20 606.80,617.20 602.80,613.20 602.80,615.20 604.80,617.20 606.80,617.20 602.80,613.20 617.20,613.20 615.98,613.31 614.98,613.64 614.20,614.20 613.64,614.98 613.31,615.98"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3right3 right3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="615.20,606.80 615.20,613.20" outlineShape="617.20,606.80 617.20,613.20 613.20,617.20 615.20,617.20 617.20,615.20 617.20,613.20 613.20,617.20 613.20,602.80 613.31,604.02 613.64,605.02 614.20,605.80 614.98,606.36 615.98,606.69"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="606.80,604.80 613.20,604.80" outlineShape="606.80,602.80 613.20,602.80 617.20,606.80 617.20,604.80 615.20,602.80 613.20,602.80 617.20,606.80 602.80,606.80 604.02,606.69 605.02,606.36 605.80,605.80 606.36,605.02 606.69,604.02"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="604.80,613.20 604.80,606.80" outlineShape="602.80,613.20 602.80,606.80 606.80,602.80 604.80,602.80 602.80,604.80 602.80,606.80 606.80,602.80 606.80,617.20 606.69,615.98 606.36,614.98 605.80,614.20 605.02,613.64 604.02,613.31"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="602.80,613.20 602.80,615.20 604.80,617.20 606.80,617.20 606.69,615.98 606.36,614.98 605.80,614.20 605.02,613.64 604.02,613.31"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="613.20,617.20 615.20,617.20 617.20,615.20 617.20,613.20 615.98,613.31 614.98,613.64 614.20,614.20 613.64,614.98 613.31,615.98"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="617.20,606.80 617.20,604.80 615.20,602.80 613.20,602.80 613.31,604.02 613.64,605.02 614.20,605.80 614.98,606.36 615.98,606.69"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="606.80,602.80 604.80,602.80 602.80,604.80 602.80,606.80 604.02,606.69 605.02,606.36 605.80,605.80 606.36,605.02 606.69,604.02"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="104.20,107.20 104.20,262.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="101.60,107.20 101.60,262.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="107.20,95.80 262.80,95.80"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="107.20,98.40 262.80,98.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="95.80,92.80 95.80,0.00"/>
        <lane id="A0bottom0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="98.40,92.80 98.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="92.80,104.20 0.00,104.20"/>
        <lane id="A0left0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="92.80,101.60 0.00,101.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="95.80,262.80 95.80,107.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="98.40,262.80 98.40,107.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="104.20,277.20 104.20,432.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="101.60,277.20 101.60,432.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="107.20,265.80 262.80,265.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="107.20,268.40 262.80,268.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="92.80,274.20 0.00,274.20"/>
        <lane id="A1left1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="92.80,271.60 0.00,271.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="95.80,432.80 95.80,277.20"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="98.40,432.80 98.40,277.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="104.20,447.20 104.20,602.80"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="101.60,447.20 101.60,602.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="107.20,435.80 262.80,435.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="107.20,438.40 262.80,438.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="92.80,444.20 0.00,444.20"/>
        <lane id="A2left2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="92.80,441.60 0.00,441.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="95.80,602.80 95.80,447.20"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="98.40,602.80 98.40,447.20"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="107.20,605.80 262.80,605.80"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="107.20,608.40 262.80,608.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="92.80,614.20 0.00,614.20"/>
        <lane id="A3left3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="92.80,611.60 0.00,611.60"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="104.20,617.20 104.20,710.00"/>
        <lane id="A3top0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="101.60,617.20 101.60,710.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="262.80,104.20 107.20,104.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="262.80,101.60 107.20,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="274.20,107.20 274.20,262.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="271.60,107.20 271.60,262.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="277.20,95.80 432.80,95.80"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="277.20,98.40 432.80,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="265.80,92.80 265.80,0.00"/>
        <lane id="B0bottom1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="268.40,92.80 268.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="262.80,274.20 107.20,274.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="262.80,271.60 107.20,271.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="265.80,262.80 265.80,107.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="268.40,262.80 268.40,107.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="274.20,277.20 274.20,432.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="271.60,277.20 271.60,432.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="277.20,265.80 432.80,265.80"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="277.20,268.40 432.80,268.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="262.80,444.20 107.20,444.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="262.80,441.60 107.20,441.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="265.80,432.80 265.80,277.20"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="268.40,432.80 268.40,277.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="274.20,447.20 274.20,602.80"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="271.60,447.20 271.60,602.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="277.20,435.80 432.80,435.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="277.20,438.40 432.80,438.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="262.80,614.20 107.20,614.20"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="262.80,611.60 107.20,611.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="265.80,602.80 265.80,447.20"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="268.40,602.80 268.40,447.20"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="277.20,605.80 432.80,605.80"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="277.20,608.40 432.80,608.40"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="274.20,617.20 274.20,710.00"/>
        <lane id="B3top1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="271.60,617.20 271.60,710.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="432.80,104.20 277.20,104.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="432.80,101.60 277.20,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="444.20,107.20 444.20,262.80"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="441.60,107.20 441.60,262.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="447.20,95.80 602.80,95.80"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="447.20,98.40 602.80,98.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="435.80,92.80 435.80,0.00"/>
        <lane id="C0bottom2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="438.40,92.80 438.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="432.80,274.20 277.20,274.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="432.80,271.60 277.20,271.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="435.80,262.80 435.80,107.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="438.40,262.80 438.40,107.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="444.20,277.20 444.20,432.80"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="441.60,277.20 441.60,432.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="447.20,265.80 602.80,265.80"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="447.20,268.40 602.80,268.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="432.80,444.20 277.20,444.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="432.80,441.60 277.20,441.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="435.80,432.80 435.80,277.20"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="438.40,432.80 438.40,277.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="444.20,447.20 444.20,602.80"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="441.60,447.20 441.60,602.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="447.20,435.80 602.80,435.80"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="447.20,438.40 602.80,438.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="432.80,614.20 277.20,614.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="432.80,611.60 277.20,611.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="435.80,602.80 435.80,447.20"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="438.40,602.80 438.40,447.20"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="447.20,605.80 602.80,605.80"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="447.20,608.40 602.80,608.40"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="444.20,617.20 444.20,710.00"/>
        <lane id="C3top2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="441.60,617.20 441.60,710.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="602.80,104.20 447.20,104.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="602.80,101.60 447.20,101.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="614.20,107.20 614.20,262.80"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="611.60,107.20 611.60,262.80"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="605.80,92.80 605.80,0.00"/>
        <lane id="D0bottom3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="608.40,92.80 608.40,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="617.20,95.80 710.00,95.80"/>
        <lane id="D0right0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="617.20,98.40 710.00,98.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="602.80,274.20 447.20,274.20"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="602.80,271.60 447.20,271.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="605.80,262.80 605.80,107.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="608.40,262.80 608.40,107.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="614.20,277.20 614.20,432.80"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="611.60,277.20 611.60,432.80"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="617.20,265.80 710.00,265.80"/>
        <lane id="D1right1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="617.20,268.40 710.00,268.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="602.80,444.20 447.20,444.20"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="602.80,441.60 447.20,441.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="605.80,432.80 605.80,277.20"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="608.40,432.80 608.40,277.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="614.20,447.20 614.20,602.80"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="611.60,447.20 611.60,602.80"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="617.20,435.80 710.00,435.80"/>
        <lane id="D2right2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="617.20,438.40 710.00,438.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="602.80,614.20 447.20,614.20"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="602.80,611.60 447.20,611.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="155.60" width="2.00" shape="605.80,602.80 605.80,447.20"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="155.60" shape="608.40,602.80 608.40,447.20"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="617.20,605.80 710.00,605.80"/>
        <lane id="D3right3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="617.20,608.40 710.00,608.40"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="614.20,617.20 614.20,710.00"/>
        <lane id="D3top3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="611.60,617.20 611.60,710.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="104.20,0.00 104.20,92.80"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="101.60,0.00 101.60,92.80"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="274.20,0.00 274.20,92.80"/>
        <lane id="bottom1B0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="271.60,0.00 271.60,92.80"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="444.20,0.00 444.20,92.80"/>
        <lane id="bottom2C0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="441.60,0.00 441.60,92.80"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="614.20,0.00 614.20,92.80"/>
        <lane id="bottom3D0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="611.60,0.00 611.60,92.80"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="0.00,95.80 92.80,95.80"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="0.00,98.40 92.80,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="0.00,265.80 92.80,265.80"/>
        <lane id="left1A1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="0.00,268.40 92.80,268.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="0.00,435.80 92.80,435.80"/>
        <lane id="left2A2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="0.00,438.40 92.80,438.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="0.00,605.80 92.80,605.80"/>
        <lane id="left3A3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="0.00,608.40 92.80,608.40"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="710.00,104.20 617.20,104.20"/>
        <lane id="right0D0_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="710.00,101.60 617.20,101.60"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="710.00,274.20 617.20,274.20"/>
        <lane id="right1D1_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="710.00,271.60 617.20,271.60"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="710.00,444.20 617.20,444.20"/>
        <lane id="right2D2_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="710.00,441.60 617.20,441.60"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="710.00,614.20 617.20,614.20"/>
        <lane id="right3D3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="710.00,611.60 617.20,611.60"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="95.80,710.00 95.80,617.20"/>
        <lane id="top0A3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="98.40,710.00 98.40,617.20"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="265.80,710.00 265.80,617.20"/>
        <lane id="top1B3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="268.40,710.00 268.40,617.20"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="435.80,710.00 435.80,617.20"/>
        <lane id="top2C3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="438.40,710.00 438.40,617.20"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" allow="pedestrian" speed="13.89" length="92.80" width="2.00" shape="605.80,710.00 605.80,617.20"/>
        <lane id="top3D3_1" index="1" disallow="pedestrian" speed="13.89" length="92.80" shape="608.40,710.00 608.40,617.20"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="100.00" y="100.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1 :A0_w1_0 :A0_w2_0 :A0_w3_0 :A0_w0_0" intLanes=":A0_12_0 :A0_1_0 :A0_13_0 :A0_14_0 :A0_4_0 :A0_15_0 :A0_16_0 :A0_7_0 :A0_17_0 :A0_18_0 :A0_10_0 :A0_19_0 :A0_c0_0 :A0_c1_0 :A0_c2_0 :A0_c3_0" shape="94.80,107.20 105.20,107.20 105.42,106.09 105.70,105.70 106.09,105.42 106.59,105.26 107.20,105.20 107.20,94.80 106.09,94.58 105.70,94.30 105.42,93.91 105.26,93.41 105.20,92.80 94.80,92.80 94.58,93.91 94.30,94.30 93.91,94.58 93.41,94.74 92.80,94.80 92.80,105.20 93.91,105.42 94.30,105.70 94.58,106.09 94.74,106.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="100.00" y="270.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_12_0 :A1_1_0 :A1_13_0 :A1_14_0 :A1_4_0 :A1_15_0 :A1_16_0 :A1_7_0 :A1_17_0 :A1_18_0 :A1_10_0 :A1_19_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="94.80,277.20 105.20,277.20 105.42,276.09 105.70,275.70 106.09,275.42 106.59,275.26 107.20,275.20 107.20,264.80 106.09,264.58 105.70,264.30 105.42,263.91 105.26,263.41 105.20,262.80 94.80,262.80 94.58,263.91 94.30,264.30 93.91,264.58 93.41,264.74 92.80,264.80 92.80,275.20 93.91,275.42 94.30,275.70 94.58,276.09 94.74,276.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="100.00" y="440.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_12_0 :A2_1_0 :A2_13_0 :A2_14_0 :A2_4_0 :A2_15_0 :A2_16_0 :A2_7_0 :A2_17_0 :A2_18_0 :A2_10_0 :A2_19_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="94.80,447.20 105.20,447.20 105.42,446.09 105.70,445.70 106.09,445.42 106.59,445.26 107.20,445.20 107.20,434.80 106.09,434.58 105.70,434.30 105.42,433.91 105.26,433.41 105.20,432.80 94.80,432.80 94.58,433.91 94.30,434.30 93.91,434.58 93.41,434.74 92.80,434.80 92.80,445.20 93.91,445.42 94.30,445.70 94.58,446.09 94.74,446.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="100.00" y="610.00" incLanes="top0A3_0 top0A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1 :A3_w1_0 :A3_w2_0 :A3_w3_0 :A3_w0_0" intLanes=":A3_12_0 :A3_1_0 :A3_13_0 :A3_14_0 :A3_4_0 :A3_15_0 :A3_16_0 :A3_7_0 :A3_17_0 :A3_18_0 :A3_10_0 :A3_19_0 :A3_c0_0 :A3_c1_0 :A3_c2_0 :A3_c3_0" shape="94.80,617.20 105.20,617.20 105.42,616.09 105.70,615.70 106.09,615.42 106.59,615.26 107.20,615.20 107.20,604.80 106.09,604.58 105.70,604.30 105.42,603.91 105.26,603.41 105.20,602.80 94.80,602.80 94.58,603.91 94.30,604.30 93.91,604.58 93.41,604.74 92.80,604.80 92.80,615.20 93.91,615.42 94.30,615.70 94.58,616.09 94.74,616.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="270.00" y="100.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_12_0 :B0_1_0 :B0_13_0 :B0_14_0 :B0_4_0 :B0_15_0 :B0_16_0 :B0_7_0 :B0_17_0 :B0_18_0 :B0_10_0 :B0_19_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="264.80,107.20 275.20,107.20 275.42,106.09 275.70,105.70 276.09,105.42 276.59,105.26 277.20,105.20 277.20,94.80 276.09,94.58 275.70,94.30 275.42,93.91 275.26,93.41 275.20,92.80 264.80,92.80 264.58,93.91 264.30,94.30 263.91,94.58 263.41,94.74 262.80,94.80 262.80,105.20 263.91,105.42 264.30,105.70 264.58,106.09 264.74,106.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="270.00" y="270.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_4_0 :B1_15_0 :B1_16_0 :B1_7_0 :B1_17_0 :B1_18_0 :B1_10_0 :B1_19_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="264.80,277.20 275.20,277.20 275.42,276.09 275.70,275.70 276.09,275.42 276.59,275.26 277.20,275.20 277.20,264.80 276.09,264.58 275.70,264.30 275.42,263.91 275.26,263.41 275.20,262.80 264.80,262.80 264.58,263.91 264.30,264.30 263.91,264.58 263.41,264.74 262.80,264.80 262.80,275.20 263.91,275.42 264.30,275.70 264.58,276.09 264.74,276.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="270.00" y="440.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_14_0 :B2_4_0 :B2_15_0 :B2_16_0 :B2_7_0 :B2_17_0 :B2_18_0 :B2_10_0 :B2_19_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="264.80,447.20 275.20,447.20 275.42,446.09 275.70,445.70 276.09,445.42 276.59,445.26 277.20,445.20 277.20,434.80 276.09,434.58 275.70,434.30 275.42,433.91 275.26,433.41 275.20,432.80 264.80,432.80 264.58,433.91 264.30,434.30 263.91,434.58 263.41,434.74 262.80,434.80 262.80,445.20 263.91,445.42 264.30,445.70 264.58,446.09 264.74,446.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="270.00" y="610.00" incLanes="top1B3_0 top1B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_12_0 :B3_1_0 :B3_13_0 :B3_14_0 :B3_4_0 :B3_15_0 :B3_16_0 :B3_7_0 :B3_17_0 :B3_18_0 :B3_10_0 :B3_19_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="264.80,617.20 275.20,617.20 275.42,616.09 275.70,615.70 276.09,615.42 276.59,615.26 277.20,615.20 277.20,604.80 276.09,604.58 275.70,604.30 275.42,603.91 275.26,603.41 275.20,602.80 264.80,602.80 264.58,603.91 264.30,604.30 263.91,604.58 263.41,604.74 262.80,604.80 262.80,615.20 263.91,615.42 264.30,615.70 264.58,616.09 264.74,616.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="440.00" y="100.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w3_0 :C0_w0_0" intLanes=":C0_12_0 :C0_1_0 :C0_13_0 :C0_14_0 :C0_4_0 :C0_15_0 :C0_16_0 :C0_7_0 :C0_17_0 :C0_18_0 :C0_10_0 :C0_19_0 :C0_c0_0 :C0_c1_0 :C0_c2_0 :C0_c3_0" shape="434.80,107.20 445.20,107.20 445.42,106.09 445.70,105.70 446.09,105.42 446.59,105.26 447.20,105.20 447.20,94.80 446.09,94.58 445.70,94.30 445.42,93.91 445.26,93.41 445.20,92.80 434.80,92.80 434.58,93.91 434.30,94.30 433.91,94.58 433.41,94.74 432.80,94.80 432.80,105.20 433.91,105.42 434.30,105.70 434.58,106.09 434.74,106.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="440.00" y="270.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_14_0 :C1_4_0 :C1_15_0 :C1_16_0 :C1_7_0 :C1_17_0 :C1_18_0 :C1_10_0 :C1_19_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="434.80,277.20 445.20,277.20 445.42,276.09 445.70,275.70 446.09,275.42 446.59,275.26 447.20,275.20 447.20,264.80 446.09,264.58 445.70,264.30 445.42,263.91 445.26,263.41 445.20,262.80 434.80,262.80 434.58,263.91 434.30,264.30 433.91,264.58 433.41,264.74 432.80,264.80 432.80,275.20 433.91,275.42 434.30,275.70 434.58,276.09 434.74,276.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="440.00" y="440.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_4_0 :C2_15_0 :C2_16_0 :C2_7_0 :C2_17_0 :C2_18_0 :C2_10_0 :C2_19_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="434.80,447.20 445.20,447.20 445.42,446.09 445.70,445.70 446.09,445.42 446.59,445.26 447.20,445.20 447.20,434.80 446.09,434.58 445.70,434.30 445.42,433.91 445.26,433.41 445.20,432.80 434.80,432.80 434.58,433.91 434.30,434.30 433.91,434.58 433.41,434.74 432.80,434.80 432.80,445.20 433.91,445.42 434.30,445.70 434.58,446.09 434.74,446.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="440.00" y="610.00" incLanes="top2C3_0 top2C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_12_0 :C3_1_0 :C3_13_0 :C3_14_0 :C3_4_0 :C3_15_0 :C3_16_0 :C3_7_0 :C3_17_0 :C3_18_0 :C3_10_0 :C3_19_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="434.80,617.20 445.20,617.20 445.42,616.09 445.70,615.70 446.09,615.42 446.59,615.26 447.20,615.20 447.20,604.80 446.09,604.58 445.70,604.30 445.42,603.91 445.26,603.41 445.20,602.80 434.80,602.80 434.58,603.91 434.30,604.30 433.91,604.58 433.41,604.74 432.80,604.80 432.80,615.20 433.91,615.42 434.30,615.70 434.58,616.09 434.74,616.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="610.00" y="100.00" incLanes="D1D0_0 D1D0_1 right0D0_0 right0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1 :D0_w1_0 :D0_w2_0 :D0_w3_0 :D0_w0_0" intLanes=":D0_12_0 :D0_1_0 :D0_13_0 :D0_14_0 :D0_4_0 :D0_15_0 :D0_16_0 :D0_7_0 :D0_17_0 :D0_18_0 :D0_10_0 :D0_19_0 :D0_c0_0 :D0_c1_0 :D0_c2_0 :D0_c3_0" shape="604.80,107.20 615.20,107.20 615.42,106.09 615.70,105.70 616.09,105.42 616.59,105.26 617.20,105.20 617.20,94.80 616.09,94.58 615.70,94.30 615.42,93.91 615.26,93.41 615.20,92.80 604.80,92.80 604.58,93.91 604.30,94.30 603.91,94.58 603.41,94.74 602.80,94.80 602.80,105.20 603.91,105.42 604.30,105.70 604.58,106.09 604.74,106.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="610.00" y="270.00" incLanes="D2D1_0 D2D1_1 right1D1_0 right1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_12_0 :D1_1_0 :D1_13_0 :D1_14_0 :D1_4_0 :D1_15_0 :D1_16_0 :D1_7_0 :D1_17_0 :D1_18_0 :D1_10_0 :D1_19_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="604.80,277.20 615.20,277.20 615.42,276.09 615.70,275.70 616.09,275.42 616.59,275.26 617.20,275.20 617.20,264.80 616.09,264.58 615.70,264.30 615.42,263.91 615.26,263.41 615.20,262.80 604.80,262.80 604.58,263.91 604.30,264.30 603.91,264.58 603.41,264.74 602.80,264.80 602.80,275.20 603.91,275.42 604.30,275.70 604.58,276.09 604.74,276.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="610.00" y="440.00" incLanes="D3D2_0 D3D2_1 right2D2_0 right2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_12_0 :D2_1_0 :D2_13_0 :D2_14_0 :D2_4_0 :D2_15_0 :D2_16_0 :D2_7_0 :D2_17_0 :D2_18_0 :D2_10_0 :D2_19_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="604.80,447.20 615.20,447.20 615.42,446.09 615.70,445.70 616.09,445.42 616.59,445.26 617.20,445.20 617.20,434.80 616.09,434.58 615.70,434.30 615.42,433.91 615.26,433.41 615.20,432.80 604.80,432.80 604.58,433.91 604.30,434.30 603.91,434.58 603.41,434.74 602.80,434.80 602.80,445.20 603.91,445.42 604.30,445.70 604.58,446.09 604.74,446.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="610.00" y="610.00" incLanes="top3D3_0 top3D3_1 right3D3_0 right3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_12_0 :D3_1_0 :D3_13_0 :D3_14_0 :D3_4_0 :D3_15_0 :D3_16_0 :D3_7_0 :D3_17_0 :D3_18_0 :D3_10_0 :D3_19_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="604.80,617.20 615.20,617.20 615.42,616.09 615.70,615.70 616.09,615.42 616.59,615.26 617.20,615.20 617.20,604.80 616.09,604.58 615.70,604.30 615.42,603.91 615.26,603.41 615.20,602.80 604.80,602.80 604.58,603.91 604.30,604.30 603.91,604.58 603.41,604.74 602.80,604.80 602.80,615.20 603.91,615.42 604.30,615.70 604.58,616.09 604.74,616.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="100.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="100.00,0.00 94.80,0.00 100.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="270.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="270.00,0.00 264.80,0.00 270.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="440.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="440.00,0.00 434.80,0.00 440.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="610.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="610.00,0.00 604.80,0.00 610.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="100.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,100.00 0.00,105.20 0.00,100.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="270.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,270.00 0.00,275.20 0.00,270.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="440.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,440.00 0.00,445.20 0.00,440.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="610.00" incLanes="A3left3_0 A3left3_1" intLanes="" shape="0.00,610.00 0.00,615.20 0.00,610.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="710.00" y="100.00" incLanes="D0right0_0 D0right0_1" intLanes="" shape="710.00,100.00 710.00,94.80 710.00,100.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="710.00" y="270.00" incLanes="D1right1_0 D1right1_1" intLanes="" shape="710.00,270.00 710.00,264.80 710.00,270.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="710.00" y="440.00" incLanes="D2right2_0 D2right2_1" intLanes="" shape="710.00,440.00 710.00,434.80 710.00,440.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="710.00" y="610.00" incLanes="D3right3_0 D3right3_1" intLanes="" shape="710.00,610.00 710.00,604.80 710.00,610.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="100.00" y="710.00" incLanes="A3top0_0 A3top0_1" intLanes="" shape="100.00,710.00 105.20,710.00 100.00,710.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="270.00" y="710.00" incLanes="B3top1_0 B3top1_1" intLanes="" shape="270.00,710.00 275.20,710.00 270.00,710.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="440.00" y="710.00" incLanes="C3top2_0 C3top2_1" intLanes="" shape="440.00,710.00 445.20,710.00 440.00,710.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="610.00" y="710.00" incLanes="D3top3_0 D3top3_1" intLanes="" shape="610.00,710.00 615.20,710.00 610.00,710.00" fringe="outer"/>

    <junction id=":A0_12_0" type="internal" x="96.80" y="102.88" incLanes=":A0_0_0" intLanes=":A0_4_0 :A0_8_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A0_13_0" type="internal" x="99.04" y="103.20" incLanes=":A0_2_0 bottom0A0_1" intLanes=":A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_10_0 :A0_11_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_14_0" type="internal" x="102.88" y="103.20" incLanes=":A0_3_0" intLanes=":A0_7_0 :A0_11_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_15_0" type="internal" x="103.20" y="100.96" incLanes=":A0_5_0 left0A0_1" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_16_0" type="internal" x="103.20" y="97.12" incLanes=":A0_6_0" intLanes=":A0_2_0 :A0_10_0 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_17_0" type="internal" x="100.96" y="96.80" incLanes=":A0_8_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_4_0 :A0_5_0 :A0_10_0 :A0_11_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_18_0" type="internal" x="97.12" y="96.80" incLanes=":A0_9_0" intLanes=":A0_1_0 :A0_5_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_19_0" type="internal" x="96.80" y="99.04" incLanes=":A0_11_0 B0A0_1" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A1_12_0" type="internal" x="96.80" y="272.88" incLanes=":A1_0_0" intLanes=":A1_4_0 :A1_8_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_13_0" type="internal" x="99.04" y="273.20" incLanes=":A1_2_0 A0A1_1" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_14_0" type="internal" x="102.88" y="273.20" incLanes=":A1_3_0" intLanes=":A1_7_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_15_0" type="internal" x="103.20" y="270.96" incLanes=":A1_5_0 left1A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_16_0" type="internal" x="103.20" y="267.12" incLanes=":A1_6_0" intLanes=":A1_2_0 :A1_10_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_17_0" type="internal" x="100.96" y="266.80" incLanes=":A1_8_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_18_0" type="internal" x="97.12" y="266.80" incLanes=":A1_9_0" intLanes=":A1_1_0 :A1_5_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_19_0" type="internal" x="96.80" y="269.04" incLanes=":A1_11_0 B1A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_12_0" type="internal" x="96.80" y="442.88" incLanes=":A2_0_0" intLanes=":A2_4_0 :A2_8_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_13_0" type="internal" x="99.04" y="443.20" incLanes=":A2_2_0 A1A2_1" intLanes=":A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_10_0 :A2_11_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_14_0" type="internal" x="102.88" y="443.20" incLanes=":A2_3_0" intLanes=":A2_7_0 :A2_11_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_15_0" type="internal" x="103.20" y="440.96" incLanes=":A2_5_0 left2A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_16_0" type="internal" x="103.20" y="437.12" incLanes=":A2_6_0" intLanes=":A2_2_0 :A2_10_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_17_0" type="internal" x="100.96" y="436.80" incLanes=":A2_8_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_4_0 :A2_5_0 :A2_10_0 :A2_11_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_18_0" type="internal" x="97.12" y="436.80" incLanes=":A2_9_0" intLanes=":A2_1_0 :A2_5_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_19_0" type="internal" x="96.80" y="439.04" incLanes=":A2_11_0 B2A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A3_12_0" type="internal" x="96.80" y="612.88" incLanes=":A3_0_0" intLanes=":A3_4_0 :A3_8_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":A3_13_0" type="internal" x="99.04" y="613.20" incLanes=":A3_2_0 A2A3_1" intLanes=":A3_4_0 :A3_5_0 :A3_6_0 :A3_7_0 :A3_10_0 :A3_11_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_14_0" type="internal" x="102.88" y="613.20" incLanes=":A3_3_0" intLanes=":A3_7_0 :A3_11_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_15_0" type="internal" x="103.20" y="610.96" incLanes=":A3_5_0 left3A3_1" intLanes=":A3_1_0 :A3_2_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_16_0" type="internal" x="103.20" y="607.12" incLanes=":A3_6_0" intLanes=":A3_2_0 :A3_10_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_17_0" type="internal" x="100.96" y="606.80" incLanes=":A3_8_0 top0A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_4_0 :A3_5_0 :A3_10_0 :A3_11_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_18_0" type="internal" x="97.12" y="606.80" incLanes=":A3_9_0" intLanes=":A3_1_0 :A3_5_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_19_0" type="internal" x="96.80" y="609.04" incLanes=":A3_11_0 B3A3_1" intLanes=":A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":B0_12_0" type="internal" x="266.80" y="102.88" incLanes=":B0_0_0" intLanes=":B0_4_0 :B0_8_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_13_0" type="internal" x="269.04" y="103.20" incLanes=":B0_2_0 bottom1B0_1" intLanes=":B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_10_0 :B0_11_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_14_0" type="internal" x="272.88" y="103.20" incLanes=":B0_3_0" intLanes=":B0_7_0 :B0_11_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_15_0" type="internal" x="273.20" y="100.96" incLanes=":B0_5_0 A0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_16_0" type="internal" x="273.20" y="97.12" incLanes=":B0_6_0" intLanes=":B0_2_0 :B0_10_0 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_17_0" type="internal" x="270.96" y="96.80" incLanes=":B0_8_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_4_0 :B0_5_0 :B0_10_0 :B0_11_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_18_0" type="internal" x="267.12" y="96.80" incLanes=":B0_9_0" intLanes=":B0_1_0 :B0_5_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_19_0" type="internal" x="266.80" y="99.04" incLanes=":B0_11_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_12_0" type="internal" x="266.80" y="272.88" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="269.04" y="273.20" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="272.88" y="273.20" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="273.20" y="270.96" incLanes=":B1_5_0 A1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="273.20" y="267.12" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="270.96" y="266.80" incLanes=":B1_8_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_18_0" type="internal" x="267.12" y="266.80" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="266.80" y="269.04" incLanes=":B1_11_0 C1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="266.80" y="442.88" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="269.04" y="443.20" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="272.88" y="443.20" incLanes=":B2_3_0" intLanes=":B2_7_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_15_0" type="internal" x="273.20" y="440.96" incLanes=":B2_5_0 A2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_16_0" type="internal" x="273.20" y="437.12" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_17_0" type="internal" x="270.96" y="436.80" incLanes=":B2_8_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_18_0" type="internal" x="267.12" y="436.80" incLanes=":B2_9_0" intLanes=":B2_1_0 :B2_5_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_19_0" type="internal" x="266.80" y="439.04" incLanes=":B2_11_0 C2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_12_0" type="internal" x="266.80" y="612.88" incLanes=":B3_0_0" intLanes=":B3_4_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_13_0" type="internal" x="269.04" y="613.20" incLanes=":B3_2_0 B2B3_1" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_14_0" type="internal" x="272.88" y="613.20" incLanes=":B3_3_0" intLanes=":B3_7_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_15_0" type="internal" x="273.20" y="610.96" incLanes=":B3_5_0 A3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_16_0" type="internal" x="273.20" y="607.12" incLanes=":B3_6_0" intLanes=":B3_2_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_17_0" type="internal" x="270.96" y="606.80" incLanes=":B3_8_0 top1B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_18_0" type="internal" x="267.12" y="606.80" incLanes=":B3_9_0" intLanes=":B3_1_0 :B3_5_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_19_0" type="internal" x="266.80" y="609.04" incLanes=":B3_11_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":C0_12_0" type="internal" x="436.80" y="102.88" incLanes=":C0_0_0" intLanes=":C0_4_0 :C0_8_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C0_13_0" type="internal" x="439.04" y="103.20" incLanes=":C0_2_0 bottom2C0_1" intLanes=":C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_10_0 :C0_11_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_14_0" type="internal" x="442.88" y="103.20" incLanes=":C0_3_0" intLanes=":C0_7_0 :C0_11_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_15_0" type="internal" x="443.20" y="100.96" incLanes=":C0_5_0 B0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_16_0" type="internal" x="443.20" y="97.12" incLanes=":C0_6_0" intLanes=":C0_2_0 :C0_10_0 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_17_0" type="internal" x="440.96" y="96.80" incLanes=":C0_8_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_4_0 :C0_5_0 :C0_10_0 :C0_11_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_18_0" type="internal" x="437.12" y="96.80" incLanes=":C0_9_0" intLanes=":C0_1_0 :C0_5_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_19_0" type="internal" x="436.80" y="99.04" incLanes=":C0_11_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C1_12_0" type="internal" x="436.80" y="272.88" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="439.04" y="273.20" incLanes=":C1_2_0 C0C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="442.88" y="273.20" incLanes=":C1_3_0" intLanes=":C1_7_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_15_0" type="internal" x="443.20" y="270.96" incLanes=":C1_5_0 B1C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_16_0" type="internal" x="443.20" y="267.12" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_17_0" type="internal" x="440.96" y="266.80" incLanes=":C1_8_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_18_0" type="internal" x="437.12" y="266.80" incLanes=":C1_9_0" intLanes=":C1_1_0 :C1_5_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_19_0" type="internal" x="436.80" y="269.04" incLanes=":C1_11_0 D1C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="436.80" y="442.88" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="439.04" y="443.20" incLanes=":C2_2_0 C1C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="442.88" y="443.20" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="443.20" y="440.96" incLanes=":C2_5_0 B2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_16_0" type="internal" x="443.20" y="437.12" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="440.96" y="436.80" incLanes=":C2_8_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_18_0" type="internal" x="437.12" y="436.80" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="436.80" y="439.04" incLanes=":C2_11_0 D2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_12_0" type="internal" x="436.80" y="612.88" incLanes=":C3_0_0" intLanes=":C3_4_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_13_0" type="internal" x="439.04" y="613.20" incLanes=":C3_2_0 C2C3_1" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_14_0" type="internal" x="442.88" y="613.20" incLanes=":C3_3_0" intLanes=":C3_7_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_15_0" type="internal" x="443.20" y="610.96" incLanes=":C3_5_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_16_0" type="internal" x="443.20" y="607.12" incLanes=":C3_6_0" intLanes=":C3_2_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_17_0" type="internal" x="440.96" y="606.80" incLanes=":C3_8_0 top2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_18_0" type="internal" x="437.12" y="606.80" incLanes=":C3_9_0" intLanes=":C3_1_0 :C3_5_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_19_0" type="internal" x="436.80" y="609.04" incLanes=":C3_11_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":D0_12_0" type="internal" x="606.80" y="102.88" incLanes=":D0_0_0" intLanes=":D0_4_0 :D0_8_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D0_13_0" type="internal" x="609.04" y="103.20" incLanes=":D0_2_0 bottom3D0_1" intLanes=":D0_4_0 :D0_5_0 :D0_6_0 :D0_7_0 :D0_10_0 :D0_11_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_14_0" type="internal" x="612.88" y="103.20" incLanes=":D0_3_0" intLanes=":D0_7_0 :D0_11_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_15_0" type="internal" x="613.20" y="100.96" incLanes=":D0_5_0 C0D0_1" intLanes=":D0_1_0 :D0_2_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_16_0" type="internal" x="613.20" y="97.12" incLanes=":D0_6_0" intLanes=":D0_2_0 :D0_10_0 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_17_0" type="internal" x="610.96" y="96.80" incLanes=":D0_8_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_4_0 :D0_5_0 :D0_10_0 :D0_11_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_18_0" type="internal" x="607.12" y="96.80" incLanes=":D0_9_0" intLanes=":D0_1_0 :D0_5_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_19_0" type="internal" x="606.80" y="99.04" incLanes=":D0_11_0 right0D0_1" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D1_12_0" type="internal" x="606.80" y="272.88" incLanes=":D1_0_0" intLanes=":D1_4_0 :D1_8_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_13_0" type="internal" x="609.04" y="273.20" incLanes=":D1_2_0 D0D1_1" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_14_0" type="internal" x="612.88" y="273.20" incLanes=":D1_3_0" intLanes=":D1_7_0 :D1_11_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_15_0" type="internal" x="613.20" y="270.96" incLanes=":D1_5_0 C1D1_1" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_16_0" type="internal" x="613.20" y="267.12" incLanes=":D1_6_0" intLanes=":D1_2_0 :D1_10_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_17_0" type="internal" x="610.96" y="266.80" incLanes=":D1_8_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_18_0" type="internal" x="607.12" y="266.80" incLanes=":D1_9_0" intLanes=":D1_1_0 :D1_5_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_19_0" type="internal" x="606.80" y="269.04" incLanes=":D1_11_0 right1D1_1" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_12_0" type="internal" x="606.80" y="442.88" incLanes=":D2_0_0" intLanes=":D2_4_0 :D2_8_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_13_0" type="internal" x="609.04" y="443.20" incLanes=":D2_2_0 D1D2_1" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_14_0" type="internal" x="612.88" y="443.20" incLanes=":D2_3_0" intLanes=":D2_7_0 :D2_11_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_15_0" type="internal" x="613.20" y="440.96" incLanes=":D2_5_0 C2D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_16_0" type="internal" x="613.20" y="437.12" incLanes=":D2_6_0" intLanes=":D2_2_0 :D2_10_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_17_0" type="internal" x="610.96" y="436.80" incLanes=":D2_8_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_18_0" type="internal" x="607.12" y="436.80" incLanes=":D2_9_0" intLanes=":D2_1_0 :D2_5_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_19_0" type="internal" x="606.80" y="439.04" incLanes=":D2_11_0 right2D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_12_0" type="internal" x="606.80" y="612.88" incLanes=":D3_0_0" intLanes=":D3_4_0 :D3_8_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_13_0" type="internal" x="609.04" y="613.20" incLanes=":D3_2_0 D2D3_1" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_14_0" type="internal" x="612.88" y="613.20" incLanes=":D3_3_0" intLanes=":D3_7_0 :D3_11_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_15_0" type="internal" x="613.20" y="610.96" incLanes=":D3_5_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_16_0" type="internal" x="613.20" y="607.12" incLanes=":D3_6_0" intLanes=":D3_2_0 :D3_10_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_17_0" type="internal" x="610.96" y="606.80" incLanes=":D3_8_0 top3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_18_0" type="internal" x="607.12" y="606.80" incLanes=":D3_9_0" intLanes=":D3_1_0 :D3_5_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_19_0" type="internal" x="606.80" y="609.04" incLanes=":D3_11_0 right3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0 :D3_c0_0 :D3_c3_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_10_0" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="1" toLane="1" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="o"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="o"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="o"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_8_0" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_5_0" tl="A0" linkIndex="5" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_10_0" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="r" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_10_0" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="o"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="D0D1" to="D1right1" fromLane="1" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="o"/>
    <connection from="D1D0" to="D0right0" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2right2" fromLane="1" toLane="1" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1right1" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3right3" fromLane="1" toLane="1" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="o"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2right2" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_0" tl="C0" linkIndex="6" dir="r" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0right0" fromLane="1" toLane="1" via=":D0_6_0" tl="D0" linkIndex="6" dir="r" state="o"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="s" state="o"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_10_0" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_10_0" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_10_0" tl="A3" linkIndex="10" dir="s" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="top0A3" to="A3left3" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="o"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="o"/>
    <connection from="top0A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="top1B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="top1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="top2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="top2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="top3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="top3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="1" via=":A0_12_0" dir="r" state="m"/>
    <connection from=":A0_12" to="A0left0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="1" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="1" via=":A0_14_0" dir="r" state="m"/>
    <connection from=":A0_14" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_4" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0bottom0" fromLane="0" toLane="1" via=":A0_15_0" dir="l" state="m"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="r" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_7" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_8" to="A0left0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0left0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="1" via=":A0_18_0" dir="r" state="m"/>
    <connection from=":A0_18" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="1" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="1" via=":A1_12_0" dir="r" state="m"/>
    <connection from=":A1_12" to="A1left1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_14_0" dir="r" state="m"/>
    <connection from=":A1_14" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_4" to="A1left1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1left1" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1left1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_9" to="A1A0" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="1" via=":A2_12_0" dir="r" state="m"/>
    <connection from=":A2_12" to="A2left2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_13_0" dir="l" state="m"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_14_0" dir="r" state="m"/>
    <connection from=":A2_14" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_4" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" via=":A2_15_0" dir="l" state="m"/>
    <connection from=":A2_15" to="A2A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="r" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_8" to="A2left2" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2left2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_9" to="A2A1" fromLane="0" toLane="1" via=":A2_18_0" dir="r" state="m"/>
    <connection from=":A2_18" to="A2A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="1" via=":A3_12_0" dir="r" state="m"/>
    <connection from=":A3_12" to="A3left3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_13_0" dir="l" state="m"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_3" to="A3top0" fromLane="0" toLane="1" via=":A3_14_0" dir="r" state="m"/>
    <connection from=":A3_14" to="A3top0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_4" to="A3left3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="1" via=":A3_15_0" dir="l" state="m"/>
    <connection from=":A3_15" to="A3A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="1" via=":A3_16_0" dir="r" state="m"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_7" to="A3top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_8" to="A3left3" fromLane="0" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3left3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_9" to="A3A2" fromLane="0" toLane="1" via=":A3_18_0" dir="r" state="m"/>
    <connection from=":A3_18" to="A3A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3top0" fromLane="0" toLane="1" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3top0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_12_0" dir="r" state="m"/>
    <connection from=":B0_12" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" via=":B0_14_0" dir="r" state="m"/>
    <connection from=":B0_14" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0bottom1" fromLane="0" toLane="1" via=":B0_15_0" dir="l" state="m"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="r" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_9" to="B0bottom1" fromLane="0" toLane="1" via=":B0_18_0" dir="r" state="m"/>
    <connection from=":B0_18" to="B0bottom1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from=":B3_12" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_3" to="B3top1" fromLane="0" toLane="1" via=":B3_14_0" dir="r" state="m"/>
    <connection from=":B3_14" to="B3top1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_7" to="B3top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3top1" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3top1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_12_0" dir="r" state="m"/>
    <connection from=":C0_12" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" via=":C0_13_0" dir="l" state="m"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="1" via=":C0_14_0" dir="r" state="m"/>
    <connection from=":C0_14" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0bottom2" fromLane="0" toLane="1" via=":C0_15_0" dir="l" state="m"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="r" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_9" to="C0bottom2" fromLane="0" toLane="1" via=":C0_18_0" dir="r" state="m"/>
    <connection from=":C0_18" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="1" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="1" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_3" to="C3top2" fromLane="0" toLane="1" via=":C3_14_0" dir="r" state="m"/>
    <connection from=":C3_14" to="C3top2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_7" to="C3top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3top2" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3top2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_12_0" dir="r" state="m"/>
    <connection from=":D0_12" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_2" to="D0right0" fromLane="0" toLane="1" via=":D0_13_0" dir="l" state="m"/>
    <connection from=":D0_13" to="D0right0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="1" via=":D0_14_0" dir="r" state="m"/>
    <connection from=":D0_14" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0bottom3" fromLane="0" toLane="1" via=":D0_15_0" dir="l" state="m"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_6" to="D0right0" fromLane="0" toLane="1" via=":D0_16_0" dir="r" state="m"/>
    <connection from=":D0_16" to="D0right0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_8" to="D0C0" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_9" to="D0bottom3" fromLane="0" toLane="1" via=":D0_18_0" dir="r" state="m"/>
    <connection from=":D0_18" to="D0bottom3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_10" to="D0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_12_0" dir="r" state="m"/>
    <connection from=":D1_12" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1right1" fromLane="0" toLane="1" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1right1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_6" to="D1right1" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1right1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_10" to="D1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_12_0" dir="r" state="m"/>
    <connection from=":D2_12" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_2" to="D2right2" fromLane="0" toLane="1" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2right2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_14_0" dir="r" state="m"/>
    <connection from=":D2_14" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_6" to="D2right2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2right2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_10" to="D2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_12_0" dir="r" state="m"/>
    <connection from=":D3_12" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_2" to="D3right3" fromLane="0" toLane="1" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3right3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_3" to="D3top3" fromLane="0" toLane="1" via=":D3_14_0" dir="r" state="m"/>
    <connection from=":D3_14" to="D3top3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="1" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_6" to="D3right3" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3right3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_7" to="D3top3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_10" to="D3right3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3top3" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3top3" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c2" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c3" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to=":A0_c3" fromLane="0" toLane="0" tl="A0" linkIndex="15" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" tl="A0" linkIndex="12" dir="s" state="M"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" tl="A0" linkIndex="13" dir="s" state="M"/>
    <connection from=":A0_w2" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom0A0" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w3" to=":A0_c2" fromLane="0" toLane="0" tl="A0" linkIndex="14" dir="s" state="M"/>
    <connection from=":A0_w3" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left0A0" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="15" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="12" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="13" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="14" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left1A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c3" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c3" fromLane="0" toLane="0" tl="A2" linkIndex="15" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="12" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="13" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="14" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left2A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c3" fromLane="0" toLane="0" tl="A3" linkIndex="15" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top0A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="12" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="13" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w3" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="14" dir="s" state="M"/>
    <connection from=":A3_w3" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left3A3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c3" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c3" fromLane="0" toLane="0" tl="B0" linkIndex="15" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="12" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="13" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom1B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w3" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="14" dir="s" state="M"/>
    <connection from=":B0_w3" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="15" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="12" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="13" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="14" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="15" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top1B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="12" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="13" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="14" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c3" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c3" fromLane="0" toLane="0" tl="C0" linkIndex="15" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="12" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="13" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom2C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w3" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="14" dir="s" state="M"/>
    <connection from=":C0_w3" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="15" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="12" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="13" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="14" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="15" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="12" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="13" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="14" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="15" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="12" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="13" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="14" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c3" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c3" fromLane="0" toLane="0" tl="D0" linkIndex="15" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="12" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="13" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom3D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w3" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="14" dir="s" state="M"/>
    <connection from=":D0_w3" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="15" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="12" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="13" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="14" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" tl="D2" linkIndex="15" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="12" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="13" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="14" dir="s" state="M"/>
    <connection from=":D2_w3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="15" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top3D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="12" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="13" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="14" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
