<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,300.00" convBoundary="0.00,0.00,1700.00,600.00" origBoundary="0.00,-300.00,1700.00,300.00" projParameter="!"/>

    <edge id=":cAN1_0" function="internal">
        <lane id=":cAN1_0_0" index="0" speed="13.89" length="0.10" shape="695.20,420.00 695.20,420.00"/>
        <lane id=":cAN1_0_1" index="1" speed="13.89" length="0.10" shape="698.40,420.00 698.40,420.00"/>
    </edge>
    <edge id=":cAN1_2" function="internal">
        <lane id=":cAN1_2_0" index="0" speed="13.89" length="0.10" shape="704.80,420.00 704.80,420.00"/>
        <lane id=":cAN1_2_1" index="1" speed="13.89" length="0.10" shape="701.60,420.00 701.60,420.00"/>
    </edge>
    <edge id=":cAS1_0" function="internal">
        <lane id=":cAS1_0_0" index="0" speed="13.89" length="0.10" shape="695.20,180.00 695.20,180.00"/>
        <lane id=":cAS1_0_1" index="1" speed="13.89" length="0.10" shape="698.40,180.00 698.40,180.00"/>
    </edge>
    <edge id=":cAS1_2" function="internal">
        <lane id=":cAS1_2_0" index="0" speed="13.89" length="0.10" shape="704.80,180.00 704.80,180.00"/>
        <lane id=":cAS1_2_1" index="1" speed="13.89" length="0.10" shape="701.60,180.00 701.60,180.00"/>
    </edge>
    <edge id=":cBN1_0" function="internal">
        <lane id=":cBN1_0_0" index="0" speed="13.89" length="0.10" shape="1395.20,420.00 1395.20,420.00"/>
        <lane id=":cBN1_0_1" index="1" speed="13.89" length="0.10" shape="1398.40,420.00 1398.40,420.00"/>
    </edge>
    <edge id=":cBN1_2" function="internal">
        <lane id=":cBN1_2_0" index="0" speed="13.89" length="0.10" shape="1404.80,420.00 1404.80,420.00"/>
        <lane id=":cBN1_2_1" index="1" speed="13.89" length="0.10" shape="1401.60,420.00 1401.60,420.00"/>
    </edge>
    <edge id=":cBS1_0" function="internal">
        <lane id=":cBS1_0_0" index="0" speed="13.89" length="0.10" shape="1395.20,180.00 1395.20,180.00"/>
        <lane id=":cBS1_0_1" index="1" speed="13.89" length="0.10" shape="1398.40,180.00 1398.40,180.00"/>
    </edge>
    <edge id=":cBS1_2" function="internal">
        <lane id=":cBS1_2_0" index="0" speed="13.89" length="0.10" shape="1404.80,180.00 1404.80,180.00"/>
        <lane id=":cBS1_2_1" index="1" speed="13.89" length="0.10" shape="1401.60,180.00 1401.60,180.00"/>
    </edge>
    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="13.89" length="13.77" shape="299.39,304.80 285.61,304.80"/>
        <lane id=":m1_0_1" index="1" speed="13.89" length="13.77" shape="299.39,301.60 285.61,301.60"/>
    </edge>
    <edge id=":m1_2" function="internal">
        <lane id=":m1_2_0" index="0" speed="12.96" length="1.41" shape="299.39,301.60 298.31,300.69"/>
    </edge>
    <edge id=":m1_8" function="internal">
        <lane id=":m1_8_0" index="0" speed="12.96" length="15.13" shape="298.31,300.69 297.29,299.83 293.60,295.87 289.97,291.77 288.05,289.59"/>
    </edge>
    <edge id=":m1_3" function="internal">
        <lane id=":m1_3_0" index="0" speed="10.36" length="10.39" shape="290.38,287.40 292.56,289.41 294.79,290.85 297.06,291.71 299.39,292.00"/>
    </edge>
    <edge id=":m1_4" function="internal">
        <lane id=":m1_4_0" index="0" speed="8.20" length="23.55" shape="290.38,287.40 295.07,293.61 295.84,298.05 292.69,300.71 285.61,301.60"/>
    </edge>
    <edge id=":m1_5" function="internal">
        <lane id=":m1_5_0" index="0" speed="5.49" length="9.65" shape="285.61,295.20 288.65,294.85 290.07,293.80 289.87,292.04 288.05,289.59"/>
    </edge>
    <edge id=":m1_6" function="internal">
        <lane id=":m1_6_0" index="0" speed="13.89" length="13.77" shape="285.61,295.20 299.39,295.20"/>
        <lane id=":m1_6_1" index="1" speed="13.89" length="13.77" shape="285.61,298.40 299.39,298.40"/>
    </edge>
    <edge id=":m10_0" function="internal">
        <lane id=":m10_0_0" index="0" speed="6.94" length="4.98" shape="1526.12,310.07 1525.22,309.16 1524.19,308.52 1523.04,308.13 1521.77,308.00"/>
    </edge>
    <edge id=":m10_1" function="internal">
        <lane id=":m10_1_0" index="0" speed="7.10" length="16.67" shape="1526.12,310.07 1522.63,304.96 1521.63,301.32 1523.12,299.13 1527.10,298.40"/>
    </edge>
    <edge id=":m10_2" function="internal">
        <lane id=":m10_2_0" index="0" speed="13.89" length="5.33" shape="1527.10,304.80 1521.77,304.80"/>
        <lane id=":m10_2_1" index="1" speed="13.89" length="5.33" shape="1527.10,301.60 1521.77,301.60"/>
    </edge>
    <edge id=":m10_4" function="internal">
        <lane id=":m10_4_0" index="0" speed="13.89" length="5.33" shape="1521.77,295.20 1527.10,295.20"/>
        <lane id=":m10_4_1" index="1" speed="13.89" length="5.33" shape="1521.77,298.40 1527.10,298.40"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="13.89" length="8.00" shape="454.00,304.80 446.00,304.80"/>
        <lane id=":m2_0_1" index="1" speed="13.89" length="8.00" shape="454.00,301.60 446.00,301.60"/>
    </edge>
    <edge id=":m2_2" function="internal">
        <lane id=":m2_2_0" index="0" speed="13.89" length="8.81" shape="446.00,292.00 448.46,292.50 450.00,293.60 451.54,294.70 454.00,295.20"/>
        <lane id=":m2_2_1" index="1" speed="13.89" length="8.81" shape="446.00,295.20 448.46,295.70 450.00,296.80 451.54,297.90 454.00,298.40"/>
    </edge>
    <edge id=":m3_0" function="internal">
        <lane id=":m3_0_0" index="0" speed="13.89" length="0.10" shape="580.00,304.80 580.00,304.80"/>
        <lane id=":m3_0_1" index="1" speed="13.89" length="0.10" shape="580.00,301.60 580.00,301.60"/>
    </edge>
    <edge id=":m3_2" function="internal">
        <lane id=":m3_2_0" index="0" speed="13.89" length="0.10" shape="580.00,295.20 580.00,295.20"/>
        <lane id=":m3_2_1" index="1" speed="13.89" length="0.10" shape="580.00,298.40 580.00,298.40"/>
    </edge>
    <edge id=":m4_0" function="internal">
        <lane id=":m4_0_0" index="0" speed="6.51" length="9.03" shape="695.20,310.40 694.85,307.95 693.80,306.20 692.05,305.15 689.60,304.80"/>
    </edge>
    <edge id=":m4_1" function="internal">
        <lane id=":m4_1_0" index="0" speed="13.89" length="20.80" shape="695.20,310.40 695.20,289.60"/>
        <lane id=":m4_1_1" index="1" speed="13.89" length="20.80" shape="698.40,310.40 698.40,289.60"/>
    </edge>
    <edge id=":m4_3" function="internal">
        <lane id=":m4_3_0" index="0" speed="9.26" length="5.01" shape="698.40,310.40 699.11,305.44"/>
    </edge>
    <edge id=":m4_16" function="internal">
        <lane id=":m4_16_0" index="0" speed="9.26" length="14.34" shape="699.11,305.44 699.15,305.15 701.40,301.40 705.15,299.15 710.40,298.40"/>
    </edge>
    <edge id=":m4_4" function="internal">
        <lane id=":m4_4_0" index="0" speed="6.51" length="9.03" shape="710.40,304.80 707.95,305.15 706.20,306.20 705.15,307.95 704.80,310.40"/>
    </edge>
    <edge id=":m4_5" function="internal">
        <lane id=":m4_5_0" index="0" speed="13.89" length="20.80" shape="710.40,304.80 689.60,304.80"/>
        <lane id=":m4_5_1" index="1" speed="13.89" length="20.80" shape="710.40,301.60 689.60,301.60"/>
    </edge>
    <edge id=":m4_7" function="internal">
        <lane id=":m4_7_0" index="0" speed="9.26" length="5.01" shape="710.40,301.60 705.44,300.89"/>
    </edge>
    <edge id=":m4_17" function="internal">
        <lane id=":m4_17_0" index="0" speed="9.26" length="14.34" shape="705.44,300.89 705.15,300.85 701.40,298.60 699.15,294.85 698.40,289.60"/>
    </edge>
    <edge id=":m4_8" function="internal">
        <lane id=":m4_8_0" index="0" speed="6.51" length="9.03" shape="704.80,289.60 705.15,292.05 706.20,293.80 707.95,294.85 710.40,295.20"/>
    </edge>
    <edge id=":m4_9" function="internal">
        <lane id=":m4_9_0" index="0" speed="13.89" length="20.80" shape="704.80,289.60 704.80,310.40"/>
        <lane id=":m4_9_1" index="1" speed="13.89" length="20.80" shape="701.60,289.60 701.60,310.40"/>
    </edge>
    <edge id=":m4_11" function="internal">
        <lane id=":m4_11_0" index="0" speed="9.26" length="5.01" shape="701.60,289.60 700.89,294.56"/>
    </edge>
    <edge id=":m4_18" function="internal">
        <lane id=":m4_18_0" index="0" speed="9.26" length="14.34" shape="700.89,294.56 700.85,294.85 698.60,298.60 694.85,300.85 689.60,301.60"/>
    </edge>
    <edge id=":m4_12" function="internal">
        <lane id=":m4_12_0" index="0" speed="6.51" length="9.03" shape="689.60,295.20 692.05,294.85 693.80,293.80 694.85,292.05 695.20,289.60"/>
    </edge>
    <edge id=":m4_13" function="internal">
        <lane id=":m4_13_0" index="0" speed="13.89" length="20.80" shape="689.60,295.20 710.40,295.20"/>
        <lane id=":m4_13_1" index="1" speed="13.89" length="20.80" shape="689.60,298.40 710.40,298.40"/>
    </edge>
    <edge id=":m4_15" function="internal">
        <lane id=":m4_15_0" index="0" speed="9.26" length="5.01" shape="689.60,298.40 694.56,299.11"/>
    </edge>
    <edge id=":m4_19" function="internal">
        <lane id=":m4_19_0" index="0" speed="9.26" length="14.34" shape="694.56,299.11 694.85,299.15 698.60,301.40 700.85,305.15 701.60,310.40"/>
    </edge>
    <edge id=":m5_0" function="internal">
        <lane id=":m5_0_0" index="0" speed="13.89" length="8.81" shape="824.00,308.00 821.54,307.50 820.00,306.40 818.46,305.30 816.00,304.80"/>
        <lane id=":m5_0_1" index="1" speed="13.89" length="8.81" shape="824.00,304.80 821.54,304.30 820.00,303.20 818.46,302.10 816.00,301.60"/>
    </edge>
    <edge id=":m5_2" function="internal">
        <lane id=":m5_2_0" index="0" speed="13.89" length="8.00" shape="816.00,295.20 824.00,295.20"/>
        <lane id=":m5_2_1" index="1" speed="13.89" length="8.00" shape="816.00,298.40 824.00,298.40"/>
    </edge>
    <edge id=":m6_0" function="internal">
        <lane id=":m6_0_0" index="0" speed="13.89" length="23.45" shape="1008.52,311.42 1005.88,309.93 1001.19,308.86 994.43,308.21 985.61,308.00"/>
    </edge>
    <edge id=":m6_1" function="internal">
        <lane id=":m6_1_0" index="0" speed="13.89" length="29.93" shape="1008.52,311.42 988.05,289.59"/>
    </edge>
    <edge id=":m6_2" function="internal">
        <lane id=":m6_2_0" index="0" speed="7.59" length="19.95" shape="1008.52,311.42 1004.03,305.73 1002.78,301.66 1004.77,299.21 1010.00,298.40"/>
    </edge>
    <edge id=":m6_3" function="internal">
        <lane id=":m6_3_0" index="0" speed="13.89" length="24.39" shape="1010.00,304.80 985.61,304.80"/>
        <lane id=":m6_3_1" index="1" speed="13.89" length="24.39" shape="1010.00,301.60 985.61,301.60"/>
    </edge>
    <edge id=":m6_5" function="internal">
        <lane id=":m6_5_0" index="0" speed="13.89" length="5.13" shape="1010.00,301.60 1004.92,300.89"/>
    </edge>
    <edge id=":m6_11" function="internal">
        <lane id=":m6_11_0" index="0" speed="13.89" length="20.56" shape="1004.92,300.89 1004.62,300.85 999.16,298.60 993.64,294.84 988.05,289.59"/>
    </edge>
    <edge id=":m6_6" function="internal">
        <lane id=":m6_6_0" index="0" speed="13.89" length="20.57" shape="990.38,287.40 993.22,289.41 997.44,290.85 1003.03,291.71 1010.00,292.00"/>
    </edge>
    <edge id=":m6_7" function="internal">
        <lane id=":m6_7_0" index="0" speed="8.20" length="23.55" shape="990.38,287.40 995.07,293.61 995.84,298.05 992.69,300.71 985.61,301.60"/>
    </edge>
    <edge id=":m6_8" function="internal">
        <lane id=":m6_8_0" index="0" speed="5.49" length="9.65" shape="985.61,295.20 988.65,294.85 990.07,293.80 989.87,292.04 988.05,289.59"/>
    </edge>
    <edge id=":m6_9" function="internal">
        <lane id=":m6_9_0" index="0" speed="13.89" length="24.39" shape="985.61,295.20 1010.00,295.20"/>
        <lane id=":m6_9_1" index="1" speed="13.89" length="24.39" shape="985.61,298.40 1010.00,298.40"/>
    </edge>
    <edge id=":m7_0" function="internal">
        <lane id=":m7_0_0" index="0" speed="13.89" length="8.00" shape="1154.00,304.80 1146.00,304.80"/>
        <lane id=":m7_0_1" index="1" speed="13.89" length="8.00" shape="1154.00,301.60 1146.00,301.60"/>
    </edge>
    <edge id=":m7_2" function="internal">
        <lane id=":m7_2_0" index="0" speed="13.89" length="8.81" shape="1146.00,292.00 1148.46,292.50 1150.00,293.60 1151.54,294.70 1154.00,295.20"/>
        <lane id=":m7_2_1" index="1" speed="13.89" length="8.81" shape="1146.00,295.20 1148.46,295.70 1150.00,296.80 1151.54,297.90 1154.00,298.40"/>
    </edge>
    <edge id=":m8_0" function="internal">
        <lane id=":m8_0_0" index="0" speed="13.89" length="8.81" shape="1284.00,308.00 1281.54,307.50 1280.00,306.40 1278.46,305.30 1276.00,304.80"/>
        <lane id=":m8_0_1" index="1" speed="13.89" length="8.81" shape="1284.00,304.80 1281.54,304.30 1280.00,303.20 1278.46,302.10 1276.00,301.60"/>
    </edge>
    <edge id=":m8_2" function="internal">
        <lane id=":m8_2_0" index="0" speed="13.89" length="8.00" shape="1276.00,295.20 1284.00,295.20"/>
        <lane id=":m8_2_1" index="1" speed="13.89" length="8.00" shape="1276.00,298.40 1284.00,298.40"/>
    </edge>
    <edge id=":m9_0" function="internal">
        <lane id=":m9_0_0" index="0" speed="6.51" length="9.03" shape="1395.20,313.60 1394.85,311.15 1393.80,309.40 1392.05,308.35 1389.60,308.00"/>
    </edge>
    <edge id=":m9_1" function="internal">
        <lane id=":m9_1_0" index="0" speed="13.89" length="24.00" shape="1395.20,313.60 1395.20,289.60"/>
        <lane id=":m9_1_1" index="1" speed="13.89" length="24.00" shape="1398.40,313.60 1398.40,289.60"/>
    </edge>
    <edge id=":m9_3" function="internal">
        <lane id=":m9_3_0" index="0" speed="9.84" length="6.30" shape="1398.40,313.60 1399.11,307.34"/>
    </edge>
    <edge id=":m9_17" function="internal">
        <lane id=":m9_17_0" index="0" speed="9.84" length="15.70" shape="1399.11,307.34 1399.15,306.95 1401.40,302.20 1405.15,299.35 1410.40,298.40"/>
    </edge>
    <edge id=":m9_4" function="internal">
        <lane id=":m9_4_0" index="0" speed="6.51" length="9.03" shape="1410.40,308.00 1407.95,308.35 1406.20,309.40 1405.15,311.15 1404.80,313.60"/>
    </edge>
    <edge id=":m9_5" function="internal">
        <lane id=":m9_5_0" index="0" speed="13.89" length="20.80" shape="1410.40,308.00 1389.60,308.00"/>
        <lane id=":m9_5_1" index="1" speed="13.89" length="20.80" shape="1410.40,304.80 1389.60,304.80"/>
        <lane id=":m9_5_2" index="2" speed="13.89" length="20.80" shape="1410.40,301.60 1389.60,301.60"/>
    </edge>
    <edge id=":m9_8" function="internal">
        <lane id=":m9_8_0" index="0" speed="9.26" length="5.01" shape="1410.40,301.60 1405.44,300.89"/>
    </edge>
    <edge id=":m9_18" function="internal">
        <lane id=":m9_18_0" index="0" speed="9.26" length="14.34" shape="1405.44,300.89 1405.15,300.85 1401.40,298.60 1399.15,294.85 1398.40,289.60"/>
    </edge>
    <edge id=":m9_9" function="internal">
        <lane id=":m9_9_0" index="0" speed="6.51" length="9.03" shape="1404.80,289.60 1405.15,292.05 1406.20,293.80 1407.95,294.85 1410.40,295.20"/>
    </edge>
    <edge id=":m9_10" function="internal">
        <lane id=":m9_10_0" index="0" speed="13.89" length="24.00" shape="1404.80,289.60 1404.80,313.60"/>
        <lane id=":m9_10_1" index="1" speed="13.89" length="24.00" shape="1401.60,289.60 1401.60,313.60"/>
    </edge>
    <edge id=":m9_12" function="internal">
        <lane id=":m9_12_0" index="0" speed="9.26" length="5.01" shape="1401.60,289.60 1400.89,294.56"/>
    </edge>
    <edge id=":m9_19" function="internal">
        <lane id=":m9_19_0" index="0" speed="9.26" length="14.34" shape="1400.89,294.56 1400.85,294.85 1398.60,298.60 1394.85,300.85 1389.60,301.60"/>
    </edge>
    <edge id=":m9_13" function="internal">
        <lane id=":m9_13_0" index="0" speed="6.51" length="9.03" shape="1389.60,295.20 1392.05,294.85 1393.80,293.80 1394.85,292.05 1395.20,289.60"/>
    </edge>
    <edge id=":m9_14" function="internal">
        <lane id=":m9_14_0" index="0" speed="13.89" length="20.80" shape="1389.60,295.20 1410.40,295.20"/>
        <lane id=":m9_14_1" index="1" speed="13.89" length="20.80" shape="1389.60,298.40 1410.40,298.40"/>
    </edge>
    <edge id=":m9_16" function="internal">
        <lane id=":m9_16_0" index="0" speed="9.84" length="4.01" shape="1389.60,298.40 1393.55,299.11"/>
    </edge>
    <edge id=":m9_20" function="internal">
        <lane id=":m9_20_0" index="0" speed="9.84" length="17.98" shape="1393.55,299.11 1394.85,299.35 1398.60,302.20 1400.85,306.95 1401.60,313.60"/>
    </edge>

    <edge id="cAN1_cAN" from="cAN1" to="cAN" priority="4">
        <lane id="cAN1_cAN_0" index="0" speed="13.89" length="180.00" shape="704.80,420.00 704.80,600.00"/>
        <lane id="cAN1_cAN_1" index="1" speed="13.89" length="180.00" shape="701.60,420.00 701.60,600.00"/>
    </edge>
    <edge id="cAN1_m4" from="cAN1" to="m4" priority="4">
        <lane id="cAN1_m4_0" index="0" speed="13.89" length="109.60" shape="695.20,420.00 695.20,310.40"/>
        <lane id="cAN1_m4_1" index="1" speed="13.89" length="109.60" shape="698.40,420.00 698.40,310.40"/>
    </edge>
    <edge id="cAN_cAN1" from="cAN" to="cAN1" priority="4">
        <lane id="cAN_cAN1_0" index="0" speed="13.89" length="180.00" shape="695.20,600.00 695.20,420.00"/>
        <lane id="cAN_cAN1_1" index="1" speed="13.89" length="180.00" shape="698.40,600.00 698.40,420.00"/>
    </edge>
    <edge id="cAS1_cAS" from="cAS1" to="cAS" priority="4">
        <lane id="cAS1_cAS_0" index="0" speed="13.89" length="180.00" shape="695.20,180.00 695.20,0.00"/>
        <lane id="cAS1_cAS_1" index="1" speed="13.89" length="180.00" shape="698.40,180.00 698.40,0.00"/>
    </edge>
    <edge id="cAS1_m4" from="cAS1" to="m4" priority="4">
        <lane id="cAS1_m4_0" index="0" speed="13.89" length="109.60" shape="704.80,180.00 704.80,289.60"/>
        <lane id="cAS1_m4_1" index="1" speed="13.89" length="109.60" shape="701.60,180.00 701.60,289.60"/>
    </edge>
    <edge id="cAS_cAS1" from="cAS" to="cAS1" priority="4">
        <lane id="cAS_cAS1_0" index="0" speed="13.89" length="180.00" shape="704.80,0.00 704.80,180.00"/>
        <lane id="cAS_cAS1_1" index="1" speed="13.89" length="180.00" shape="701.60,0.00 701.60,180.00"/>
    </edge>
    <edge id="cBN1_cBN" from="cBN1" to="cBN" priority="4">
        <lane id="cBN1_cBN_0" index="0" speed="13.89" length="180.00" shape="1404.80,420.00 1404.80,600.00"/>
        <lane id="cBN1_cBN_1" index="1" speed="13.89" length="180.00" shape="1401.60,420.00 1401.60,600.00"/>
    </edge>
    <edge id="cBN1_m9" from="cBN1" to="m9" priority="4">
        <lane id="cBN1_m9_0" index="0" speed="13.89" length="106.40" shape="1395.20,420.00 1395.20,313.60"/>
        <lane id="cBN1_m9_1" index="1" speed="13.89" length="106.40" shape="1398.40,420.00 1398.40,313.60"/>
    </edge>
    <edge id="cBN_cBN1" from="cBN" to="cBN1" priority="4">
        <lane id="cBN_cBN1_0" index="0" speed="13.89" length="180.00" shape="1395.20,600.00 1395.20,420.00"/>
        <lane id="cBN_cBN1_1" index="1" speed="13.89" length="180.00" shape="1398.40,600.00 1398.40,420.00"/>
    </edge>
    <edge id="cBS1_cBS" from="cBS1" to="cBS" priority="4">
        <lane id="cBS1_cBS_0" index="0" speed="13.89" length="180.00" shape="1395.20,180.00 1395.20,0.00"/>
        <lane id="cBS1_cBS_1" index="1" speed="13.89" length="180.00" shape="1398.40,180.00 1398.40,0.00"/>
    </edge>
    <edge id="cBS1_m9" from="cBS1" to="m9" priority="4">
        <lane id="cBS1_m9_0" index="0" speed="13.89" length="109.60" shape="1404.80,180.00 1404.80,289.60"/>
        <lane id="cBS1_m9_1" index="1" speed="13.89" length="109.60" shape="1401.60,180.00 1401.60,289.60"/>
    </edge>
    <edge id="cBS_cBS1" from="cBS" to="cBS1" priority="4">
        <lane id="cBS_cBS1_0" index="0" speed="13.89" length="180.00" shape="1404.80,0.00 1404.80,180.00"/>
        <lane id="cBS_cBS1_1" index="1" speed="13.89" length="180.00" shape="1401.60,0.00 1401.60,180.00"/>
    </edge>
    <edge id="m0_m1" from="m0" to="m1" priority="6">
        <lane id="m0_m1_0" index="0" speed="13.89" length="285.61" shape="0.00,295.20 285.61,295.20"/>
        <lane id="m0_m1_1" index="1" speed="13.89" length="285.61" shape="0.00,298.40 285.61,298.40"/>
    </edge>
    <edge id="m10_m11" from="m10" to="m11" priority="6">
        <lane id="m10_m11_0" index="0" speed="13.89" length="172.90" shape="1527.10,295.20 1700.00,295.20"/>
        <lane id="m10_m11_1" index="1" speed="13.89" length="172.90" shape="1527.10,298.40 1700.00,298.40"/>
    </edge>
    <edge id="m10_m9" from="m10" to="m9" priority="6">
        <lane id="m10_m9_0" index="0" speed="13.89" length="111.37" shape="1521.77,308.00 1410.40,308.00"/>
        <lane id="m10_m9_1" index="1" speed="13.89" length="111.37" shape="1521.77,304.80 1410.40,304.80"/>
        <lane id="m10_m9_2" index="2" speed="13.89" length="111.37" shape="1521.77,301.60 1410.40,301.60"/>
    </edge>
    <edge id="m11_m10" from="m11" to="m10" priority="6">
        <lane id="m11_m10_0" index="0" speed="13.89" length="172.90" shape="1700.00,304.80 1527.10,304.80"/>
        <lane id="m11_m10_1" index="1" speed="13.89" length="172.90" shape="1700.00,301.60 1527.10,301.60"/>
    </edge>
    <edge id="m1_m0" from="m1" to="m0" priority="6">
        <lane id="m1_m0_0" index="0" speed="13.89" length="285.61" shape="285.61,304.80 0.00,304.80"/>
        <lane id="m1_m0_1" index="1" speed="13.89" length="285.61" shape="285.61,301.60 0.00,301.60"/>
    </edge>
    <edge id="m1_m2" from="m1" to="m2" priority="6">
        <lane id="m1_m2_0" index="0" speed="13.89" length="146.61" shape="299.39,292.00 446.00,292.00"/>
        <lane id="m1_m2_1" index="1" speed="13.89" length="146.61" shape="299.39,295.20 446.00,295.20"/>
        <lane id="m1_m2_2" index="2" speed="13.89" length="146.61" shape="299.39,298.40 446.00,298.40"/>
    </edge>
    <edge id="m1_r1" from="m1" to="r1" priority="2">
        <lane id="m1_r1_0" index="0" speed="13.89" length="203.54" shape="288.05,289.59 148.83,141.09"/>
    </edge>
    <edge id="m2_m1" from="m2" to="m1" priority="6">
        <lane id="m2_m1_0" index="0" speed="13.89" length="146.61" shape="446.00,304.80 299.39,304.80"/>
        <lane id="m2_m1_1" index="1" speed="13.89" length="146.61" shape="446.00,301.60 299.39,301.60"/>
    </edge>
    <edge id="m2_m3" from="m2" to="m3" priority="6">
        <lane id="m2_m3_0" index="0" speed="13.89" length="126.00" shape="454.00,295.20 580.00,295.20"/>
        <lane id="m2_m3_1" index="1" speed="13.89" length="126.00" shape="454.00,298.40 580.00,298.40"/>
    </edge>
    <edge id="m3_m2" from="m3" to="m2" priority="6">
        <lane id="m3_m2_0" index="0" speed="13.89" length="126.00" shape="580.00,304.80 454.00,304.80"/>
        <lane id="m3_m2_1" index="1" speed="13.89" length="126.00" shape="580.00,301.60 454.00,301.60"/>
    </edge>
    <edge id="m3_m4" from="m3" to="m4" priority="6">
        <lane id="m3_m4_0" index="0" speed="13.89" length="109.60" shape="580.00,295.20 689.60,295.20"/>
        <lane id="m3_m4_1" index="1" speed="13.89" length="109.60" shape="580.00,298.40 689.60,298.40"/>
    </edge>
    <edge id="m4_cAN1" from="m4" to="cAN1" priority="4">
        <lane id="m4_cAN1_0" index="0" speed="13.89" length="109.60" shape="704.80,310.40 704.80,420.00"/>
        <lane id="m4_cAN1_1" index="1" speed="13.89" length="109.60" shape="701.60,310.40 701.60,420.00"/>
    </edge>
    <edge id="m4_cAS1" from="m4" to="cAS1" priority="4">
        <lane id="m4_cAS1_0" index="0" speed="13.89" length="109.60" shape="695.20,289.60 695.20,180.00"/>
        <lane id="m4_cAS1_1" index="1" speed="13.89" length="109.60" shape="698.40,289.60 698.40,180.00"/>
    </edge>
    <edge id="m4_m3" from="m4" to="m3" priority="6">
        <lane id="m4_m3_0" index="0" speed="13.89" length="109.60" shape="689.60,304.80 580.00,304.80"/>
        <lane id="m4_m3_1" index="1" speed="13.89" length="109.60" shape="689.60,301.60 580.00,301.60"/>
    </edge>
    <edge id="m4_m5" from="m4" to="m5" priority="6">
        <lane id="m4_m5_0" index="0" speed="13.89" length="105.60" shape="710.40,295.20 816.00,295.20"/>
        <lane id="m4_m5_1" index="1" speed="13.89" length="105.60" shape="710.40,298.40 816.00,298.40"/>
    </edge>
    <edge id="m5_m4" from="m5" to="m4" priority="6">
        <lane id="m5_m4_0" index="0" speed="13.89" length="105.60" shape="816.00,304.80 710.40,304.80"/>
        <lane id="m5_m4_1" index="1" speed="13.89" length="105.60" shape="816.00,301.60 710.40,301.60"/>
    </edge>
    <edge id="m5_m6" from="m5" to="m6" priority="6">
        <lane id="m5_m6_0" index="0" speed="13.89" length="161.61" shape="824.00,295.20 985.61,295.20"/>
        <lane id="m5_m6_1" index="1" speed="13.89" length="161.61" shape="824.00,298.40 985.61,298.40"/>
    </edge>
    <edge id="m6_m5" from="m6" to="m5" priority="6">
        <lane id="m6_m5_0" index="0" speed="13.89" length="161.61" shape="985.61,308.00 824.00,308.00"/>
        <lane id="m6_m5_1" index="1" speed="13.89" length="161.61" shape="985.61,304.80 824.00,304.80"/>
        <lane id="m6_m5_2" index="2" speed="13.89" length="161.61" shape="985.61,301.60 824.00,301.60"/>
    </edge>
    <edge id="m6_m7" from="m6" to="m7" priority="6">
        <lane id="m6_m7_0" index="0" speed="13.89" length="136.00" shape="1010.00,292.00 1146.00,292.00"/>
        <lane id="m6_m7_1" index="1" speed="13.89" length="136.00" shape="1010.00,295.20 1146.00,295.20"/>
        <lane id="m6_m7_2" index="2" speed="13.89" length="136.00" shape="1010.00,298.40 1146.00,298.40"/>
    </edge>
    <edge id="m6_r3" from="m6" to="r3" priority="2">
        <lane id="m6_r3_0" index="0" speed="13.89" length="203.54" shape="988.05,289.59 848.83,141.09"/>
    </edge>
    <edge id="m7_m6" from="m7" to="m6" priority="6">
        <lane id="m7_m6_0" index="0" speed="13.89" length="136.00" shape="1146.00,304.80 1010.00,304.80"/>
        <lane id="m7_m6_1" index="1" speed="13.89" length="136.00" shape="1146.00,301.60 1010.00,301.60"/>
    </edge>
    <edge id="m7_m8" from="m7" to="m8" priority="6">
        <lane id="m7_m8_0" index="0" speed="13.89" length="122.00" shape="1154.00,295.20 1276.00,295.20"/>
        <lane id="m7_m8_1" index="1" speed="13.89" length="122.00" shape="1154.00,298.40 1276.00,298.40"/>
    </edge>
    <edge id="m8_m7" from="m8" to="m7" priority="6">
        <lane id="m8_m7_0" index="0" speed="13.89" length="122.00" shape="1276.00,304.80 1154.00,304.80"/>
        <lane id="m8_m7_1" index="1" speed="13.89" length="122.00" shape="1276.00,301.60 1154.00,301.60"/>
    </edge>
    <edge id="m8_m9" from="m8" to="m9" priority="6">
        <lane id="m8_m9_0" index="0" speed="13.89" length="105.60" shape="1284.00,295.20 1389.60,295.20"/>
        <lane id="m8_m9_1" index="1" speed="13.89" length="105.60" shape="1284.00,298.40 1389.60,298.40"/>
    </edge>
    <edge id="m9_cBN1" from="m9" to="cBN1" priority="4">
        <lane id="m9_cBN1_0" index="0" speed="13.89" length="106.40" shape="1404.80,313.60 1404.80,420.00"/>
        <lane id="m9_cBN1_1" index="1" speed="13.89" length="106.40" shape="1401.60,313.60 1401.60,420.00"/>
    </edge>
    <edge id="m9_cBS1" from="m9" to="cBS1" priority="4">
        <lane id="m9_cBS1_0" index="0" speed="13.89" length="109.60" shape="1395.20,289.60 1395.20,180.00"/>
        <lane id="m9_cBS1_1" index="1" speed="13.89" length="109.60" shape="1398.40,289.60 1398.40,180.00"/>
    </edge>
    <edge id="m9_m10" from="m9" to="m10" priority="6">
        <lane id="m9_m10_0" index="0" speed="13.89" length="111.37" shape="1410.40,295.20 1521.77,295.20"/>
        <lane id="m9_m10_1" index="1" speed="13.89" length="111.37" shape="1410.40,298.40 1521.77,298.40"/>
    </edge>
    <edge id="m9_m8" from="m9" to="m8" priority="6">
        <lane id="m9_m8_0" index="0" speed="13.89" length="105.60" shape="1389.60,308.00 1284.00,308.00"/>
        <lane id="m9_m8_1" index="1" speed="13.89" length="105.60" shape="1389.60,304.80 1284.00,304.80"/>
        <lane id="m9_m8_2" index="2" speed="13.89" length="105.60" shape="1389.60,301.60 1284.00,301.60"/>
    </edge>
    <edge id="r1_m1" from="r1" to="m1" priority="2">
        <lane id="r1_m1_0" index="0" speed="13.89" length="203.54" shape="151.17,138.91 290.38,287.40"/>
    </edge>
    <edge id="r2_m6" from="r2" to="m6" priority="2">
        <lane id="r2_m6_0" index="0" speed="13.89" length="205.16" shape="1148.83,461.09 1008.52,311.42"/>
    </edge>
    <edge id="r3_m6" from="r3" to="m6" priority="2">
        <lane id="r3_m6_0" index="0" speed="13.89" length="203.54" shape="851.17,138.91 990.38,287.40"/>
    </edge>
    <edge id="r4_m10" from="r4" to="m10" priority="2">
        <lane id="r4_m10_0" index="0" speed="13.89" length="194.48" shape="1648.76,461.01 1526.12,310.07"/>
    </edge>

    <tlLogic id="m4" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="25" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="m9" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyy"/>
        <phase duration="25" state="GGGgrrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="cAN" type="dead_end" x="700.00" y="600.00" incLanes="cAN1_cAN_0 cAN1_cAN_1" intLanes="" shape="700.00,600.00 706.40,600.00 700.00,600.00"/>
    <junction id="cAN1" type="priority" x="700.00" y="420.00" incLanes="cAN_cAN1_0 cAN_cAN1_1 m4_cAN1_0 m4_cAN1_1" intLanes=":cAN1_0_0 :cAN1_0_1 :cAN1_2_0 :cAN1_2_1" shape="693.60,420.00 706.40,420.00 693.60,420.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cAS" type="dead_end" x="700.00" y="0.00" incLanes="cAS1_cAS_0 cAS1_cAS_1" intLanes="" shape="700.00,0.00 693.60,0.00 700.00,0.00"/>
    <junction id="cAS1" type="priority" x="700.00" y="180.00" incLanes="m4_cAS1_0 m4_cAS1_1 cAS_cAS1_0 cAS_cAS1_1" intLanes=":cAS1_0_0 :cAS1_0_1 :cAS1_2_0 :cAS1_2_1" shape="693.60,180.00 706.40,180.00 693.60,180.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cBN" type="dead_end" x="1400.00" y="600.00" incLanes="cBN1_cBN_0 cBN1_cBN_1" intLanes="" shape="1400.00,600.00 1406.40,600.00 1400.00,600.00"/>
    <junction id="cBN1" type="priority" x="1400.00" y="420.00" incLanes="cBN_cBN1_0 cBN_cBN1_1 m9_cBN1_0 m9_cBN1_1" intLanes=":cBN1_0_0 :cBN1_0_1 :cBN1_2_0 :cBN1_2_1" shape="1393.60,420.00 1406.40,420.00 1393.60,420.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cBS" type="dead_end" x="1400.00" y="0.00" incLanes="cBS1_cBS_0 cBS1_cBS_1" intLanes="" shape="1400.00,0.00 1393.60,0.00 1400.00,0.00"/>
    <junction id="cBS1" type="priority" x="1400.00" y="180.00" incLanes="m9_cBS1_0 m9_cBS1_1 cBS_cBS1_0 cBS_cBS1_1" intLanes=":cBS1_0_0 :cBS1_0_1 :cBS1_2_0 :cBS1_2_1" shape="1393.60,180.00 1406.40,180.00 1393.60,180.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m0" type="dead_end" x="0.00" y="300.00" incLanes="m1_m0_0 m1_m0_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00"/>
    <junction id="m1" type="priority" x="300.00" y="300.00" incLanes="m2_m1_0 m2_m1_1 r1_m1_0 m0_m1_0 m0_m1_1" intLanes=":m1_0_0 :m1_0_1 :m1_8_0 :m1_3_0 :m1_4_0 :m1_5_0 :m1_6_0 :m1_6_1" shape="299.39,306.40 299.39,290.40 296.74,289.94 295.43,289.38 294.12,288.58 292.83,287.56 291.55,286.30 286.88,290.68 287.95,292.30 287.93,292.87 287.53,293.28 286.76,293.52 285.61,293.60 285.61,306.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="00000000" foes="00000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00010100" cont="0"/>
        <request index="7" response="00000000" foes="00010100" cont="0"/>
    </junction>
    <junction id="m10" type="priority" x="1520.00" y="300.00" incLanes="r4_m10_0 m11_m10_0 m11_m10_1 m9_m10_0 m9_m10_1" intLanes=":m10_0_0 :m10_1_0 :m10_2_0 :m10_2_1 :m10_4_0 :m10_4_1" shape="1524.88,311.08 1527.36,309.06 1526.37,307.58 1526.22,307.06 1526.29,306.70 1526.58,306.47 1527.10,306.40 1527.10,293.60 1521.77,293.60 1521.77,309.60 1522.96,309.76 1523.50,309.97 1524.00,310.26 1524.46,310.63">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="111100" foes="111100" cont="0"/>
        <request index="2" response="000000" foes="000010" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="m11" type="dead_end" x="1700.00" y="300.00" incLanes="m10_m11_0 m10_m11_1" intLanes="" shape="1700.00,300.00 1700.00,293.60 1700.00,300.00"/>
    <junction id="m2" type="priority" x="450.00" y="300.00" incLanes="m3_m2_0 m3_m2_1 m1_m2_0 m1_m2_1 m1_m2_2" intLanes=":m2_0_0 :m2_0_1 :m2_2_0 :m2_2_1" shape="454.00,306.40 454.00,293.60 450.97,292.77 449.03,291.23 447.79,290.64 446.00,290.40 446.00,306.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m3" type="priority" x="580.00" y="300.00" incLanes="m4_m3_0 m4_m3_1 m2_m3_0 m2_m3_1" intLanes=":m3_0_0 :m3_0_1 :m3_2_0 :m3_2_1" shape="580.00,306.40 580.00,293.60 580.00,306.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m4" type="traffic_light" x="700.00" y="300.00" incLanes="cAN1_m4_0 cAN1_m4_1 m5_m4_0 m5_m4_1 cAS1_m4_0 cAS1_m4_1 m3_m4_0 m3_m4_1" intLanes=":m4_0_0 :m4_1_0 :m4_1_1 :m4_16_0 :m4_4_0 :m4_5_0 :m4_5_1 :m4_17_0 :m4_8_0 :m4_9_0 :m4_9_1 :m4_18_0 :m4_12_0 :m4_13_0 :m4_13_1 :m4_19_0" shape="693.60,310.40 706.40,310.40 706.84,308.18 707.40,307.40 708.18,306.84 709.18,306.51 710.40,306.40 710.40,293.60 708.18,293.16 707.40,292.60 706.84,291.82 706.51,290.82 706.40,289.60 693.60,289.60 693.16,291.82 692.60,292.60 691.82,293.16 690.82,293.49 689.60,293.60 689.60,306.40 691.82,306.84 692.60,307.40 693.16,308.18 693.49,309.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="m5" type="priority" x="820.00" y="300.00" incLanes="m6_m5_0 m6_m5_1 m6_m5_2 m4_m5_0 m4_m5_1" intLanes=":m5_0_0 :m5_0_1 :m5_2_0 :m5_2_1" shape="824.00,309.60 824.00,293.60 816.00,293.60 816.00,306.40 819.03,307.23 820.97,308.77 822.21,309.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m6" type="priority" x="1000.00" y="300.00" incLanes="r2_m6_0 m7_m6_0 m7_m6_1 r3_m6_0 m5_m6_0 m5_m6_1" intLanes=":m6_0_0 :m6_1_0 :m6_2_0 :m6_3_0 :m6_3_1 :m6_11_0 :m6_6_0 :m6_7_0 :m6_8_0 :m6_9_0 :m6_9_1" shape="1007.35,312.52 1009.68,310.33 1008.08,308.15 1007.92,307.38 1008.19,306.84 1008.88,306.51 1010.00,306.40 1010.00,290.40 1005.43,290.29 1001.45,289.94 998.08,289.38 995.30,288.58 993.13,287.56 991.55,286.30 986.88,290.68 987.95,292.30 987.93,292.87 987.53,293.28 986.76,293.52 985.61,293.60 985.61,309.60 991.50,309.68 996.47,309.92 1000.55,310.33 1003.72,310.90 1005.99,311.63">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="11100111000" foes="11110111000" cont="0"/>
        <request index="2"  response="11000111000" foes="11000111000" cont="0"/>
        <request index="3"  response="00000000000" foes="00010000110" cont="0"/>
        <request index="4"  response="00000000000" foes="00010000110" cont="0"/>
        <request index="5"  response="11100000000" foes="11110000110" cont="1"/>
        <request index="6"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="7"  response="11000111010" foes="11000111010" cont="0"/>
        <request index="8"  response="00000000000" foes="00000100010" cont="0"/>
        <request index="9"  response="00000000000" foes="00010100110" cont="0"/>
        <request index="10" response="00000000000" foes="00010100110" cont="0"/>
    </junction>
    <junction id="m7" type="priority" x="1150.00" y="300.00" incLanes="m8_m7_0 m8_m7_1 m6_m7_0 m6_m7_1 m6_m7_2" intLanes=":m7_0_0 :m7_0_1 :m7_2_0 :m7_2_1" shape="1154.00,306.40 1154.00,293.60 1150.97,292.77 1149.03,291.23 1147.79,290.64 1146.00,290.40 1146.00,306.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m8" type="priority" x="1280.00" y="300.00" incLanes="m9_m8_0 m9_m8_1 m9_m8_2 m7_m8_0 m7_m8_1" intLanes=":m8_0_0 :m8_0_1 :m8_2_0 :m8_2_1" shape="1284.00,309.60 1284.00,293.60 1276.00,293.60 1276.00,306.40 1279.03,307.23 1280.97,308.77 1282.21,309.36">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m9" type="traffic_light" x="1400.00" y="300.00" incLanes="cBN1_m9_0 cBN1_m9_1 m10_m9_0 m10_m9_1 m10_m9_2 cBS1_m9_0 cBS1_m9_1 m8_m9_0 m8_m9_1" intLanes=":m9_0_0 :m9_1_0 :m9_1_1 :m9_17_0 :m9_4_0 :m9_5_0 :m9_5_1 :m9_5_2 :m9_18_0 :m9_9_0 :m9_10_0 :m9_10_1 :m9_19_0 :m9_13_0 :m9_14_0 :m9_14_1 :m9_20_0" shape="1393.60,313.60 1406.40,313.60 1406.84,311.38 1407.40,310.60 1408.18,310.04 1409.18,309.71 1410.40,309.60 1410.40,293.60 1408.18,293.16 1407.40,292.60 1406.84,291.82 1406.51,290.82 1406.40,289.60 1393.60,289.60 1393.16,291.82 1392.60,292.60 1391.82,293.16 1390.82,293.49 1389.60,293.60 1389.60,309.60 1391.82,310.04 1392.60,310.60 1393.16,311.38 1393.49,312.38">
        <request index="0"  response="00000000011100000" foes="00000000011100000" cont="0"/>
        <request index="1"  response="11110000111100000" foes="11111000111100000" cont="0"/>
        <request index="2"  response="11110000111100000" foes="11111000111100000" cont="0"/>
        <request index="3"  response="11100110111100000" foes="11100110111100000" cont="1"/>
        <request index="4"  response="00000000000000000" foes="00000110000000000" cont="0"/>
        <request index="5"  response="00000000000001000" foes="10001110000001111" cont="0"/>
        <request index="6"  response="00000000000001000" foes="10001110000001111" cont="0"/>
        <request index="7"  response="00001000000001000" foes="10001110000001111" cont="0"/>
        <request index="8"  response="01101000000001000" foes="01101110000001110" cont="1"/>
        <request index="9"  response="01100000000000000" foes="01100000000000000" cont="0"/>
        <request index="10" response="11100000111110000" foes="11100000111111000" cont="0"/>
        <request index="11" response="11100000111110000" foes="11100000111111000" cont="0"/>
        <request index="12" response="11100000111100110" foes="11100000111100110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00000000000000110" cont="0"/>
        <request index="14" response="00001000000000000" foes="00001111100001110" cont="0"/>
        <request index="15" response="00001000000001000" foes="00001111100001110" cont="0"/>
        <request index="16" response="00001000011101000" foes="00001110011101110" cont="1"/>
    </junction>
    <junction id="r1" type="dead_end" x="150.00" y="140.00" incLanes="m1_r1_0" intLanes="" shape="150.00,140.00 147.67,142.19 150.00,140.00"/>
    <junction id="r2" type="dead_end" x="1150.00" y="460.00" incLanes="" intLanes="" shape="1150.00,460.00 1147.67,462.19"/>
    <junction id="r3" type="dead_end" x="850.00" y="140.00" incLanes="m6_r3_0" intLanes="" shape="850.00,140.00 847.67,142.19 850.00,140.00"/>
    <junction id="r4" type="dead_end" x="1650.00" y="460.00" incLanes="" intLanes="" shape="1650.00,460.00 1647.52,462.02"/>

    <junction id=":m1_8_0" type="internal" x="298.31" y="300.69" incLanes=":m1_2_0 m0_m1_0 m0_m1_1" intLanes=":m1_4_0 :m1_5_0 :m1_6_0 :m1_6_1"/>
    <junction id=":m4_16_0" type="internal" x="699.11" y="305.44" incLanes=":m4_3_0 cAS1_m4_0 cAS1_m4_1" intLanes=":m4_5_0 :m4_5_1 :m4_7_0 :m4_8_0 :m4_9_0 :m4_9_1 :m4_13_0 :m4_13_1 :m4_15_0"/>
    <junction id=":m4_17_0" type="internal" x="705.44" y="300.89" incLanes=":m4_7_0 m3_m4_0 m3_m4_1" intLanes=":m4_1_0 :m4_1_1 :m4_3_0 :m4_9_0 :m4_9_1 :m4_11_0 :m4_12_0 :m4_13_0 :m4_13_1"/>
    <junction id=":m4_18_0" type="internal" x="700.89" y="294.56" incLanes=":m4_11_0 cAN1_m4_0 cAN1_m4_1" intLanes=":m4_0_0 :m4_1_0 :m4_1_1 :m4_5_0 :m4_5_1 :m4_7_0 :m4_13_0 :m4_13_1 :m4_15_0"/>
    <junction id=":m4_19_0" type="internal" x="694.56" y="299.11" incLanes=":m4_15_0 m5_m4_0 m5_m4_1" intLanes=":m4_1_0 :m4_1_1 :m4_3_0 :m4_4_0 :m4_5_0 :m4_5_1 :m4_9_0 :m4_9_1 :m4_11_0"/>
    <junction id=":m6_11_0" type="internal" x="1004.92" y="300.89" incLanes=":m6_5_0 m5_m6_0 m5_m6_1" intLanes=":m6_1_0 :m6_2_0 :m6_7_0 :m6_8_0 :m6_9_0 :m6_9_1"/>
    <junction id=":m9_17_0" type="internal" x="1399.11" y="307.34" incLanes=":m9_3_0 cBS1_m9_0 cBS1_m9_1" intLanes=":m9_5_0 :m9_5_1 :m9_5_2 :m9_8_0 :m9_9_0 :m9_10_0 :m9_10_1 :m9_14_0 :m9_14_1 :m9_16_0"/>
    <junction id=":m9_18_0" type="internal" x="1405.44" y="300.89" incLanes=":m9_8_0 m8_m9_0 m8_m9_1" intLanes=":m9_1_0 :m9_1_1 :m9_3_0 :m9_10_0 :m9_10_1 :m9_12_0 :m9_13_0 :m9_14_0 :m9_14_1"/>
    <junction id=":m9_19_0" type="internal" x="1400.89" y="294.56" incLanes=":m9_12_0 cBN1_m9_0 cBN1_m9_1" intLanes=":m9_0_0 :m9_1_0 :m9_1_1 :m9_5_0 :m9_5_1 :m9_5_2 :m9_8_0 :m9_14_0 :m9_14_1 :m9_16_0"/>
    <junction id=":m9_20_0" type="internal" x="1393.55" y="299.11" incLanes=":m9_16_0 m10_m9_0 m10_m9_1 m10_m9_2" intLanes=":m9_1_0 :m9_1_1 :m9_3_0 :m9_4_0 :m9_5_0 :m9_5_1 :m9_5_2 :m9_10_0 :m9_10_1 :m9_12_0"/>

    <connection from="cAN1_m4" to="m4_m3" fromLane="0" toLane="0" via=":m4_0_0" tl="m4" linkIndex="0" dir="r" state="o"/>
    <connection from="cAN1_m4" to="m4_cAS1" fromLane="0" toLane="0" via=":m4_1_0" tl="m4" linkIndex="1" dir="s" state="o"/>
    <connection from="cAN1_m4" to="m4_cAS1" fromLane="1" toLane="1" via=":m4_1_1" tl="m4" linkIndex="2" dir="s" state="o"/>
    <connection from="cAN1_m4" to="m4_m5" fromLane="1" toLane="1" via=":m4_3_0" tl="m4" linkIndex="3" dir="l" state="o"/>
    <connection from="cAN_cAN1" to="cAN1_m4" fromLane="0" toLane="0" via=":cAN1_0_0" dir="s" state="M"/>
    <connection from="cAN_cAN1" to="cAN1_m4" fromLane="1" toLane="1" via=":cAN1_0_1" dir="s" state="M"/>
    <connection from="cAS1_m4" to="m4_m5" fromLane="0" toLane="0" via=":m4_8_0" tl="m4" linkIndex="8" dir="r" state="o"/>
    <connection from="cAS1_m4" to="m4_cAN1" fromLane="0" toLane="0" via=":m4_9_0" tl="m4" linkIndex="9" dir="s" state="o"/>
    <connection from="cAS1_m4" to="m4_cAN1" fromLane="1" toLane="1" via=":m4_9_1" tl="m4" linkIndex="10" dir="s" state="o"/>
    <connection from="cAS1_m4" to="m4_m3" fromLane="1" toLane="1" via=":m4_11_0" tl="m4" linkIndex="11" dir="l" state="o"/>
    <connection from="cAS_cAS1" to="cAS1_m4" fromLane="0" toLane="0" via=":cAS1_2_0" dir="s" state="M"/>
    <connection from="cAS_cAS1" to="cAS1_m4" fromLane="1" toLane="1" via=":cAS1_2_1" dir="s" state="M"/>
    <connection from="cBN1_m9" to="m9_m8" fromLane="0" toLane="0" via=":m9_0_0" tl="m9" linkIndex="0" dir="r" state="o"/>
    <connection from="cBN1_m9" to="m9_cBS1" fromLane="0" toLane="0" via=":m9_1_0" tl="m9" linkIndex="1" dir="s" state="o"/>
    <connection from="cBN1_m9" to="m9_cBS1" fromLane="1" toLane="1" via=":m9_1_1" tl="m9" linkIndex="2" dir="s" state="o"/>
    <connection from="cBN1_m9" to="m9_m10" fromLane="1" toLane="1" via=":m9_3_0" tl="m9" linkIndex="3" dir="l" state="o"/>
    <connection from="cBN_cBN1" to="cBN1_m9" fromLane="0" toLane="0" via=":cBN1_0_0" dir="s" state="M"/>
    <connection from="cBN_cBN1" to="cBN1_m9" fromLane="1" toLane="1" via=":cBN1_0_1" dir="s" state="M"/>
    <connection from="cBS1_m9" to="m9_m10" fromLane="0" toLane="0" via=":m9_9_0" tl="m9" linkIndex="9" dir="r" state="o"/>
    <connection from="cBS1_m9" to="m9_cBN1" fromLane="0" toLane="0" via=":m9_10_0" tl="m9" linkIndex="10" dir="s" state="o"/>
    <connection from="cBS1_m9" to="m9_cBN1" fromLane="1" toLane="1" via=":m9_10_1" tl="m9" linkIndex="11" dir="s" state="o"/>
    <connection from="cBS1_m9" to="m9_m8" fromLane="1" toLane="2" via=":m9_12_0" tl="m9" linkIndex="12" dir="l" state="o"/>
    <connection from="cBS_cBS1" to="cBS1_m9" fromLane="0" toLane="0" via=":cBS1_2_0" dir="s" state="M"/>
    <connection from="cBS_cBS1" to="cBS1_m9" fromLane="1" toLane="1" via=":cBS1_2_1" dir="s" state="M"/>
    <connection from="m0_m1" to="m1_r1" fromLane="0" toLane="0" via=":m1_5_0" dir="r" state="M"/>
    <connection from="m0_m1" to="m1_m2" fromLane="0" toLane="1" via=":m1_6_0" dir="s" state="M"/>
    <connection from="m0_m1" to="m1_m2" fromLane="1" toLane="2" via=":m1_6_1" dir="s" state="M"/>
    <connection from="m10_m9" to="m9_cBN1" fromLane="0" toLane="0" via=":m9_4_0" tl="m9" linkIndex="4" dir="r" state="O"/>
    <connection from="m10_m9" to="m9_m8" fromLane="0" toLane="0" via=":m9_5_0" tl="m9" linkIndex="5" dir="s" state="O"/>
    <connection from="m10_m9" to="m9_m8" fromLane="1" toLane="1" via=":m9_5_1" tl="m9" linkIndex="6" dir="s" state="O"/>
    <connection from="m10_m9" to="m9_m8" fromLane="2" toLane="2" via=":m9_5_2" tl="m9" linkIndex="7" dir="s" state="O"/>
    <connection from="m10_m9" to="m9_cBS1" fromLane="2" toLane="1" via=":m9_8_0" tl="m9" linkIndex="8" dir="l" state="o"/>
    <connection from="m11_m10" to="m10_m9" fromLane="0" toLane="1" via=":m10_2_0" dir="s" state="M"/>
    <connection from="m11_m10" to="m10_m9" fromLane="1" toLane="2" via=":m10_2_1" dir="s" state="M"/>
    <connection from="m1_m2" to="m2_m3" fromLane="0" toLane="0" via=":m2_2_0" dir="s" state="M"/>
    <connection from="m1_m2" to="m2_m3" fromLane="1" toLane="1" via=":m2_2_1" dir="s" state="M"/>
    <connection from="m2_m1" to="m1_m0" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="m2_m1" to="m1_m0" fromLane="1" toLane="1" via=":m1_0_1" dir="s" state="M"/>
    <connection from="m2_m1" to="m1_r1" fromLane="1" toLane="0" via=":m1_2_0" dir="l" state="m"/>
    <connection from="m2_m3" to="m3_m4" fromLane="0" toLane="0" via=":m3_2_0" dir="s" state="M"/>
    <connection from="m2_m3" to="m3_m4" fromLane="1" toLane="1" via=":m3_2_1" dir="s" state="M"/>
    <connection from="m3_m2" to="m2_m1" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="m3_m2" to="m2_m1" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="m3_m4" to="m4_cAS1" fromLane="0" toLane="0" via=":m4_12_0" tl="m4" linkIndex="12" dir="r" state="O"/>
    <connection from="m3_m4" to="m4_m5" fromLane="0" toLane="0" via=":m4_13_0" tl="m4" linkIndex="13" dir="s" state="O"/>
    <connection from="m3_m4" to="m4_m5" fromLane="1" toLane="1" via=":m4_13_1" tl="m4" linkIndex="14" dir="s" state="O"/>
    <connection from="m3_m4" to="m4_cAN1" fromLane="1" toLane="1" via=":m4_15_0" tl="m4" linkIndex="15" dir="l" state="o"/>
    <connection from="m4_cAN1" to="cAN1_cAN" fromLane="0" toLane="0" via=":cAN1_2_0" dir="s" state="M"/>
    <connection from="m4_cAN1" to="cAN1_cAN" fromLane="1" toLane="1" via=":cAN1_2_1" dir="s" state="M"/>
    <connection from="m4_cAS1" to="cAS1_cAS" fromLane="0" toLane="0" via=":cAS1_0_0" dir="s" state="M"/>
    <connection from="m4_cAS1" to="cAS1_cAS" fromLane="1" toLane="1" via=":cAS1_0_1" dir="s" state="M"/>
    <connection from="m4_m3" to="m3_m2" fromLane="0" toLane="0" via=":m3_0_0" dir="s" state="M"/>
    <connection from="m4_m3" to="m3_m2" fromLane="1" toLane="1" via=":m3_0_1" dir="s" state="M"/>
    <connection from="m4_m5" to="m5_m6" fromLane="0" toLane="0" via=":m5_2_0" dir="s" state="M"/>
    <connection from="m4_m5" to="m5_m6" fromLane="1" toLane="1" via=":m5_2_1" dir="s" state="M"/>
    <connection from="m5_m4" to="m4_cAN1" fromLane="0" toLane="0" via=":m4_4_0" tl="m4" linkIndex="4" dir="r" state="O"/>
    <connection from="m5_m4" to="m4_m3" fromLane="0" toLane="0" via=":m4_5_0" tl="m4" linkIndex="5" dir="s" state="O"/>
    <connection from="m5_m4" to="m4_m3" fromLane="1" toLane="1" via=":m4_5_1" tl="m4" linkIndex="6" dir="s" state="O"/>
    <connection from="m5_m4" to="m4_cAS1" fromLane="1" toLane="1" via=":m4_7_0" tl="m4" linkIndex="7" dir="l" state="o"/>
    <connection from="m5_m6" to="m6_r3" fromLane="0" toLane="0" via=":m6_8_0" dir="r" state="M"/>
    <connection from="m5_m6" to="m6_m7" fromLane="0" toLane="1" via=":m6_9_0" dir="s" state="M"/>
    <connection from="m5_m6" to="m6_m7" fromLane="1" toLane="2" via=":m6_9_1" dir="s" state="M"/>
    <connection from="m6_m5" to="m5_m4" fromLane="0" toLane="0" via=":m5_0_0" dir="s" state="M"/>
    <connection from="m6_m5" to="m5_m4" fromLane="1" toLane="1" via=":m5_0_1" dir="s" state="M"/>
    <connection from="m6_m7" to="m7_m8" fromLane="0" toLane="0" via=":m7_2_0" dir="s" state="M"/>
    <connection from="m6_m7" to="m7_m8" fromLane="1" toLane="1" via=":m7_2_1" dir="s" state="M"/>
    <connection from="m7_m6" to="m6_m5" fromLane="0" toLane="1" via=":m6_3_0" dir="s" state="M"/>
    <connection from="m7_m6" to="m6_m5" fromLane="1" toLane="2" via=":m6_3_1" dir="s" state="M"/>
    <connection from="m7_m6" to="m6_r3" fromLane="1" toLane="0" via=":m6_5_0" dir="l" state="m"/>
    <connection from="m7_m8" to="m8_m9" fromLane="0" toLane="0" via=":m8_2_0" dir="s" state="M"/>
    <connection from="m7_m8" to="m8_m9" fromLane="1" toLane="1" via=":m8_2_1" dir="s" state="M"/>
    <connection from="m8_m7" to="m7_m6" fromLane="0" toLane="0" via=":m7_0_0" dir="s" state="M"/>
    <connection from="m8_m7" to="m7_m6" fromLane="1" toLane="1" via=":m7_0_1" dir="s" state="M"/>
    <connection from="m8_m9" to="m9_cBS1" fromLane="0" toLane="0" via=":m9_13_0" tl="m9" linkIndex="13" dir="r" state="O"/>
    <connection from="m8_m9" to="m9_m10" fromLane="0" toLane="0" via=":m9_14_0" tl="m9" linkIndex="14" dir="s" state="O"/>
    <connection from="m8_m9" to="m9_m10" fromLane="1" toLane="1" via=":m9_14_1" tl="m9" linkIndex="15" dir="s" state="O"/>
    <connection from="m8_m9" to="m9_cBN1" fromLane="1" toLane="1" via=":m9_16_0" tl="m9" linkIndex="16" dir="l" state="o"/>
    <connection from="m9_cBN1" to="cBN1_cBN" fromLane="0" toLane="0" via=":cBN1_2_0" dir="s" state="M"/>
    <connection from="m9_cBN1" to="cBN1_cBN" fromLane="1" toLane="1" via=":cBN1_2_1" dir="s" state="M"/>
    <connection from="m9_cBS1" to="cBS1_cBS" fromLane="0" toLane="0" via=":cBS1_0_0" dir="s" state="M"/>
    <connection from="m9_cBS1" to="cBS1_cBS" fromLane="1" toLane="1" via=":cBS1_0_1" dir="s" state="M"/>
    <connection from="m9_m10" to="m10_m11" fromLane="0" toLane="0" via=":m10_4_0" dir="s" state="M"/>
    <connection from="m9_m10" to="m10_m11" fromLane="1" toLane="1" via=":m10_4_1" dir="s" state="M"/>
    <connection from="m9_m8" to="m8_m7" fromLane="0" toLane="0" via=":m8_0_0" dir="s" state="M"/>
    <connection from="m9_m8" to="m8_m7" fromLane="1" toLane="1" via=":m8_0_1" dir="s" state="M"/>
    <connection from="r1_m1" to="m1_m2" fromLane="0" toLane="0" via=":m1_3_0" dir="r" state="M"/>
    <connection from="r1_m1" to="m1_m0" fromLane="0" toLane="1" via=":m1_4_0" dir="l" state="m"/>
    <connection from="r2_m6" to="m6_m5" fromLane="0" toLane="0" via=":m6_0_0" dir="r" state="M"/>
    <connection from="r2_m6" to="m6_r3" fromLane="0" toLane="0" via=":m6_1_0" dir="s" state="m"/>
    <connection from="r2_m6" to="m6_m7" fromLane="0" toLane="2" via=":m6_2_0" dir="l" state="m"/>
    <connection from="r3_m6" to="m6_m7" fromLane="0" toLane="0" via=":m6_6_0" dir="r" state="M"/>
    <connection from="r3_m6" to="m6_m5" fromLane="0" toLane="2" via=":m6_7_0" dir="l" state="m"/>
    <connection from="r4_m10" to="m10_m9" fromLane="0" toLane="0" via=":m10_0_0" dir="r" state="M"/>
    <connection from="r4_m10" to="m10_m11" fromLane="0" toLane="1" via=":m10_1_0" dir="l" state="m"/>

    <connection from=":cAN1_0" to="cAN1_m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cAN1_0" to="cAN1_m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cAN1_2" to="cAN1_cAN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cAN1_2" to="cAN1_cAN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cAS1_0" to="cAS1_cAS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cAS1_0" to="cAS1_cAS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cAS1_2" to="cAS1_m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cAS1_2" to="cAS1_m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cBN1_0" to="cBN1_m9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cBN1_0" to="cBN1_m9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cBN1_2" to="cBN1_cBN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cBN1_2" to="cBN1_cBN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cBS1_0" to="cBS1_cBS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cBS1_0" to="cBS1_cBS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cBS1_2" to="cBS1_m9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cBS1_2" to="cBS1_m9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m1_0" to="m1_m0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_0" to="m1_m0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m1_2" to="m1_r1" fromLane="0" toLane="0" via=":m1_8_0" dir="l" state="m"/>
    <connection from=":m1_8" to="m1_r1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":m1_3" to="m1_m2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m1_4" to="m1_m0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m1_5" to="m1_r1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m1_6" to="m1_m2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_6" to="m1_m2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m10_0" to="m10_m9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m10_1" to="m10_m11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m10_2" to="m10_m9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m10_2" to="m10_m9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m10_4" to="m10_m11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m10_4" to="m10_m11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="m2_m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="m2_m1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_2" to="m2_m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_2" to="m2_m3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3_0" to="m3_m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3_0" to="m3_m2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m3_2" to="m3_m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3_2" to="m3_m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_0" to="m4_m3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m4_1" to="m4_cAS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m4_1" to="m4_cAS1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_3" to="m4_m5" fromLane="0" toLane="1" via=":m4_16_0" dir="l" state="m"/>
    <connection from=":m4_16" to="m4_m5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m4_4" to="m4_cAN1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m4_5" to="m4_m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m4_5" to="m4_m3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_7" to="m4_cAS1" fromLane="0" toLane="1" via=":m4_17_0" dir="l" state="m"/>
    <connection from=":m4_17" to="m4_cAS1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m4_8" to="m4_m5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m4_9" to="m4_cAN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m4_9" to="m4_cAN1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_11" to="m4_m3" fromLane="0" toLane="1" via=":m4_18_0" dir="l" state="m"/>
    <connection from=":m4_18" to="m4_m3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m4_12" to="m4_cAS1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m4_13" to="m4_m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m4_13" to="m4_m5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m4_15" to="m4_cAN1" fromLane="0" toLane="1" via=":m4_19_0" dir="l" state="m"/>
    <connection from=":m4_19" to="m4_cAN1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m5_0" to="m5_m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m5_0" to="m5_m4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m5_2" to="m5_m6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m5_2" to="m5_m6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m6_0" to="m6_m5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m6_1" to="m6_r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m6_2" to="m6_m7" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m6_3" to="m6_m5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m6_3" to="m6_m5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m6_5" to="m6_r3" fromLane="0" toLane="0" via=":m6_11_0" dir="l" state="m"/>
    <connection from=":m6_11" to="m6_r3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":m6_6" to="m6_m7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m6_7" to="m6_m5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m6_8" to="m6_r3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m6_9" to="m6_m7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m6_9" to="m6_m7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m7_0" to="m7_m6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m7_0" to="m7_m6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m7_2" to="m7_m8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m7_2" to="m7_m8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m8_0" to="m8_m7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m8_0" to="m8_m7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m8_2" to="m8_m9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m8_2" to="m8_m9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m9_0" to="m9_m8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m9_1" to="m9_cBS1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m9_1" to="m9_cBS1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m9_3" to="m9_m10" fromLane="0" toLane="1" via=":m9_17_0" dir="l" state="m"/>
    <connection from=":m9_17" to="m9_m10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m9_4" to="m9_cBN1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m9_5" to="m9_m8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m9_5" to="m9_m8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m9_5" to="m9_m8" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m9_8" to="m9_cBS1" fromLane="0" toLane="1" via=":m9_18_0" dir="l" state="m"/>
    <connection from=":m9_18" to="m9_cBS1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":m9_9" to="m9_m10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m9_10" to="m9_cBN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m9_10" to="m9_cBN1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m9_12" to="m9_m8" fromLane="0" toLane="2" via=":m9_19_0" dir="l" state="m"/>
    <connection from=":m9_19" to="m9_m8" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m9_13" to="m9_cBS1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m9_14" to="m9_m10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m9_14" to="m9_m10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m9_16" to="m9_cBN1" fromLane="0" toLane="1" via=":m9_20_0" dir="l" state="m"/>
    <connection from=":m9_20" to="m9_cBN1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
