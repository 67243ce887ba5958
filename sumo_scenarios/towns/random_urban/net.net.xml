<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="990.00,1210.00" convBoundary="0.00,0.00,1650.00,1980.00" origBoundary="-990.00,-1210.00,660.00,770.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="6.51" length="9.03" shape="988.40,1217.20 988.05,1214.75 987.00,1213.00 985.25,1211.95 982.80,1211.60"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="14.40" shape="988.40,1217.20 988.40,1202.80"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="8.00" length="4.07" shape="988.40,1217.20 988.95,1213.35 989.04,1213.20"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="8.00" length="10.13" shape="989.04,1213.20 990.60,1210.60 993.35,1208.95 997.20,1208.40"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="6.51" length="9.03" shape="997.20,1211.60 994.75,1211.95 993.00,1213.00 991.95,1214.75 991.60,1217.20"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="14.40" shape="997.20,1211.60 982.80,1211.60"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="8.00" length="4.07" shape="997.20,1211.60 993.35,1211.05 993.20,1210.96"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="8.00" length="10.13" shape="993.20,1210.96 990.60,1209.40 988.95,1206.65 988.40,1202.80"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="6.51" length="9.03" shape="991.60,1202.80 991.95,1205.25 993.00,1207.00 994.75,1208.05 997.20,1208.40"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="13.89" length="14.40" shape="991.60,1202.80 991.60,1217.20"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="8.00" length="4.07" shape="991.60,1202.80 991.05,1206.65 990.96,1206.80"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" speed="8.00" length="10.13" shape="990.96,1206.80 989.40,1209.40 986.65,1211.05 982.80,1211.60"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="6.51" length="9.03" shape="982.80,1208.40 985.25,1208.05 987.00,1207.00 988.05,1205.25 988.40,1202.80"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="13.89" length="14.40" shape="982.80,1208.40 997.20,1208.40"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="8.00" length="4.07" shape="982.80,1208.40 986.65,1208.95 986.80,1209.04"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="8.00" length="10.13" shape="986.80,1209.04 989.40,1210.60 991.05,1213.35 991.60,1217.20"/>
    </edge>
    <edge id=":1094_0" function="internal">
        <lane id=":1094_0_0" index="0" speed="6.08" length="7.74" shape="883.20,771.60 881.10,771.30 879.60,770.40 878.70,768.90 878.40,766.80"/>
    </edge>
    <edge id=":1094_1" function="internal">
        <lane id=":1094_1_0" index="0" speed="3.90" length="2.58" shape="881.60,766.80 881.70,767.50 882.00,768.00 882.50,768.30 883.20,768.40"/>
    </edge>
    <edge id=":1104_0" function="internal">
        <lane id=":1104_0_0" index="0" speed="6.51" length="9.03" shape="988.40,667.20 988.05,664.75 987.00,663.00 985.25,661.95 982.80,661.60"/>
    </edge>
    <edge id=":1104_1" function="internal">
        <lane id=":1104_1_0" index="0" speed="8.00" length="14.19" shape="988.40,667.20 988.95,663.35 990.60,660.60 993.35,658.95 997.20,658.40"/>
    </edge>
    <edge id=":1104_2" function="internal">
        <lane id=":1104_2_0" index="0" speed="6.51" length="9.03" shape="997.20,661.60 994.75,661.95 993.00,663.00 991.95,664.75 991.60,667.20"/>
    </edge>
    <edge id=":1104_3" function="internal">
        <lane id=":1104_3_0" index="0" speed="13.89" length="14.40" shape="997.20,661.60 982.80,661.60"/>
    </edge>
    <edge id=":1104_4" function="internal">
        <lane id=":1104_4_0" index="0" speed="13.89" length="14.40" shape="982.80,658.40 997.20,658.40"/>
    </edge>
    <edge id=":1104_5" function="internal">
        <lane id=":1104_5_0" index="0" speed="8.00" length="4.07" shape="982.80,658.40 986.65,658.95 986.80,659.04"/>
    </edge>
    <edge id=":1104_6" function="internal">
        <lane id=":1104_6_0" index="0" speed="8.00" length="10.13" shape="986.80,659.04 989.40,660.60 991.05,663.35 991.60,667.20"/>
    </edge>
    <edge id=":1110_0" function="internal">
        <lane id=":1110_0_0" index="0" speed="13.89" length="14.40" shape="1107.20,771.60 1092.80,771.60"/>
    </edge>
    <edge id=":1110_1" function="internal">
        <lane id=":1110_1_0" index="0" speed="8.00" length="4.07" shape="1107.20,771.60 1103.35,771.05 1103.20,770.96"/>
    </edge>
    <edge id=":1110_6" function="internal">
        <lane id=":1110_6_0" index="0" speed="8.00" length="10.13" shape="1103.20,770.96 1100.60,769.40 1098.95,766.65 1098.40,762.80"/>
    </edge>
    <edge id=":1110_2" function="internal">
        <lane id=":1110_2_0" index="0" speed="6.51" length="9.03" shape="1101.60,762.80 1101.95,765.25 1103.00,767.00 1104.75,768.05 1107.20,768.40"/>
    </edge>
    <edge id=":1110_3" function="internal">
        <lane id=":1110_3_0" index="0" speed="8.00" length="14.19" shape="1101.60,762.80 1101.05,766.65 1099.40,769.40 1096.65,771.05 1092.80,771.60"/>
    </edge>
    <edge id=":1110_4" function="internal">
        <lane id=":1110_4_0" index="0" speed="6.51" length="9.03" shape="1092.80,768.40 1095.25,768.05 1097.00,767.00 1098.05,765.25 1098.40,762.80"/>
    </edge>
    <edge id=":1110_5" function="internal">
        <lane id=":1110_5_0" index="0" speed="13.89" length="14.40" shape="1092.80,768.40 1107.20,768.40"/>
    </edge>
    <edge id=":1229_0" function="internal">
        <lane id=":1229_0_0" index="0" speed="13.89" length="14.40" shape="878.40,1657.20 878.40,1642.80"/>
    </edge>
    <edge id=":1229_1" function="internal">
        <lane id=":1229_1_0" index="0" speed="8.00" length="4.07" shape="878.40,1657.20 878.95,1653.35 879.04,1653.20"/>
    </edge>
    <edge id=":1229_6" function="internal">
        <lane id=":1229_6_0" index="0" speed="8.00" length="10.13" shape="879.04,1653.20 880.60,1650.60 883.35,1648.95 887.20,1648.40"/>
    </edge>
    <edge id=":1229_2" function="internal">
        <lane id=":1229_2_0" index="0" speed="6.51" length="9.03" shape="887.20,1651.60 884.75,1651.95 883.00,1653.00 881.95,1654.75 881.60,1657.20"/>
    </edge>
    <edge id=":1229_3" function="internal">
        <lane id=":1229_3_0" index="0" speed="8.00" length="14.19" shape="887.20,1651.60 883.35,1651.05 880.60,1649.40 878.95,1646.65 878.40,1642.80"/>
    </edge>
    <edge id=":1229_4" function="internal">
        <lane id=":1229_4_0" index="0" speed="6.51" length="9.03" shape="881.60,1642.80 881.95,1645.25 883.00,1647.00 884.75,1648.05 887.20,1648.40"/>
    </edge>
    <edge id=":1229_5" function="internal">
        <lane id=":1229_5_0" index="0" speed="13.89" length="14.40" shape="881.60,1642.80 881.60,1657.20"/>
    </edge>
    <edge id=":143_0" function="internal">
        <lane id=":143_0_0" index="0" speed="13.89" length="14.40" shape="887.20,1321.60 872.80,1321.60"/>
    </edge>
    <edge id=":143_1" function="internal">
        <lane id=":143_1_0" index="0" speed="8.00" length="4.07" shape="887.20,1321.60 883.35,1321.05 883.20,1320.96"/>
    </edge>
    <edge id=":143_6" function="internal">
        <lane id=":143_6_0" index="0" speed="8.00" length="10.13" shape="883.20,1320.96 880.60,1319.40 878.95,1316.65 878.40,1312.80"/>
    </edge>
    <edge id=":143_2" function="internal">
        <lane id=":143_2_0" index="0" speed="6.51" length="9.03" shape="881.60,1312.80 881.95,1315.25 883.00,1317.00 884.75,1318.05 887.20,1318.40"/>
    </edge>
    <edge id=":143_3" function="internal">
        <lane id=":143_3_0" index="0" speed="8.00" length="14.19" shape="881.60,1312.80 881.05,1316.65 879.40,1319.40 876.65,1321.05 872.80,1321.60"/>
    </edge>
    <edge id=":143_4" function="internal">
        <lane id=":143_4_0" index="0" speed="6.51" length="9.03" shape="872.80,1318.40 875.25,1318.05 877.00,1317.00 878.05,1315.25 878.40,1312.80"/>
    </edge>
    <edge id=":143_5" function="internal">
        <lane id=":143_5_0" index="0" speed="13.89" length="14.40" shape="872.80,1318.40 887.20,1318.40"/>
    </edge>
    <edge id=":1448_0" function="internal">
        <lane id=":1448_0_0" index="0" speed="6.51" length="9.03" shape="1318.40,1217.20 1318.05,1214.75 1317.00,1213.00 1315.25,1211.95 1312.80,1211.60"/>
    </edge>
    <edge id=":1448_1" function="internal">
        <lane id=":1448_1_0" index="0" speed="8.00" length="14.19" shape="1318.40,1217.20 1318.95,1213.35 1320.60,1210.60 1323.35,1208.95 1327.20,1208.40"/>
    </edge>
    <edge id=":1448_2" function="internal">
        <lane id=":1448_2_0" index="0" speed="6.51" length="9.03" shape="1327.20,1211.60 1324.75,1211.95 1323.00,1213.00 1321.95,1214.75 1321.60,1217.20"/>
    </edge>
    <edge id=":1448_3" function="internal">
        <lane id=":1448_3_0" index="0" speed="13.89" length="14.40" shape="1327.20,1211.60 1312.80,1211.60"/>
    </edge>
    <edge id=":1448_4" function="internal">
        <lane id=":1448_4_0" index="0" speed="13.89" length="14.40" shape="1312.80,1208.40 1327.20,1208.40"/>
    </edge>
    <edge id=":1448_5" function="internal">
        <lane id=":1448_5_0" index="0" speed="8.00" length="4.07" shape="1312.80,1208.40 1316.65,1208.95 1316.80,1209.04"/>
    </edge>
    <edge id=":1448_6" function="internal">
        <lane id=":1448_6_0" index="0" speed="8.00" length="10.13" shape="1316.80,1209.04 1319.40,1210.60 1321.05,1213.35 1321.60,1217.20"/>
    </edge>
    <edge id=":1453_0" function="internal">
        <lane id=":1453_0_0" index="0" speed="13.89" length="14.40" shape="1327.20,1321.60 1312.80,1321.60"/>
    </edge>
    <edge id=":1453_1" function="internal">
        <lane id=":1453_1_0" index="0" speed="8.00" length="4.07" shape="1327.20,1321.60 1323.35,1321.05 1323.20,1320.96"/>
    </edge>
    <edge id=":1453_6" function="internal">
        <lane id=":1453_6_0" index="0" speed="8.00" length="10.13" shape="1323.20,1320.96 1320.60,1319.40 1318.95,1316.65 1318.40,1312.80"/>
    </edge>
    <edge id=":1453_2" function="internal">
        <lane id=":1453_2_0" index="0" speed="6.51" length="9.03" shape="1321.60,1312.80 1321.95,1315.25 1323.00,1317.00 1324.75,1318.05 1327.20,1318.40"/>
    </edge>
    <edge id=":1453_3" function="internal">
        <lane id=":1453_3_0" index="0" speed="8.00" length="14.19" shape="1321.60,1312.80 1321.05,1316.65 1319.40,1319.40 1316.65,1321.05 1312.80,1321.60"/>
    </edge>
    <edge id=":1453_4" function="internal">
        <lane id=":1453_4_0" index="0" speed="6.51" length="9.03" shape="1312.80,1318.40 1315.25,1318.05 1317.00,1317.00 1318.05,1315.25 1318.40,1312.80"/>
    </edge>
    <edge id=":1453_5" function="internal">
        <lane id=":1453_5_0" index="0" speed="13.89" length="14.40" shape="1312.80,1318.40 1327.20,1318.40"/>
    </edge>
    <edge id=":1467_0" function="internal">
        <lane id=":1467_0_0" index="0" speed="13.89" length="14.40" shape="667.20,1211.60 652.80,1211.60"/>
    </edge>
    <edge id=":1467_1" function="internal">
        <lane id=":1467_1_0" index="0" speed="8.00" length="4.07" shape="667.20,1211.60 663.35,1211.05 663.20,1210.96"/>
    </edge>
    <edge id=":1467_6" function="internal">
        <lane id=":1467_6_0" index="0" speed="8.00" length="10.13" shape="663.20,1210.96 660.60,1209.40 658.95,1206.65 658.40,1202.80"/>
    </edge>
    <edge id=":1467_2" function="internal">
        <lane id=":1467_2_0" index="0" speed="6.51" length="9.03" shape="661.60,1202.80 661.95,1205.25 663.00,1207.00 664.75,1208.05 667.20,1208.40"/>
    </edge>
    <edge id=":1467_3" function="internal">
        <lane id=":1467_3_0" index="0" speed="8.00" length="14.19" shape="661.60,1202.80 661.05,1206.65 659.40,1209.40 656.65,1211.05 652.80,1211.60"/>
    </edge>
    <edge id=":1467_4" function="internal">
        <lane id=":1467_4_0" index="0" speed="6.51" length="9.03" shape="652.80,1208.40 655.25,1208.05 657.00,1207.00 658.05,1205.25 658.40,1202.80"/>
    </edge>
    <edge id=":1467_5" function="internal">
        <lane id=":1467_5_0" index="0" speed="13.89" length="14.40" shape="652.80,1208.40 667.20,1208.40"/>
    </edge>
    <edge id=":1471_0" function="internal">
        <lane id=":1471_0_0" index="0" speed="6.51" length="9.03" shape="878.40,667.20 878.05,664.75 877.00,663.00 875.25,661.95 872.80,661.60"/>
    </edge>
    <edge id=":1471_1" function="internal">
        <lane id=":1471_1_0" index="0" speed="13.89" length="14.40" shape="878.40,667.20 878.40,652.80"/>
    </edge>
    <edge id=":1471_2" function="internal">
        <lane id=":1471_2_0" index="0" speed="8.00" length="4.07" shape="878.40,667.20 878.95,663.35 879.04,663.20"/>
    </edge>
    <edge id=":1471_12" function="internal">
        <lane id=":1471_12_0" index="0" speed="8.00" length="10.13" shape="879.04,663.20 880.60,660.60 883.35,658.95 887.20,658.40"/>
    </edge>
    <edge id=":1471_3" function="internal">
        <lane id=":1471_3_0" index="0" speed="6.51" length="9.03" shape="887.20,661.60 884.75,661.95 883.00,663.00 881.95,664.75 881.60,667.20"/>
    </edge>
    <edge id=":1471_4" function="internal">
        <lane id=":1471_4_0" index="0" speed="13.89" length="14.40" shape="887.20,661.60 872.80,661.60"/>
    </edge>
    <edge id=":1471_5" function="internal">
        <lane id=":1471_5_0" index="0" speed="8.00" length="4.07" shape="887.20,661.60 883.35,661.05 883.20,660.96"/>
    </edge>
    <edge id=":1471_13" function="internal">
        <lane id=":1471_13_0" index="0" speed="8.00" length="10.13" shape="883.20,660.96 880.60,659.40 878.95,656.65 878.40,652.80"/>
    </edge>
    <edge id=":1471_6" function="internal">
        <lane id=":1471_6_0" index="0" speed="6.51" length="9.03" shape="881.60,652.80 881.95,655.25 883.00,657.00 884.75,658.05 887.20,658.40"/>
    </edge>
    <edge id=":1471_7" function="internal">
        <lane id=":1471_7_0" index="0" speed="13.89" length="14.40" shape="881.60,652.80 881.60,667.20"/>
    </edge>
    <edge id=":1471_8" function="internal">
        <lane id=":1471_8_0" index="0" speed="8.00" length="4.07" shape="881.60,652.80 881.05,656.65 880.96,656.80"/>
    </edge>
    <edge id=":1471_14" function="internal">
        <lane id=":1471_14_0" index="0" speed="8.00" length="10.13" shape="880.96,656.80 879.40,659.40 876.65,661.05 872.80,661.60"/>
    </edge>
    <edge id=":1471_9" function="internal">
        <lane id=":1471_9_0" index="0" speed="6.51" length="9.03" shape="872.80,658.40 875.25,658.05 877.00,657.00 878.05,655.25 878.40,652.80"/>
    </edge>
    <edge id=":1471_10" function="internal">
        <lane id=":1471_10_0" index="0" speed="13.89" length="14.40" shape="872.80,658.40 887.20,658.40"/>
    </edge>
    <edge id=":1471_11" function="internal">
        <lane id=":1471_11_0" index="0" speed="8.00" length="4.07" shape="872.80,658.40 876.65,658.95 876.80,659.04"/>
    </edge>
    <edge id=":1471_15" function="internal">
        <lane id=":1471_15_0" index="0" speed="8.00" length="10.13" shape="876.80,659.04 879.40,660.60 881.05,663.35 881.60,667.20"/>
    </edge>
    <edge id=":1484_0" function="internal">
        <lane id=":1484_0_0" index="0" speed="6.51" length="9.03" shape="658.40,1107.20 658.05,1104.75 657.00,1103.00 655.25,1101.95 652.80,1101.60"/>
    </edge>
    <edge id=":1484_1" function="internal">
        <lane id=":1484_1_0" index="0" speed="13.89" length="14.40" shape="658.40,1107.20 658.40,1092.80"/>
    </edge>
    <edge id=":1484_2" function="internal">
        <lane id=":1484_2_0" index="0" speed="8.00" length="4.07" shape="658.40,1107.20 658.95,1103.35 659.04,1103.20"/>
    </edge>
    <edge id=":1484_12" function="internal">
        <lane id=":1484_12_0" index="0" speed="8.00" length="10.13" shape="659.04,1103.20 660.60,1100.60 663.35,1098.95 667.20,1098.40"/>
    </edge>
    <edge id=":1484_3" function="internal">
        <lane id=":1484_3_0" index="0" speed="6.51" length="9.03" shape="667.20,1101.60 664.75,1101.95 663.00,1103.00 661.95,1104.75 661.60,1107.20"/>
    </edge>
    <edge id=":1484_4" function="internal">
        <lane id=":1484_4_0" index="0" speed="13.89" length="14.40" shape="667.20,1101.60 652.80,1101.60"/>
    </edge>
    <edge id=":1484_5" function="internal">
        <lane id=":1484_5_0" index="0" speed="8.00" length="4.07" shape="667.20,1101.60 663.35,1101.05 663.20,1100.96"/>
    </edge>
    <edge id=":1484_13" function="internal">
        <lane id=":1484_13_0" index="0" speed="8.00" length="10.13" shape="663.20,1100.96 660.60,1099.40 658.95,1096.65 658.40,1092.80"/>
    </edge>
    <edge id=":1484_6" function="internal">
        <lane id=":1484_6_0" index="0" speed="6.51" length="9.03" shape="661.60,1092.80 661.95,1095.25 663.00,1097.00 664.75,1098.05 667.20,1098.40"/>
    </edge>
    <edge id=":1484_7" function="internal">
        <lane id=":1484_7_0" index="0" speed="13.89" length="14.40" shape="661.60,1092.80 661.60,1107.20"/>
    </edge>
    <edge id=":1484_8" function="internal">
        <lane id=":1484_8_0" index="0" speed="8.00" length="4.07" shape="661.60,1092.80 661.05,1096.65 660.96,1096.80"/>
    </edge>
    <edge id=":1484_14" function="internal">
        <lane id=":1484_14_0" index="0" speed="8.00" length="10.13" shape="660.96,1096.80 659.40,1099.40 656.65,1101.05 652.80,1101.60"/>
    </edge>
    <edge id=":1484_9" function="internal">
        <lane id=":1484_9_0" index="0" speed="6.51" length="9.03" shape="652.80,1098.40 655.25,1098.05 657.00,1097.00 658.05,1095.25 658.40,1092.80"/>
    </edge>
    <edge id=":1484_10" function="internal">
        <lane id=":1484_10_0" index="0" speed="13.89" length="14.40" shape="652.80,1098.40 667.20,1098.40"/>
    </edge>
    <edge id=":1484_11" function="internal">
        <lane id=":1484_11_0" index="0" speed="8.00" length="4.07" shape="652.80,1098.40 656.65,1098.95 656.80,1099.04"/>
    </edge>
    <edge id=":1484_15" function="internal">
        <lane id=":1484_15_0" index="0" speed="8.00" length="10.13" shape="656.80,1099.04 659.40,1100.60 661.05,1103.35 661.60,1107.20"/>
    </edge>
    <edge id=":1503_0" function="internal">
        <lane id=":1503_0_0" index="0" speed="6.51" length="9.03" shape="548.40,1217.20 548.05,1214.75 547.00,1213.00 545.25,1211.95 542.80,1211.60"/>
    </edge>
    <edge id=":1503_1" function="internal">
        <lane id=":1503_1_0" index="0" speed="13.89" length="14.40" shape="548.40,1217.20 548.40,1202.80"/>
    </edge>
    <edge id=":1503_2" function="internal">
        <lane id=":1503_2_0" index="0" speed="8.00" length="4.07" shape="548.40,1217.20 548.95,1213.35 549.04,1213.20"/>
    </edge>
    <edge id=":1503_12" function="internal">
        <lane id=":1503_12_0" index="0" speed="8.00" length="10.13" shape="549.04,1213.20 550.60,1210.60 553.35,1208.95 557.20,1208.40"/>
    </edge>
    <edge id=":1503_3" function="internal">
        <lane id=":1503_3_0" index="0" speed="6.51" length="9.03" shape="557.20,1211.60 554.75,1211.95 553.00,1213.00 551.95,1214.75 551.60,1217.20"/>
    </edge>
    <edge id=":1503_4" function="internal">
        <lane id=":1503_4_0" index="0" speed="13.89" length="14.40" shape="557.20,1211.60 542.80,1211.60"/>
    </edge>
    <edge id=":1503_5" function="internal">
        <lane id=":1503_5_0" index="0" speed="8.00" length="4.07" shape="557.20,1211.60 553.35,1211.05 553.20,1210.96"/>
    </edge>
    <edge id=":1503_13" function="internal">
        <lane id=":1503_13_0" index="0" speed="8.00" length="10.13" shape="553.20,1210.96 550.60,1209.40 548.95,1206.65 548.40,1202.80"/>
    </edge>
    <edge id=":1503_6" function="internal">
        <lane id=":1503_6_0" index="0" speed="6.51" length="9.03" shape="551.60,1202.80 551.95,1205.25 553.00,1207.00 554.75,1208.05 557.20,1208.40"/>
    </edge>
    <edge id=":1503_7" function="internal">
        <lane id=":1503_7_0" index="0" speed="13.89" length="14.40" shape="551.60,1202.80 551.60,1217.20"/>
    </edge>
    <edge id=":1503_8" function="internal">
        <lane id=":1503_8_0" index="0" speed="8.00" length="4.07" shape="551.60,1202.80 551.05,1206.65 550.96,1206.80"/>
    </edge>
    <edge id=":1503_14" function="internal">
        <lane id=":1503_14_0" index="0" speed="8.00" length="10.13" shape="550.96,1206.80 549.40,1209.40 546.65,1211.05 542.80,1211.60"/>
    </edge>
    <edge id=":1503_9" function="internal">
        <lane id=":1503_9_0" index="0" speed="6.51" length="9.03" shape="542.80,1208.40 545.25,1208.05 547.00,1207.00 548.05,1205.25 548.40,1202.80"/>
    </edge>
    <edge id=":1503_10" function="internal">
        <lane id=":1503_10_0" index="0" speed="13.89" length="14.40" shape="542.80,1208.40 557.20,1208.40"/>
    </edge>
    <edge id=":1503_11" function="internal">
        <lane id=":1503_11_0" index="0" speed="8.00" length="4.07" shape="542.80,1208.40 546.65,1208.95 546.80,1209.04"/>
    </edge>
    <edge id=":1503_15" function="internal">
        <lane id=":1503_15_0" index="0" speed="8.00" length="10.13" shape="546.80,1209.04 549.40,1210.60 551.05,1213.35 551.60,1217.20"/>
    </edge>
    <edge id=":151_0" function="internal">
        <lane id=":151_0_0" index="0" speed="6.51" length="9.03" shape="1208.40,1217.20 1208.05,1214.75 1207.00,1213.00 1205.25,1211.95 1202.80,1211.60"/>
    </edge>
    <edge id=":151_1" function="internal">
        <lane id=":151_1_0" index="0" speed="8.00" length="14.19" shape="1208.40,1217.20 1208.95,1213.35 1210.60,1210.60 1213.35,1208.95 1217.20,1208.40"/>
    </edge>
    <edge id=":151_2" function="internal">
        <lane id=":151_2_0" index="0" speed="6.51" length="9.03" shape="1217.20,1211.60 1214.75,1211.95 1213.00,1213.00 1211.95,1214.75 1211.60,1217.20"/>
    </edge>
    <edge id=":151_3" function="internal">
        <lane id=":151_3_0" index="0" speed="13.89" length="14.40" shape="1217.20,1211.60 1202.80,1211.60"/>
    </edge>
    <edge id=":151_4" function="internal">
        <lane id=":151_4_0" index="0" speed="13.89" length="14.40" shape="1202.80,1208.40 1217.20,1208.40"/>
    </edge>
    <edge id=":151_5" function="internal">
        <lane id=":151_5_0" index="0" speed="8.00" length="4.07" shape="1202.80,1208.40 1206.65,1208.95 1206.80,1209.04"/>
    </edge>
    <edge id=":151_6" function="internal">
        <lane id=":151_6_0" index="0" speed="8.00" length="10.13" shape="1206.80,1209.04 1209.40,1210.60 1211.05,1213.35 1211.60,1217.20"/>
    </edge>
    <edge id=":153_0" function="internal">
        <lane id=":153_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1327.20 1098.05,1324.75 1097.00,1323.00 1095.25,1321.95 1092.80,1321.60"/>
    </edge>
    <edge id=":153_1" function="internal">
        <lane id=":153_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1327.20 1098.40,1312.80"/>
    </edge>
    <edge id=":153_2" function="internal">
        <lane id=":153_2_0" index="0" speed="8.00" length="4.07" shape="1098.40,1327.20 1098.95,1323.35 1099.04,1323.20"/>
    </edge>
    <edge id=":153_12" function="internal">
        <lane id=":153_12_0" index="0" speed="8.00" length="10.13" shape="1099.04,1323.20 1100.60,1320.60 1103.35,1318.95 1107.20,1318.40"/>
    </edge>
    <edge id=":153_3" function="internal">
        <lane id=":153_3_0" index="0" speed="6.51" length="9.03" shape="1107.20,1321.60 1104.75,1321.95 1103.00,1323.00 1101.95,1324.75 1101.60,1327.20"/>
    </edge>
    <edge id=":153_4" function="internal">
        <lane id=":153_4_0" index="0" speed="13.89" length="14.40" shape="1107.20,1321.60 1092.80,1321.60"/>
    </edge>
    <edge id=":153_5" function="internal">
        <lane id=":153_5_0" index="0" speed="8.00" length="4.07" shape="1107.20,1321.60 1103.35,1321.05 1103.20,1320.96"/>
    </edge>
    <edge id=":153_13" function="internal">
        <lane id=":153_13_0" index="0" speed="8.00" length="10.13" shape="1103.20,1320.96 1100.60,1319.40 1098.95,1316.65 1098.40,1312.80"/>
    </edge>
    <edge id=":153_6" function="internal">
        <lane id=":153_6_0" index="0" speed="6.51" length="9.03" shape="1101.60,1312.80 1101.95,1315.25 1103.00,1317.00 1104.75,1318.05 1107.20,1318.40"/>
    </edge>
    <edge id=":153_7" function="internal">
        <lane id=":153_7_0" index="0" speed="13.89" length="14.40" shape="1101.60,1312.80 1101.60,1327.20"/>
    </edge>
    <edge id=":153_8" function="internal">
        <lane id=":153_8_0" index="0" speed="8.00" length="4.07" shape="1101.60,1312.80 1101.05,1316.65 1100.96,1316.80"/>
    </edge>
    <edge id=":153_14" function="internal">
        <lane id=":153_14_0" index="0" speed="8.00" length="10.13" shape="1100.96,1316.80 1099.40,1319.40 1096.65,1321.05 1092.80,1321.60"/>
    </edge>
    <edge id=":153_9" function="internal">
        <lane id=":153_9_0" index="0" speed="6.51" length="9.03" shape="1092.80,1318.40 1095.25,1318.05 1097.00,1317.00 1098.05,1315.25 1098.40,1312.80"/>
    </edge>
    <edge id=":153_10" function="internal">
        <lane id=":153_10_0" index="0" speed="13.89" length="14.40" shape="1092.80,1318.40 1107.20,1318.40"/>
    </edge>
    <edge id=":153_11" function="internal">
        <lane id=":153_11_0" index="0" speed="8.00" length="4.07" shape="1092.80,1318.40 1096.65,1318.95 1096.80,1319.04"/>
    </edge>
    <edge id=":153_15" function="internal">
        <lane id=":153_15_0" index="0" speed="8.00" length="10.13" shape="1096.80,1319.04 1099.40,1320.60 1101.05,1323.35 1101.60,1327.20"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="6.51" length="9.03" shape="988.40,1107.20 988.05,1104.75 987.00,1103.00 985.25,1101.95 982.80,1101.60"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" speed="13.89" length="14.40" shape="988.40,1107.20 988.40,1092.80"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" speed="8.00" length="4.07" shape="988.40,1107.20 988.95,1103.35 989.04,1103.20"/>
    </edge>
    <edge id=":16_12" function="internal">
        <lane id=":16_12_0" index="0" speed="8.00" length="10.13" shape="989.04,1103.20 990.60,1100.60 993.35,1098.95 997.20,1098.40"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" speed="6.51" length="9.03" shape="997.20,1101.60 994.75,1101.95 993.00,1103.00 991.95,1104.75 991.60,1107.20"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" speed="13.89" length="14.40" shape="997.20,1101.60 982.80,1101.60"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" speed="8.00" length="4.07" shape="997.20,1101.60 993.35,1101.05 993.20,1100.96"/>
    </edge>
    <edge id=":16_13" function="internal">
        <lane id=":16_13_0" index="0" speed="8.00" length="10.13" shape="993.20,1100.96 990.60,1099.40 988.95,1096.65 988.40,1092.80"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" speed="6.51" length="9.03" shape="991.60,1092.80 991.95,1095.25 993.00,1097.00 994.75,1098.05 997.20,1098.40"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" speed="13.89" length="14.40" shape="991.60,1092.80 991.60,1107.20"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" speed="8.00" length="4.07" shape="991.60,1092.80 991.05,1096.65 990.96,1096.80"/>
    </edge>
    <edge id=":16_14" function="internal">
        <lane id=":16_14_0" index="0" speed="8.00" length="10.13" shape="990.96,1096.80 989.40,1099.40 986.65,1101.05 982.80,1101.60"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" speed="6.51" length="9.03" shape="982.80,1098.40 985.25,1098.05 987.00,1097.00 988.05,1095.25 988.40,1092.80"/>
    </edge>
    <edge id=":16_10" function="internal">
        <lane id=":16_10_0" index="0" speed="13.89" length="14.40" shape="982.80,1098.40 997.20,1098.40"/>
    </edge>
    <edge id=":16_11" function="internal">
        <lane id=":16_11_0" index="0" speed="8.00" length="4.07" shape="982.80,1098.40 986.65,1098.95 986.80,1099.04"/>
    </edge>
    <edge id=":16_15" function="internal">
        <lane id=":16_15_0" index="0" speed="8.00" length="10.13" shape="986.80,1099.04 989.40,1100.60 991.05,1103.35 991.60,1107.20"/>
    </edge>
    <edge id=":1609_0" function="internal">
        <lane id=":1609_0_0" index="0" speed="6.51" length="9.03" shape="878.40,557.20 878.05,554.75 877.00,553.00 875.25,551.95 872.80,551.60"/>
    </edge>
    <edge id=":1609_1" function="internal">
        <lane id=":1609_1_0" index="0" speed="8.00" length="14.19" shape="878.40,557.20 878.95,553.35 880.60,550.60 883.35,548.95 887.20,548.40"/>
    </edge>
    <edge id=":1609_2" function="internal">
        <lane id=":1609_2_0" index="0" speed="6.51" length="9.03" shape="887.20,551.60 884.75,551.95 883.00,553.00 881.95,554.75 881.60,557.20"/>
    </edge>
    <edge id=":1609_3" function="internal">
        <lane id=":1609_3_0" index="0" speed="13.89" length="14.40" shape="887.20,551.60 872.80,551.60"/>
    </edge>
    <edge id=":1609_4" function="internal">
        <lane id=":1609_4_0" index="0" speed="13.89" length="14.40" shape="872.80,548.40 887.20,548.40"/>
    </edge>
    <edge id=":1609_5" function="internal">
        <lane id=":1609_5_0" index="0" speed="8.00" length="4.07" shape="872.80,548.40 876.65,548.95 876.80,549.04"/>
    </edge>
    <edge id=":1609_6" function="internal">
        <lane id=":1609_6_0" index="0" speed="8.00" length="10.13" shape="876.80,549.04 879.40,550.60 881.05,553.35 881.60,557.20"/>
    </edge>
    <edge id=":1611_0" function="internal">
        <lane id=":1611_0_0" index="0" speed="10.77" length="10.63" shape="777.20,661.60 774.13,661.81 771.47,662.42 769.22,663.45 767.37,664.90"/>
    </edge>
    <edge id=":1611_1" function="internal">
        <lane id=":1611_1_0" index="0" speed="8.00" length="3.37" shape="777.20,661.60 773.87,661.12"/>
    </edge>
    <edge id=":1611_6" function="internal">
        <lane id=":1611_6_0" index="0" speed="8.00" length="10.83" shape="773.87,661.12 773.35,661.05 770.60,659.40 768.95,656.65 768.40,652.80"/>
    </edge>
    <edge id=":1611_2" function="internal">
        <lane id=":1611_2_0" index="0" speed="6.51" length="9.03" shape="771.60,652.80 771.95,655.25 773.00,657.00 774.75,658.05 777.20,658.40"/>
    </edge>
    <edge id=":1611_3" function="internal">
        <lane id=":1611_3_0" index="0" speed="11.94" length="13.14" shape="771.60,652.80 771.34,656.50 770.54,659.76 769.22,662.55 767.37,664.90"/>
    </edge>
    <edge id=":1611_4" function="internal">
        <lane id=":1611_4_0" index="0" speed="10.77" length="10.63" shape="765.10,662.63 766.55,660.78 767.58,658.53 768.19,655.87 768.40,652.80"/>
    </edge>
    <edge id=":1611_5" function="internal">
        <lane id=":1611_5_0" index="0" speed="11.94" length="13.14" shape="765.10,662.63 767.45,660.78 770.24,659.46 773.50,658.66 777.20,658.40"/>
    </edge>
    <edge id=":1724_0" function="internal">
        <lane id=":1724_0_0" index="0" speed="6.51" length="9.03" shape="1428.40,1327.20 1428.05,1324.75 1427.00,1323.00 1425.25,1321.95 1422.80,1321.60"/>
    </edge>
    <edge id=":1724_1" function="internal">
        <lane id=":1724_1_0" index="0" speed="13.89" length="14.40" shape="1428.40,1327.20 1428.40,1312.80"/>
    </edge>
    <edge id=":1724_2" function="internal">
        <lane id=":1724_2_0" index="0" speed="13.89" length="14.40" shape="1431.60,1312.80 1431.60,1327.20"/>
    </edge>
    <edge id=":1724_3" function="internal">
        <lane id=":1724_3_0" index="0" speed="8.00" length="4.07" shape="1431.60,1312.80 1431.05,1316.65 1430.96,1316.80"/>
    </edge>
    <edge id=":1724_6" function="internal">
        <lane id=":1724_6_0" index="0" speed="8.00" length="10.13" shape="1430.96,1316.80 1429.40,1319.40 1426.65,1321.05 1422.80,1321.60"/>
    </edge>
    <edge id=":1724_4" function="internal">
        <lane id=":1724_4_0" index="0" speed="6.51" length="9.03" shape="1422.80,1318.40 1425.25,1318.05 1427.00,1317.00 1428.05,1315.25 1428.40,1312.80"/>
    </edge>
    <edge id=":1724_5" function="internal">
        <lane id=":1724_5_0" index="0" speed="8.00" length="14.19" shape="1422.80,1318.40 1426.65,1318.95 1429.40,1320.60 1431.05,1323.35 1431.60,1327.20"/>
    </edge>
    <edge id=":173_0" function="internal">
        <lane id=":173_0_0" index="0" speed="13.89" length="14.40" shape="768.40,1327.20 768.40,1312.80"/>
    </edge>
    <edge id=":173_1" function="internal">
        <lane id=":173_1_0" index="0" speed="8.00" length="4.07" shape="768.40,1327.20 768.95,1323.35 769.04,1323.20"/>
    </edge>
    <edge id=":173_6" function="internal">
        <lane id=":173_6_0" index="0" speed="8.00" length="10.13" shape="769.04,1323.20 770.60,1320.60 773.35,1318.95 777.20,1318.40"/>
    </edge>
    <edge id=":173_2" function="internal">
        <lane id=":173_2_0" index="0" speed="6.51" length="9.03" shape="777.20,1321.60 774.75,1321.95 773.00,1323.00 771.95,1324.75 771.60,1327.20"/>
    </edge>
    <edge id=":173_3" function="internal">
        <lane id=":173_3_0" index="0" speed="8.00" length="14.19" shape="777.20,1321.60 773.35,1321.05 770.60,1319.40 768.95,1316.65 768.40,1312.80"/>
    </edge>
    <edge id=":173_4" function="internal">
        <lane id=":173_4_0" index="0" speed="6.51" length="9.03" shape="771.60,1312.80 771.95,1315.25 773.00,1317.00 774.75,1318.05 777.20,1318.40"/>
    </edge>
    <edge id=":173_5" function="internal">
        <lane id=":173_5_0" index="0" speed="13.89" length="14.40" shape="771.60,1312.80 771.60,1327.20"/>
    </edge>
    <edge id=":1732_0" function="internal">
        <lane id=":1732_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1547.20 1098.05,1544.75 1097.00,1543.00 1095.25,1541.95 1092.80,1541.60"/>
    </edge>
    <edge id=":1732_1" function="internal">
        <lane id=":1732_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1547.20 1098.40,1532.80"/>
    </edge>
    <edge id=":1732_2" function="internal">
        <lane id=":1732_2_0" index="0" speed="13.89" length="14.40" shape="1101.60,1532.80 1101.60,1547.20"/>
    </edge>
    <edge id=":1732_3" function="internal">
        <lane id=":1732_3_0" index="0" speed="8.00" length="4.07" shape="1101.60,1532.80 1101.05,1536.65 1100.96,1536.80"/>
    </edge>
    <edge id=":1732_6" function="internal">
        <lane id=":1732_6_0" index="0" speed="8.00" length="10.13" shape="1100.96,1536.80 1099.40,1539.40 1096.65,1541.05 1092.80,1541.60"/>
    </edge>
    <edge id=":1732_4" function="internal">
        <lane id=":1732_4_0" index="0" speed="6.51" length="9.03" shape="1092.80,1538.40 1095.25,1538.05 1097.00,1537.00 1098.05,1535.25 1098.40,1532.80"/>
    </edge>
    <edge id=":1732_5" function="internal">
        <lane id=":1732_5_0" index="0" speed="8.00" length="14.19" shape="1092.80,1538.40 1096.65,1538.95 1099.40,1540.60 1101.05,1543.35 1101.60,1547.20"/>
    </edge>
    <edge id=":1950_0" function="internal">
        <lane id=":1950_0_0" index="0" speed="13.89" length="14.40" shape="548.40,997.20 548.40,982.80"/>
    </edge>
    <edge id=":1950_1" function="internal">
        <lane id=":1950_1_0" index="0" speed="8.00" length="4.07" shape="548.40,997.20 548.95,993.35 549.04,993.20"/>
    </edge>
    <edge id=":1950_6" function="internal">
        <lane id=":1950_6_0" index="0" speed="8.00" length="10.13" shape="549.04,993.20 550.60,990.60 553.35,988.95 557.20,988.40"/>
    </edge>
    <edge id=":1950_2" function="internal">
        <lane id=":1950_2_0" index="0" speed="6.51" length="9.03" shape="557.20,991.60 554.75,991.95 553.00,993.00 551.95,994.75 551.60,997.20"/>
    </edge>
    <edge id=":1950_3" function="internal">
        <lane id=":1950_3_0" index="0" speed="8.00" length="14.19" shape="557.20,991.60 553.35,991.05 550.60,989.40 548.95,986.65 548.40,982.80"/>
    </edge>
    <edge id=":1950_4" function="internal">
        <lane id=":1950_4_0" index="0" speed="6.51" length="9.03" shape="551.60,982.80 551.95,985.25 553.00,987.00 554.75,988.05 557.20,988.40"/>
    </edge>
    <edge id=":1950_5" function="internal">
        <lane id=":1950_5_0" index="0" speed="13.89" length="14.40" shape="551.60,982.80 551.60,997.20"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1217.20 1098.05,1214.75 1097.00,1213.00 1095.25,1211.95 1092.80,1211.60"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1217.20 1098.40,1202.80"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="8.00" length="4.07" shape="1098.40,1217.20 1098.95,1213.35 1099.04,1213.20"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="8.00" length="10.13" shape="1099.04,1213.20 1100.60,1210.60 1103.35,1208.95 1107.20,1208.40"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="6.51" length="9.03" shape="1107.20,1211.60 1104.75,1211.95 1103.00,1213.00 1101.95,1214.75 1101.60,1217.20"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="13.89" length="14.40" shape="1107.20,1211.60 1092.80,1211.60"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="8.00" length="4.07" shape="1107.20,1211.60 1103.35,1211.05 1103.20,1210.96"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="8.00" length="10.13" shape="1103.20,1210.96 1100.60,1209.40 1098.95,1206.65 1098.40,1202.80"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="6.51" length="9.03" shape="1101.60,1202.80 1101.95,1205.25 1103.00,1207.00 1104.75,1208.05 1107.20,1208.40"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.89" length="14.40" shape="1101.60,1202.80 1101.60,1217.20"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="8.00" length="4.07" shape="1101.60,1202.80 1101.05,1206.65 1100.96,1206.80"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" speed="8.00" length="10.13" shape="1100.96,1206.80 1099.40,1209.40 1096.65,1211.05 1092.80,1211.60"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="6.51" length="9.03" shape="1092.80,1208.40 1095.25,1208.05 1097.00,1207.00 1098.05,1205.25 1098.40,1202.80"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="13.89" length="14.40" shape="1092.80,1208.40 1107.20,1208.40"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="8.00" length="4.07" shape="1092.80,1208.40 1096.65,1208.95 1096.80,1209.04"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" speed="8.00" length="10.13" shape="1096.80,1209.04 1099.40,1210.60 1101.05,1213.35 1101.60,1217.20"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="6.51" length="9.03" shape="988.40,1437.20 988.05,1434.75 987.00,1433.00 985.25,1431.95 982.80,1431.60"/>
    </edge>
    <edge id=":21_1" function="internal">
        <lane id=":21_1_0" index="0" speed="13.89" length="14.40" shape="988.40,1437.20 988.40,1422.80"/>
    </edge>
    <edge id=":21_2" function="internal">
        <lane id=":21_2_0" index="0" speed="8.00" length="4.07" shape="988.40,1437.20 988.95,1433.35 989.04,1433.20"/>
    </edge>
    <edge id=":21_12" function="internal">
        <lane id=":21_12_0" index="0" speed="8.00" length="10.13" shape="989.04,1433.20 990.60,1430.60 993.35,1428.95 997.20,1428.40"/>
    </edge>
    <edge id=":21_3" function="internal">
        <lane id=":21_3_0" index="0" speed="6.51" length="9.03" shape="997.20,1431.60 994.75,1431.95 993.00,1433.00 991.95,1434.75 991.60,1437.20"/>
    </edge>
    <edge id=":21_4" function="internal">
        <lane id=":21_4_0" index="0" speed="13.89" length="14.40" shape="997.20,1431.60 982.80,1431.60"/>
    </edge>
    <edge id=":21_5" function="internal">
        <lane id=":21_5_0" index="0" speed="8.00" length="4.07" shape="997.20,1431.60 993.35,1431.05 993.20,1430.96"/>
    </edge>
    <edge id=":21_13" function="internal">
        <lane id=":21_13_0" index="0" speed="8.00" length="10.13" shape="993.20,1430.96 990.60,1429.40 988.95,1426.65 988.40,1422.80"/>
    </edge>
    <edge id=":21_6" function="internal">
        <lane id=":21_6_0" index="0" speed="6.51" length="9.03" shape="991.60,1422.80 991.95,1425.25 993.00,1427.00 994.75,1428.05 997.20,1428.40"/>
    </edge>
    <edge id=":21_7" function="internal">
        <lane id=":21_7_0" index="0" speed="13.89" length="14.40" shape="991.60,1422.80 991.60,1437.20"/>
    </edge>
    <edge id=":21_8" function="internal">
        <lane id=":21_8_0" index="0" speed="8.00" length="4.07" shape="991.60,1422.80 991.05,1426.65 990.96,1426.80"/>
    </edge>
    <edge id=":21_14" function="internal">
        <lane id=":21_14_0" index="0" speed="8.00" length="10.13" shape="990.96,1426.80 989.40,1429.40 986.65,1431.05 982.80,1431.60"/>
    </edge>
    <edge id=":21_9" function="internal">
        <lane id=":21_9_0" index="0" speed="6.51" length="9.03" shape="982.80,1428.40 985.25,1428.05 987.00,1427.00 988.05,1425.25 988.40,1422.80"/>
    </edge>
    <edge id=":21_10" function="internal">
        <lane id=":21_10_0" index="0" speed="13.89" length="14.40" shape="982.80,1428.40 997.20,1428.40"/>
    </edge>
    <edge id=":21_11" function="internal">
        <lane id=":21_11_0" index="0" speed="8.00" length="4.07" shape="982.80,1428.40 986.65,1428.95 986.80,1429.04"/>
    </edge>
    <edge id=":21_15" function="internal">
        <lane id=":21_15_0" index="0" speed="8.00" length="10.13" shape="986.80,1429.04 989.40,1430.60 991.05,1433.35 991.60,1437.20"/>
    </edge>
    <edge id=":2263_0" function="internal">
        <lane id=":2263_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1657.20 1098.05,1654.75 1097.00,1653.00 1095.25,1651.95 1092.80,1651.60"/>
    </edge>
    <edge id=":2263_1" function="internal">
        <lane id=":2263_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1657.20 1098.40,1642.80"/>
    </edge>
    <edge id=":2263_2" function="internal">
        <lane id=":2263_2_0" index="0" speed="13.89" length="14.40" shape="1101.60,1642.80 1101.60,1657.20"/>
    </edge>
    <edge id=":2263_3" function="internal">
        <lane id=":2263_3_0" index="0" speed="8.00" length="4.07" shape="1101.60,1642.80 1101.05,1646.65 1100.96,1646.80"/>
    </edge>
    <edge id=":2263_6" function="internal">
        <lane id=":2263_6_0" index="0" speed="8.00" length="10.13" shape="1100.96,1646.80 1099.40,1649.40 1096.65,1651.05 1092.80,1651.60"/>
    </edge>
    <edge id=":2263_4" function="internal">
        <lane id=":2263_4_0" index="0" speed="6.51" length="9.03" shape="1092.80,1648.40 1095.25,1648.05 1097.00,1647.00 1098.05,1645.25 1098.40,1642.80"/>
    </edge>
    <edge id=":2263_5" function="internal">
        <lane id=":2263_5_0" index="0" speed="8.00" length="14.19" shape="1092.80,1648.40 1096.65,1648.95 1099.40,1650.60 1101.05,1653.35 1101.60,1657.20"/>
    </edge>
    <edge id=":2372_0" function="internal">
        <lane id=":2372_0_0" index="0" speed="13.89" length="14.40" shape="447.20,1431.60 432.80,1431.60"/>
    </edge>
    <edge id=":2372_1" function="internal">
        <lane id=":2372_1_0" index="0" speed="8.00" length="4.07" shape="447.20,1431.60 443.35,1431.05 443.20,1430.96"/>
    </edge>
    <edge id=":2372_6" function="internal">
        <lane id=":2372_6_0" index="0" speed="8.00" length="10.13" shape="443.20,1430.96 440.60,1429.40 438.95,1426.65 438.40,1422.80"/>
    </edge>
    <edge id=":2372_2" function="internal">
        <lane id=":2372_2_0" index="0" speed="6.51" length="9.03" shape="441.60,1422.80 441.95,1425.25 443.00,1427.00 444.75,1428.05 447.20,1428.40"/>
    </edge>
    <edge id=":2372_3" function="internal">
        <lane id=":2372_3_0" index="0" speed="8.00" length="14.19" shape="441.60,1422.80 441.05,1426.65 439.40,1429.40 436.65,1431.05 432.80,1431.60"/>
    </edge>
    <edge id=":2372_4" function="internal">
        <lane id=":2372_4_0" index="0" speed="6.51" length="9.03" shape="432.80,1428.40 435.25,1428.05 437.00,1427.00 438.05,1425.25 438.40,1422.80"/>
    </edge>
    <edge id=":2372_5" function="internal">
        <lane id=":2372_5_0" index="0" speed="13.89" length="14.40" shape="432.80,1428.40 447.20,1428.40"/>
    </edge>
    <edge id=":2495_0" function="internal">
        <lane id=":2495_0_0" index="0" speed="13.89" length="14.40" shape="1217.20,1101.60 1202.80,1101.60"/>
    </edge>
    <edge id=":2495_1" function="internal">
        <lane id=":2495_1_0" index="0" speed="8.00" length="4.07" shape="1217.20,1101.60 1213.35,1101.05 1213.20,1100.96"/>
    </edge>
    <edge id=":2495_6" function="internal">
        <lane id=":2495_6_0" index="0" speed="8.00" length="10.13" shape="1213.20,1100.96 1210.60,1099.40 1208.95,1096.65 1208.40,1092.80"/>
    </edge>
    <edge id=":2495_2" function="internal">
        <lane id=":2495_2_0" index="0" speed="6.51" length="9.03" shape="1211.60,1092.80 1211.95,1095.25 1213.00,1097.00 1214.75,1098.05 1217.20,1098.40"/>
    </edge>
    <edge id=":2495_3" function="internal">
        <lane id=":2495_3_0" index="0" speed="8.00" length="14.19" shape="1211.60,1092.80 1211.05,1096.65 1209.40,1099.40 1206.65,1101.05 1202.80,1101.60"/>
    </edge>
    <edge id=":2495_4" function="internal">
        <lane id=":2495_4_0" index="0" speed="6.51" length="9.03" shape="1202.80,1098.40 1205.25,1098.05 1207.00,1097.00 1208.05,1095.25 1208.40,1092.80"/>
    </edge>
    <edge id=":2495_5" function="internal">
        <lane id=":2495_5_0" index="0" speed="13.89" length="14.40" shape="1202.80,1098.40 1217.20,1098.40"/>
    </edge>
    <edge id=":2505_0" function="internal">
        <lane id=":2505_0_0" index="0" speed="13.89" length="0.10" shape="330.00,1431.60 330.00,1431.60"/>
    </edge>
    <edge id=":2505_1" function="internal">
        <lane id=":2505_1_0" index="0" speed="13.89" length="0.10" shape="330.00,1428.40 330.00,1428.40"/>
    </edge>
    <edge id=":2509_0" function="internal">
        <lane id=":2509_0_0" index="0" speed="3.90" length="2.58" shape="438.40,1323.20 438.30,1322.50 438.00,1322.00 437.50,1321.70 436.80,1321.60"/>
    </edge>
    <edge id=":2509_1" function="internal">
        <lane id=":2509_1_0" index="0" speed="6.08" length="7.74" shape="436.80,1318.40 438.90,1318.70 440.40,1319.60 441.30,1321.10 441.60,1323.20"/>
    </edge>
    <edge id=":2618_0" function="internal">
        <lane id=":2618_0_0" index="0" speed="13.89" length="14.40" shape="768.40,557.20 768.40,542.80"/>
    </edge>
    <edge id=":2618_1" function="internal">
        <lane id=":2618_1_0" index="0" speed="8.00" length="4.07" shape="768.40,557.20 768.95,553.35 769.04,553.20"/>
    </edge>
    <edge id=":2618_6" function="internal">
        <lane id=":2618_6_0" index="0" speed="8.00" length="10.13" shape="769.04,553.20 770.60,550.60 773.35,548.95 777.20,548.40"/>
    </edge>
    <edge id=":2618_2" function="internal">
        <lane id=":2618_2_0" index="0" speed="6.51" length="9.03" shape="777.20,551.60 774.75,551.95 773.00,553.00 771.95,554.75 771.60,557.20"/>
    </edge>
    <edge id=":2618_3" function="internal">
        <lane id=":2618_3_0" index="0" speed="8.00" length="14.19" shape="777.20,551.60 773.35,551.05 770.60,549.40 768.95,546.65 768.40,542.80"/>
    </edge>
    <edge id=":2618_4" function="internal">
        <lane id=":2618_4_0" index="0" speed="6.51" length="9.03" shape="771.60,542.80 771.95,545.25 773.00,547.00 774.75,548.05 777.20,548.40"/>
    </edge>
    <edge id=":2618_5" function="internal">
        <lane id=":2618_5_0" index="0" speed="13.89" length="14.40" shape="771.60,542.80 771.60,557.20"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" speed="6.08" length="7.74" shape="878.40,1433.20 878.70,1431.10 879.60,1429.60 881.10,1428.70 883.20,1428.40"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" speed="3.90" length="2.58" shape="883.20,1431.60 882.50,1431.70 882.00,1432.00 881.70,1432.50 881.60,1433.20"/>
    </edge>
    <edge id=":2724_0" function="internal">
        <lane id=":2724_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,667.20 1098.05,664.75 1097.00,663.00 1095.25,661.95 1092.80,661.60"/>
    </edge>
    <edge id=":2724_1" function="internal">
        <lane id=":2724_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,667.20 1098.40,652.80"/>
    </edge>
    <edge id=":2724_2" function="internal">
        <lane id=":2724_2_0" index="0" speed="13.89" length="14.40" shape="1101.60,652.80 1101.60,667.20"/>
    </edge>
    <edge id=":2724_3" function="internal">
        <lane id=":2724_3_0" index="0" speed="8.00" length="4.07" shape="1101.60,652.80 1101.05,656.65 1100.96,656.80"/>
    </edge>
    <edge id=":2724_6" function="internal">
        <lane id=":2724_6_0" index="0" speed="8.00" length="10.13" shape="1100.96,656.80 1099.40,659.40 1096.65,661.05 1092.80,661.60"/>
    </edge>
    <edge id=":2724_4" function="internal">
        <lane id=":2724_4_0" index="0" speed="6.51" length="9.03" shape="1092.80,658.40 1095.25,658.05 1097.00,657.00 1098.05,655.25 1098.40,652.80"/>
    </edge>
    <edge id=":2724_5" function="internal">
        <lane id=":2724_5_0" index="0" speed="8.00" length="14.19" shape="1092.80,658.40 1096.65,658.95 1099.40,660.60 1101.05,663.35 1101.60,667.20"/>
    </edge>
    <edge id=":2730_0" function="internal">
        <lane id=":2730_0_0" index="0" speed="13.89" length="14.40" shape="548.40,777.20 548.40,762.80"/>
    </edge>
    <edge id=":2730_1" function="internal">
        <lane id=":2730_1_0" index="0" speed="8.00" length="4.07" shape="548.40,777.20 548.95,773.35 549.04,773.20"/>
    </edge>
    <edge id=":2730_6" function="internal">
        <lane id=":2730_6_0" index="0" speed="8.00" length="10.13" shape="549.04,773.20 550.60,770.60 553.35,768.95 557.20,768.40"/>
    </edge>
    <edge id=":2730_2" function="internal">
        <lane id=":2730_2_0" index="0" speed="6.51" length="9.03" shape="557.20,771.60 554.75,771.95 553.00,773.00 551.95,774.75 551.60,777.20"/>
    </edge>
    <edge id=":2730_3" function="internal">
        <lane id=":2730_3_0" index="0" speed="8.00" length="14.19" shape="557.20,771.60 553.35,771.05 550.60,769.40 548.95,766.65 548.40,762.80"/>
    </edge>
    <edge id=":2730_4" function="internal">
        <lane id=":2730_4_0" index="0" speed="6.51" length="9.03" shape="551.60,762.80 551.95,765.25 553.00,767.00 554.75,768.05 557.20,768.40"/>
    </edge>
    <edge id=":2730_5" function="internal">
        <lane id=":2730_5_0" index="0" speed="13.89" length="14.40" shape="551.60,762.80 551.60,777.20"/>
    </edge>
    <edge id=":2744_0" function="internal">
        <lane id=":2744_0_0" index="0" speed="13.89" length="14.40" shape="227.20,1431.60 212.80,1431.60"/>
    </edge>
    <edge id=":2744_1" function="internal">
        <lane id=":2744_1_0" index="0" speed="8.00" length="4.07" shape="227.20,1431.60 223.35,1431.05 223.20,1430.96"/>
    </edge>
    <edge id=":2744_6" function="internal">
        <lane id=":2744_6_0" index="0" speed="8.00" length="10.13" shape="223.20,1430.96 220.60,1429.40 218.95,1426.65 218.40,1422.80"/>
    </edge>
    <edge id=":2744_2" function="internal">
        <lane id=":2744_2_0" index="0" speed="6.51" length="9.03" shape="221.60,1422.80 221.95,1425.25 223.00,1427.00 224.75,1428.05 227.20,1428.40"/>
    </edge>
    <edge id=":2744_3" function="internal">
        <lane id=":2744_3_0" index="0" speed="8.00" length="14.19" shape="221.60,1422.80 221.05,1426.65 219.40,1429.40 216.65,1431.05 212.80,1431.60"/>
    </edge>
    <edge id=":2744_4" function="internal">
        <lane id=":2744_4_0" index="0" speed="6.51" length="9.03" shape="212.80,1428.40 215.25,1428.05 217.00,1427.00 218.05,1425.25 218.40,1422.80"/>
    </edge>
    <edge id=":2744_5" function="internal">
        <lane id=":2744_5_0" index="0" speed="13.89" length="14.40" shape="212.80,1428.40 227.20,1428.40"/>
    </edge>
    <edge id=":2775_0" function="internal">
        <lane id=":2775_0_0" index="0" speed="6.51" length="9.03" shape="768.40,447.20 768.05,444.75 767.00,443.00 765.25,441.95 762.80,441.60"/>
    </edge>
    <edge id=":2775_1" function="internal">
        <lane id=":2775_1_0" index="0" speed="13.89" length="14.40" shape="768.40,447.20 768.40,432.80"/>
    </edge>
    <edge id=":2775_2" function="internal">
        <lane id=":2775_2_0" index="0" speed="8.00" length="4.07" shape="768.40,447.20 768.95,443.35 769.04,443.20"/>
    </edge>
    <edge id=":2775_12" function="internal">
        <lane id=":2775_12_0" index="0" speed="8.00" length="10.13" shape="769.04,443.20 770.60,440.60 773.35,438.95 777.20,438.40"/>
    </edge>
    <edge id=":2775_3" function="internal">
        <lane id=":2775_3_0" index="0" speed="6.51" length="9.03" shape="777.20,441.60 774.75,441.95 773.00,443.00 771.95,444.75 771.60,447.20"/>
    </edge>
    <edge id=":2775_4" function="internal">
        <lane id=":2775_4_0" index="0" speed="13.89" length="14.40" shape="777.20,441.60 762.80,441.60"/>
    </edge>
    <edge id=":2775_5" function="internal">
        <lane id=":2775_5_0" index="0" speed="8.00" length="4.07" shape="777.20,441.60 773.35,441.05 773.20,440.96"/>
    </edge>
    <edge id=":2775_13" function="internal">
        <lane id=":2775_13_0" index="0" speed="8.00" length="10.13" shape="773.20,440.96 770.60,439.40 768.95,436.65 768.40,432.80"/>
    </edge>
    <edge id=":2775_6" function="internal">
        <lane id=":2775_6_0" index="0" speed="6.51" length="9.03" shape="771.60,432.80 771.95,435.25 773.00,437.00 774.75,438.05 777.20,438.40"/>
    </edge>
    <edge id=":2775_7" function="internal">
        <lane id=":2775_7_0" index="0" speed="13.89" length="14.40" shape="771.60,432.80 771.60,447.20"/>
    </edge>
    <edge id=":2775_8" function="internal">
        <lane id=":2775_8_0" index="0" speed="8.00" length="4.07" shape="771.60,432.80 771.05,436.65 770.96,436.80"/>
    </edge>
    <edge id=":2775_14" function="internal">
        <lane id=":2775_14_0" index="0" speed="8.00" length="10.13" shape="770.96,436.80 769.40,439.40 766.65,441.05 762.80,441.60"/>
    </edge>
    <edge id=":2775_9" function="internal">
        <lane id=":2775_9_0" index="0" speed="6.51" length="9.03" shape="762.80,438.40 765.25,438.05 767.00,437.00 768.05,435.25 768.40,432.80"/>
    </edge>
    <edge id=":2775_10" function="internal">
        <lane id=":2775_10_0" index="0" speed="13.89" length="14.40" shape="762.80,438.40 777.20,438.40"/>
    </edge>
    <edge id=":2775_11" function="internal">
        <lane id=":2775_11_0" index="0" speed="8.00" length="4.07" shape="762.80,438.40 766.65,438.95 766.80,439.04"/>
    </edge>
    <edge id=":2775_15" function="internal">
        <lane id=":2775_15_0" index="0" speed="8.00" length="10.13" shape="766.80,439.04 769.40,440.60 771.05,443.35 771.60,447.20"/>
    </edge>
    <edge id=":2778_0" function="internal">
        <lane id=":2778_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,557.20 1098.05,554.75 1097.00,553.00 1095.25,551.95 1092.80,551.60"/>
    </edge>
    <edge id=":2778_1" function="internal">
        <lane id=":2778_1_0" index="0" speed="8.00" length="14.19" shape="1098.40,557.20 1098.95,553.35 1100.60,550.60 1103.35,548.95 1107.20,548.40"/>
    </edge>
    <edge id=":2778_2" function="internal">
        <lane id=":2778_2_0" index="0" speed="6.51" length="9.03" shape="1107.20,551.60 1104.75,551.95 1103.00,553.00 1101.95,554.75 1101.60,557.20"/>
    </edge>
    <edge id=":2778_3" function="internal">
        <lane id=":2778_3_0" index="0" speed="13.89" length="14.40" shape="1107.20,551.60 1092.80,551.60"/>
    </edge>
    <edge id=":2778_4" function="internal">
        <lane id=":2778_4_0" index="0" speed="13.89" length="14.40" shape="1092.80,548.40 1107.20,548.40"/>
    </edge>
    <edge id=":2778_5" function="internal">
        <lane id=":2778_5_0" index="0" speed="8.00" length="4.07" shape="1092.80,548.40 1096.65,548.95 1096.80,549.04"/>
    </edge>
    <edge id=":2778_6" function="internal">
        <lane id=":2778_6_0" index="0" speed="8.00" length="10.13" shape="1096.80,549.04 1099.40,550.60 1101.05,553.35 1101.60,557.20"/>
    </edge>
    <edge id=":2888_0" function="internal">
        <lane id=":2888_0_0" index="0" speed="13.89" length="0.10" shape="548.40,660.00 548.40,660.00"/>
    </edge>
    <edge id=":2888_1" function="internal">
        <lane id=":2888_1_0" index="0" speed="13.89" length="0.10" shape="551.60,660.00 551.60,660.00"/>
    </edge>
    <edge id=":289_0" function="internal">
        <lane id=":289_0_0" index="0" speed="13.89" length="14.40" shape="777.20,1431.60 762.80,1431.60"/>
    </edge>
    <edge id=":289_1" function="internal">
        <lane id=":289_1_0" index="0" speed="8.00" length="4.07" shape="777.20,1431.60 773.35,1431.05 773.20,1430.96"/>
    </edge>
    <edge id=":289_6" function="internal">
        <lane id=":289_6_0" index="0" speed="8.00" length="10.13" shape="773.20,1430.96 770.60,1429.40 768.95,1426.65 768.40,1422.80"/>
    </edge>
    <edge id=":289_2" function="internal">
        <lane id=":289_2_0" index="0" speed="6.51" length="9.03" shape="771.60,1422.80 771.95,1425.25 773.00,1427.00 774.75,1428.05 777.20,1428.40"/>
    </edge>
    <edge id=":289_3" function="internal">
        <lane id=":289_3_0" index="0" speed="8.00" length="14.19" shape="771.60,1422.80 771.05,1426.65 769.40,1429.40 766.65,1431.05 762.80,1431.60"/>
    </edge>
    <edge id=":289_4" function="internal">
        <lane id=":289_4_0" index="0" speed="6.51" length="9.03" shape="762.80,1428.40 765.25,1428.05 767.00,1427.00 768.05,1425.25 768.40,1422.80"/>
    </edge>
    <edge id=":289_5" function="internal">
        <lane id=":289_5_0" index="0" speed="13.89" length="14.40" shape="762.80,1428.40 777.20,1428.40"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" speed="13.89" length="14.40" shape="997.20,1541.60 982.80,1541.60"/>
    </edge>
    <edge id=":29_1" function="internal">
        <lane id=":29_1_0" index="0" speed="8.00" length="4.07" shape="997.20,1541.60 993.35,1541.05 993.20,1540.96"/>
    </edge>
    <edge id=":29_6" function="internal">
        <lane id=":29_6_0" index="0" speed="8.00" length="10.13" shape="993.20,1540.96 990.60,1539.40 988.95,1536.65 988.40,1532.80"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" speed="6.51" length="9.03" shape="991.60,1532.80 991.95,1535.25 993.00,1537.00 994.75,1538.05 997.20,1538.40"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" speed="8.00" length="14.19" shape="991.60,1532.80 991.05,1536.65 989.40,1539.40 986.65,1541.05 982.80,1541.60"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" speed="6.51" length="9.03" shape="982.80,1538.40 985.25,1538.05 987.00,1537.00 988.05,1535.25 988.40,1532.80"/>
    </edge>
    <edge id=":29_5" function="internal">
        <lane id=":29_5_0" index="0" speed="13.89" length="14.40" shape="982.80,1538.40 997.20,1538.40"/>
    </edge>
    <edge id=":298_0" function="internal">
        <lane id=":298_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1107.20 1098.05,1104.75 1097.00,1103.00 1095.25,1101.95 1092.80,1101.60"/>
    </edge>
    <edge id=":298_1" function="internal">
        <lane id=":298_1_0" index="0" speed="8.00" length="14.19" shape="1098.40,1107.20 1098.95,1103.35 1100.60,1100.60 1103.35,1098.95 1107.20,1098.40"/>
    </edge>
    <edge id=":298_2" function="internal">
        <lane id=":298_2_0" index="0" speed="6.51" length="9.03" shape="1107.20,1101.60 1104.75,1101.95 1103.00,1103.00 1101.95,1104.75 1101.60,1107.20"/>
    </edge>
    <edge id=":298_3" function="internal">
        <lane id=":298_3_0" index="0" speed="13.89" length="14.40" shape="1107.20,1101.60 1092.80,1101.60"/>
    </edge>
    <edge id=":298_4" function="internal">
        <lane id=":298_4_0" index="0" speed="13.89" length="14.40" shape="1092.80,1098.40 1107.20,1098.40"/>
    </edge>
    <edge id=":298_5" function="internal">
        <lane id=":298_5_0" index="0" speed="8.00" length="4.07" shape="1092.80,1098.40 1096.65,1098.95 1096.80,1099.04"/>
    </edge>
    <edge id=":298_6" function="internal">
        <lane id=":298_6_0" index="0" speed="8.00" length="10.13" shape="1096.80,1099.04 1099.40,1100.60 1101.05,1103.35 1101.60,1107.20"/>
    </edge>
    <edge id=":3007_0" function="internal">
        <lane id=":3007_0_0" index="0" speed="13.89" length="14.40" shape="218.40,1327.20 218.40,1312.80"/>
    </edge>
    <edge id=":3007_1" function="internal">
        <lane id=":3007_1_0" index="0" speed="8.00" length="4.07" shape="218.40,1327.20 218.95,1323.35 219.04,1323.20"/>
    </edge>
    <edge id=":3007_6" function="internal">
        <lane id=":3007_6_0" index="0" speed="8.00" length="10.13" shape="219.04,1323.20 220.60,1320.60 223.35,1318.95 227.20,1318.40"/>
    </edge>
    <edge id=":3007_2" function="internal">
        <lane id=":3007_2_0" index="0" speed="6.51" length="9.03" shape="227.20,1321.60 224.75,1321.95 223.00,1323.00 221.95,1324.75 221.60,1327.20"/>
    </edge>
    <edge id=":3007_3" function="internal">
        <lane id=":3007_3_0" index="0" speed="8.00" length="14.19" shape="227.20,1321.60 223.35,1321.05 220.60,1319.40 218.95,1316.65 218.40,1312.80"/>
    </edge>
    <edge id=":3007_4" function="internal">
        <lane id=":3007_4_0" index="0" speed="6.51" length="9.03" shape="221.60,1312.80 221.95,1315.25 223.00,1317.00 224.75,1318.05 227.20,1318.40"/>
    </edge>
    <edge id=":3007_5" function="internal">
        <lane id=":3007_5_0" index="0" speed="13.89" length="14.40" shape="221.60,1312.80 221.60,1327.20"/>
    </edge>
    <edge id=":3017_0" function="internal">
        <lane id=":3017_0_0" index="0" speed="13.89" length="14.40" shape="117.20,1431.60 102.80,1431.60"/>
    </edge>
    <edge id=":3017_1" function="internal">
        <lane id=":3017_1_0" index="0" speed="8.00" length="4.07" shape="117.20,1431.60 113.35,1431.05 113.20,1430.96"/>
    </edge>
    <edge id=":3017_6" function="internal">
        <lane id=":3017_6_0" index="0" speed="8.00" length="10.13" shape="113.20,1430.96 110.60,1429.40 108.95,1426.65 108.40,1422.80"/>
    </edge>
    <edge id=":3017_2" function="internal">
        <lane id=":3017_2_0" index="0" speed="6.51" length="9.03" shape="111.60,1422.80 111.95,1425.25 113.00,1427.00 114.75,1428.05 117.20,1428.40"/>
    </edge>
    <edge id=":3017_3" function="internal">
        <lane id=":3017_3_0" index="0" speed="8.00" length="14.19" shape="111.60,1422.80 111.05,1426.65 109.40,1429.40 106.65,1431.05 102.80,1431.60"/>
    </edge>
    <edge id=":3017_4" function="internal">
        <lane id=":3017_4_0" index="0" speed="6.51" length="9.03" shape="102.80,1428.40 105.25,1428.05 107.00,1427.00 108.05,1425.25 108.40,1422.80"/>
    </edge>
    <edge id=":3017_5" function="internal">
        <lane id=":3017_5_0" index="0" speed="13.89" length="14.40" shape="102.80,1428.40 117.20,1428.40"/>
    </edge>
    <edge id=":306_0" function="internal">
        <lane id=":306_0_0" index="0" speed="13.89" length="14.40" shape="667.20,1431.60 652.80,1431.60"/>
    </edge>
    <edge id=":306_1" function="internal">
        <lane id=":306_1_0" index="0" speed="8.00" length="4.07" shape="667.20,1431.60 663.35,1431.05 663.20,1430.96"/>
    </edge>
    <edge id=":306_6" function="internal">
        <lane id=":306_6_0" index="0" speed="8.00" length="10.13" shape="663.20,1430.96 660.60,1429.40 658.95,1426.65 658.40,1422.80"/>
    </edge>
    <edge id=":306_2" function="internal">
        <lane id=":306_2_0" index="0" speed="6.51" length="9.03" shape="661.60,1422.80 661.95,1425.25 663.00,1427.00 664.75,1428.05 667.20,1428.40"/>
    </edge>
    <edge id=":306_3" function="internal">
        <lane id=":306_3_0" index="0" speed="8.00" length="14.19" shape="661.60,1422.80 661.05,1426.65 659.40,1429.40 656.65,1431.05 652.80,1431.60"/>
    </edge>
    <edge id=":306_4" function="internal">
        <lane id=":306_4_0" index="0" speed="6.51" length="9.03" shape="652.80,1428.40 655.25,1428.05 657.00,1427.00 658.05,1425.25 658.40,1422.80"/>
    </edge>
    <edge id=":306_5" function="internal">
        <lane id=":306_5_0" index="0" speed="13.89" length="14.40" shape="652.80,1428.40 667.20,1428.40"/>
    </edge>
    <edge id=":3127_0" function="internal">
        <lane id=":3127_0_0" index="0" speed="6.51" length="9.03" shape="1208.40,557.20 1208.05,554.75 1207.00,553.00 1205.25,551.95 1202.80,551.60"/>
    </edge>
    <edge id=":3127_1" function="internal">
        <lane id=":3127_1_0" index="0" speed="13.89" length="14.40" shape="1208.40,557.20 1208.40,542.80"/>
    </edge>
    <edge id=":3127_2" function="internal">
        <lane id=":3127_2_0" index="0" speed="8.00" length="4.07" shape="1208.40,557.20 1208.95,553.35 1209.04,553.20"/>
    </edge>
    <edge id=":3127_12" function="internal">
        <lane id=":3127_12_0" index="0" speed="8.00" length="10.13" shape="1209.04,553.20 1210.60,550.60 1213.35,548.95 1217.20,548.40"/>
    </edge>
    <edge id=":3127_3" function="internal">
        <lane id=":3127_3_0" index="0" speed="6.51" length="9.03" shape="1217.20,551.60 1214.75,551.95 1213.00,553.00 1211.95,554.75 1211.60,557.20"/>
    </edge>
    <edge id=":3127_4" function="internal">
        <lane id=":3127_4_0" index="0" speed="13.89" length="14.40" shape="1217.20,551.60 1202.80,551.60"/>
    </edge>
    <edge id=":3127_5" function="internal">
        <lane id=":3127_5_0" index="0" speed="8.00" length="4.07" shape="1217.20,551.60 1213.35,551.05 1213.20,550.96"/>
    </edge>
    <edge id=":3127_13" function="internal">
        <lane id=":3127_13_0" index="0" speed="8.00" length="10.13" shape="1213.20,550.96 1210.60,549.40 1208.95,546.65 1208.40,542.80"/>
    </edge>
    <edge id=":3127_6" function="internal">
        <lane id=":3127_6_0" index="0" speed="6.51" length="9.03" shape="1211.60,542.80 1211.95,545.25 1213.00,547.00 1214.75,548.05 1217.20,548.40"/>
    </edge>
    <edge id=":3127_7" function="internal">
        <lane id=":3127_7_0" index="0" speed="13.89" length="14.40" shape="1211.60,542.80 1211.60,557.20"/>
    </edge>
    <edge id=":3127_8" function="internal">
        <lane id=":3127_8_0" index="0" speed="8.00" length="4.07" shape="1211.60,542.80 1211.05,546.65 1210.96,546.80"/>
    </edge>
    <edge id=":3127_14" function="internal">
        <lane id=":3127_14_0" index="0" speed="8.00" length="10.13" shape="1210.96,546.80 1209.40,549.40 1206.65,551.05 1202.80,551.60"/>
    </edge>
    <edge id=":3127_9" function="internal">
        <lane id=":3127_9_0" index="0" speed="6.51" length="9.03" shape="1202.80,548.40 1205.25,548.05 1207.00,547.00 1208.05,545.25 1208.40,542.80"/>
    </edge>
    <edge id=":3127_10" function="internal">
        <lane id=":3127_10_0" index="0" speed="13.89" length="14.40" shape="1202.80,548.40 1217.20,548.40"/>
    </edge>
    <edge id=":3127_11" function="internal">
        <lane id=":3127_11_0" index="0" speed="8.00" length="4.07" shape="1202.80,548.40 1206.65,548.95 1206.80,549.04"/>
    </edge>
    <edge id=":3127_15" function="internal">
        <lane id=":3127_15_0" index="0" speed="8.00" length="10.13" shape="1206.80,549.04 1209.40,550.60 1211.05,553.35 1211.60,557.20"/>
    </edge>
    <edge id=":3136_0" function="internal">
        <lane id=":3136_0_0" index="0" speed="6.51" length="9.03" shape="1208.40,777.20 1208.05,774.75 1207.00,773.00 1205.25,771.95 1202.80,771.60"/>
    </edge>
    <edge id=":3136_1" function="internal">
        <lane id=":3136_1_0" index="0" speed="13.89" length="14.40" shape="1208.40,777.20 1208.40,762.80"/>
    </edge>
    <edge id=":3136_2" function="internal">
        <lane id=":3136_2_0" index="0" speed="13.89" length="14.40" shape="1211.60,762.80 1211.60,777.20"/>
    </edge>
    <edge id=":3136_3" function="internal">
        <lane id=":3136_3_0" index="0" speed="8.00" length="4.07" shape="1211.60,762.80 1211.05,766.65 1210.96,766.80"/>
    </edge>
    <edge id=":3136_6" function="internal">
        <lane id=":3136_6_0" index="0" speed="8.00" length="10.13" shape="1210.96,766.80 1209.40,769.40 1206.65,771.05 1202.80,771.60"/>
    </edge>
    <edge id=":3136_4" function="internal">
        <lane id=":3136_4_0" index="0" speed="6.51" length="9.03" shape="1202.80,768.40 1205.25,768.05 1207.00,767.00 1208.05,765.25 1208.40,762.80"/>
    </edge>
    <edge id=":3136_5" function="internal">
        <lane id=":3136_5_0" index="0" speed="8.00" length="14.19" shape="1202.80,768.40 1206.65,768.95 1209.40,770.60 1211.05,773.35 1211.60,777.20"/>
    </edge>
    <edge id=":3247_0" function="internal">
        <lane id=":3247_0_0" index="0" speed="13.89" length="14.40" shape="548.40,1107.20 548.40,1092.80"/>
    </edge>
    <edge id=":3247_1" function="internal">
        <lane id=":3247_1_0" index="0" speed="8.00" length="4.07" shape="548.40,1107.20 548.95,1103.35 549.04,1103.20"/>
    </edge>
    <edge id=":3247_6" function="internal">
        <lane id=":3247_6_0" index="0" speed="8.00" length="10.13" shape="549.04,1103.20 550.60,1100.60 553.35,1098.95 557.20,1098.40"/>
    </edge>
    <edge id=":3247_2" function="internal">
        <lane id=":3247_2_0" index="0" speed="6.51" length="9.03" shape="557.20,1101.60 554.75,1101.95 553.00,1103.00 551.95,1104.75 551.60,1107.20"/>
    </edge>
    <edge id=":3247_3" function="internal">
        <lane id=":3247_3_0" index="0" speed="8.00" length="14.19" shape="557.20,1101.60 553.35,1101.05 550.60,1099.40 548.95,1096.65 548.40,1092.80"/>
    </edge>
    <edge id=":3247_4" function="internal">
        <lane id=":3247_4_0" index="0" speed="6.51" length="9.03" shape="551.60,1092.80 551.95,1095.25 553.00,1097.00 554.75,1098.05 557.20,1098.40"/>
    </edge>
    <edge id=":3247_5" function="internal">
        <lane id=":3247_5_0" index="0" speed="13.89" length="14.40" shape="551.60,1092.80 551.60,1107.20"/>
    </edge>
    <edge id=":3371_0" function="internal">
        <lane id=":3371_0_0" index="0" speed="13.89" length="0.10" shape="1208.40,440.00 1208.40,440.00"/>
    </edge>
    <edge id=":3371_1" function="internal">
        <lane id=":3371_1_0" index="0" speed="13.89" length="0.10" shape="1211.60,440.00 1211.60,440.00"/>
    </edge>
    <edge id=":3391_0" function="internal">
        <lane id=":3391_0_0" index="0" speed="13.89" length="0.10" shape="1320.00,551.60 1320.00,551.60"/>
    </edge>
    <edge id=":3391_1" function="internal">
        <lane id=":3391_1_0" index="0" speed="13.89" length="0.10" shape="1320.00,548.40 1320.00,548.40"/>
    </edge>
    <edge id=":3397_0" function="internal">
        <lane id=":3397_0_0" index="0" speed="13.89" length="0.10" shape="1208.40,880.00 1208.40,880.00"/>
    </edge>
    <edge id=":3397_1" function="internal">
        <lane id=":3397_1_0" index="0" speed="13.89" length="0.10" shape="1211.60,880.00 1211.60,880.00"/>
    </edge>
    <edge id=":3507_0" function="internal">
        <lane id=":3507_0_0" index="0" speed="6.51" length="9.03" shape="1428.40,1217.20 1428.05,1214.75 1427.00,1213.00 1425.25,1211.95 1422.80,1211.60"/>
    </edge>
    <edge id=":3507_1" function="internal">
        <lane id=":3507_1_0" index="0" speed="13.89" length="14.40" shape="1428.40,1217.20 1428.40,1202.80"/>
    </edge>
    <edge id=":3507_2" function="internal">
        <lane id=":3507_2_0" index="0" speed="13.89" length="14.40" shape="1431.60,1202.80 1431.60,1217.20"/>
    </edge>
    <edge id=":3507_3" function="internal">
        <lane id=":3507_3_0" index="0" speed="8.00" length="4.07" shape="1431.60,1202.80 1431.05,1206.65 1430.96,1206.80"/>
    </edge>
    <edge id=":3507_6" function="internal">
        <lane id=":3507_6_0" index="0" speed="8.00" length="10.13" shape="1430.96,1206.80 1429.40,1209.40 1426.65,1211.05 1422.80,1211.60"/>
    </edge>
    <edge id=":3507_4" function="internal">
        <lane id=":3507_4_0" index="0" speed="6.51" length="9.03" shape="1422.80,1208.40 1425.25,1208.05 1427.00,1207.00 1428.05,1205.25 1428.40,1202.80"/>
    </edge>
    <edge id=":3507_5" function="internal">
        <lane id=":3507_5_0" index="0" speed="8.00" length="14.19" shape="1422.80,1208.40 1426.65,1208.95 1429.40,1210.60 1431.05,1213.35 1431.60,1217.20"/>
    </edge>
    <edge id=":3511_0" function="internal">
        <lane id=":3511_0_0" index="0" speed="6.51" length="9.03" shape="1428.40,1437.20 1428.05,1434.75 1427.00,1433.00 1425.25,1431.95 1422.80,1431.60"/>
    </edge>
    <edge id=":3511_1" function="internal">
        <lane id=":3511_1_0" index="0" speed="13.89" length="14.40" shape="1428.40,1437.20 1428.40,1422.80"/>
    </edge>
    <edge id=":3511_2" function="internal">
        <lane id=":3511_2_0" index="0" speed="13.89" length="14.40" shape="1431.60,1422.80 1431.60,1437.20"/>
    </edge>
    <edge id=":3511_3" function="internal">
        <lane id=":3511_3_0" index="0" speed="8.00" length="4.07" shape="1431.60,1422.80 1431.05,1426.65 1430.96,1426.80"/>
    </edge>
    <edge id=":3511_6" function="internal">
        <lane id=":3511_6_0" index="0" speed="8.00" length="10.13" shape="1430.96,1426.80 1429.40,1429.40 1426.65,1431.05 1422.80,1431.60"/>
    </edge>
    <edge id=":3511_4" function="internal">
        <lane id=":3511_4_0" index="0" speed="6.51" length="9.03" shape="1422.80,1428.40 1425.25,1428.05 1427.00,1427.00 1428.05,1425.25 1428.40,1422.80"/>
    </edge>
    <edge id=":3511_5" function="internal">
        <lane id=":3511_5_0" index="0" speed="8.00" length="14.19" shape="1422.80,1428.40 1426.65,1428.95 1429.40,1430.60 1431.05,1433.35 1431.60,1437.20"/>
    </edge>
    <edge id=":3531_0" function="internal">
        <lane id=":3531_0_0" index="0" speed="13.89" length="14.40" shape="337.20,1321.60 322.80,1321.60"/>
    </edge>
    <edge id=":3531_1" function="internal">
        <lane id=":3531_1_0" index="0" speed="8.00" length="4.07" shape="337.20,1321.60 333.35,1321.05 333.20,1320.96"/>
    </edge>
    <edge id=":3531_6" function="internal">
        <lane id=":3531_6_0" index="0" speed="8.00" length="10.13" shape="333.20,1320.96 330.60,1319.40 328.95,1316.65 328.40,1312.80"/>
    </edge>
    <edge id=":3531_2" function="internal">
        <lane id=":3531_2_0" index="0" speed="6.51" length="9.03" shape="331.60,1312.80 331.95,1315.25 333.00,1317.00 334.75,1318.05 337.20,1318.40"/>
    </edge>
    <edge id=":3531_3" function="internal">
        <lane id=":3531_3_0" index="0" speed="8.00" length="14.19" shape="331.60,1312.80 331.05,1316.65 329.40,1319.40 326.65,1321.05 322.80,1321.60"/>
    </edge>
    <edge id=":3531_4" function="internal">
        <lane id=":3531_4_0" index="0" speed="6.51" length="9.03" shape="322.80,1318.40 325.25,1318.05 327.00,1317.00 328.05,1315.25 328.40,1312.80"/>
    </edge>
    <edge id=":3531_5" function="internal">
        <lane id=":3531_5_0" index="0" speed="13.89" length="14.40" shape="322.80,1318.40 337.20,1318.40"/>
    </edge>
    <edge id=":3537_0" function="internal">
        <lane id=":3537_0_0" index="0" speed="6.08" length="7.74" shape="218.40,1213.20 218.70,1211.10 219.60,1209.60 221.10,1208.70 223.20,1208.40"/>
    </edge>
    <edge id=":3537_1" function="internal">
        <lane id=":3537_1_0" index="0" speed="3.90" length="2.58" shape="223.20,1211.60 222.50,1211.70 222.00,1212.00 221.70,1212.50 221.60,1213.20"/>
    </edge>
    <edge id=":3654_0" function="internal">
        <lane id=":3654_0_0" index="0" speed="13.89" length="14.40" shape="768.40,337.20 768.40,322.80"/>
    </edge>
    <edge id=":3654_1" function="internal">
        <lane id=":3654_1_0" index="0" speed="8.00" length="4.07" shape="768.40,337.20 768.95,333.35 769.04,333.20"/>
    </edge>
    <edge id=":3654_6" function="internal">
        <lane id=":3654_6_0" index="0" speed="8.00" length="10.13" shape="769.04,333.20 770.60,330.60 773.35,328.95 777.20,328.40"/>
    </edge>
    <edge id=":3654_2" function="internal">
        <lane id=":3654_2_0" index="0" speed="6.51" length="9.03" shape="777.20,331.60 774.75,331.95 773.00,333.00 771.95,334.75 771.60,337.20"/>
    </edge>
    <edge id=":3654_3" function="internal">
        <lane id=":3654_3_0" index="0" speed="8.00" length="14.19" shape="777.20,331.60 773.35,331.05 770.60,329.40 768.95,326.65 768.40,322.80"/>
    </edge>
    <edge id=":3654_4" function="internal">
        <lane id=":3654_4_0" index="0" speed="6.51" length="9.03" shape="771.60,322.80 771.95,325.25 773.00,327.00 774.75,328.05 777.20,328.40"/>
    </edge>
    <edge id=":3654_5" function="internal">
        <lane id=":3654_5_0" index="0" speed="13.89" length="14.40" shape="771.60,322.80 771.60,337.20"/>
    </edge>
    <edge id=":3656_0" function="internal">
        <lane id=":3656_0_0" index="0" speed="13.89" length="14.40" shape="887.20,441.60 872.80,441.60"/>
    </edge>
    <edge id=":3656_1" function="internal">
        <lane id=":3656_1_0" index="0" speed="8.00" length="4.07" shape="887.20,441.60 883.35,441.05 883.20,440.96"/>
    </edge>
    <edge id=":3656_6" function="internal">
        <lane id=":3656_6_0" index="0" speed="8.00" length="10.13" shape="883.20,440.96 880.60,439.40 878.95,436.65 878.40,432.80"/>
    </edge>
    <edge id=":3656_2" function="internal">
        <lane id=":3656_2_0" index="0" speed="6.51" length="9.03" shape="881.60,432.80 881.95,435.25 883.00,437.00 884.75,438.05 887.20,438.40"/>
    </edge>
    <edge id=":3656_3" function="internal">
        <lane id=":3656_3_0" index="0" speed="8.00" length="14.19" shape="881.60,432.80 881.05,436.65 879.40,439.40 876.65,441.05 872.80,441.60"/>
    </edge>
    <edge id=":3656_4" function="internal">
        <lane id=":3656_4_0" index="0" speed="6.51" length="9.03" shape="872.80,438.40 875.25,438.05 877.00,437.00 878.05,435.25 878.40,432.80"/>
    </edge>
    <edge id=":3656_5" function="internal">
        <lane id=":3656_5_0" index="0" speed="13.89" length="14.40" shape="872.80,438.40 887.20,438.40"/>
    </edge>
    <edge id=":3674_0" function="internal">
        <lane id=":3674_0_0" index="0" speed="10.77" length="10.63" shape="667.20,441.60 664.13,441.81 661.47,442.42 659.22,443.45 657.37,444.90"/>
    </edge>
    <edge id=":3674_1" function="internal">
        <lane id=":3674_1_0" index="0" speed="8.00" length="3.65" shape="667.20,441.60 663.59,441.08"/>
    </edge>
    <edge id=":3674_6" function="internal">
        <lane id=":3674_6_0" index="0" speed="8.00" length="10.54" shape="663.59,441.08 663.35,441.05 660.60,439.40 658.95,436.65 658.40,432.80"/>
    </edge>
    <edge id=":3674_2" function="internal">
        <lane id=":3674_2_0" index="0" speed="6.51" length="9.03" shape="661.60,432.80 661.95,435.25 663.00,437.00 664.75,438.05 667.20,438.40"/>
    </edge>
    <edge id=":3674_3" function="internal">
        <lane id=":3674_3_0" index="0" speed="11.94" length="13.14" shape="661.60,432.80 661.34,436.50 660.54,439.76 659.22,442.55 657.37,444.90"/>
    </edge>
    <edge id=":3674_4" function="internal">
        <lane id=":3674_4_0" index="0" speed="10.77" length="10.63" shape="655.10,442.63 656.55,440.78 657.58,438.53 658.19,435.87 658.40,432.80"/>
    </edge>
    <edge id=":3674_5" function="internal">
        <lane id=":3674_5_0" index="0" speed="11.96" length="13.20" shape="655.10,442.63 657.78,440.48 660.60,439.19 663.70,438.56 667.20,438.40"/>
    </edge>
    <edge id=":3887_0" function="internal">
        <lane id=":3887_0_0" index="0" speed="6.51" length="9.03" shape="1428.40,1107.20 1428.05,1104.75 1427.00,1103.00 1425.25,1101.95 1422.80,1101.60"/>
    </edge>
    <edge id=":3887_1" function="internal">
        <lane id=":3887_1_0" index="0" speed="13.89" length="14.40" shape="1428.40,1107.20 1428.40,1092.80"/>
    </edge>
    <edge id=":3887_2" function="internal">
        <lane id=":3887_2_0" index="0" speed="8.00" length="4.07" shape="1428.40,1107.20 1428.95,1103.35 1429.04,1103.20"/>
    </edge>
    <edge id=":3887_12" function="internal">
        <lane id=":3887_12_0" index="0" speed="8.00" length="10.13" shape="1429.04,1103.20 1430.60,1100.60 1433.35,1098.95 1437.20,1098.40"/>
    </edge>
    <edge id=":3887_3" function="internal">
        <lane id=":3887_3_0" index="0" speed="6.51" length="9.03" shape="1437.20,1101.60 1434.75,1101.95 1433.00,1103.00 1431.95,1104.75 1431.60,1107.20"/>
    </edge>
    <edge id=":3887_4" function="internal">
        <lane id=":3887_4_0" index="0" speed="13.89" length="14.40" shape="1437.20,1101.60 1422.80,1101.60"/>
    </edge>
    <edge id=":3887_5" function="internal">
        <lane id=":3887_5_0" index="0" speed="8.00" length="4.07" shape="1437.20,1101.60 1433.35,1101.05 1433.20,1100.96"/>
    </edge>
    <edge id=":3887_13" function="internal">
        <lane id=":3887_13_0" index="0" speed="8.00" length="10.13" shape="1433.20,1100.96 1430.60,1099.40 1428.95,1096.65 1428.40,1092.80"/>
    </edge>
    <edge id=":3887_6" function="internal">
        <lane id=":3887_6_0" index="0" speed="6.51" length="9.03" shape="1431.60,1092.80 1431.95,1095.25 1433.00,1097.00 1434.75,1098.05 1437.20,1098.40"/>
    </edge>
    <edge id=":3887_7" function="internal">
        <lane id=":3887_7_0" index="0" speed="13.89" length="14.40" shape="1431.60,1092.80 1431.60,1107.20"/>
    </edge>
    <edge id=":3887_8" function="internal">
        <lane id=":3887_8_0" index="0" speed="8.00" length="4.07" shape="1431.60,1092.80 1431.05,1096.65 1430.96,1096.80"/>
    </edge>
    <edge id=":3887_14" function="internal">
        <lane id=":3887_14_0" index="0" speed="8.00" length="10.13" shape="1430.96,1096.80 1429.40,1099.40 1426.65,1101.05 1422.80,1101.60"/>
    </edge>
    <edge id=":3887_9" function="internal">
        <lane id=":3887_9_0" index="0" speed="6.51" length="9.03" shape="1422.80,1098.40 1425.25,1098.05 1427.00,1097.00 1428.05,1095.25 1428.40,1092.80"/>
    </edge>
    <edge id=":3887_10" function="internal">
        <lane id=":3887_10_0" index="0" speed="13.89" length="14.40" shape="1422.80,1098.40 1437.20,1098.40"/>
    </edge>
    <edge id=":3887_11" function="internal">
        <lane id=":3887_11_0" index="0" speed="8.00" length="4.07" shape="1422.80,1098.40 1426.65,1098.95 1426.80,1099.04"/>
    </edge>
    <edge id=":3887_15" function="internal">
        <lane id=":3887_15_0" index="0" speed="8.00" length="10.13" shape="1426.80,1099.04 1429.40,1100.60 1431.05,1103.35 1431.60,1107.20"/>
    </edge>
    <edge id=":3889_0" function="internal">
        <lane id=":3889_0_0" index="0" speed="6.51" length="9.03" shape="1318.40,1437.20 1318.05,1434.75 1317.00,1433.00 1315.25,1431.95 1312.80,1431.60"/>
    </edge>
    <edge id=":3889_1" function="internal">
        <lane id=":3889_1_0" index="0" speed="8.00" length="14.19" shape="1318.40,1437.20 1318.95,1433.35 1320.60,1430.60 1323.35,1428.95 1327.20,1428.40"/>
    </edge>
    <edge id=":3889_2" function="internal">
        <lane id=":3889_2_0" index="0" speed="6.51" length="9.03" shape="1327.20,1431.60 1324.75,1431.95 1323.00,1433.00 1321.95,1434.75 1321.60,1437.20"/>
    </edge>
    <edge id=":3889_3" function="internal">
        <lane id=":3889_3_0" index="0" speed="13.89" length="14.40" shape="1327.20,1431.60 1312.80,1431.60"/>
    </edge>
    <edge id=":3889_4" function="internal">
        <lane id=":3889_4_0" index="0" speed="13.89" length="14.40" shape="1312.80,1428.40 1327.20,1428.40"/>
    </edge>
    <edge id=":3889_5" function="internal">
        <lane id=":3889_5_0" index="0" speed="8.00" length="4.07" shape="1312.80,1428.40 1316.65,1428.95 1316.80,1429.04"/>
    </edge>
    <edge id=":3889_6" function="internal">
        <lane id=":3889_6_0" index="0" speed="8.00" length="10.13" shape="1316.80,1429.04 1319.40,1430.60 1321.05,1433.35 1321.60,1437.20"/>
    </edge>
    <edge id=":3891_0" function="internal">
        <lane id=":3891_0_0" index="0" speed="6.08" length="7.74" shape="1431.60,1536.80 1431.30,1538.90 1430.40,1540.40 1428.90,1541.30 1426.80,1541.60"/>
    </edge>
    <edge id=":3891_1" function="internal">
        <lane id=":3891_1_0" index="0" speed="3.90" length="2.58" shape="1426.80,1538.40 1427.50,1538.30 1428.00,1538.00 1428.30,1537.50 1428.40,1536.80"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1437.20 1098.05,1434.75 1097.00,1433.00 1095.25,1431.95 1092.80,1431.60"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1437.20 1098.40,1422.80"/>
    </edge>
    <edge id=":39_2" function="internal">
        <lane id=":39_2_0" index="0" speed="8.00" length="4.07" shape="1098.40,1437.20 1098.95,1433.35 1099.04,1433.20"/>
    </edge>
    <edge id=":39_12" function="internal">
        <lane id=":39_12_0" index="0" speed="8.00" length="10.13" shape="1099.04,1433.20 1100.60,1430.60 1103.35,1428.95 1107.20,1428.40"/>
    </edge>
    <edge id=":39_3" function="internal">
        <lane id=":39_3_0" index="0" speed="6.51" length="9.03" shape="1107.20,1431.60 1104.75,1431.95 1103.00,1433.00 1101.95,1434.75 1101.60,1437.20"/>
    </edge>
    <edge id=":39_4" function="internal">
        <lane id=":39_4_0" index="0" speed="13.89" length="14.40" shape="1107.20,1431.60 1092.80,1431.60"/>
    </edge>
    <edge id=":39_5" function="internal">
        <lane id=":39_5_0" index="0" speed="8.00" length="4.07" shape="1107.20,1431.60 1103.35,1431.05 1103.20,1430.96"/>
    </edge>
    <edge id=":39_13" function="internal">
        <lane id=":39_13_0" index="0" speed="8.00" length="10.13" shape="1103.20,1430.96 1100.60,1429.40 1098.95,1426.65 1098.40,1422.80"/>
    </edge>
    <edge id=":39_6" function="internal">
        <lane id=":39_6_0" index="0" speed="6.51" length="9.03" shape="1101.60,1422.80 1101.95,1425.25 1103.00,1427.00 1104.75,1428.05 1107.20,1428.40"/>
    </edge>
    <edge id=":39_7" function="internal">
        <lane id=":39_7_0" index="0" speed="13.89" length="14.40" shape="1101.60,1422.80 1101.60,1437.20"/>
    </edge>
    <edge id=":39_8" function="internal">
        <lane id=":39_8_0" index="0" speed="8.00" length="4.07" shape="1101.60,1422.80 1101.05,1426.65 1100.96,1426.80"/>
    </edge>
    <edge id=":39_14" function="internal">
        <lane id=":39_14_0" index="0" speed="8.00" length="10.13" shape="1100.96,1426.80 1099.40,1429.40 1096.65,1431.05 1092.80,1431.60"/>
    </edge>
    <edge id=":39_9" function="internal">
        <lane id=":39_9_0" index="0" speed="6.51" length="9.03" shape="1092.80,1428.40 1095.25,1428.05 1097.00,1427.00 1098.05,1425.25 1098.40,1422.80"/>
    </edge>
    <edge id=":39_10" function="internal">
        <lane id=":39_10_0" index="0" speed="13.89" length="14.40" shape="1092.80,1428.40 1107.20,1428.40"/>
    </edge>
    <edge id=":39_11" function="internal">
        <lane id=":39_11_0" index="0" speed="8.00" length="4.07" shape="1092.80,1428.40 1096.65,1428.95 1096.80,1429.04"/>
    </edge>
    <edge id=":39_15" function="internal">
        <lane id=":39_15_0" index="0" speed="8.00" length="10.13" shape="1096.80,1429.04 1099.40,1430.60 1101.05,1433.35 1101.60,1437.20"/>
    </edge>
    <edge id=":3909_0" function="internal">
        <lane id=":3909_0_0" index="0" speed="6.51" length="9.03" shape="878.40,337.20 878.05,334.75 877.00,333.00 875.25,331.95 872.80,331.60"/>
    </edge>
    <edge id=":3909_1" function="internal">
        <lane id=":3909_1_0" index="0" speed="8.00" length="14.19" shape="878.40,337.20 878.95,333.35 880.60,330.60 883.35,328.95 887.20,328.40"/>
    </edge>
    <edge id=":3909_2" function="internal">
        <lane id=":3909_2_0" index="0" speed="6.51" length="9.03" shape="887.20,331.60 884.75,331.95 883.00,333.00 881.95,334.75 881.60,337.20"/>
    </edge>
    <edge id=":3909_3" function="internal">
        <lane id=":3909_3_0" index="0" speed="13.89" length="14.40" shape="887.20,331.60 872.80,331.60"/>
    </edge>
    <edge id=":3909_4" function="internal">
        <lane id=":3909_4_0" index="0" speed="13.89" length="14.40" shape="872.80,328.40 887.20,328.40"/>
    </edge>
    <edge id=":3909_5" function="internal">
        <lane id=":3909_5_0" index="0" speed="8.00" length="4.07" shape="872.80,328.40 876.65,328.95 876.80,329.04"/>
    </edge>
    <edge id=":3909_6" function="internal">
        <lane id=":3909_6_0" index="0" speed="8.00" length="10.13" shape="876.80,329.04 879.40,330.60 881.05,333.35 881.60,337.20"/>
    </edge>
    <edge id=":3926_0" function="internal">
        <lane id=":3926_0_0" index="0" speed="6.51" length="9.03" shape="1428.40,997.20 1428.05,994.75 1427.00,993.00 1425.25,991.95 1422.80,991.60"/>
    </edge>
    <edge id=":3926_1" function="internal">
        <lane id=":3926_1_0" index="0" speed="13.89" length="14.40" shape="1428.40,997.20 1428.40,982.80"/>
    </edge>
    <edge id=":3926_2" function="internal">
        <lane id=":3926_2_0" index="0" speed="8.00" length="4.07" shape="1428.40,997.20 1428.95,993.35 1429.04,993.20"/>
    </edge>
    <edge id=":3926_12" function="internal">
        <lane id=":3926_12_0" index="0" speed="8.00" length="10.13" shape="1429.04,993.20 1430.60,990.60 1433.35,988.95 1437.20,988.40"/>
    </edge>
    <edge id=":3926_3" function="internal">
        <lane id=":3926_3_0" index="0" speed="6.51" length="9.03" shape="1437.20,991.60 1434.75,991.95 1433.00,993.00 1431.95,994.75 1431.60,997.20"/>
    </edge>
    <edge id=":3926_4" function="internal">
        <lane id=":3926_4_0" index="0" speed="13.89" length="14.40" shape="1437.20,991.60 1422.80,991.60"/>
    </edge>
    <edge id=":3926_5" function="internal">
        <lane id=":3926_5_0" index="0" speed="8.00" length="4.07" shape="1437.20,991.60 1433.35,991.05 1433.20,990.96"/>
    </edge>
    <edge id=":3926_13" function="internal">
        <lane id=":3926_13_0" index="0" speed="8.00" length="10.13" shape="1433.20,990.96 1430.60,989.40 1428.95,986.65 1428.40,982.80"/>
    </edge>
    <edge id=":3926_6" function="internal">
        <lane id=":3926_6_0" index="0" speed="6.51" length="9.03" shape="1431.60,982.80 1431.95,985.25 1433.00,987.00 1434.75,988.05 1437.20,988.40"/>
    </edge>
    <edge id=":3926_7" function="internal">
        <lane id=":3926_7_0" index="0" speed="13.89" length="14.40" shape="1431.60,982.80 1431.60,997.20"/>
    </edge>
    <edge id=":3926_8" function="internal">
        <lane id=":3926_8_0" index="0" speed="8.00" length="4.07" shape="1431.60,982.80 1431.05,986.65 1430.96,986.80"/>
    </edge>
    <edge id=":3926_14" function="internal">
        <lane id=":3926_14_0" index="0" speed="8.00" length="10.13" shape="1430.96,986.80 1429.40,989.40 1426.65,991.05 1422.80,991.60"/>
    </edge>
    <edge id=":3926_9" function="internal">
        <lane id=":3926_9_0" index="0" speed="6.51" length="9.03" shape="1422.80,988.40 1425.25,988.05 1427.00,987.00 1428.05,985.25 1428.40,982.80"/>
    </edge>
    <edge id=":3926_10" function="internal">
        <lane id=":3926_10_0" index="0" speed="13.89" length="14.40" shape="1422.80,988.40 1437.20,988.40"/>
    </edge>
    <edge id=":3926_11" function="internal">
        <lane id=":3926_11_0" index="0" speed="8.00" length="4.07" shape="1422.80,988.40 1426.65,988.95 1426.80,989.04"/>
    </edge>
    <edge id=":3926_15" function="internal">
        <lane id=":3926_15_0" index="0" speed="8.00" length="10.13" shape="1426.80,989.04 1429.40,990.60 1431.05,993.35 1431.60,997.20"/>
    </edge>
    <edge id=":3933_0" function="internal">
        <lane id=":3933_0_0" index="0" speed="6.51" length="9.03" shape="878.40,1767.20 878.05,1764.75 877.00,1763.00 875.25,1761.95 872.80,1761.60"/>
    </edge>
    <edge id=":3933_1" function="internal">
        <lane id=":3933_1_0" index="0" speed="13.89" length="14.40" shape="878.40,1767.20 878.40,1752.80"/>
    </edge>
    <edge id=":3933_2" function="internal">
        <lane id=":3933_2_0" index="0" speed="8.00" length="4.07" shape="878.40,1767.20 878.95,1763.35 879.04,1763.20"/>
    </edge>
    <edge id=":3933_12" function="internal">
        <lane id=":3933_12_0" index="0" speed="8.00" length="10.13" shape="879.04,1763.20 880.60,1760.60 883.35,1758.95 887.20,1758.40"/>
    </edge>
    <edge id=":3933_3" function="internal">
        <lane id=":3933_3_0" index="0" speed="6.51" length="9.03" shape="887.20,1761.60 884.75,1761.95 883.00,1763.00 881.95,1764.75 881.60,1767.20"/>
    </edge>
    <edge id=":3933_4" function="internal">
        <lane id=":3933_4_0" index="0" speed="13.89" length="14.40" shape="887.20,1761.60 872.80,1761.60"/>
    </edge>
    <edge id=":3933_5" function="internal">
        <lane id=":3933_5_0" index="0" speed="8.00" length="4.07" shape="887.20,1761.60 883.35,1761.05 883.20,1760.96"/>
    </edge>
    <edge id=":3933_13" function="internal">
        <lane id=":3933_13_0" index="0" speed="8.00" length="10.13" shape="883.20,1760.96 880.60,1759.40 878.95,1756.65 878.40,1752.80"/>
    </edge>
    <edge id=":3933_6" function="internal">
        <lane id=":3933_6_0" index="0" speed="6.51" length="9.03" shape="881.60,1752.80 881.95,1755.25 883.00,1757.00 884.75,1758.05 887.20,1758.40"/>
    </edge>
    <edge id=":3933_7" function="internal">
        <lane id=":3933_7_0" index="0" speed="13.89" length="14.40" shape="881.60,1752.80 881.60,1767.20"/>
    </edge>
    <edge id=":3933_8" function="internal">
        <lane id=":3933_8_0" index="0" speed="8.00" length="4.07" shape="881.60,1752.80 881.05,1756.65 880.96,1756.80"/>
    </edge>
    <edge id=":3933_14" function="internal">
        <lane id=":3933_14_0" index="0" speed="8.00" length="10.13" shape="880.96,1756.80 879.40,1759.40 876.65,1761.05 872.80,1761.60"/>
    </edge>
    <edge id=":3933_9" function="internal">
        <lane id=":3933_9_0" index="0" speed="6.51" length="9.03" shape="872.80,1758.40 875.25,1758.05 877.00,1757.00 878.05,1755.25 878.40,1752.80"/>
    </edge>
    <edge id=":3933_10" function="internal">
        <lane id=":3933_10_0" index="0" speed="13.89" length="14.40" shape="872.80,1758.40 887.20,1758.40"/>
    </edge>
    <edge id=":3933_11" function="internal">
        <lane id=":3933_11_0" index="0" speed="8.00" length="4.07" shape="872.80,1758.40 876.65,1758.95 876.80,1759.04"/>
    </edge>
    <edge id=":3933_15" function="internal">
        <lane id=":3933_15_0" index="0" speed="8.00" length="10.13" shape="876.80,1759.04 879.40,1760.60 881.05,1763.35 881.60,1767.20"/>
    </edge>
    <edge id=":3952_0" function="internal">
        <lane id=":3952_0_0" index="0" speed="6.51" length="9.03" shape="988.40,337.20 988.05,334.75 987.00,333.00 985.25,331.95 982.80,331.60"/>
    </edge>
    <edge id=":3952_1" function="internal">
        <lane id=":3952_1_0" index="0" speed="13.89" length="14.40" shape="988.40,337.20 988.40,322.80"/>
    </edge>
    <edge id=":3952_2" function="internal">
        <lane id=":3952_2_0" index="0" speed="8.00" length="4.07" shape="988.40,337.20 988.95,333.35 989.04,333.20"/>
    </edge>
    <edge id=":3952_12" function="internal">
        <lane id=":3952_12_0" index="0" speed="8.00" length="10.13" shape="989.04,333.20 990.60,330.60 993.35,328.95 997.20,328.40"/>
    </edge>
    <edge id=":3952_3" function="internal">
        <lane id=":3952_3_0" index="0" speed="6.51" length="9.03" shape="997.20,331.60 994.75,331.95 993.00,333.00 991.95,334.75 991.60,337.20"/>
    </edge>
    <edge id=":3952_4" function="internal">
        <lane id=":3952_4_0" index="0" speed="13.89" length="14.40" shape="997.20,331.60 982.80,331.60"/>
    </edge>
    <edge id=":3952_5" function="internal">
        <lane id=":3952_5_0" index="0" speed="8.00" length="4.07" shape="997.20,331.60 993.35,331.05 993.20,330.96"/>
    </edge>
    <edge id=":3952_13" function="internal">
        <lane id=":3952_13_0" index="0" speed="8.00" length="10.13" shape="993.20,330.96 990.60,329.40 988.95,326.65 988.40,322.80"/>
    </edge>
    <edge id=":3952_6" function="internal">
        <lane id=":3952_6_0" index="0" speed="6.51" length="9.03" shape="991.60,322.80 991.95,325.25 993.00,327.00 994.75,328.05 997.20,328.40"/>
    </edge>
    <edge id=":3952_7" function="internal">
        <lane id=":3952_7_0" index="0" speed="13.89" length="14.40" shape="991.60,322.80 991.60,337.20"/>
    </edge>
    <edge id=":3952_8" function="internal">
        <lane id=":3952_8_0" index="0" speed="8.00" length="4.07" shape="991.60,322.80 991.05,326.65 990.96,326.80"/>
    </edge>
    <edge id=":3952_14" function="internal">
        <lane id=":3952_14_0" index="0" speed="8.00" length="10.13" shape="990.96,326.80 989.40,329.40 986.65,331.05 982.80,331.60"/>
    </edge>
    <edge id=":3952_9" function="internal">
        <lane id=":3952_9_0" index="0" speed="6.51" length="9.03" shape="982.80,328.40 985.25,328.05 987.00,327.00 988.05,325.25 988.40,322.80"/>
    </edge>
    <edge id=":3952_10" function="internal">
        <lane id=":3952_10_0" index="0" speed="13.89" length="14.40" shape="982.80,328.40 997.20,328.40"/>
    </edge>
    <edge id=":3952_11" function="internal">
        <lane id=":3952_11_0" index="0" speed="8.00" length="4.07" shape="982.80,328.40 986.65,328.95 986.80,329.04"/>
    </edge>
    <edge id=":3952_15" function="internal">
        <lane id=":3952_15_0" index="0" speed="8.00" length="10.13" shape="986.80,329.04 989.40,330.60 991.05,333.35 991.60,337.20"/>
    </edge>
    <edge id=":3959_0" function="internal">
        <lane id=":3959_0_0" index="0" speed="6.63" length="3.77" shape="548.40,551.33 548.49,550.37 548.75,549.48 549.19,548.67 549.81,547.93"/>
    </edge>
    <edge id=":3959_1" function="internal">
        <lane id=":3959_1_0" index="0" speed="4.20" length="1.26" shape="552.07,550.19 551.86,550.44 551.72,550.71 551.63,551.01 551.60,551.33"/>
    </edge>
    <edge id=":3968_0" function="internal">
        <lane id=":3968_0_0" index="0" speed="3.90" length="2.58" shape="1428.40,883.20 1428.30,882.50 1428.00,882.00 1427.50,881.70 1426.80,881.60"/>
    </edge>
    <edge id=":3968_1" function="internal">
        <lane id=":3968_1_0" index="0" speed="6.08" length="7.74" shape="1426.80,878.40 1428.90,878.70 1430.40,879.60 1431.30,881.10 1431.60,883.20"/>
    </edge>
    <edge id=":3970_0" function="internal">
        <lane id=":3970_0_0" index="0" speed="3.90" length="2.58" shape="1538.40,993.20 1538.30,992.50 1538.00,992.00 1537.50,991.70 1536.80,991.60"/>
    </edge>
    <edge id=":3970_1" function="internal">
        <lane id=":3970_1_0" index="0" speed="6.08" length="7.74" shape="1536.80,988.40 1538.90,988.70 1540.40,989.60 1541.30,991.10 1541.60,993.20"/>
    </edge>
    <edge id=":3981_0" function="internal">
        <lane id=":3981_0_0" index="0" speed="13.89" length="14.40" shape="878.40,1877.20 878.40,1862.80"/>
    </edge>
    <edge id=":3981_1" function="internal">
        <lane id=":3981_1_0" index="0" speed="8.00" length="4.07" shape="878.40,1877.20 878.95,1873.35 879.04,1873.20"/>
    </edge>
    <edge id=":3981_6" function="internal">
        <lane id=":3981_6_0" index="0" speed="8.00" length="10.13" shape="879.04,1873.20 880.60,1870.60 883.35,1868.95 887.20,1868.40"/>
    </edge>
    <edge id=":3981_2" function="internal">
        <lane id=":3981_2_0" index="0" speed="6.51" length="9.03" shape="887.20,1871.60 884.75,1871.95 883.00,1873.00 881.95,1874.75 881.60,1877.20"/>
    </edge>
    <edge id=":3981_3" function="internal">
        <lane id=":3981_3_0" index="0" speed="8.00" length="14.19" shape="887.20,1871.60 883.35,1871.05 880.60,1869.40 878.95,1866.65 878.40,1862.80"/>
    </edge>
    <edge id=":3981_4" function="internal">
        <lane id=":3981_4_0" index="0" speed="6.51" length="9.03" shape="881.60,1862.80 881.95,1865.25 883.00,1867.00 884.75,1868.05 887.20,1868.40"/>
    </edge>
    <edge id=":3981_5" function="internal">
        <lane id=":3981_5_0" index="0" speed="13.89" length="14.40" shape="881.60,1862.80 881.60,1877.20"/>
    </edge>
    <edge id=":3985_0" function="internal">
        <lane id=":3985_0_0" index="0" speed="13.89" length="0.10" shape="990.00,1761.60 990.00,1761.60"/>
    </edge>
    <edge id=":3985_1" function="internal">
        <lane id=":3985_1_0" index="0" speed="13.89" length="0.10" shape="990.00,1758.40 990.00,1758.40"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="6.51" length="9.03" shape="988.40,1327.20 988.05,1324.75 987.00,1323.00 985.25,1321.95 982.80,1321.60"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="13.89" length="14.40" shape="988.40,1327.20 988.40,1312.80"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="8.00" length="4.07" shape="988.40,1327.20 988.95,1323.35 989.04,1323.20"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" speed="8.00" length="10.13" shape="989.04,1323.20 990.60,1320.60 993.35,1318.95 997.20,1318.40"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="6.51" length="9.03" shape="997.20,1321.60 994.75,1321.95 993.00,1323.00 991.95,1324.75 991.60,1327.20"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="13.89" length="14.40" shape="997.20,1321.60 982.80,1321.60"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="8.00" length="4.07" shape="997.20,1321.60 993.35,1321.05 993.20,1320.96"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" speed="8.00" length="10.13" shape="993.20,1320.96 990.60,1319.40 988.95,1316.65 988.40,1312.80"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="6.51" length="9.03" shape="991.60,1312.80 991.95,1315.25 993.00,1317.00 994.75,1318.05 997.20,1318.40"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="13.89" length="14.40" shape="991.60,1312.80 991.60,1327.20"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="8.00" length="4.07" shape="991.60,1312.80 991.05,1316.65 990.96,1316.80"/>
    </edge>
    <edge id=":4_14" function="internal">
        <lane id=":4_14_0" index="0" speed="8.00" length="10.13" shape="990.96,1316.80 989.40,1319.40 986.65,1321.05 982.80,1321.60"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="6.51" length="9.03" shape="982.80,1318.40 985.25,1318.05 987.00,1317.00 988.05,1315.25 988.40,1312.80"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" speed="13.89" length="14.40" shape="982.80,1318.40 997.20,1318.40"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="8.00" length="4.07" shape="982.80,1318.40 986.65,1318.95 986.80,1319.04"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" speed="8.00" length="10.13" shape="986.80,1319.04 989.40,1320.60 991.05,1323.35 991.60,1327.20"/>
    </edge>
    <edge id=":410_0" function="internal">
        <lane id=":410_0_0" index="0" speed="6.51" length="9.03" shape="768.40,1217.20 768.05,1214.75 767.00,1213.00 765.25,1211.95 762.80,1211.60"/>
    </edge>
    <edge id=":410_1" function="internal">
        <lane id=":410_1_0" index="0" speed="13.89" length="14.40" shape="768.40,1217.20 768.40,1202.80"/>
    </edge>
    <edge id=":410_2" function="internal">
        <lane id=":410_2_0" index="0" speed="8.00" length="4.07" shape="768.40,1217.20 768.95,1213.35 769.04,1213.20"/>
    </edge>
    <edge id=":410_12" function="internal">
        <lane id=":410_12_0" index="0" speed="8.00" length="10.13" shape="769.04,1213.20 770.60,1210.60 773.35,1208.95 777.20,1208.40"/>
    </edge>
    <edge id=":410_3" function="internal">
        <lane id=":410_3_0" index="0" speed="6.51" length="9.03" shape="777.20,1211.60 774.75,1211.95 773.00,1213.00 771.95,1214.75 771.60,1217.20"/>
    </edge>
    <edge id=":410_4" function="internal">
        <lane id=":410_4_0" index="0" speed="13.89" length="14.40" shape="777.20,1211.60 762.80,1211.60"/>
    </edge>
    <edge id=":410_5" function="internal">
        <lane id=":410_5_0" index="0" speed="8.00" length="4.07" shape="777.20,1211.60 773.35,1211.05 773.20,1210.96"/>
    </edge>
    <edge id=":410_13" function="internal">
        <lane id=":410_13_0" index="0" speed="8.00" length="10.13" shape="773.20,1210.96 770.60,1209.40 768.95,1206.65 768.40,1202.80"/>
    </edge>
    <edge id=":410_6" function="internal">
        <lane id=":410_6_0" index="0" speed="6.51" length="9.03" shape="771.60,1202.80 771.95,1205.25 773.00,1207.00 774.75,1208.05 777.20,1208.40"/>
    </edge>
    <edge id=":410_7" function="internal">
        <lane id=":410_7_0" index="0" speed="13.89" length="14.40" shape="771.60,1202.80 771.60,1217.20"/>
    </edge>
    <edge id=":410_8" function="internal">
        <lane id=":410_8_0" index="0" speed="8.00" length="4.07" shape="771.60,1202.80 771.05,1206.65 770.96,1206.80"/>
    </edge>
    <edge id=":410_14" function="internal">
        <lane id=":410_14_0" index="0" speed="8.00" length="10.13" shape="770.96,1206.80 769.40,1209.40 766.65,1211.05 762.80,1211.60"/>
    </edge>
    <edge id=":410_9" function="internal">
        <lane id=":410_9_0" index="0" speed="6.51" length="9.03" shape="762.80,1208.40 765.25,1208.05 767.00,1207.00 768.05,1205.25 768.40,1202.80"/>
    </edge>
    <edge id=":410_10" function="internal">
        <lane id=":410_10_0" index="0" speed="13.89" length="14.40" shape="762.80,1208.40 777.20,1208.40"/>
    </edge>
    <edge id=":410_11" function="internal">
        <lane id=":410_11_0" index="0" speed="8.00" length="4.07" shape="762.80,1208.40 766.65,1208.95 766.80,1209.04"/>
    </edge>
    <edge id=":410_15" function="internal">
        <lane id=":410_15_0" index="0" speed="8.00" length="10.13" shape="766.80,1209.04 769.40,1210.60 771.05,1213.35 771.60,1217.20"/>
    </edge>
    <edge id=":4202_0" function="internal">
        <lane id=":4202_0_0" index="0" speed="13.89" length="14.40" shape="997.20,441.60 982.80,441.60"/>
    </edge>
    <edge id=":4202_1" function="internal">
        <lane id=":4202_1_0" index="0" speed="8.00" length="4.07" shape="997.20,441.60 993.35,441.05 993.20,440.96"/>
    </edge>
    <edge id=":4202_6" function="internal">
        <lane id=":4202_6_0" index="0" speed="8.00" length="10.13" shape="993.20,440.96 990.60,439.40 988.95,436.65 988.40,432.80"/>
    </edge>
    <edge id=":4202_2" function="internal">
        <lane id=":4202_2_0" index="0" speed="6.51" length="9.03" shape="991.60,432.80 991.95,435.25 993.00,437.00 994.75,438.05 997.20,438.40"/>
    </edge>
    <edge id=":4202_3" function="internal">
        <lane id=":4202_3_0" index="0" speed="8.00" length="14.19" shape="991.60,432.80 991.05,436.65 989.40,439.40 986.65,441.05 982.80,441.60"/>
    </edge>
    <edge id=":4202_4" function="internal">
        <lane id=":4202_4_0" index="0" speed="6.51" length="9.03" shape="982.80,438.40 985.25,438.05 987.00,437.00 988.05,435.25 988.40,432.80"/>
    </edge>
    <edge id=":4202_5" function="internal">
        <lane id=":4202_5_0" index="0" speed="13.89" length="14.40" shape="982.80,438.40 997.20,438.40"/>
    </edge>
    <edge id=":4205_0" function="internal">
        <lane id=":4205_0_0" index="0" speed="3.90" length="2.58" shape="658.40,333.20 658.30,332.50 658.00,332.00 657.50,331.70 656.80,331.60"/>
    </edge>
    <edge id=":4205_1" function="internal">
        <lane id=":4205_1_0" index="0" speed="6.08" length="7.74" shape="656.80,328.40 658.90,328.70 660.40,329.60 661.30,331.10 661.60,333.20"/>
    </edge>
    <edge id=":421_0" function="internal">
        <lane id=":421_0_0" index="0" speed="6.51" length="9.03" shape="988.40,997.20 988.05,994.75 987.00,993.00 985.25,991.95 982.80,991.60"/>
    </edge>
    <edge id=":421_1" function="internal">
        <lane id=":421_1_0" index="0" speed="13.89" length="14.40" shape="988.40,997.20 988.40,982.80"/>
    </edge>
    <edge id=":421_2" function="internal">
        <lane id=":421_2_0" index="0" speed="13.89" length="14.40" shape="991.60,982.80 991.60,997.20"/>
    </edge>
    <edge id=":421_3" function="internal">
        <lane id=":421_3_0" index="0" speed="8.00" length="4.07" shape="991.60,982.80 991.05,986.65 990.96,986.80"/>
    </edge>
    <edge id=":421_6" function="internal">
        <lane id=":421_6_0" index="0" speed="8.00" length="10.13" shape="990.96,986.80 989.40,989.40 986.65,991.05 982.80,991.60"/>
    </edge>
    <edge id=":421_4" function="internal">
        <lane id=":421_4_0" index="0" speed="6.51" length="9.03" shape="982.80,988.40 985.25,988.05 987.00,987.00 988.05,985.25 988.40,982.80"/>
    </edge>
    <edge id=":421_5" function="internal">
        <lane id=":421_5_0" index="0" speed="8.00" length="14.19" shape="982.80,988.40 986.65,988.95 989.40,990.60 991.05,993.35 991.60,997.20"/>
    </edge>
    <edge id=":425_0" function="internal">
        <lane id=":425_0_0" index="0" speed="13.89" length="14.40" shape="887.20,1101.60 872.80,1101.60"/>
    </edge>
    <edge id=":425_1" function="internal">
        <lane id=":425_1_0" index="0" speed="8.00" length="4.07" shape="887.20,1101.60 883.35,1101.05 883.20,1100.96"/>
    </edge>
    <edge id=":425_6" function="internal">
        <lane id=":425_6_0" index="0" speed="8.00" length="10.13" shape="883.20,1100.96 880.60,1099.40 878.95,1096.65 878.40,1092.80"/>
    </edge>
    <edge id=":425_2" function="internal">
        <lane id=":425_2_0" index="0" speed="6.51" length="9.03" shape="881.60,1092.80 881.95,1095.25 883.00,1097.00 884.75,1098.05 887.20,1098.40"/>
    </edge>
    <edge id=":425_3" function="internal">
        <lane id=":425_3_0" index="0" speed="8.00" length="14.19" shape="881.60,1092.80 881.05,1096.65 879.40,1099.40 876.65,1101.05 872.80,1101.60"/>
    </edge>
    <edge id=":425_4" function="internal">
        <lane id=":425_4_0" index="0" speed="6.51" length="9.03" shape="872.80,1098.40 875.25,1098.05 877.00,1097.00 878.05,1095.25 878.40,1092.80"/>
    </edge>
    <edge id=":425_5" function="internal">
        <lane id=":425_5_0" index="0" speed="13.89" length="14.40" shape="872.80,1098.40 887.20,1098.40"/>
    </edge>
    <edge id=":4522_0" function="internal">
        <lane id=":4522_0_0" index="0" speed="13.89" length="14.40" shape="1547.20,1101.60 1532.80,1101.60"/>
    </edge>
    <edge id=":4522_1" function="internal">
        <lane id=":4522_1_0" index="0" speed="8.00" length="4.07" shape="1547.20,1101.60 1543.35,1101.05 1543.20,1100.96"/>
    </edge>
    <edge id=":4522_6" function="internal">
        <lane id=":4522_6_0" index="0" speed="8.00" length="10.13" shape="1543.20,1100.96 1540.60,1099.40 1538.95,1096.65 1538.40,1092.80"/>
    </edge>
    <edge id=":4522_2" function="internal">
        <lane id=":4522_2_0" index="0" speed="6.51" length="9.03" shape="1541.60,1092.80 1541.95,1095.25 1543.00,1097.00 1544.75,1098.05 1547.20,1098.40"/>
    </edge>
    <edge id=":4522_3" function="internal">
        <lane id=":4522_3_0" index="0" speed="8.00" length="14.19" shape="1541.60,1092.80 1541.05,1096.65 1539.40,1099.40 1536.65,1101.05 1532.80,1101.60"/>
    </edge>
    <edge id=":4522_4" function="internal">
        <lane id=":4522_4_0" index="0" speed="6.51" length="9.03" shape="1532.80,1098.40 1535.25,1098.05 1537.00,1097.00 1538.05,1095.25 1538.40,1092.80"/>
    </edge>
    <edge id=":4522_5" function="internal">
        <lane id=":4522_5_0" index="0" speed="13.89" length="14.40" shape="1532.80,1098.40 1547.20,1098.40"/>
    </edge>
    <edge id=":4532_0" function="internal">
        <lane id=":4532_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,1767.20 1098.05,1764.75 1097.00,1763.00 1095.25,1761.95 1092.80,1761.60"/>
    </edge>
    <edge id=":4532_1" function="internal">
        <lane id=":4532_1_0" index="0" speed="13.89" length="14.40" shape="1098.40,1767.20 1098.40,1752.80"/>
    </edge>
    <edge id=":4532_2" function="internal">
        <lane id=":4532_2_0" index="0" speed="13.89" length="14.40" shape="1101.60,1752.80 1101.60,1767.20"/>
    </edge>
    <edge id=":4532_3" function="internal">
        <lane id=":4532_3_0" index="0" speed="8.00" length="4.07" shape="1101.60,1752.80 1101.05,1756.65 1100.96,1756.80"/>
    </edge>
    <edge id=":4532_6" function="internal">
        <lane id=":4532_6_0" index="0" speed="8.00" length="10.13" shape="1100.96,1756.80 1099.40,1759.40 1096.65,1761.05 1092.80,1761.60"/>
    </edge>
    <edge id=":4532_4" function="internal">
        <lane id=":4532_4_0" index="0" speed="6.51" length="9.03" shape="1092.80,1758.40 1095.25,1758.05 1097.00,1757.00 1098.05,1755.25 1098.40,1752.80"/>
    </edge>
    <edge id=":4532_5" function="internal">
        <lane id=":4532_5_0" index="0" speed="8.00" length="14.19" shape="1092.80,1758.40 1096.65,1758.95 1099.40,1760.60 1101.05,1763.35 1101.60,1767.20"/>
    </edge>
    <edge id=":4645_0" function="internal">
        <lane id=":4645_0_0" index="0" speed="13.89" length="14.40" shape="768.40,227.20 768.40,212.80"/>
    </edge>
    <edge id=":4645_1" function="internal">
        <lane id=":4645_1_0" index="0" speed="8.00" length="4.07" shape="768.40,227.20 768.95,223.35 769.04,223.20"/>
    </edge>
    <edge id=":4645_6" function="internal">
        <lane id=":4645_6_0" index="0" speed="8.00" length="10.13" shape="769.04,223.20 770.60,220.60 773.35,218.95 777.20,218.40"/>
    </edge>
    <edge id=":4645_2" function="internal">
        <lane id=":4645_2_0" index="0" speed="6.51" length="9.03" shape="777.20,221.60 774.75,221.95 773.00,223.00 771.95,224.75 771.60,227.20"/>
    </edge>
    <edge id=":4645_3" function="internal">
        <lane id=":4645_3_0" index="0" speed="8.00" length="14.19" shape="777.20,221.60 773.35,221.05 770.60,219.40 768.95,216.65 768.40,212.80"/>
    </edge>
    <edge id=":4645_4" function="internal">
        <lane id=":4645_4_0" index="0" speed="6.51" length="9.03" shape="771.60,212.80 771.95,215.25 773.00,217.00 774.75,218.05 777.20,218.40"/>
    </edge>
    <edge id=":4645_5" function="internal">
        <lane id=":4645_5_0" index="0" speed="13.89" length="14.40" shape="771.60,212.80 771.60,227.20"/>
    </edge>
    <edge id=":4650_0" function="internal">
        <lane id=":4650_0_0" index="0" speed="3.90" length="2.58" shape="988.40,223.20 988.30,222.50 988.00,222.00 987.50,221.70 986.80,221.60"/>
    </edge>
    <edge id=":4650_1" function="internal">
        <lane id=":4650_1_0" index="0" speed="6.08" length="7.74" shape="986.80,218.40 988.90,218.70 990.40,219.60 991.30,221.10 991.60,223.20"/>
    </edge>
    <edge id=":4774_0" function="internal">
        <lane id=":4774_0_0" index="0" speed="13.89" length="14.40" shape="1318.40,1547.20 1318.40,1532.80"/>
    </edge>
    <edge id=":4774_1" function="internal">
        <lane id=":4774_1_0" index="0" speed="8.00" length="4.07" shape="1318.40,1547.20 1318.95,1543.35 1319.04,1543.20"/>
    </edge>
    <edge id=":4774_6" function="internal">
        <lane id=":4774_6_0" index="0" speed="8.00" length="10.13" shape="1319.04,1543.20 1320.60,1540.60 1323.35,1538.95 1327.20,1538.40"/>
    </edge>
    <edge id=":4774_2" function="internal">
        <lane id=":4774_2_0" index="0" speed="6.51" length="9.03" shape="1327.20,1541.60 1324.75,1541.95 1323.00,1543.00 1321.95,1544.75 1321.60,1547.20"/>
    </edge>
    <edge id=":4774_3" function="internal">
        <lane id=":4774_3_0" index="0" speed="8.00" length="14.19" shape="1327.20,1541.60 1323.35,1541.05 1320.60,1539.40 1318.95,1536.65 1318.40,1532.80"/>
    </edge>
    <edge id=":4774_4" function="internal">
        <lane id=":4774_4_0" index="0" speed="6.51" length="9.03" shape="1321.60,1532.80 1321.95,1535.25 1323.00,1537.00 1324.75,1538.05 1327.20,1538.40"/>
    </edge>
    <edge id=":4774_5" function="internal">
        <lane id=":4774_5_0" index="0" speed="13.89" length="14.40" shape="1321.60,1532.80 1321.60,1547.20"/>
    </edge>
    <edge id=":4784_0" function="internal">
        <lane id=":4784_0_0" index="0" speed="6.08" length="7.74" shape="1101.60,1866.80 1101.30,1868.90 1100.40,1870.40 1098.90,1871.30 1096.80,1871.60"/>
    </edge>
    <edge id=":4784_1" function="internal">
        <lane id=":4784_1_0" index="0" speed="3.90" length="2.58" shape="1096.80,1868.40 1097.50,1868.30 1098.00,1868.00 1098.30,1867.50 1098.40,1866.80"/>
    </edge>
    <edge id=":5000_0" function="internal">
        <lane id=":5000_0_0" index="0" speed="13.89" length="14.40" shape="768.40,117.20 768.40,102.80"/>
    </edge>
    <edge id=":5000_1" function="internal">
        <lane id=":5000_1_0" index="0" speed="8.00" length="4.07" shape="768.40,117.20 768.95,113.35 769.04,113.20"/>
    </edge>
    <edge id=":5000_6" function="internal">
        <lane id=":5000_6_0" index="0" speed="8.00" length="10.13" shape="769.04,113.20 770.60,110.60 773.35,108.95 777.20,108.40"/>
    </edge>
    <edge id=":5000_2" function="internal">
        <lane id=":5000_2_0" index="0" speed="6.51" length="9.03" shape="777.20,111.60 774.75,111.95 773.00,113.00 771.95,114.75 771.60,117.20"/>
    </edge>
    <edge id=":5000_3" function="internal">
        <lane id=":5000_3_0" index="0" speed="8.00" length="14.19" shape="777.20,111.60 773.35,111.05 770.60,109.40 768.95,106.65 768.40,102.80"/>
    </edge>
    <edge id=":5000_4" function="internal">
        <lane id=":5000_4_0" index="0" speed="6.51" length="9.03" shape="771.60,102.80 771.95,105.25 773.00,107.00 774.75,108.05 777.20,108.40"/>
    </edge>
    <edge id=":5000_5" function="internal">
        <lane id=":5000_5_0" index="0" speed="13.89" length="14.40" shape="771.60,102.80 771.60,117.20"/>
    </edge>
    <edge id=":5004_0" function="internal">
        <lane id=":5004_0_0" index="0" speed="13.89" length="14.40" shape="887.20,221.60 872.80,221.60"/>
    </edge>
    <edge id=":5004_1" function="internal">
        <lane id=":5004_1_0" index="0" speed="8.00" length="4.07" shape="887.20,221.60 883.35,221.05 883.20,220.96"/>
    </edge>
    <edge id=":5004_6" function="internal">
        <lane id=":5004_6_0" index="0" speed="8.00" length="10.13" shape="883.20,220.96 880.60,219.40 878.95,216.65 878.40,212.80"/>
    </edge>
    <edge id=":5004_2" function="internal">
        <lane id=":5004_2_0" index="0" speed="6.51" length="9.03" shape="881.60,212.80 881.95,215.25 883.00,217.00 884.75,218.05 887.20,218.40"/>
    </edge>
    <edge id=":5004_3" function="internal">
        <lane id=":5004_3_0" index="0" speed="8.00" length="14.19" shape="881.60,212.80 881.05,216.65 879.40,219.40 876.65,221.05 872.80,221.60"/>
    </edge>
    <edge id=":5004_4" function="internal">
        <lane id=":5004_4_0" index="0" speed="6.51" length="9.03" shape="872.80,218.40 875.25,218.05 877.00,217.00 878.05,215.25 878.40,212.80"/>
    </edge>
    <edge id=":5004_5" function="internal">
        <lane id=":5004_5_0" index="0" speed="13.89" length="14.40" shape="872.80,218.40 887.20,218.40"/>
    </edge>
    <edge id=":5015_0" function="internal">
        <lane id=":5015_0_0" index="0" speed="13.89" length="14.40" shape="557.20,331.60 542.80,331.60"/>
    </edge>
    <edge id=":5015_1" function="internal">
        <lane id=":5015_1_0" index="0" speed="8.00" length="4.07" shape="557.20,331.60 553.35,331.05 553.20,330.96"/>
    </edge>
    <edge id=":5015_6" function="internal">
        <lane id=":5015_6_0" index="0" speed="8.00" length="10.13" shape="553.20,330.96 550.60,329.40 548.95,326.65 548.40,322.80"/>
    </edge>
    <edge id=":5015_2" function="internal">
        <lane id=":5015_2_0" index="0" speed="6.51" length="9.03" shape="551.60,322.80 551.95,325.25 553.00,327.00 554.75,328.05 557.20,328.40"/>
    </edge>
    <edge id=":5015_3" function="internal">
        <lane id=":5015_3_0" index="0" speed="8.00" length="14.19" shape="551.60,322.80 551.05,326.65 549.40,329.40 546.65,331.05 542.80,331.60"/>
    </edge>
    <edge id=":5015_4" function="internal">
        <lane id=":5015_4_0" index="0" speed="6.51" length="9.03" shape="542.80,328.40 545.25,328.05 547.00,327.00 548.05,325.25 548.40,322.80"/>
    </edge>
    <edge id=":5015_5" function="internal">
        <lane id=":5015_5_0" index="0" speed="13.89" length="14.40" shape="542.80,328.40 557.20,328.40"/>
    </edge>
    <edge id=":5351_0" function="internal">
        <lane id=":5351_0_0" index="0" speed="6.51" length="9.03" shape="328.40,1217.20 328.05,1214.75 327.00,1213.00 325.25,1211.95 322.80,1211.60"/>
    </edge>
    <edge id=":5351_1" function="internal">
        <lane id=":5351_1_0" index="0" speed="13.89" length="14.40" shape="328.40,1217.20 328.40,1202.80"/>
    </edge>
    <edge id=":5351_2" function="internal">
        <lane id=":5351_2_0" index="0" speed="13.89" length="14.40" shape="331.60,1202.80 331.60,1217.20"/>
    </edge>
    <edge id=":5351_3" function="internal">
        <lane id=":5351_3_0" index="0" speed="8.00" length="4.07" shape="331.60,1202.80 331.05,1206.65 330.96,1206.80"/>
    </edge>
    <edge id=":5351_6" function="internal">
        <lane id=":5351_6_0" index="0" speed="8.00" length="10.13" shape="330.96,1206.80 329.40,1209.40 326.65,1211.05 322.80,1211.60"/>
    </edge>
    <edge id=":5351_4" function="internal">
        <lane id=":5351_4_0" index="0" speed="6.51" length="9.03" shape="322.80,1208.40 325.25,1208.05 327.00,1207.00 328.05,1205.25 328.40,1202.80"/>
    </edge>
    <edge id=":5351_5" function="internal">
        <lane id=":5351_5_0" index="0" speed="8.00" length="14.19" shape="322.80,1208.40 326.65,1208.95 329.40,1210.60 331.05,1213.35 331.60,1217.20"/>
    </edge>
    <edge id=":5478_0" function="internal">
        <lane id=":5478_0_0" index="0" speed="3.90" length="2.58" shape="878.40,113.20 878.30,112.50 878.00,112.00 877.50,111.70 876.80,111.60"/>
    </edge>
    <edge id=":5478_1" function="internal">
        <lane id=":5478_1_0" index="0" speed="6.08" length="7.74" shape="876.80,108.40 878.90,108.70 880.40,109.60 881.30,111.10 881.60,113.20"/>
    </edge>
    <edge id=":551_0" function="internal">
        <lane id=":551_0_0" index="0" speed="13.89" length="14.40" shape="557.20,1431.60 542.80,1431.60"/>
    </edge>
    <edge id=":551_1" function="internal">
        <lane id=":551_1_0" index="0" speed="8.00" length="4.07" shape="557.20,1431.60 553.35,1431.05 553.20,1430.96"/>
    </edge>
    <edge id=":551_6" function="internal">
        <lane id=":551_6_0" index="0" speed="8.00" length="10.13" shape="553.20,1430.96 550.60,1429.40 548.95,1426.65 548.40,1422.80"/>
    </edge>
    <edge id=":551_2" function="internal">
        <lane id=":551_2_0" index="0" speed="6.51" length="9.03" shape="551.60,1422.80 551.95,1425.25 553.00,1427.00 554.75,1428.05 557.20,1428.40"/>
    </edge>
    <edge id=":551_3" function="internal">
        <lane id=":551_3_0" index="0" speed="8.00" length="14.19" shape="551.60,1422.80 551.05,1426.65 549.40,1429.40 546.65,1431.05 542.80,1431.60"/>
    </edge>
    <edge id=":551_4" function="internal">
        <lane id=":551_4_0" index="0" speed="6.51" length="9.03" shape="542.80,1428.40 545.25,1428.05 547.00,1427.00 548.05,1425.25 548.40,1422.80"/>
    </edge>
    <edge id=":551_5" function="internal">
        <lane id=":551_5_0" index="0" speed="13.89" length="14.40" shape="542.80,1428.40 557.20,1428.40"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="6.51" length="9.03" shape="878.40,1217.20 878.05,1214.75 877.00,1213.00 875.25,1211.95 872.80,1211.60"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="8.00" length="14.19" shape="878.40,1217.20 878.95,1213.35 880.60,1210.60 883.35,1208.95 887.20,1208.40"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="6.51" length="9.03" shape="887.20,1211.60 884.75,1211.95 883.00,1213.00 881.95,1214.75 881.60,1217.20"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="13.89" length="14.40" shape="887.20,1211.60 872.80,1211.60"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="13.89" length="14.40" shape="872.80,1208.40 887.20,1208.40"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="8.00" length="4.07" shape="872.80,1208.40 876.65,1208.95 876.80,1209.04"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="8.00" length="10.13" shape="876.80,1209.04 879.40,1210.60 881.05,1213.35 881.60,1217.20"/>
    </edge>
    <edge id=":700_0" function="internal">
        <lane id=":700_0_0" index="0" speed="6.51" length="9.03" shape="988.40,887.20 988.05,884.75 987.00,883.00 985.25,881.95 982.80,881.60"/>
    </edge>
    <edge id=":700_1" function="internal">
        <lane id=":700_1_0" index="0" speed="13.89" length="14.40" shape="988.40,887.20 988.40,872.80"/>
    </edge>
    <edge id=":700_2" function="internal">
        <lane id=":700_2_0" index="0" speed="13.89" length="14.40" shape="991.60,872.80 991.60,887.20"/>
    </edge>
    <edge id=":700_3" function="internal">
        <lane id=":700_3_0" index="0" speed="8.00" length="4.07" shape="991.60,872.80 991.05,876.65 990.96,876.80"/>
    </edge>
    <edge id=":700_6" function="internal">
        <lane id=":700_6_0" index="0" speed="8.00" length="10.13" shape="990.96,876.80 989.40,879.40 986.65,881.05 982.80,881.60"/>
    </edge>
    <edge id=":700_4" function="internal">
        <lane id=":700_4_0" index="0" speed="6.51" length="9.03" shape="982.80,878.40 985.25,878.05 987.00,877.00 988.05,875.25 988.40,872.80"/>
    </edge>
    <edge id=":700_5" function="internal">
        <lane id=":700_5_0" index="0" speed="8.00" length="14.19" shape="982.80,878.40 986.65,878.95 989.40,880.60 991.05,883.35 991.60,887.20"/>
    </edge>
    <edge id=":702_0" function="internal">
        <lane id=":702_0_0" index="0" speed="6.51" length="9.03" shape="878.40,997.20 878.05,994.75 877.00,993.00 875.25,991.95 872.80,991.60"/>
    </edge>
    <edge id=":702_1" function="internal">
        <lane id=":702_1_0" index="0" speed="13.89" length="14.40" shape="878.40,997.20 878.40,982.80"/>
    </edge>
    <edge id=":702_2" function="internal">
        <lane id=":702_2_0" index="0" speed="8.00" length="4.07" shape="878.40,997.20 878.95,993.35 879.04,993.20"/>
    </edge>
    <edge id=":702_12" function="internal">
        <lane id=":702_12_0" index="0" speed="8.00" length="10.13" shape="879.04,993.20 880.60,990.60 883.35,988.95 887.20,988.40"/>
    </edge>
    <edge id=":702_3" function="internal">
        <lane id=":702_3_0" index="0" speed="6.51" length="9.03" shape="887.20,991.60 884.75,991.95 883.00,993.00 881.95,994.75 881.60,997.20"/>
    </edge>
    <edge id=":702_4" function="internal">
        <lane id=":702_4_0" index="0" speed="13.89" length="14.40" shape="887.20,991.60 872.80,991.60"/>
    </edge>
    <edge id=":702_5" function="internal">
        <lane id=":702_5_0" index="0" speed="8.00" length="4.07" shape="887.20,991.60 883.35,991.05 883.20,990.96"/>
    </edge>
    <edge id=":702_13" function="internal">
        <lane id=":702_13_0" index="0" speed="8.00" length="10.13" shape="883.20,990.96 880.60,989.40 878.95,986.65 878.40,982.80"/>
    </edge>
    <edge id=":702_6" function="internal">
        <lane id=":702_6_0" index="0" speed="6.51" length="9.03" shape="881.60,982.80 881.95,985.25 883.00,987.00 884.75,988.05 887.20,988.40"/>
    </edge>
    <edge id=":702_7" function="internal">
        <lane id=":702_7_0" index="0" speed="13.89" length="14.40" shape="881.60,982.80 881.60,997.20"/>
    </edge>
    <edge id=":702_8" function="internal">
        <lane id=":702_8_0" index="0" speed="8.00" length="4.07" shape="881.60,982.80 881.05,986.65 880.96,986.80"/>
    </edge>
    <edge id=":702_14" function="internal">
        <lane id=":702_14_0" index="0" speed="8.00" length="10.13" shape="880.96,986.80 879.40,989.40 876.65,991.05 872.80,991.60"/>
    </edge>
    <edge id=":702_9" function="internal">
        <lane id=":702_9_0" index="0" speed="6.51" length="9.03" shape="872.80,988.40 875.25,988.05 877.00,987.00 878.05,985.25 878.40,982.80"/>
    </edge>
    <edge id=":702_10" function="internal">
        <lane id=":702_10_0" index="0" speed="13.89" length="14.40" shape="872.80,988.40 887.20,988.40"/>
    </edge>
    <edge id=":702_11" function="internal">
        <lane id=":702_11_0" index="0" speed="8.00" length="4.07" shape="872.80,988.40 876.65,988.95 876.80,989.04"/>
    </edge>
    <edge id=":702_15" function="internal">
        <lane id=":702_15_0" index="0" speed="8.00" length="10.13" shape="876.80,989.04 879.40,990.60 881.05,993.35 881.60,997.20"/>
    </edge>
    <edge id=":717_0" function="internal">
        <lane id=":717_0_0" index="0" speed="6.51" length="9.03" shape="878.40,887.20 878.05,884.75 877.00,883.00 875.25,881.95 872.80,881.60"/>
    </edge>
    <edge id=":717_1" function="internal">
        <lane id=":717_1_0" index="0" speed="8.00" length="14.19" shape="878.40,887.20 878.95,883.35 880.60,880.60 883.35,878.95 887.20,878.40"/>
    </edge>
    <edge id=":717_2" function="internal">
        <lane id=":717_2_0" index="0" speed="6.51" length="9.03" shape="887.20,881.60 884.75,881.95 883.00,883.00 881.95,884.75 881.60,887.20"/>
    </edge>
    <edge id=":717_3" function="internal">
        <lane id=":717_3_0" index="0" speed="13.89" length="14.40" shape="887.20,881.60 872.80,881.60"/>
    </edge>
    <edge id=":717_4" function="internal">
        <lane id=":717_4_0" index="0" speed="13.89" length="14.40" shape="872.80,878.40 887.20,878.40"/>
    </edge>
    <edge id=":717_5" function="internal">
        <lane id=":717_5_0" index="0" speed="8.00" length="4.07" shape="872.80,878.40 876.65,878.95 876.80,879.04"/>
    </edge>
    <edge id=":717_6" function="internal">
        <lane id=":717_6_0" index="0" speed="8.00" length="10.13" shape="876.80,879.04 879.40,880.60 881.05,883.35 881.60,887.20"/>
    </edge>
    <edge id=":734_0" function="internal">
        <lane id=":734_0_0" index="0" speed="13.89" length="14.40" shape="777.20,991.60 762.80,991.60"/>
    </edge>
    <edge id=":734_1" function="internal">
        <lane id=":734_1_0" index="0" speed="8.00" length="4.07" shape="777.20,991.60 773.35,991.05 773.20,990.96"/>
    </edge>
    <edge id=":734_6" function="internal">
        <lane id=":734_6_0" index="0" speed="8.00" length="10.13" shape="773.20,990.96 770.60,989.40 768.95,986.65 768.40,982.80"/>
    </edge>
    <edge id=":734_2" function="internal">
        <lane id=":734_2_0" index="0" speed="6.51" length="9.03" shape="771.60,982.80 771.95,985.25 773.00,987.00 774.75,988.05 777.20,988.40"/>
    </edge>
    <edge id=":734_3" function="internal">
        <lane id=":734_3_0" index="0" speed="8.00" length="14.19" shape="771.60,982.80 771.05,986.65 769.40,989.40 766.65,991.05 762.80,991.60"/>
    </edge>
    <edge id=":734_4" function="internal">
        <lane id=":734_4_0" index="0" speed="6.51" length="9.03" shape="762.80,988.40 765.25,988.05 767.00,987.00 768.05,985.25 768.40,982.80"/>
    </edge>
    <edge id=":734_5" function="internal">
        <lane id=":734_5_0" index="0" speed="13.89" length="14.40" shape="762.80,988.40 777.20,988.40"/>
    </edge>
    <edge id=":751_0" function="internal">
        <lane id=":751_0_0" index="0" speed="6.51" length="9.03" shape="768.40,887.20 768.05,884.75 767.00,883.00 765.25,881.95 762.80,881.60"/>
    </edge>
    <edge id=":751_1" function="internal">
        <lane id=":751_1_0" index="0" speed="8.00" length="14.19" shape="768.40,887.20 768.95,883.35 770.60,880.60 773.35,878.95 777.20,878.40"/>
    </edge>
    <edge id=":751_2" function="internal">
        <lane id=":751_2_0" index="0" speed="6.51" length="9.03" shape="777.20,881.60 774.75,881.95 773.00,883.00 771.95,884.75 771.60,887.20"/>
    </edge>
    <edge id=":751_3" function="internal">
        <lane id=":751_3_0" index="0" speed="13.89" length="14.40" shape="777.20,881.60 762.80,881.60"/>
    </edge>
    <edge id=":751_4" function="internal">
        <lane id=":751_4_0" index="0" speed="13.89" length="14.40" shape="762.80,878.40 777.20,878.40"/>
    </edge>
    <edge id=":751_5" function="internal">
        <lane id=":751_5_0" index="0" speed="8.00" length="4.07" shape="762.80,878.40 766.65,878.95 766.80,879.04"/>
    </edge>
    <edge id=":751_6" function="internal">
        <lane id=":751_6_0" index="0" speed="8.00" length="10.13" shape="766.80,879.04 769.40,880.60 771.05,883.35 771.60,887.20"/>
    </edge>
    <edge id=":781_0" function="internal">
        <lane id=":781_0_0" index="0" speed="13.89" length="14.40" shape="1217.20,1321.60 1202.80,1321.60"/>
    </edge>
    <edge id=":781_1" function="internal">
        <lane id=":781_1_0" index="0" speed="8.00" length="4.07" shape="1217.20,1321.60 1213.35,1321.05 1213.20,1320.96"/>
    </edge>
    <edge id=":781_6" function="internal">
        <lane id=":781_6_0" index="0" speed="8.00" length="10.13" shape="1213.20,1320.96 1210.60,1319.40 1208.95,1316.65 1208.40,1312.80"/>
    </edge>
    <edge id=":781_2" function="internal">
        <lane id=":781_2_0" index="0" speed="6.51" length="9.03" shape="1211.60,1312.80 1211.95,1315.25 1213.00,1317.00 1214.75,1318.05 1217.20,1318.40"/>
    </edge>
    <edge id=":781_3" function="internal">
        <lane id=":781_3_0" index="0" speed="8.00" length="14.19" shape="1211.60,1312.80 1211.05,1316.65 1209.40,1319.40 1206.65,1321.05 1202.80,1321.60"/>
    </edge>
    <edge id=":781_4" function="internal">
        <lane id=":781_4_0" index="0" speed="6.51" length="9.03" shape="1202.80,1318.40 1205.25,1318.05 1207.00,1317.00 1208.05,1315.25 1208.40,1312.80"/>
    </edge>
    <edge id=":781_5" function="internal">
        <lane id=":781_5_0" index="0" speed="13.89" length="14.40" shape="1202.80,1318.40 1217.20,1318.40"/>
    </edge>
    <edge id=":792_0" function="internal">
        <lane id=":792_0_0" index="0" speed="6.08" length="7.74" shape="768.40,1103.20 768.70,1101.10 769.60,1099.60 771.10,1098.70 773.20,1098.40"/>
    </edge>
    <edge id=":792_1" function="internal">
        <lane id=":792_1_0" index="0" speed="3.90" length="2.58" shape="773.20,1101.60 772.50,1101.70 772.00,1102.00 771.70,1102.50 771.60,1103.20"/>
    </edge>
    <edge id=":801_0" function="internal">
        <lane id=":801_0_0" index="0" speed="6.51" length="9.03" shape="658.40,887.20 658.05,884.75 657.00,883.00 655.25,881.95 652.80,881.60"/>
    </edge>
    <edge id=":801_1" function="internal">
        <lane id=":801_1_0" index="0" speed="13.89" length="14.40" shape="658.40,887.20 658.40,872.80"/>
    </edge>
    <edge id=":801_2" function="internal">
        <lane id=":801_2_0" index="0" speed="8.00" length="4.07" shape="658.40,887.20 658.95,883.35 659.04,883.20"/>
    </edge>
    <edge id=":801_12" function="internal">
        <lane id=":801_12_0" index="0" speed="8.00" length="10.13" shape="659.04,883.20 660.60,880.60 663.35,878.95 667.20,878.40"/>
    </edge>
    <edge id=":801_3" function="internal">
        <lane id=":801_3_0" index="0" speed="6.51" length="9.03" shape="667.20,881.60 664.75,881.95 663.00,883.00 661.95,884.75 661.60,887.20"/>
    </edge>
    <edge id=":801_4" function="internal">
        <lane id=":801_4_0" index="0" speed="13.89" length="14.40" shape="667.20,881.60 652.80,881.60"/>
    </edge>
    <edge id=":801_5" function="internal">
        <lane id=":801_5_0" index="0" speed="8.00" length="4.07" shape="667.20,881.60 663.35,881.05 663.20,880.96"/>
    </edge>
    <edge id=":801_13" function="internal">
        <lane id=":801_13_0" index="0" speed="8.00" length="10.13" shape="663.20,880.96 660.60,879.40 658.95,876.65 658.40,872.80"/>
    </edge>
    <edge id=":801_6" function="internal">
        <lane id=":801_6_0" index="0" speed="6.51" length="9.03" shape="661.60,872.80 661.95,875.25 663.00,877.00 664.75,878.05 667.20,878.40"/>
    </edge>
    <edge id=":801_7" function="internal">
        <lane id=":801_7_0" index="0" speed="13.89" length="14.40" shape="661.60,872.80 661.60,887.20"/>
    </edge>
    <edge id=":801_8" function="internal">
        <lane id=":801_8_0" index="0" speed="8.00" length="4.07" shape="661.60,872.80 661.05,876.65 660.96,876.80"/>
    </edge>
    <edge id=":801_14" function="internal">
        <lane id=":801_14_0" index="0" speed="8.00" length="10.13" shape="660.96,876.80 659.40,879.40 656.65,881.05 652.80,881.60"/>
    </edge>
    <edge id=":801_9" function="internal">
        <lane id=":801_9_0" index="0" speed="6.51" length="9.03" shape="652.80,878.40 655.25,878.05 657.00,877.00 658.05,875.25 658.40,872.80"/>
    </edge>
    <edge id=":801_10" function="internal">
        <lane id=":801_10_0" index="0" speed="13.89" length="14.40" shape="652.80,878.40 667.20,878.40"/>
    </edge>
    <edge id=":801_11" function="internal">
        <lane id=":801_11_0" index="0" speed="8.00" length="4.07" shape="652.80,878.40 656.65,878.95 656.80,879.04"/>
    </edge>
    <edge id=":801_15" function="internal">
        <lane id=":801_15_0" index="0" speed="8.00" length="10.13" shape="656.80,879.04 659.40,880.60 661.05,883.35 661.60,887.20"/>
    </edge>
    <edge id=":804_0" function="internal">
        <lane id=":804_0_0" index="0" speed="6.51" length="9.03" shape="658.40,997.20 658.05,994.75 657.00,993.00 655.25,991.95 652.80,991.60"/>
    </edge>
    <edge id=":804_1" function="internal">
        <lane id=":804_1_0" index="0" speed="13.89" length="14.40" shape="658.40,997.20 658.40,982.80"/>
    </edge>
    <edge id=":804_2" function="internal">
        <lane id=":804_2_0" index="0" speed="8.00" length="4.07" shape="658.40,997.20 658.95,993.35 659.04,993.20"/>
    </edge>
    <edge id=":804_12" function="internal">
        <lane id=":804_12_0" index="0" speed="8.00" length="10.13" shape="659.04,993.20 660.60,990.60 663.35,988.95 667.20,988.40"/>
    </edge>
    <edge id=":804_3" function="internal">
        <lane id=":804_3_0" index="0" speed="6.51" length="9.03" shape="667.20,991.60 664.75,991.95 663.00,993.00 661.95,994.75 661.60,997.20"/>
    </edge>
    <edge id=":804_4" function="internal">
        <lane id=":804_4_0" index="0" speed="13.89" length="14.40" shape="667.20,991.60 652.80,991.60"/>
    </edge>
    <edge id=":804_5" function="internal">
        <lane id=":804_5_0" index="0" speed="8.00" length="4.07" shape="667.20,991.60 663.35,991.05 663.20,990.96"/>
    </edge>
    <edge id=":804_13" function="internal">
        <lane id=":804_13_0" index="0" speed="8.00" length="10.13" shape="663.20,990.96 660.60,989.40 658.95,986.65 658.40,982.80"/>
    </edge>
    <edge id=":804_6" function="internal">
        <lane id=":804_6_0" index="0" speed="6.51" length="9.03" shape="661.60,982.80 661.95,985.25 663.00,987.00 664.75,988.05 667.20,988.40"/>
    </edge>
    <edge id=":804_7" function="internal">
        <lane id=":804_7_0" index="0" speed="13.89" length="14.40" shape="661.60,982.80 661.60,997.20"/>
    </edge>
    <edge id=":804_8" function="internal">
        <lane id=":804_8_0" index="0" speed="8.00" length="4.07" shape="661.60,982.80 661.05,986.65 660.96,986.80"/>
    </edge>
    <edge id=":804_14" function="internal">
        <lane id=":804_14_0" index="0" speed="8.00" length="10.13" shape="660.96,986.80 659.40,989.40 656.65,991.05 652.80,991.60"/>
    </edge>
    <edge id=":804_9" function="internal">
        <lane id=":804_9_0" index="0" speed="6.51" length="9.03" shape="652.80,988.40 655.25,988.05 657.00,987.00 658.05,985.25 658.40,982.80"/>
    </edge>
    <edge id=":804_10" function="internal">
        <lane id=":804_10_0" index="0" speed="13.89" length="14.40" shape="652.80,988.40 667.20,988.40"/>
    </edge>
    <edge id=":804_11" function="internal">
        <lane id=":804_11_0" index="0" speed="8.00" length="4.07" shape="652.80,988.40 656.65,988.95 656.80,989.04"/>
    </edge>
    <edge id=":804_15" function="internal">
        <lane id=":804_15_0" index="0" speed="8.00" length="10.13" shape="656.80,989.04 659.40,990.60 661.05,993.35 661.60,997.20"/>
    </edge>
    <edge id=":926_0" function="internal">
        <lane id=":926_0_0" index="0" speed="6.51" length="9.03" shape="988.40,777.20 988.05,774.75 987.00,773.00 985.25,771.95 982.80,771.60"/>
    </edge>
    <edge id=":926_1" function="internal">
        <lane id=":926_1_0" index="0" speed="13.89" length="14.40" shape="988.40,777.20 988.40,762.80"/>
    </edge>
    <edge id=":926_2" function="internal">
        <lane id=":926_2_0" index="0" speed="8.00" length="4.07" shape="988.40,777.20 988.95,773.35 989.04,773.20"/>
    </edge>
    <edge id=":926_12" function="internal">
        <lane id=":926_12_0" index="0" speed="8.00" length="10.13" shape="989.04,773.20 990.60,770.60 993.35,768.95 997.20,768.40"/>
    </edge>
    <edge id=":926_3" function="internal">
        <lane id=":926_3_0" index="0" speed="6.51" length="9.03" shape="997.20,771.60 994.75,771.95 993.00,773.00 991.95,774.75 991.60,777.20"/>
    </edge>
    <edge id=":926_4" function="internal">
        <lane id=":926_4_0" index="0" speed="13.89" length="14.40" shape="997.20,771.60 982.80,771.60"/>
    </edge>
    <edge id=":926_5" function="internal">
        <lane id=":926_5_0" index="0" speed="8.00" length="4.07" shape="997.20,771.60 993.35,771.05 993.20,770.96"/>
    </edge>
    <edge id=":926_13" function="internal">
        <lane id=":926_13_0" index="0" speed="8.00" length="10.13" shape="993.20,770.96 990.60,769.40 988.95,766.65 988.40,762.80"/>
    </edge>
    <edge id=":926_6" function="internal">
        <lane id=":926_6_0" index="0" speed="6.51" length="9.03" shape="991.60,762.80 991.95,765.25 993.00,767.00 994.75,768.05 997.20,768.40"/>
    </edge>
    <edge id=":926_7" function="internal">
        <lane id=":926_7_0" index="0" speed="13.89" length="14.40" shape="991.60,762.80 991.60,777.20"/>
    </edge>
    <edge id=":926_8" function="internal">
        <lane id=":926_8_0" index="0" speed="8.00" length="4.07" shape="991.60,762.80 991.05,766.65 990.96,766.80"/>
    </edge>
    <edge id=":926_14" function="internal">
        <lane id=":926_14_0" index="0" speed="8.00" length="10.13" shape="990.96,766.80 989.40,769.40 986.65,771.05 982.80,771.60"/>
    </edge>
    <edge id=":926_9" function="internal">
        <lane id=":926_9_0" index="0" speed="6.51" length="9.03" shape="982.80,768.40 985.25,768.05 987.00,767.00 988.05,765.25 988.40,762.80"/>
    </edge>
    <edge id=":926_10" function="internal">
        <lane id=":926_10_0" index="0" speed="13.89" length="14.40" shape="982.80,768.40 997.20,768.40"/>
    </edge>
    <edge id=":926_11" function="internal">
        <lane id=":926_11_0" index="0" speed="8.00" length="4.07" shape="982.80,768.40 986.65,768.95 986.80,769.04"/>
    </edge>
    <edge id=":926_15" function="internal">
        <lane id=":926_15_0" index="0" speed="8.00" length="10.13" shape="986.80,769.04 989.40,770.60 991.05,773.35 991.60,777.20"/>
    </edge>
    <edge id=":933_0" function="internal">
        <lane id=":933_0_0" index="0" speed="6.51" length="9.03" shape="658.40,777.20 658.05,774.75 657.00,773.00 655.25,771.95 652.80,771.60"/>
    </edge>
    <edge id=":933_1" function="internal">
        <lane id=":933_1_0" index="0" speed="11.94" length="13.14" shape="658.40,777.20 658.66,773.50 659.46,770.24 660.78,767.45 662.63,765.10"/>
    </edge>
    <edge id=":933_2" function="internal">
        <lane id=":933_2_0" index="0" speed="10.77" length="10.63" shape="664.90,767.37 663.45,769.22 662.42,771.47 661.81,774.13 661.60,777.20"/>
    </edge>
    <edge id=":933_3" function="internal">
        <lane id=":933_3_0" index="0" speed="11.94" length="2.88" shape="664.90,767.37 662.64,769.15"/>
    </edge>
    <edge id=":933_6" function="internal">
        <lane id=":933_6_0" index="0" speed="11.94" length="10.26" shape="662.64,769.15 662.55,769.22 659.76,770.54 656.50,771.34 652.80,771.60"/>
    </edge>
    <edge id=":933_4" function="internal">
        <lane id=":933_4_0" index="0" speed="10.77" length="10.63" shape="652.80,768.40 655.87,768.19 658.53,767.58 660.78,766.55 662.63,765.10"/>
    </edge>
    <edge id=":933_5" function="internal">
        <lane id=":933_5_0" index="0" speed="8.00" length="14.19" shape="652.80,768.40 656.65,768.95 659.40,770.60 661.05,773.35 661.60,777.20"/>
    </edge>
    <edge id=":967_0" function="internal">
        <lane id=":967_0_0" index="0" speed="13.89" length="14.40" shape="548.40,887.20 548.40,872.80"/>
    </edge>
    <edge id=":967_1" function="internal">
        <lane id=":967_1_0" index="0" speed="8.00" length="4.07" shape="548.40,887.20 548.95,883.35 549.04,883.20"/>
    </edge>
    <edge id=":967_6" function="internal">
        <lane id=":967_6_0" index="0" speed="8.00" length="10.13" shape="549.04,883.20 550.60,880.60 553.35,878.95 557.20,878.40"/>
    </edge>
    <edge id=":967_2" function="internal">
        <lane id=":967_2_0" index="0" speed="6.51" length="9.03" shape="557.20,881.60 554.75,881.95 553.00,883.00 551.95,884.75 551.60,887.20"/>
    </edge>
    <edge id=":967_3" function="internal">
        <lane id=":967_3_0" index="0" speed="8.00" length="14.19" shape="557.20,881.60 553.35,881.05 550.60,879.40 548.95,876.65 548.40,872.80"/>
    </edge>
    <edge id=":967_4" function="internal">
        <lane id=":967_4_0" index="0" speed="6.51" length="9.03" shape="551.60,872.80 551.95,875.25 553.00,877.00 554.75,878.05 557.20,878.40"/>
    </edge>
    <edge id=":967_5" function="internal">
        <lane id=":967_5_0" index="0" speed="13.89" length="14.40" shape="551.60,872.80 551.60,887.20"/>
    </edge>
    <edge id=":983_0" function="internal">
        <lane id=":983_0_0" index="0" speed="13.89" length="14.40" shape="878.40,1547.20 878.40,1532.80"/>
    </edge>
    <edge id=":983_1" function="internal">
        <lane id=":983_1_0" index="0" speed="8.00" length="4.07" shape="878.40,1547.20 878.95,1543.35 879.04,1543.20"/>
    </edge>
    <edge id=":983_6" function="internal">
        <lane id=":983_6_0" index="0" speed="8.00" length="10.13" shape="879.04,1543.20 880.60,1540.60 883.35,1538.95 887.20,1538.40"/>
    </edge>
    <edge id=":983_2" function="internal">
        <lane id=":983_2_0" index="0" speed="6.51" length="9.03" shape="887.20,1541.60 884.75,1541.95 883.00,1543.00 881.95,1544.75 881.60,1547.20"/>
    </edge>
    <edge id=":983_3" function="internal">
        <lane id=":983_3_0" index="0" speed="8.00" length="14.19" shape="887.20,1541.60 883.35,1541.05 880.60,1539.40 878.95,1536.65 878.40,1532.80"/>
    </edge>
    <edge id=":983_4" function="internal">
        <lane id=":983_4_0" index="0" speed="6.51" length="9.03" shape="881.60,1532.80 881.95,1535.25 883.00,1537.00 884.75,1538.05 887.20,1538.40"/>
    </edge>
    <edge id=":983_5" function="internal">
        <lane id=":983_5_0" index="0" speed="13.89" length="14.40" shape="881.60,1532.80 881.60,1547.20"/>
    </edge>

    <edge id="-1095" from="1094" to="926" priority="-1">
        <lane id="-1095_0" index="0" speed="13.89" length="99.60" shape="883.20,768.40 982.80,768.40"/>
    </edge>
    <edge id="-1105" from="1104" to="926" priority="-1">
        <lane id="-1105_0" index="0" speed="13.89" length="95.60" shape="991.60,667.20 991.60,762.80"/>
    </edge>
    <edge id="-1111" from="1110" to="926" priority="-1">
        <lane id="-1111_0" index="0" speed="13.89" length="95.60" shape="1092.80,771.60 997.20,771.60"/>
    </edge>
    <edge id="-1222" from="29" to="983" priority="-1">
        <lane id="-1222_0" index="0" speed="13.89" length="95.60" shape="982.80,1541.60 887.20,1541.60"/>
    </edge>
    <edge id="-1230" from="1229" to="983" priority="-1">
        <lane id="-1230_0" index="0" speed="13.89" length="95.60" shape="878.40,1642.80 878.40,1547.20"/>
    </edge>
    <edge id="-144" from="143" to="6" priority="-1">
        <lane id="-144_0" index="0" speed="13.89" length="95.60" shape="878.40,1312.80 878.40,1217.20"/>
    </edge>
    <edge id="-1449" from="1448" to="151" priority="-1">
        <lane id="-1449_0" index="0" speed="13.89" length="95.60" shape="1312.80,1211.60 1217.20,1211.60"/>
    </edge>
    <edge id="-1454" from="1453" to="781" priority="-1">
        <lane id="-1454_0" index="0" speed="13.89" length="95.60" shape="1312.80,1321.60 1217.20,1321.60"/>
    </edge>
    <edge id="-1468" from="1467" to="410" priority="-1">
        <lane id="-1468_0" index="0" speed="13.89" length="95.60" shape="667.20,1208.40 762.80,1208.40"/>
    </edge>
    <edge id="-1472" from="1471" to="1104" priority="-1">
        <lane id="-1472_0" index="0" speed="13.89" length="95.60" shape="887.20,658.40 982.80,658.40"/>
    </edge>
    <edge id="-1485" from="1484" to="804" priority="-1">
        <lane id="-1485_0" index="0" speed="13.89" length="95.60" shape="658.40,1092.80 658.40,997.20"/>
    </edge>
    <edge id="-1488" from="1453" to="1448" priority="-1">
        <lane id="-1488_0" index="0" speed="13.89" length="95.60" shape="1318.40,1312.80 1318.40,1217.20"/>
    </edge>
    <edge id="-1502" from="1484" to="1467" priority="-1">
        <lane id="-1502_0" index="0" speed="13.89" length="95.60" shape="661.60,1107.20 661.60,1202.80"/>
    </edge>
    <edge id="-1504" from="1503" to="1467" priority="-1">
        <lane id="-1504_0" index="0" speed="13.89" length="95.60" shape="557.20,1208.40 652.80,1208.40"/>
    </edge>
    <edge id="-152" from="151" to="2" priority="-1">
        <lane id="-152_0" index="0" speed="13.89" length="95.60" shape="1202.80,1211.60 1107.20,1211.60"/>
    </edge>
    <edge id="-154" from="153" to="2" priority="-1">
        <lane id="-154_0" index="0" speed="13.89" length="95.60" shape="1098.40,1312.80 1098.40,1217.20"/>
    </edge>
    <edge id="-159" from="143" to="4" priority="-1">
        <lane id="-159_0" index="0" speed="13.89" length="95.60" shape="887.20,1318.40 982.80,1318.40"/>
    </edge>
    <edge id="-1607" from="1471" to="1094" priority="-1">
        <lane id="-1607_0" index="0" speed="13.89" length="99.60" shape="881.60,667.20 881.60,766.80"/>
    </edge>
    <edge id="-1610" from="1609" to="1471" priority="-1">
        <lane id="-1610_0" index="0" speed="13.89" length="95.60" shape="881.60,557.20 881.60,652.80"/>
    </edge>
    <edge id="-1612" from="1611" to="1471" priority="-1">
        <lane id="-1612_0" index="0" speed="13.89" length="95.60" shape="777.20,658.40 872.80,658.40"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" speed="13.89" length="95.60" shape="991.60,1107.20 991.60,1202.80"/>
    </edge>
    <edge id="-1725" from="1724" to="1453" priority="-1">
        <lane id="-1725_0" index="0" speed="13.89" length="95.60" shape="1422.80,1321.60 1327.20,1321.60"/>
    </edge>
    <edge id="-1733" from="1732" to="39" priority="-1">
        <lane id="-1733_0" index="0" speed="13.89" length="95.60" shape="1098.40,1532.80 1098.40,1437.20"/>
    </edge>
    <edge id="-174" from="173" to="143" priority="-1">
        <lane id="-174_0" index="0" speed="13.89" length="95.60" shape="777.20,1318.40 872.80,1318.40"/>
    </edge>
    <edge id="-1942" from="933" to="1611" priority="-1">
        <lane id="-1942_0" index="0" speed="13.89" length="144.91" shape="662.63,765.10 765.10,662.63"/>
    </edge>
    <edge id="-1951" from="1950" to="804" priority="-1">
        <lane id="-1951_0" index="0" speed="13.89" length="95.60" shape="557.20,988.40 652.80,988.40"/>
    </edge>
    <edge id="-22" from="21" to="4" priority="-1">
        <lane id="-22_0" index="0" speed="13.89" length="95.60" shape="988.40,1422.80 988.40,1327.20"/>
    </edge>
    <edge id="-2261" from="1732" to="29" priority="-1">
        <lane id="-2261_0" index="0" speed="13.89" length="95.60" shape="1092.80,1541.60 997.20,1541.60"/>
    </edge>
    <edge id="-2264" from="2263" to="1732" priority="-1">
        <lane id="-2264_0" index="0" speed="13.89" length="95.60" shape="1098.40,1642.80 1098.40,1547.20"/>
    </edge>
    <edge id="-2367" from="1503" to="551" priority="-1">
        <lane id="-2367_0" index="0" speed="13.89" length="205.60" shape="551.60,1217.20 551.60,1422.80"/>
    </edge>
    <edge id="-2373" from="2372" to="551" priority="-1">
        <lane id="-2373_0" index="0" speed="13.89" length="95.60" shape="447.20,1428.40 542.80,1428.40"/>
    </edge>
    <edge id="-2483" from="1950" to="967" priority="-1">
        <lane id="-2483_0" index="0" speed="13.89" length="95.60" shape="548.40,982.80 548.40,887.20"/>
    </edge>
    <edge id="-2496" from="2495" to="298" priority="-1">
        <lane id="-2496_0" index="0" speed="13.89" length="95.60" shape="1202.80,1101.60 1107.20,1101.60"/>
    </edge>
    <edge id="-2500" from="1229" to="2263" priority="-1">
        <lane id="-2500_0" index="0" speed="13.89" length="205.60" shape="887.20,1648.40 1092.80,1648.40"/>
    </edge>
    <edge id="-2506" from="2505" to="2372" priority="-1">
        <lane id="-2506_0" index="0" speed="13.89" length="102.80" shape="330.00,1428.40 432.80,1428.40"/>
    </edge>
    <edge id="-2510" from="2509" to="2372" priority="-1">
        <lane id="-2510_0" index="0" speed="13.89" length="99.60" shape="441.60,1323.20 441.60,1422.80"/>
    </edge>
    <edge id="-2619" from="2618" to="1611" priority="-1">
        <lane id="-2619_0" index="0" speed="13.89" length="95.60" shape="771.60,557.20 771.60,652.80"/>
    </edge>
    <edge id="-2725" from="2724" to="1110" priority="-1">
        <lane id="-2725_0" index="0" speed="13.89" length="95.60" shape="1101.60,667.20 1101.60,762.80"/>
    </edge>
    <edge id="-2731" from="2730" to="967" priority="-1">
        <lane id="-2731_0" index="0" speed="13.89" length="95.60" shape="551.60,777.20 551.60,872.80"/>
    </edge>
    <edge id="-2745" from="2744" to="2505" priority="-1">
        <lane id="-2745_0" index="0" speed="13.89" length="102.80" shape="227.20,1428.40 330.00,1428.40"/>
    </edge>
    <edge id="-2751" from="2618" to="1609" priority="-1">
        <lane id="-2751_0" index="0" speed="13.89" length="95.60" shape="777.20,548.40 872.80,548.40"/>
    </edge>
    <edge id="-2776" from="2775" to="2618" priority="-1">
        <lane id="-2776_0" index="0" speed="13.89" length="95.60" shape="771.60,447.20 771.60,542.80"/>
    </edge>
    <edge id="-2777" from="2724" to="1104" priority="-1">
        <lane id="-2777_0" index="0" speed="13.89" length="95.60" shape="1092.80,661.60 997.20,661.60"/>
    </edge>
    <edge id="-2779" from="2778" to="2724" priority="-1">
        <lane id="-2779_0" index="0" speed="13.89" length="95.60" shape="1101.60,557.20 1101.60,652.80"/>
    </edge>
    <edge id="-279" from="39" to="153" priority="-1">
        <lane id="-279_0" index="0" speed="13.89" length="95.60" shape="1098.40,1422.80 1098.40,1327.20"/>
    </edge>
    <edge id="-28" from="27" to="21" priority="-1">
        <lane id="-28_0" index="0" speed="13.89" length="99.60" shape="883.20,1428.40 982.80,1428.40"/>
    </edge>
    <edge id="-280" from="4" to="153" priority="-1">
        <lane id="-280_0" index="0" speed="13.89" length="95.60" shape="997.20,1318.40 1092.80,1318.40"/>
    </edge>
    <edge id="-2882" from="2730" to="933" priority="-1">
        <lane id="-2882_0" index="0" speed="13.89" length="95.60" shape="557.20,768.40 652.80,768.40"/>
    </edge>
    <edge id="-2889" from="2888" to="2730" priority="-1">
        <lane id="-2889_0" index="0" speed="13.89" length="102.80" shape="551.60,660.00 551.60,762.80"/>
    </edge>
    <edge id="-290" from="289" to="173" priority="-1">
        <lane id="-290_0" index="0" speed="13.89" length="95.60" shape="768.40,1422.80 768.40,1327.20"/>
    </edge>
    <edge id="-299" from="298" to="2" priority="-1">
        <lane id="-299_0" index="0" speed="13.89" length="95.60" shape="1101.60,1107.20 1101.60,1202.80"/>
    </edge>
    <edge id="-2993" from="2992" to="1484" priority="-1">
        <lane id="-2993_0" index="0" speed="13.89" length="102.80" shape="770.00,1101.60 667.20,1101.60"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.89" length="95.60" shape="1092.80,1211.60 997.20,1211.60"/>
    </edge>
    <edge id="-30" from="29" to="21" priority="-1">
        <lane id="-30_0" index="0" speed="13.89" length="95.60" shape="988.40,1532.80 988.40,1437.20"/>
    </edge>
    <edge id="-3008" from="3007" to="2744" priority="-1">
        <lane id="-3008_0" index="0" speed="13.89" length="95.60" shape="221.60,1327.20 221.60,1422.80"/>
    </edge>
    <edge id="-3018" from="3017" to="2744" priority="-1">
        <lane id="-3018_0" index="0" speed="13.89" length="95.60" shape="117.20,1428.40 212.80,1428.40"/>
    </edge>
    <edge id="-305" from="304" to="289" priority="-1">
        <lane id="-305_0" index="0" speed="13.89" length="102.80" shape="880.00,1431.60 777.20,1431.60"/>
    </edge>
    <edge id="-307" from="306" to="289" priority="-1">
        <lane id="-307_0" index="0" speed="13.89" length="95.60" shape="667.20,1428.40 762.80,1428.40"/>
    </edge>
    <edge id="-3128" from="3127" to="2778" priority="-1">
        <lane id="-3128_0" index="0" speed="13.89" length="95.60" shape="1202.80,551.60 1107.20,551.60"/>
    </edge>
    <edge id="-3129" from="1609" to="2778" priority="-1">
        <lane id="-3129_0" index="0" speed="13.89" length="205.60" shape="887.20,548.40 1092.80,548.40"/>
    </edge>
    <edge id="-3137" from="3136" to="1110" priority="-1">
        <lane id="-3137_0" index="0" speed="13.89" length="95.60" shape="1202.80,771.60 1107.20,771.60"/>
    </edge>
    <edge id="-3248" from="3247" to="1950" priority="-1">
        <lane id="-3248_0" index="0" speed="13.89" length="95.60" shape="548.40,1092.80 548.40,997.20"/>
    </edge>
    <edge id="-3366" from="3136" to="3127" priority="-1">
        <lane id="-3366_0" index="0" speed="13.89" length="205.60" shape="1208.40,762.80 1208.40,557.20"/>
    </edge>
    <edge id="-3372" from="3371" to="3127" priority="-1">
        <lane id="-3372_0" index="0" speed="13.89" length="102.80" shape="1211.60,440.00 1211.60,542.80"/>
    </edge>
    <edge id="-3392" from="3391" to="3127" priority="-1">
        <lane id="-3392_0" index="0" speed="13.89" length="102.80" shape="1320.00,551.60 1217.20,551.60"/>
    </edge>
    <edge id="-3398" from="3397" to="3136" priority="-1">
        <lane id="-3398_0" index="0" speed="13.89" length="102.80" shape="1208.40,880.00 1208.40,777.20"/>
    </edge>
    <edge id="-3402" from="3247" to="1484" priority="-1">
        <lane id="-3402_0" index="0" speed="13.89" length="95.60" shape="557.20,1098.40 652.80,1098.40"/>
    </edge>
    <edge id="-3404" from="1503" to="3247" priority="-1">
        <lane id="-3404_0" index="0" speed="13.89" length="95.60" shape="548.40,1202.80 548.40,1107.20"/>
    </edge>
    <edge id="-3508" from="3507" to="1724" priority="-1">
        <lane id="-3508_0" index="0" speed="13.89" length="95.60" shape="1431.60,1217.20 1431.60,1312.80"/>
    </edge>
    <edge id="-3512" from="3511" to="1724" priority="-1">
        <lane id="-3512_0" index="0" speed="13.89" length="95.60" shape="1428.40,1422.80 1428.40,1327.20"/>
    </edge>
    <edge id="-3514" from="3397" to="2495" priority="-1">
        <lane id="-3514_0" index="0" speed="13.89" length="212.80" shape="1211.60,880.00 1211.60,1092.80"/>
    </edge>
    <edge id="-3532" from="3531" to="3007" priority="-1">
        <lane id="-3532_0" index="0" speed="13.89" length="95.60" shape="322.80,1321.60 227.20,1321.60"/>
    </edge>
    <edge id="-3538" from="3537" to="3007" priority="-1">
        <lane id="-3538_0" index="0" speed="13.89" length="99.60" shape="221.60,1213.20 221.60,1312.80"/>
    </edge>
    <edge id="-3540" from="3539" to="3017" priority="-1">
        <lane id="-3540_0" index="0" speed="13.89" length="102.80" shape="0.00,1428.40 102.80,1428.40"/>
    </edge>
    <edge id="-3546" from="3545" to="3017" priority="-1">
        <lane id="-3546_0" index="0" speed="13.89" length="102.80" shape="111.60,1320.00 111.60,1422.80"/>
    </edge>
    <edge id="-3655" from="3654" to="2775" priority="-1">
        <lane id="-3655_0" index="0" speed="13.89" length="95.60" shape="771.60,337.20 771.60,432.80"/>
    </edge>
    <edge id="-3657" from="3656" to="2775" priority="-1">
        <lane id="-3657_0" index="0" speed="13.89" length="95.60" shape="872.80,441.60 777.20,441.60"/>
    </edge>
    <edge id="-3675" from="3674" to="2775" priority="-1">
        <lane id="-3675_0" index="0" speed="13.89" length="95.60" shape="667.20,438.40 762.80,438.40"/>
    </edge>
    <edge id="-3883" from="3507" to="1448" priority="-1">
        <lane id="-3883_0" index="0" speed="13.89" length="95.60" shape="1422.80,1211.60 1327.20,1211.60"/>
    </edge>
    <edge id="-3888" from="3887" to="3507" priority="-1">
        <lane id="-3888_0" index="0" speed="13.89" length="95.60" shape="1431.60,1107.20 1431.60,1202.80"/>
    </edge>
    <edge id="-3890" from="3889" to="3511" priority="-1">
        <lane id="-3890_0" index="0" speed="13.89" length="95.60" shape="1327.20,1428.40 1422.80,1428.40"/>
    </edge>
    <edge id="-3892" from="3891" to="3511" priority="-1">
        <lane id="-3892_0" index="0" speed="13.89" length="99.60" shape="1428.40,1536.80 1428.40,1437.20"/>
    </edge>
    <edge id="-3899" from="3889" to="39" priority="-1">
        <lane id="-3899_0" index="0" speed="13.89" length="205.60" shape="1312.80,1431.60 1107.20,1431.60"/>
    </edge>
    <edge id="-3910" from="3909" to="3656" priority="-1">
        <lane id="-3910_0" index="0" speed="13.89" length="95.60" shape="881.60,337.20 881.60,432.80"/>
    </edge>
    <edge id="-3919" from="2495" to="3887" priority="-1">
        <lane id="-3919_0" index="0" speed="13.89" length="205.60" shape="1217.20,1098.40 1422.80,1098.40"/>
    </edge>
    <edge id="-3927" from="3926" to="3887" priority="-1">
        <lane id="-3927_0" index="0" speed="13.89" length="95.60" shape="1431.60,997.20 1431.60,1092.80"/>
    </edge>
    <edge id="-3934" from="3933" to="1229" priority="-1">
        <lane id="-3934_0" index="0" speed="13.89" length="95.60" shape="878.40,1752.80 878.40,1657.20"/>
    </edge>
    <edge id="-3946" from="3909" to="3654" priority="-1">
        <lane id="-3946_0" index="0" speed="13.89" length="95.60" shape="872.80,331.60 777.20,331.60"/>
    </edge>
    <edge id="-3953" from="3952" to="3909" priority="-1">
        <lane id="-3953_0" index="0" speed="13.89" length="95.60" shape="982.80,331.60 887.20,331.60"/>
    </edge>
    <edge id="-3960" from="3959" to="2888" priority="-1">
        <lane id="-3960_0" index="0" speed="13.89" length="108.67" shape="551.60,551.33 551.60,660.00"/>
    </edge>
    <edge id="-3967" from="3966" to="3926" priority="-1">
        <lane id="-3967_0" index="0" speed="13.89" length="102.80" shape="1320.00,988.40 1422.80,988.40"/>
    </edge>
    <edge id="-3969" from="3968" to="3926" priority="-1">
        <lane id="-3969_0" index="0" speed="13.89" length="99.60" shape="1431.60,883.20 1431.60,982.80"/>
    </edge>
    <edge id="-3971" from="3970" to="3926" priority="-1">
        <lane id="-3971_0" index="0" speed="13.89" length="99.60" shape="1536.80,991.60 1437.20,991.60"/>
    </edge>
    <edge id="-3980" from="3979" to="3933" priority="-1">
        <lane id="-3980_0" index="0" speed="13.89" length="102.80" shape="770.00,1758.40 872.80,1758.40"/>
    </edge>
    <edge id="-3982" from="3981" to="3933" priority="-1">
        <lane id="-3982_0" index="0" speed="13.89" length="95.60" shape="878.40,1862.80 878.40,1767.20"/>
    </edge>
    <edge id="-3986" from="3985" to="3933" priority="-1">
        <lane id="-3986_0" index="0" speed="13.89" length="102.80" shape="990.00,1761.60 887.20,1761.60"/>
    </edge>
    <edge id="-40" from="39" to="21" priority="-1">
        <lane id="-40_0" index="0" speed="13.89" length="95.60" shape="1092.80,1431.60 997.20,1431.60"/>
    </edge>
    <edge id="-411" from="410" to="6" priority="-1">
        <lane id="-411_0" index="0" speed="13.89" length="95.60" shape="777.20,1208.40 872.80,1208.40"/>
    </edge>
    <edge id="-412" from="298" to="16" priority="-1">
        <lane id="-412_0" index="0" speed="13.89" length="95.60" shape="1092.80,1101.60 997.20,1101.60"/>
    </edge>
    <edge id="-4203" from="4202" to="3656" priority="-1">
        <lane id="-4203_0" index="0" speed="13.89" length="95.60" shape="982.80,441.60 887.20,441.60"/>
    </edge>
    <edge id="-4204" from="3959" to="3674" priority="-1">
        <lane id="-4204_0" index="0" speed="13.89" length="148.91" shape="549.81,547.93 655.10,442.63"/>
    </edge>
    <edge id="-4206" from="4205" to="3674" priority="-1">
        <lane id="-4206_0" index="0" speed="13.89" length="99.60" shape="661.60,333.20 661.60,432.80"/>
    </edge>
    <edge id="-422" from="421" to="16" priority="-1">
        <lane id="-422_0" index="0" speed="13.89" length="95.60" shape="991.60,997.20 991.60,1092.80"/>
    </edge>
    <edge id="-426" from="425" to="16" priority="-1">
        <lane id="-426_0" index="0" speed="13.89" length="95.60" shape="887.20,1098.40 982.80,1098.40"/>
    </edge>
    <edge id="-436" from="410" to="173" priority="-1">
        <lane id="-436_0" index="0" speed="13.89" length="95.60" shape="771.60,1217.20 771.60,1312.80"/>
    </edge>
    <edge id="-4523" from="4522" to="3887" priority="-1">
        <lane id="-4523_0" index="0" speed="13.89" length="95.60" shape="1532.80,1101.60 1437.20,1101.60"/>
    </edge>
    <edge id="-4533" from="4532" to="3985" priority="-1">
        <lane id="-4533_0" index="0" speed="13.89" length="102.80" shape="1092.80,1761.60 990.00,1761.60"/>
    </edge>
    <edge id="-4644" from="4643" to="1503" priority="-1">
        <lane id="-4644_0" index="0" speed="13.89" length="102.80" shape="440.00,1208.40 542.80,1208.40"/>
    </edge>
    <edge id="-4646" from="4645" to="3654" priority="-1">
        <lane id="-4646_0" index="0" speed="13.89" length="95.60" shape="771.60,227.20 771.60,322.80"/>
    </edge>
    <edge id="-4647" from="4202" to="3952" priority="-1">
        <lane id="-4647_0" index="0" speed="13.89" length="95.60" shape="988.40,432.80 988.40,337.20"/>
    </edge>
    <edge id="-4651" from="4650" to="3952" priority="-1">
        <lane id="-4651_0" index="0" speed="13.89" length="99.60" shape="991.60,223.20 991.60,322.80"/>
    </edge>
    <edge id="-4659" from="4658" to="3952" priority="-1">
        <lane id="-4659_0" index="0" speed="13.89" length="102.80" shape="1100.00,331.60 997.20,331.60"/>
    </edge>
    <edge id="-4769" from="4522" to="3970" priority="-1">
        <lane id="-4769_0" index="0" speed="13.89" length="99.60" shape="1538.40,1092.80 1538.40,993.20"/>
    </edge>
    <edge id="-4772" from="4771" to="4522" priority="-1">
        <lane id="-4772_0" index="0" speed="13.89" length="102.80" shape="1650.00,1101.60 1547.20,1101.60"/>
    </edge>
    <edge id="-4775" from="4774" to="3891" priority="-1">
        <lane id="-4775_0" index="0" speed="13.89" length="99.60" shape="1327.20,1538.40 1426.80,1538.40"/>
    </edge>
    <edge id="-4781" from="2263" to="4532" priority="-1">
        <lane id="-4781_0" index="0" speed="13.89" length="95.60" shape="1101.60,1657.20 1101.60,1752.80"/>
    </edge>
    <edge id="-4785" from="4784" to="4532" priority="-1">
        <lane id="-4785_0" index="0" speed="13.89" length="99.60" shape="1098.40,1866.80 1098.40,1767.20"/>
    </edge>
    <edge id="-4892" from="3531" to="2509" priority="-1">
        <lane id="-4892_0" index="0" speed="13.89" length="99.60" shape="337.20,1318.40 436.80,1318.40"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="13.89" length="95.60" shape="988.40,1312.80 988.40,1217.20"/>
    </edge>
    <edge id="-5001" from="5000" to="4645" priority="-1">
        <lane id="-5001_0" index="0" speed="13.89" length="95.60" shape="771.60,117.20 771.60,212.80"/>
    </edge>
    <edge id="-5005" from="5004" to="4645" priority="-1">
        <lane id="-5005_0" index="0" speed="13.89" length="95.60" shape="872.80,221.60 777.20,221.60"/>
    </edge>
    <edge id="-5016" from="5015" to="4205" priority="-1">
        <lane id="-5016_0" index="0" speed="13.89" length="99.60" shape="557.20,328.40 656.80,328.40"/>
    </edge>
    <edge id="-5224" from="5223" to="3968" priority="-1">
        <lane id="-5224_0" index="0" speed="13.89" length="106.80" shape="1320.00,878.40 1426.80,878.40"/>
    </edge>
    <edge id="-5228" from="4774" to="3889" priority="-1">
        <lane id="-5228_0" index="0" speed="13.89" length="95.60" shape="1318.40,1532.80 1318.40,1437.20"/>
    </edge>
    <edge id="-5239" from="5238" to="4774" priority="-1">
        <lane id="-5239_0" index="0" speed="13.89" length="102.80" shape="1318.40,1650.00 1318.40,1547.20"/>
    </edge>
    <edge id="-5345" from="4784" to="3981" priority="-1">
        <lane id="-5345_0" index="0" speed="13.89" length="209.60" shape="1096.80,1871.60 887.20,1871.60"/>
    </edge>
    <edge id="-5352" from="5351" to="3531" priority="-1">
        <lane id="-5352_0" index="0" speed="13.89" length="95.60" shape="331.60,1217.20 331.60,1312.80"/>
    </edge>
    <edge id="-5459" from="4650" to="5004" priority="-1">
        <lane id="-5459_0" index="0" speed="13.89" length="99.60" shape="986.80,221.60 887.20,221.60"/>
    </edge>
    <edge id="-5479" from="5478" to="5004" priority="-1">
        <lane id="-5479_0" index="0" speed="13.89" length="99.60" shape="881.60,113.20 881.60,212.80"/>
    </edge>
    <edge id="-5484" from="5483" to="5015" priority="-1">
        <lane id="-5484_0" index="0" speed="13.89" length="102.80" shape="551.60,220.00 551.60,322.80"/>
    </edge>
    <edge id="-5488" from="5487" to="5015" priority="-1">
        <lane id="-5488_0" index="0" speed="13.89" length="102.80" shape="440.00,328.40 542.80,328.40"/>
    </edge>
    <edge id="-5493" from="5492" to="3391" priority="-1">
        <lane id="-5493_0" index="0" speed="13.89" length="110.00" shape="1430.00,551.60 1320.00,551.60"/>
    </edge>
    <edge id="-552" from="551" to="306" priority="-1">
        <lane id="-552_0" index="0" speed="13.89" length="95.60" shape="557.20,1428.40 652.80,1428.40"/>
    </edge>
    <edge id="-558" from="557" to="306" priority="-1">
        <lane id="-558_0" index="0" speed="13.89" length="102.80" shape="661.60,1320.00 661.60,1422.80"/>
    </edge>
    <edge id="-5608" from="5607" to="3981" priority="-1">
        <lane id="-5608_0" index="0" speed="13.89" length="102.80" shape="878.40,1980.00 878.40,1877.20"/>
    </edge>
    <edge id="-5611" from="3537" to="5351" priority="-1">
        <lane id="-5611_0" index="0" speed="13.89" length="99.60" shape="223.20,1208.40 322.80,1208.40"/>
    </edge>
    <edge id="-5615" from="5614" to="5351" priority="-1">
        <lane id="-5615_0" index="0" speed="13.89" length="102.80" shape="331.60,1100.00 331.60,1202.80"/>
    </edge>
    <edge id="-5721" from="5478" to="5000" priority="-1">
        <lane id="-5721_0" index="0" speed="13.89" length="99.60" shape="876.80,111.60 777.20,111.60"/>
    </edge>
    <edge id="-5723" from="5722" to="5000" priority="-1">
        <lane id="-5723_0" index="0" speed="13.89" length="102.80" shape="771.60,0.00 771.60,102.80"/>
    </edge>
    <edge id="-5847" from="5846" to="4202" priority="-1">
        <lane id="-5847_0" index="0" speed="13.89" length="102.80" shape="1100.00,441.60 997.20,441.60"/>
    </edge>
    <edge id="-5852" from="5851" to="3371" priority="-1">
        <lane id="-5852_0" index="0" speed="13.89" length="110.00" shape="1211.60,330.00 1211.60,440.00"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="13.89" length="95.60" shape="887.20,1208.40 982.80,1208.40"/>
    </edge>
    <edge id="-701" from="700" to="421" priority="-1">
        <lane id="-701_0" index="0" speed="13.89" length="95.60" shape="991.60,887.20 991.60,982.80"/>
    </edge>
    <edge id="-703" from="702" to="421" priority="-1">
        <lane id="-703_0" index="0" speed="13.89" length="95.60" shape="887.20,988.40 982.80,988.40"/>
    </edge>
    <edge id="-718" from="717" to="702" priority="-1">
        <lane id="-718_0" index="0" speed="13.89" length="95.60" shape="881.60,887.20 881.60,982.80"/>
    </edge>
    <edge id="-719" from="425" to="702" priority="-1">
        <lane id="-719_0" index="0" speed="13.89" length="95.60" shape="878.40,1092.80 878.40,997.20"/>
    </edge>
    <edge id="-735" from="734" to="702" priority="-1">
        <lane id="-735_0" index="0" speed="13.89" length="95.60" shape="777.20,988.40 872.80,988.40"/>
    </edge>
    <edge id="-749" from="717" to="700" priority="-1">
        <lane id="-749_0" index="0" speed="13.89" length="95.60" shape="887.20,878.40 982.80,878.40"/>
    </edge>
    <edge id="-752" from="751" to="717" priority="-1">
        <lane id="-752_0" index="0" speed="13.89" length="95.60" shape="777.20,878.40 872.80,878.40"/>
    </edge>
    <edge id="-782" from="781" to="153" priority="-1">
        <lane id="-782_0" index="0" speed="13.89" length="95.60" shape="1202.80,1321.60 1107.20,1321.60"/>
    </edge>
    <edge id="-793" from="792" to="410" priority="-1">
        <lane id="-793_0" index="0" speed="13.89" length="99.60" shape="771.60,1103.20 771.60,1202.80"/>
    </edge>
    <edge id="-796" from="734" to="751" priority="-1">
        <lane id="-796_0" index="0" speed="13.89" length="95.60" shape="768.40,982.80 768.40,887.20"/>
    </edge>
    <edge id="-802" from="801" to="751" priority="-1">
        <lane id="-802_0" index="0" speed="13.89" length="95.60" shape="667.20,878.40 762.80,878.40"/>
    </edge>
    <edge id="-805" from="804" to="734" priority="-1">
        <lane id="-805_0" index="0" speed="13.89" length="95.60" shape="667.20,988.40 762.80,988.40"/>
    </edge>
    <edge id="-807" from="792" to="425" priority="-1">
        <lane id="-807_0" index="0" speed="13.89" length="99.60" shape="773.20,1098.40 872.80,1098.40"/>
    </edge>
    <edge id="-927" from="926" to="700" priority="-1">
        <lane id="-927_0" index="0" speed="13.89" length="95.60" shape="991.60,777.20 991.60,872.80"/>
    </edge>
    <edge id="-928" from="804" to="801" priority="-1">
        <lane id="-928_0" index="0" speed="13.89" length="95.60" shape="658.40,982.80 658.40,887.20"/>
    </edge>
    <edge id="-934" from="933" to="801" priority="-1">
        <lane id="-934_0" index="0" speed="13.89" length="95.60" shape="661.60,777.20 661.60,872.80"/>
    </edge>
    <edge id="-968" from="967" to="801" priority="-1">
        <lane id="-968_0" index="0" speed="13.89" length="95.60" shape="557.20,878.40 652.80,878.40"/>
    </edge>
    <edge id="-972" from="781" to="151" priority="-1">
        <lane id="-972_0" index="0" speed="13.89" length="95.60" shape="1208.40,1312.80 1208.40,1217.20"/>
    </edge>
    <edge id="-984" from="983" to="27" priority="-1">
        <lane id="-984_0" index="0" speed="13.89" length="99.60" shape="878.40,1532.80 878.40,1433.20"/>
    </edge>
    <edge id="1095" from="926" to="1094" priority="-1">
        <lane id="1095_0" index="0" speed="13.89" length="99.60" shape="982.80,771.60 883.20,771.60"/>
    </edge>
    <edge id="1105" from="926" to="1104" priority="-1">
        <lane id="1105_0" index="0" speed="13.89" length="95.60" shape="988.40,762.80 988.40,667.20"/>
    </edge>
    <edge id="1111" from="926" to="1110" priority="-1">
        <lane id="1111_0" index="0" speed="13.89" length="95.60" shape="997.20,768.40 1092.80,768.40"/>
    </edge>
    <edge id="1222" from="983" to="29" priority="-1">
        <lane id="1222_0" index="0" speed="13.89" length="95.60" shape="887.20,1538.40 982.80,1538.40"/>
    </edge>
    <edge id="1230" from="983" to="1229" priority="-1">
        <lane id="1230_0" index="0" speed="13.89" length="95.60" shape="881.60,1547.20 881.60,1642.80"/>
    </edge>
    <edge id="144" from="6" to="143" priority="-1">
        <lane id="144_0" index="0" speed="13.89" length="95.60" shape="881.60,1217.20 881.60,1312.80"/>
    </edge>
    <edge id="1449" from="151" to="1448" priority="-1">
        <lane id="1449_0" index="0" speed="13.89" length="95.60" shape="1217.20,1208.40 1312.80,1208.40"/>
    </edge>
    <edge id="1454" from="781" to="1453" priority="-1">
        <lane id="1454_0" index="0" speed="13.89" length="95.60" shape="1217.20,1318.40 1312.80,1318.40"/>
    </edge>
    <edge id="1468" from="410" to="1467" priority="-1">
        <lane id="1468_0" index="0" speed="13.89" length="95.60" shape="762.80,1211.60 667.20,1211.60"/>
    </edge>
    <edge id="1472" from="1104" to="1471" priority="-1">
        <lane id="1472_0" index="0" speed="13.89" length="95.60" shape="982.80,661.60 887.20,661.60"/>
    </edge>
    <edge id="1485" from="804" to="1484" priority="-1">
        <lane id="1485_0" index="0" speed="13.89" length="95.60" shape="661.60,997.20 661.60,1092.80"/>
    </edge>
    <edge id="1488" from="1448" to="1453" priority="-1">
        <lane id="1488_0" index="0" speed="13.89" length="95.60" shape="1321.60,1217.20 1321.60,1312.80"/>
    </edge>
    <edge id="1502" from="1467" to="1484" priority="-1">
        <lane id="1502_0" index="0" speed="13.89" length="95.60" shape="658.40,1202.80 658.40,1107.20"/>
    </edge>
    <edge id="1504" from="1467" to="1503" priority="-1">
        <lane id="1504_0" index="0" speed="13.89" length="95.60" shape="652.80,1211.60 557.20,1211.60"/>
    </edge>
    <edge id="152" from="2" to="151" priority="-1">
        <lane id="152_0" index="0" speed="13.89" length="95.60" shape="1107.20,1208.40 1202.80,1208.40"/>
    </edge>
    <edge id="154" from="2" to="153" priority="-1">
        <lane id="154_0" index="0" speed="13.89" length="95.60" shape="1101.60,1217.20 1101.60,1312.80"/>
    </edge>
    <edge id="159" from="4" to="143" priority="-1">
        <lane id="159_0" index="0" speed="13.89" length="95.60" shape="982.80,1321.60 887.20,1321.60"/>
    </edge>
    <edge id="1607" from="1094" to="1471" priority="-1">
        <lane id="1607_0" index="0" speed="13.89" length="99.60" shape="878.40,766.80 878.40,667.20"/>
    </edge>
    <edge id="1610" from="1471" to="1609" priority="-1">
        <lane id="1610_0" index="0" speed="13.89" length="95.60" shape="878.40,652.80 878.40,557.20"/>
    </edge>
    <edge id="1612" from="1471" to="1611" priority="-1">
        <lane id="1612_0" index="0" speed="13.89" length="95.60" shape="872.80,661.60 777.20,661.60"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" speed="13.89" length="95.60" shape="988.40,1202.80 988.40,1107.20"/>
    </edge>
    <edge id="1725" from="1453" to="1724" priority="-1">
        <lane id="1725_0" index="0" speed="13.89" length="95.60" shape="1327.20,1318.40 1422.80,1318.40"/>
    </edge>
    <edge id="1733" from="39" to="1732" priority="-1">
        <lane id="1733_0" index="0" speed="13.89" length="95.60" shape="1101.60,1437.20 1101.60,1532.80"/>
    </edge>
    <edge id="174" from="143" to="173" priority="-1">
        <lane id="174_0" index="0" speed="13.89" length="95.60" shape="872.80,1321.60 777.20,1321.60"/>
    </edge>
    <edge id="1942" from="1611" to="933" priority="-1">
        <lane id="1942_0" index="0" speed="13.89" length="144.91" shape="767.37,664.90 664.90,767.37"/>
    </edge>
    <edge id="1951" from="804" to="1950" priority="-1">
        <lane id="1951_0" index="0" speed="13.89" length="95.60" shape="652.80,991.60 557.20,991.60"/>
    </edge>
    <edge id="22" from="4" to="21" priority="-1">
        <lane id="22_0" index="0" speed="13.89" length="95.60" shape="991.60,1327.20 991.60,1422.80"/>
    </edge>
    <edge id="2261" from="29" to="1732" priority="-1">
        <lane id="2261_0" index="0" speed="13.89" length="95.60" shape="997.20,1538.40 1092.80,1538.40"/>
    </edge>
    <edge id="2264" from="1732" to="2263" priority="-1">
        <lane id="2264_0" index="0" speed="13.89" length="95.60" shape="1101.60,1547.20 1101.60,1642.80"/>
    </edge>
    <edge id="2367" from="551" to="1503" priority="-1">
        <lane id="2367_0" index="0" speed="13.89" length="205.60" shape="548.40,1422.80 548.40,1217.20"/>
    </edge>
    <edge id="2373" from="551" to="2372" priority="-1">
        <lane id="2373_0" index="0" speed="13.89" length="95.60" shape="542.80,1431.60 447.20,1431.60"/>
    </edge>
    <edge id="2483" from="967" to="1950" priority="-1">
        <lane id="2483_0" index="0" speed="13.89" length="95.60" shape="551.60,887.20 551.60,982.80"/>
    </edge>
    <edge id="2496" from="298" to="2495" priority="-1">
        <lane id="2496_0" index="0" speed="13.89" length="95.60" shape="1107.20,1098.40 1202.80,1098.40"/>
    </edge>
    <edge id="2500" from="2263" to="1229" priority="-1">
        <lane id="2500_0" index="0" speed="13.89" length="205.60" shape="1092.80,1651.60 887.20,1651.60"/>
    </edge>
    <edge id="2506" from="2372" to="2505" priority="-1">
        <lane id="2506_0" index="0" speed="13.89" length="102.80" shape="432.80,1431.60 330.00,1431.60"/>
    </edge>
    <edge id="2510" from="2372" to="2509" priority="-1">
        <lane id="2510_0" index="0" speed="13.89" length="99.60" shape="438.40,1422.80 438.40,1323.20"/>
    </edge>
    <edge id="2619" from="1611" to="2618" priority="-1">
        <lane id="2619_0" index="0" speed="13.89" length="95.60" shape="768.40,652.80 768.40,557.20"/>
    </edge>
    <edge id="2725" from="1110" to="2724" priority="-1">
        <lane id="2725_0" index="0" speed="13.89" length="95.60" shape="1098.40,762.80 1098.40,667.20"/>
    </edge>
    <edge id="2731" from="967" to="2730" priority="-1">
        <lane id="2731_0" index="0" speed="13.89" length="95.60" shape="548.40,872.80 548.40,777.20"/>
    </edge>
    <edge id="2745" from="2505" to="2744" priority="-1">
        <lane id="2745_0" index="0" speed="13.89" length="102.80" shape="330.00,1431.60 227.20,1431.60"/>
    </edge>
    <edge id="2751" from="1609" to="2618" priority="-1">
        <lane id="2751_0" index="0" speed="13.89" length="95.60" shape="872.80,551.60 777.20,551.60"/>
    </edge>
    <edge id="2776" from="2618" to="2775" priority="-1">
        <lane id="2776_0" index="0" speed="13.89" length="95.60" shape="768.40,542.80 768.40,447.20"/>
    </edge>
    <edge id="2777" from="1104" to="2724" priority="-1">
        <lane id="2777_0" index="0" speed="13.89" length="95.60" shape="997.20,658.40 1092.80,658.40"/>
    </edge>
    <edge id="2779" from="2724" to="2778" priority="-1">
        <lane id="2779_0" index="0" speed="13.89" length="95.60" shape="1098.40,652.80 1098.40,557.20"/>
    </edge>
    <edge id="279" from="153" to="39" priority="-1">
        <lane id="279_0" index="0" speed="13.89" length="95.60" shape="1101.60,1327.20 1101.60,1422.80"/>
    </edge>
    <edge id="28" from="21" to="27" priority="-1">
        <lane id="28_0" index="0" speed="13.89" length="99.60" shape="982.80,1431.60 883.20,1431.60"/>
    </edge>
    <edge id="280" from="153" to="4" priority="-1">
        <lane id="280_0" index="0" speed="13.89" length="95.60" shape="1092.80,1321.60 997.20,1321.60"/>
    </edge>
    <edge id="2882" from="933" to="2730" priority="-1">
        <lane id="2882_0" index="0" speed="13.89" length="95.60" shape="652.80,771.60 557.20,771.60"/>
    </edge>
    <edge id="2889" from="2730" to="2888" priority="-1">
        <lane id="2889_0" index="0" speed="13.89" length="102.80" shape="548.40,762.80 548.40,660.00"/>
    </edge>
    <edge id="290" from="173" to="289" priority="-1">
        <lane id="290_0" index="0" speed="13.89" length="95.60" shape="771.60,1327.20 771.60,1422.80"/>
    </edge>
    <edge id="299" from="2" to="298" priority="-1">
        <lane id="299_0" index="0" speed="13.89" length="95.60" shape="1098.40,1202.80 1098.40,1107.20"/>
    </edge>
    <edge id="2993" from="1484" to="2992" priority="-1">
        <lane id="2993_0" index="0" speed="13.89" length="102.80" shape="667.20,1098.40 770.00,1098.40"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.89" length="95.60" shape="997.20,1208.40 1092.80,1208.40"/>
    </edge>
    <edge id="30" from="21" to="29" priority="-1">
        <lane id="30_0" index="0" speed="13.89" length="95.60" shape="991.60,1437.20 991.60,1532.80"/>
    </edge>
    <edge id="3008" from="2744" to="3007" priority="-1">
        <lane id="3008_0" index="0" speed="13.89" length="95.60" shape="218.40,1422.80 218.40,1327.20"/>
    </edge>
    <edge id="3018" from="2744" to="3017" priority="-1">
        <lane id="3018_0" index="0" speed="13.89" length="95.60" shape="212.80,1431.60 117.20,1431.60"/>
    </edge>
    <edge id="305" from="289" to="304" priority="-1">
        <lane id="305_0" index="0" speed="13.89" length="102.80" shape="777.20,1428.40 880.00,1428.40"/>
    </edge>
    <edge id="307" from="289" to="306" priority="-1">
        <lane id="307_0" index="0" speed="13.89" length="95.60" shape="762.80,1431.60 667.20,1431.60"/>
    </edge>
    <edge id="3128" from="2778" to="3127" priority="-1">
        <lane id="3128_0" index="0" speed="13.89" length="95.60" shape="1107.20,548.40 1202.80,548.40"/>
    </edge>
    <edge id="3129" from="2778" to="1609" priority="-1">
        <lane id="3129_0" index="0" speed="13.89" length="205.60" shape="1092.80,551.60 887.20,551.60"/>
    </edge>
    <edge id="3137" from="1110" to="3136" priority="-1">
        <lane id="3137_0" index="0" speed="13.89" length="95.60" shape="1107.20,768.40 1202.80,768.40"/>
    </edge>
    <edge id="3248" from="1950" to="3247" priority="-1">
        <lane id="3248_0" index="0" speed="13.89" length="95.60" shape="551.60,997.20 551.60,1092.80"/>
    </edge>
    <edge id="3366" from="3127" to="3136" priority="-1">
        <lane id="3366_0" index="0" speed="13.89" length="205.60" shape="1211.60,557.20 1211.60,762.80"/>
    </edge>
    <edge id="3372" from="3127" to="3371" priority="-1">
        <lane id="3372_0" index="0" speed="13.89" length="102.80" shape="1208.40,542.80 1208.40,440.00"/>
    </edge>
    <edge id="3392" from="3127" to="3391" priority="-1">
        <lane id="3392_0" index="0" speed="13.89" length="102.80" shape="1217.20,548.40 1320.00,548.40"/>
    </edge>
    <edge id="3398" from="3136" to="3397" priority="-1">
        <lane id="3398_0" index="0" speed="13.89" length="102.80" shape="1211.60,777.20 1211.60,880.00"/>
    </edge>
    <edge id="3402" from="1484" to="3247" priority="-1">
        <lane id="3402_0" index="0" speed="13.89" length="95.60" shape="652.80,1101.60 557.20,1101.60"/>
    </edge>
    <edge id="3404" from="3247" to="1503" priority="-1">
        <lane id="3404_0" index="0" speed="13.89" length="95.60" shape="551.60,1107.20 551.60,1202.80"/>
    </edge>
    <edge id="3508" from="1724" to="3507" priority="-1">
        <lane id="3508_0" index="0" speed="13.89" length="95.60" shape="1428.40,1312.80 1428.40,1217.20"/>
    </edge>
    <edge id="3512" from="1724" to="3511" priority="-1">
        <lane id="3512_0" index="0" speed="13.89" length="95.60" shape="1431.60,1327.20 1431.60,1422.80"/>
    </edge>
    <edge id="3514" from="2495" to="3397" priority="-1">
        <lane id="3514_0" index="0" speed="13.89" length="212.80" shape="1208.40,1092.80 1208.40,880.00"/>
    </edge>
    <edge id="3532" from="3007" to="3531" priority="-1">
        <lane id="3532_0" index="0" speed="13.89" length="95.60" shape="227.20,1318.40 322.80,1318.40"/>
    </edge>
    <edge id="3538" from="3007" to="3537" priority="-1">
        <lane id="3538_0" index="0" speed="13.89" length="99.60" shape="218.40,1312.80 218.40,1213.20"/>
    </edge>
    <edge id="3540" from="3017" to="3539" priority="-1">
        <lane id="3540_0" index="0" speed="13.89" length="102.80" shape="102.80,1431.60 0.00,1431.60"/>
    </edge>
    <edge id="3546" from="3017" to="3545" priority="-1">
        <lane id="3546_0" index="0" speed="13.89" length="102.80" shape="108.40,1422.80 108.40,1320.00"/>
    </edge>
    <edge id="3655" from="2775" to="3654" priority="-1">
        <lane id="3655_0" index="0" speed="13.89" length="95.60" shape="768.40,432.80 768.40,337.20"/>
    </edge>
    <edge id="3657" from="2775" to="3656" priority="-1">
        <lane id="3657_0" index="0" speed="13.89" length="95.60" shape="777.20,438.40 872.80,438.40"/>
    </edge>
    <edge id="3675" from="2775" to="3674" priority="-1">
        <lane id="3675_0" index="0" speed="13.89" length="95.60" shape="762.80,441.60 667.20,441.60"/>
    </edge>
    <edge id="3883" from="1448" to="3507" priority="-1">
        <lane id="3883_0" index="0" speed="13.89" length="95.60" shape="1327.20,1208.40 1422.80,1208.40"/>
    </edge>
    <edge id="3888" from="3507" to="3887" priority="-1">
        <lane id="3888_0" index="0" speed="13.89" length="95.60" shape="1428.40,1202.80 1428.40,1107.20"/>
    </edge>
    <edge id="3890" from="3511" to="3889" priority="-1">
        <lane id="3890_0" index="0" speed="13.89" length="95.60" shape="1422.80,1431.60 1327.20,1431.60"/>
    </edge>
    <edge id="3892" from="3511" to="3891" priority="-1">
        <lane id="3892_0" index="0" speed="13.89" length="99.60" shape="1431.60,1437.20 1431.60,1536.80"/>
    </edge>
    <edge id="3899" from="39" to="3889" priority="-1">
        <lane id="3899_0" index="0" speed="13.89" length="205.60" shape="1107.20,1428.40 1312.80,1428.40"/>
    </edge>
    <edge id="3910" from="3656" to="3909" priority="-1">
        <lane id="3910_0" index="0" speed="13.89" length="95.60" shape="878.40,432.80 878.40,337.20"/>
    </edge>
    <edge id="3919" from="3887" to="2495" priority="-1">
        <lane id="3919_0" index="0" speed="13.89" length="205.60" shape="1422.80,1101.60 1217.20,1101.60"/>
    </edge>
    <edge id="3927" from="3887" to="3926" priority="-1">
        <lane id="3927_0" index="0" speed="13.89" length="95.60" shape="1428.40,1092.80 1428.40,997.20"/>
    </edge>
    <edge id="3934" from="1229" to="3933" priority="-1">
        <lane id="3934_0" index="0" speed="13.89" length="95.60" shape="881.60,1657.20 881.60,1752.80"/>
    </edge>
    <edge id="3946" from="3654" to="3909" priority="-1">
        <lane id="3946_0" index="0" speed="13.89" length="95.60" shape="777.20,328.40 872.80,328.40"/>
    </edge>
    <edge id="3953" from="3909" to="3952" priority="-1">
        <lane id="3953_0" index="0" speed="13.89" length="95.60" shape="887.20,328.40 982.80,328.40"/>
    </edge>
    <edge id="3960" from="2888" to="3959" priority="-1">
        <lane id="3960_0" index="0" speed="13.89" length="108.67" shape="548.40,660.00 548.40,551.33"/>
    </edge>
    <edge id="3967" from="3926" to="3966" priority="-1">
        <lane id="3967_0" index="0" speed="13.89" length="102.80" shape="1422.80,991.60 1320.00,991.60"/>
    </edge>
    <edge id="3969" from="3926" to="3968" priority="-1">
        <lane id="3969_0" index="0" speed="13.89" length="99.60" shape="1428.40,982.80 1428.40,883.20"/>
    </edge>
    <edge id="3971" from="3926" to="3970" priority="-1">
        <lane id="3971_0" index="0" speed="13.89" length="99.60" shape="1437.20,988.40 1536.80,988.40"/>
    </edge>
    <edge id="3980" from="3933" to="3979" priority="-1">
        <lane id="3980_0" index="0" speed="13.89" length="102.80" shape="872.80,1761.60 770.00,1761.60"/>
    </edge>
    <edge id="3982" from="3933" to="3981" priority="-1">
        <lane id="3982_0" index="0" speed="13.89" length="95.60" shape="881.60,1767.20 881.60,1862.80"/>
    </edge>
    <edge id="3986" from="3933" to="3985" priority="-1">
        <lane id="3986_0" index="0" speed="13.89" length="102.80" shape="887.20,1758.40 990.00,1758.40"/>
    </edge>
    <edge id="40" from="21" to="39" priority="-1">
        <lane id="40_0" index="0" speed="13.89" length="95.60" shape="997.20,1428.40 1092.80,1428.40"/>
    </edge>
    <edge id="411" from="6" to="410" priority="-1">
        <lane id="411_0" index="0" speed="13.89" length="95.60" shape="872.80,1211.60 777.20,1211.60"/>
    </edge>
    <edge id="412" from="16" to="298" priority="-1">
        <lane id="412_0" index="0" speed="13.89" length="95.60" shape="997.20,1098.40 1092.80,1098.40"/>
    </edge>
    <edge id="4203" from="3656" to="4202" priority="-1">
        <lane id="4203_0" index="0" speed="13.89" length="95.60" shape="887.20,438.40 982.80,438.40"/>
    </edge>
    <edge id="4204" from="3674" to="3959" priority="-1">
        <lane id="4204_0" index="0" speed="13.89" length="148.91" shape="657.37,444.90 552.07,550.19"/>
    </edge>
    <edge id="4206" from="3674" to="4205" priority="-1">
        <lane id="4206_0" index="0" speed="13.89" length="99.60" shape="658.40,432.80 658.40,333.20"/>
    </edge>
    <edge id="422" from="16" to="421" priority="-1">
        <lane id="422_0" index="0" speed="13.89" length="95.60" shape="988.40,1092.80 988.40,997.20"/>
    </edge>
    <edge id="426" from="16" to="425" priority="-1">
        <lane id="426_0" index="0" speed="13.89" length="95.60" shape="982.80,1101.60 887.20,1101.60"/>
    </edge>
    <edge id="436" from="173" to="410" priority="-1">
        <lane id="436_0" index="0" speed="13.89" length="95.60" shape="768.40,1312.80 768.40,1217.20"/>
    </edge>
    <edge id="4523" from="3887" to="4522" priority="-1">
        <lane id="4523_0" index="0" speed="13.89" length="95.60" shape="1437.20,1098.40 1532.80,1098.40"/>
    </edge>
    <edge id="4533" from="3985" to="4532" priority="-1">
        <lane id="4533_0" index="0" speed="13.89" length="102.80" shape="990.00,1758.40 1092.80,1758.40"/>
    </edge>
    <edge id="4644" from="1503" to="4643" priority="-1">
        <lane id="4644_0" index="0" speed="13.89" length="102.80" shape="542.80,1211.60 440.00,1211.60"/>
    </edge>
    <edge id="4646" from="3654" to="4645" priority="-1">
        <lane id="4646_0" index="0" speed="13.89" length="95.60" shape="768.40,322.80 768.40,227.20"/>
    </edge>
    <edge id="4647" from="3952" to="4202" priority="-1">
        <lane id="4647_0" index="0" speed="13.89" length="95.60" shape="991.60,337.20 991.60,432.80"/>
    </edge>
    <edge id="4651" from="3952" to="4650" priority="-1">
        <lane id="4651_0" index="0" speed="13.89" length="99.60" shape="988.40,322.80 988.40,223.20"/>
    </edge>
    <edge id="4659" from="3952" to="4658" priority="-1">
        <lane id="4659_0" index="0" speed="13.89" length="102.80" shape="997.20,328.40 1100.00,328.40"/>
    </edge>
    <edge id="4769" from="3970" to="4522" priority="-1">
        <lane id="4769_0" index="0" speed="13.89" length="99.60" shape="1541.60,993.20 1541.60,1092.80"/>
    </edge>
    <edge id="4772" from="4522" to="4771" priority="-1">
        <lane id="4772_0" index="0" speed="13.89" length="102.80" shape="1547.20,1098.40 1650.00,1098.40"/>
    </edge>
    <edge id="4775" from="3891" to="4774" priority="-1">
        <lane id="4775_0" index="0" speed="13.89" length="99.60" shape="1426.80,1541.60 1327.20,1541.60"/>
    </edge>
    <edge id="4781" from="4532" to="2263" priority="-1">
        <lane id="4781_0" index="0" speed="13.89" length="95.60" shape="1098.40,1752.80 1098.40,1657.20"/>
    </edge>
    <edge id="4785" from="4532" to="4784" priority="-1">
        <lane id="4785_0" index="0" speed="13.89" length="99.60" shape="1101.60,1767.20 1101.60,1866.80"/>
    </edge>
    <edge id="4892" from="2509" to="3531" priority="-1">
        <lane id="4892_0" index="0" speed="13.89" length="99.60" shape="436.80,1321.60 337.20,1321.60"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="13.89" length="95.60" shape="991.60,1217.20 991.60,1312.80"/>
    </edge>
    <edge id="5001" from="4645" to="5000" priority="-1">
        <lane id="5001_0" index="0" speed="13.89" length="95.60" shape="768.40,212.80 768.40,117.20"/>
    </edge>
    <edge id="5005" from="4645" to="5004" priority="-1">
        <lane id="5005_0" index="0" speed="13.89" length="95.60" shape="777.20,218.40 872.80,218.40"/>
    </edge>
    <edge id="5016" from="4205" to="5015" priority="-1">
        <lane id="5016_0" index="0" speed="13.89" length="99.60" shape="656.80,331.60 557.20,331.60"/>
    </edge>
    <edge id="5224" from="3968" to="5223" priority="-1">
        <lane id="5224_0" index="0" speed="13.89" length="106.80" shape="1426.80,881.60 1320.00,881.60"/>
    </edge>
    <edge id="5228" from="3889" to="4774" priority="-1">
        <lane id="5228_0" index="0" speed="13.89" length="95.60" shape="1321.60,1437.20 1321.60,1532.80"/>
    </edge>
    <edge id="5239" from="4774" to="5238" priority="-1">
        <lane id="5239_0" index="0" speed="13.89" length="102.80" shape="1321.60,1547.20 1321.60,1650.00"/>
    </edge>
    <edge id="5345" from="3981" to="4784" priority="-1">
        <lane id="5345_0" index="0" speed="13.89" length="209.60" shape="887.20,1868.40 1096.80,1868.40"/>
    </edge>
    <edge id="5352" from="3531" to="5351" priority="-1">
        <lane id="5352_0" index="0" speed="13.89" length="95.60" shape="328.40,1312.80 328.40,1217.20"/>
    </edge>
    <edge id="5459" from="5004" to="4650" priority="-1">
        <lane id="5459_0" index="0" speed="13.89" length="99.60" shape="887.20,218.40 986.80,218.40"/>
    </edge>
    <edge id="5479" from="5004" to="5478" priority="-1">
        <lane id="5479_0" index="0" speed="13.89" length="99.60" shape="878.40,212.80 878.40,113.20"/>
    </edge>
    <edge id="5484" from="5015" to="5483" priority="-1">
        <lane id="5484_0" index="0" speed="13.89" length="102.80" shape="548.40,322.80 548.40,220.00"/>
    </edge>
    <edge id="5488" from="5015" to="5487" priority="-1">
        <lane id="5488_0" index="0" speed="13.89" length="102.80" shape="542.80,331.60 440.00,331.60"/>
    </edge>
    <edge id="5493" from="3391" to="5492" priority="-1">
        <lane id="5493_0" index="0" speed="13.89" length="110.00" shape="1320.00,548.40 1430.00,548.40"/>
    </edge>
    <edge id="552" from="306" to="551" priority="-1">
        <lane id="552_0" index="0" speed="13.89" length="95.60" shape="652.80,1431.60 557.20,1431.60"/>
    </edge>
    <edge id="558" from="306" to="557" priority="-1">
        <lane id="558_0" index="0" speed="13.89" length="102.80" shape="658.40,1422.80 658.40,1320.00"/>
    </edge>
    <edge id="5608" from="3981" to="5607" priority="-1">
        <lane id="5608_0" index="0" speed="13.89" length="102.80" shape="881.60,1877.20 881.60,1980.00"/>
    </edge>
    <edge id="5611" from="5351" to="3537" priority="-1">
        <lane id="5611_0" index="0" speed="13.89" length="99.60" shape="322.80,1211.60 223.20,1211.60"/>
    </edge>
    <edge id="5615" from="5351" to="5614" priority="-1">
        <lane id="5615_0" index="0" speed="13.89" length="102.80" shape="328.40,1202.80 328.40,1100.00"/>
    </edge>
    <edge id="5721" from="5000" to="5478" priority="-1">
        <lane id="5721_0" index="0" speed="13.89" length="99.60" shape="777.20,108.40 876.80,108.40"/>
    </edge>
    <edge id="5723" from="5000" to="5722" priority="-1">
        <lane id="5723_0" index="0" speed="13.89" length="102.80" shape="768.40,102.80 768.40,0.00"/>
    </edge>
    <edge id="5847" from="4202" to="5846" priority="-1">
        <lane id="5847_0" index="0" speed="13.89" length="102.80" shape="997.20,438.40 1100.00,438.40"/>
    </edge>
    <edge id="5852" from="3371" to="5851" priority="-1">
        <lane id="5852_0" index="0" speed="13.89" length="110.00" shape="1208.40,440.00 1208.40,330.00"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="13.89" length="95.60" shape="982.80,1211.60 887.20,1211.60"/>
    </edge>
    <edge id="701" from="421" to="700" priority="-1">
        <lane id="701_0" index="0" speed="13.89" length="95.60" shape="988.40,982.80 988.40,887.20"/>
    </edge>
    <edge id="703" from="421" to="702" priority="-1">
        <lane id="703_0" index="0" speed="13.89" length="95.60" shape="982.80,991.60 887.20,991.60"/>
    </edge>
    <edge id="718" from="702" to="717" priority="-1">
        <lane id="718_0" index="0" speed="13.89" length="95.60" shape="878.40,982.80 878.40,887.20"/>
    </edge>
    <edge id="719" from="702" to="425" priority="-1">
        <lane id="719_0" index="0" speed="13.89" length="95.60" shape="881.60,997.20 881.60,1092.80"/>
    </edge>
    <edge id="735" from="702" to="734" priority="-1">
        <lane id="735_0" index="0" speed="13.89" length="95.60" shape="872.80,991.60 777.20,991.60"/>
    </edge>
    <edge id="749" from="700" to="717" priority="-1">
        <lane id="749_0" index="0" speed="13.89" length="95.60" shape="982.80,881.60 887.20,881.60"/>
    </edge>
    <edge id="752" from="717" to="751" priority="-1">
        <lane id="752_0" index="0" speed="13.89" length="95.60" shape="872.80,881.60 777.20,881.60"/>
    </edge>
    <edge id="782" from="153" to="781" priority="-1">
        <lane id="782_0" index="0" speed="13.89" length="95.60" shape="1107.20,1318.40 1202.80,1318.40"/>
    </edge>
    <edge id="793" from="410" to="792" priority="-1">
        <lane id="793_0" index="0" speed="13.89" length="99.60" shape="768.40,1202.80 768.40,1103.20"/>
    </edge>
    <edge id="796" from="751" to="734" priority="-1">
        <lane id="796_0" index="0" speed="13.89" length="95.60" shape="771.60,887.20 771.60,982.80"/>
    </edge>
    <edge id="802" from="751" to="801" priority="-1">
        <lane id="802_0" index="0" speed="13.89" length="95.60" shape="762.80,881.60 667.20,881.60"/>
    </edge>
    <edge id="805" from="734" to="804" priority="-1">
        <lane id="805_0" index="0" speed="13.89" length="95.60" shape="762.80,991.60 667.20,991.60"/>
    </edge>
    <edge id="807" from="425" to="792" priority="-1">
        <lane id="807_0" index="0" speed="13.89" length="99.60" shape="872.80,1101.60 773.20,1101.60"/>
    </edge>
    <edge id="927" from="700" to="926" priority="-1">
        <lane id="927_0" index="0" speed="13.89" length="95.60" shape="988.40,872.80 988.40,777.20"/>
    </edge>
    <edge id="928" from="801" to="804" priority="-1">
        <lane id="928_0" index="0" speed="13.89" length="95.60" shape="661.60,887.20 661.60,982.80"/>
    </edge>
    <edge id="934" from="801" to="933" priority="-1">
        <lane id="934_0" index="0" speed="13.89" length="95.60" shape="658.40,872.80 658.40,777.20"/>
    </edge>
    <edge id="968" from="801" to="967" priority="-1">
        <lane id="968_0" index="0" speed="13.89" length="95.60" shape="652.80,881.60 557.20,881.60"/>
    </edge>
    <edge id="972" from="151" to="781" priority="-1">
        <lane id="972_0" index="0" speed="13.89" length="95.60" shape="1211.60,1217.20 1211.60,1312.80"/>
    </edge>
    <edge id="984" from="27" to="983" priority="-1">
        <lane id="984_0" index="0" speed="13.89" length="99.60" shape="881.60,1433.20 881.60,1532.80"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="1471" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="1484" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="1503" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="153" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="16" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="21" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="2775" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="3127" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="3887" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="39" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="3926" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="3933" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="3952" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="410" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="702" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="801" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="804" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="926" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="990.00" y="1210.00" incLanes="-5_0 -3_0 -17_0 -7_0" intLanes=":1_0_0 :1_1_0 :1_12_0 :1_3_0 :1_4_0 :1_13_0 :1_6_0 :1_7_0 :1_14_0 :1_9_0 :1_10_0 :1_15_0" shape="986.80,1217.20 993.20,1217.20 993.64,1214.98 994.20,1214.20 994.98,1213.64 995.98,1213.31 997.20,1213.20 997.20,1206.80 994.98,1206.36 994.20,1205.80 993.64,1205.02 993.31,1204.02 993.20,1202.80 986.80,1202.80 986.36,1205.02 985.80,1205.80 985.02,1206.36 984.02,1206.69 982.80,1206.80 982.80,1213.20 985.02,1213.64 985.80,1214.20 986.36,1214.98 986.69,1215.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="1094" type="priority" x="880.00" y="770.00" incLanes="1095_0 -1607_0" intLanes=":1094_0_0 :1094_1_0" shape="883.20,773.20 883.20,766.80 876.80,766.80 877.51,770.36 878.40,771.60 879.64,772.49 881.24,773.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1104" type="priority" x="990.00" y="660.00" incLanes="1105_0 -2777_0 -1472_0" intLanes=":1104_0_0 :1104_1_0 :1104_2_0 :1104_3_0 :1104_4_0 :1104_6_0" shape="986.80,667.20 993.20,667.20 993.64,664.98 994.20,664.20 994.98,663.64 995.98,663.31 997.20,663.20 997.20,656.80 982.80,656.80 982.80,663.20 985.02,663.64 985.80,664.20 986.36,664.98 986.69,665.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="1110" type="priority" x="1100.00" y="770.00" incLanes="-3137_0 -2725_0 1111_0" intLanes=":1110_0_0 :1110_6_0 :1110_2_0 :1110_3_0 :1110_4_0 :1110_5_0" shape="1107.20,773.20 1107.20,766.80 1104.98,766.36 1104.20,765.80 1103.64,765.02 1103.31,764.02 1103.20,762.80 1096.80,762.80 1096.36,765.02 1095.80,765.80 1095.02,766.36 1094.02,766.69 1092.80,766.80 1092.80,773.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1229" type="priority" x="880.00" y="1650.00" incLanes="-3934_0 2500_0 1230_0" intLanes=":1229_0_0 :1229_6_0 :1229_2_0 :1229_3_0 :1229_4_0 :1229_5_0" shape="876.80,1657.20 883.20,1657.20 883.64,1654.98 884.20,1654.20 884.98,1653.64 885.98,1653.31 887.20,1653.20 887.20,1646.80 884.98,1646.36 884.20,1645.80 883.64,1645.02 883.31,1644.02 883.20,1642.80 876.80,1642.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="143" type="priority" x="880.00" y="1320.00" incLanes="159_0 144_0 -174_0" intLanes=":143_0_0 :143_6_0 :143_2_0 :143_3_0 :143_4_0 :143_5_0" shape="887.20,1323.20 887.20,1316.80 884.98,1316.36 884.20,1315.80 883.64,1315.02 883.31,1314.02 883.20,1312.80 876.80,1312.80 876.36,1315.02 875.80,1315.80 875.02,1316.36 874.02,1316.69 872.80,1316.80 872.80,1323.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1448" type="priority" x="1320.00" y="1210.00" incLanes="-1488_0 -3883_0 1449_0" intLanes=":1448_0_0 :1448_1_0 :1448_2_0 :1448_3_0 :1448_4_0 :1448_6_0" shape="1316.80,1217.20 1323.20,1217.20 1323.64,1214.98 1324.20,1214.20 1324.98,1213.64 1325.98,1213.31 1327.20,1213.20 1327.20,1206.80 1312.80,1206.80 1312.80,1213.20 1315.02,1213.64 1315.80,1214.20 1316.36,1214.98 1316.69,1215.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="1453" type="priority" x="1320.00" y="1320.00" incLanes="-1725_0 1488_0 1454_0" intLanes=":1453_0_0 :1453_6_0 :1453_2_0 :1453_3_0 :1453_4_0 :1453_5_0" shape="1327.20,1323.20 1327.20,1316.80 1324.98,1316.36 1324.20,1315.80 1323.64,1315.02 1323.31,1314.02 1323.20,1312.80 1316.80,1312.80 1316.36,1315.02 1315.80,1315.80 1315.02,1316.36 1314.02,1316.69 1312.80,1316.80 1312.80,1323.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1467" type="priority" x="660.00" y="1210.00" incLanes="1468_0 -1502_0 -1504_0" intLanes=":1467_0_0 :1467_6_0 :1467_2_0 :1467_3_0 :1467_4_0 :1467_5_0" shape="667.20,1213.20 667.20,1206.80 664.98,1206.36 664.20,1205.80 663.64,1205.02 663.31,1204.02 663.20,1202.80 656.80,1202.80 656.36,1205.02 655.80,1205.80 655.02,1206.36 654.02,1206.69 652.80,1206.80 652.80,1213.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1471" type="traffic_light" x="880.00" y="660.00" incLanes="1607_0 1472_0 -1610_0 -1612_0" intLanes=":1471_0_0 :1471_1_0 :1471_12_0 :1471_3_0 :1471_4_0 :1471_13_0 :1471_6_0 :1471_7_0 :1471_14_0 :1471_9_0 :1471_10_0 :1471_15_0" shape="876.80,667.20 883.20,667.20 883.64,664.98 884.20,664.20 884.98,663.64 885.98,663.31 887.20,663.20 887.20,656.80 884.98,656.36 884.20,655.80 883.64,655.02 883.31,654.02 883.20,652.80 876.80,652.80 876.36,655.02 875.80,655.80 875.02,656.36 874.02,656.69 872.80,656.80 872.80,663.20 875.02,663.64 875.80,664.20 876.36,664.98 876.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="1484" type="traffic_light" x="660.00" y="1100.00" incLanes="1502_0 -2993_0 1485_0 -3402_0" intLanes=":1484_0_0 :1484_1_0 :1484_12_0 :1484_3_0 :1484_4_0 :1484_13_0 :1484_6_0 :1484_7_0 :1484_14_0 :1484_9_0 :1484_10_0 :1484_15_0" shape="656.80,1107.20 663.20,1107.20 663.64,1104.98 664.20,1104.20 664.98,1103.64 665.98,1103.31 667.20,1103.20 667.20,1096.80 664.98,1096.36 664.20,1095.80 663.64,1095.02 663.31,1094.02 663.20,1092.80 656.80,1092.80 656.36,1095.02 655.80,1095.80 655.02,1096.36 654.02,1096.69 652.80,1096.80 652.80,1103.20 655.02,1103.64 655.80,1104.20 656.36,1104.98 656.69,1105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="1503" type="traffic_light" x="550.00" y="1210.00" incLanes="2367_0 1504_0 3404_0 -4644_0" intLanes=":1503_0_0 :1503_1_0 :1503_12_0 :1503_3_0 :1503_4_0 :1503_13_0 :1503_6_0 :1503_7_0 :1503_14_0 :1503_9_0 :1503_10_0 :1503_15_0" shape="546.80,1217.20 553.20,1217.20 553.64,1214.98 554.20,1214.20 554.98,1213.64 555.98,1213.31 557.20,1213.20 557.20,1206.80 554.98,1206.36 554.20,1205.80 553.64,1205.02 553.31,1204.02 553.20,1202.80 546.80,1202.80 546.36,1205.02 545.80,1205.80 545.02,1206.36 544.02,1206.69 542.80,1206.80 542.80,1213.20 545.02,1213.64 545.80,1214.20 546.36,1214.98 546.69,1215.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="151" type="priority" x="1210.00" y="1210.00" incLanes="-972_0 -1449_0 152_0" intLanes=":151_0_0 :151_1_0 :151_2_0 :151_3_0 :151_4_0 :151_6_0" shape="1206.80,1217.20 1213.20,1217.20 1213.64,1214.98 1214.20,1214.20 1214.98,1213.64 1215.98,1213.31 1217.20,1213.20 1217.20,1206.80 1202.80,1206.80 1202.80,1213.20 1205.02,1213.64 1205.80,1214.20 1206.36,1214.98 1206.69,1215.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="153" type="traffic_light" x="1100.00" y="1320.00" incLanes="-279_0 -782_0 154_0 -280_0" intLanes=":153_0_0 :153_1_0 :153_12_0 :153_3_0 :153_4_0 :153_13_0 :153_6_0 :153_7_0 :153_14_0 :153_9_0 :153_10_0 :153_15_0" shape="1096.80,1327.20 1103.20,1327.20 1103.64,1324.98 1104.20,1324.20 1104.98,1323.64 1105.98,1323.31 1107.20,1323.20 1107.20,1316.80 1104.98,1316.36 1104.20,1315.80 1103.64,1315.02 1103.31,1314.02 1103.20,1312.80 1096.80,1312.80 1096.36,1315.02 1095.80,1315.80 1095.02,1316.36 1094.02,1316.69 1092.80,1316.80 1092.80,1323.20 1095.02,1323.64 1095.80,1324.20 1096.36,1324.98 1096.69,1325.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="16" type="traffic_light" x="990.00" y="1100.00" incLanes="17_0 -412_0 -422_0 -426_0" intLanes=":16_0_0 :16_1_0 :16_12_0 :16_3_0 :16_4_0 :16_13_0 :16_6_0 :16_7_0 :16_14_0 :16_9_0 :16_10_0 :16_15_0" shape="986.80,1107.20 993.20,1107.20 993.64,1104.98 994.20,1104.20 994.98,1103.64 995.98,1103.31 997.20,1103.20 997.20,1096.80 994.98,1096.36 994.20,1095.80 993.64,1095.02 993.31,1094.02 993.20,1092.80 986.80,1092.80 986.36,1095.02 985.80,1095.80 985.02,1096.36 984.02,1096.69 982.80,1096.80 982.80,1103.20 985.02,1103.64 985.80,1104.20 986.36,1104.98 986.69,1105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="1609" type="priority" x="880.00" y="550.00" incLanes="1610_0 3129_0 -2751_0" intLanes=":1609_0_0 :1609_1_0 :1609_2_0 :1609_3_0 :1609_4_0 :1609_6_0" shape="876.80,557.20 883.20,557.20 883.64,554.98 884.20,554.20 884.98,553.64 885.98,553.31 887.20,553.20 887.20,546.80 872.80,546.80 872.80,553.20 875.02,553.64 875.80,554.20 876.36,554.98 876.69,555.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="1611" type="priority" x="770.00" y="660.00" incLanes="1612_0 -2619_0 -1942_0" intLanes=":1611_0_0 :1611_6_0 :1611_2_0 :1611_3_0 :1611_4_0 :1611_5_0" shape="777.20,663.20 777.20,656.80 774.98,656.36 774.20,655.80 773.64,655.02 773.31,654.02 773.20,652.80 766.80,652.80 766.49,656.38 766.09,657.91 765.54,659.28 764.84,660.48 763.97,661.50 768.50,666.03 770.72,664.46 772.09,663.91 773.62,663.51 775.33,663.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1724" type="priority" x="1430.00" y="1320.00" incLanes="-3512_0 -3508_0 1725_0" intLanes=":1724_0_0 :1724_1_0 :1724_2_0 :1724_6_0 :1724_4_0 :1724_5_0" shape="1426.80,1327.20 1433.20,1327.20 1433.20,1312.80 1426.80,1312.80 1426.36,1315.02 1425.80,1315.80 1425.02,1316.36 1424.02,1316.69 1422.80,1316.80 1422.80,1323.20 1425.02,1323.64 1425.80,1324.20 1426.36,1324.98 1426.69,1325.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="173" type="priority" x="770.00" y="1320.00" incLanes="-290_0 174_0 -436_0" intLanes=":173_0_0 :173_6_0 :173_2_0 :173_3_0 :173_4_0 :173_5_0" shape="766.80,1327.20 773.20,1327.20 773.64,1324.98 774.20,1324.20 774.98,1323.64 775.98,1323.31 777.20,1323.20 777.20,1316.80 774.98,1316.36 774.20,1315.80 773.64,1315.02 773.31,1314.02 773.20,1312.80 766.80,1312.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="1732" type="priority" x="1100.00" y="1540.00" incLanes="-2264_0 1733_0 2261_0" intLanes=":1732_0_0 :1732_1_0 :1732_2_0 :1732_6_0 :1732_4_0 :1732_5_0" shape="1096.80,1547.20 1103.20,1547.20 1103.20,1532.80 1096.80,1532.80 1096.36,1535.02 1095.80,1535.80 1095.02,1536.36 1094.02,1536.69 1092.80,1536.80 1092.80,1543.20 1095.02,1543.64 1095.80,1544.20 1096.36,1544.98 1096.69,1545.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="1950" type="priority" x="550.00" y="990.00" incLanes="-3248_0 1951_0 2483_0" intLanes=":1950_0_0 :1950_6_0 :1950_2_0 :1950_3_0 :1950_4_0 :1950_5_0" shape="546.80,997.20 553.20,997.20 553.64,994.98 554.20,994.20 554.98,993.64 555.98,993.31 557.20,993.20 557.20,986.80 554.98,986.36 554.20,985.80 553.64,985.02 553.31,984.02 553.20,982.80 546.80,982.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="1100.00" y="1210.00" incLanes="-154_0 -152_0 -299_0 3_0" intLanes=":2_0_0 :2_1_0 :2_12_0 :2_3_0 :2_4_0 :2_13_0 :2_6_0 :2_7_0 :2_14_0 :2_9_0 :2_10_0 :2_15_0" shape="1096.80,1217.20 1103.20,1217.20 1103.64,1214.98 1104.20,1214.20 1104.98,1213.64 1105.98,1213.31 1107.20,1213.20 1107.20,1206.80 1104.98,1206.36 1104.20,1205.80 1103.64,1205.02 1103.31,1204.02 1103.20,1202.80 1096.80,1202.80 1096.36,1205.02 1095.80,1205.80 1095.02,1206.36 1094.02,1206.69 1092.80,1206.80 1092.80,1213.20 1095.02,1213.64 1095.80,1214.20 1096.36,1214.98 1096.69,1215.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="21" type="traffic_light" x="990.00" y="1430.00" incLanes="-30_0 -40_0 22_0 -28_0" intLanes=":21_0_0 :21_1_0 :21_12_0 :21_3_0 :21_4_0 :21_13_0 :21_6_0 :21_7_0 :21_14_0 :21_9_0 :21_10_0 :21_15_0" shape="986.80,1437.20 993.20,1437.20 993.64,1434.98 994.20,1434.20 994.98,1433.64 995.98,1433.31 997.20,1433.20 997.20,1426.80 994.98,1426.36 994.20,1425.80 993.64,1425.02 993.31,1424.02 993.20,1422.80 986.80,1422.80 986.36,1425.02 985.80,1425.80 985.02,1426.36 984.02,1426.69 982.80,1426.80 982.80,1433.20 985.02,1433.64 985.80,1434.20 986.36,1434.98 986.69,1435.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2263" type="priority" x="1100.00" y="1650.00" incLanes="4781_0 2264_0 -2500_0" intLanes=":2263_0_0 :2263_1_0 :2263_2_0 :2263_6_0 :2263_4_0 :2263_5_0" shape="1096.80,1657.20 1103.20,1657.20 1103.20,1642.80 1096.80,1642.80 1096.36,1645.02 1095.80,1645.80 1095.02,1646.36 1094.02,1646.69 1092.80,1646.80 1092.80,1653.20 1095.02,1653.64 1095.80,1654.20 1096.36,1654.98 1096.69,1655.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="2372" type="priority" x="440.00" y="1430.00" incLanes="2373_0 -2510_0 -2506_0" intLanes=":2372_0_0 :2372_6_0 :2372_2_0 :2372_3_0 :2372_4_0 :2372_5_0" shape="447.20,1433.20 447.20,1426.80 444.98,1426.36 444.20,1425.80 443.64,1425.02 443.31,1424.02 443.20,1422.80 436.80,1422.80 436.36,1425.02 435.80,1425.80 435.02,1426.36 434.02,1426.69 432.80,1426.80 432.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2495" type="priority" x="1210.00" y="1100.00" incLanes="3919_0 -3514_0 2496_0" intLanes=":2495_0_0 :2495_6_0 :2495_2_0 :2495_3_0 :2495_4_0 :2495_5_0" shape="1217.20,1103.20 1217.20,1096.80 1214.98,1096.36 1214.20,1095.80 1213.64,1095.02 1213.31,1094.02 1213.20,1092.80 1206.80,1092.80 1206.36,1095.02 1205.80,1095.80 1205.02,1096.36 1204.02,1096.69 1202.80,1096.80 1202.80,1103.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2505" type="priority" x="330.00" y="1430.00" incLanes="2506_0 -2745_0" intLanes=":2505_0_0 :2505_1_0" shape="330.00,1433.20 330.00,1426.80 330.00,1433.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2509" type="priority" x="440.00" y="1320.00" incLanes="2510_0 -4892_0" intLanes=":2509_0_0 :2509_1_0" shape="436.80,1323.20 443.20,1323.20 442.49,1319.64 441.60,1318.40 440.36,1317.51 438.76,1316.98 436.80,1316.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2618" type="priority" x="770.00" y="550.00" incLanes="2619_0 2751_0 -2776_0" intLanes=":2618_0_0 :2618_6_0 :2618_2_0 :2618_3_0 :2618_4_0 :2618_5_0" shape="766.80,557.20 773.20,557.20 773.64,554.98 774.20,554.20 774.98,553.64 775.98,553.31 777.20,553.20 777.20,546.80 774.98,546.36 774.20,545.80 773.64,545.02 773.31,544.02 773.20,542.80 766.80,542.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="27" type="priority" x="880.00" y="1430.00" incLanes="-984_0 28_0" intLanes=":27_0_0 :27_1_0" shape="876.80,1433.20 883.20,1433.20 883.20,1426.80 879.64,1427.51 878.40,1428.40 877.51,1429.64 876.98,1431.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2724" type="priority" x="1100.00" y="660.00" incLanes="2725_0 -2779_0 2777_0" intLanes=":2724_0_0 :2724_1_0 :2724_2_0 :2724_6_0 :2724_4_0 :2724_5_0" shape="1096.80,667.20 1103.20,667.20 1103.20,652.80 1096.80,652.80 1096.36,655.02 1095.80,655.80 1095.02,656.36 1094.02,656.69 1092.80,656.80 1092.80,663.20 1095.02,663.64 1095.80,664.20 1096.36,664.98 1096.69,665.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="2730" type="priority" x="550.00" y="770.00" incLanes="2731_0 2882_0 -2889_0" intLanes=":2730_0_0 :2730_6_0 :2730_2_0 :2730_3_0 :2730_4_0 :2730_5_0" shape="546.80,777.20 553.20,777.20 553.64,774.98 554.20,774.20 554.98,773.64 555.98,773.31 557.20,773.20 557.20,766.80 554.98,766.36 554.20,765.80 553.64,765.02 553.31,764.02 553.20,762.80 546.80,762.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2744" type="priority" x="220.00" y="1430.00" incLanes="2745_0 -3008_0 -3018_0" intLanes=":2744_0_0 :2744_6_0 :2744_2_0 :2744_3_0 :2744_4_0 :2744_5_0" shape="227.20,1433.20 227.20,1426.80 224.98,1426.36 224.20,1425.80 223.64,1425.02 223.31,1424.02 223.20,1422.80 216.80,1422.80 216.36,1425.02 215.80,1425.80 215.02,1426.36 214.02,1426.69 212.80,1426.80 212.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="2775" type="traffic_light" x="770.00" y="440.00" incLanes="2776_0 -3657_0 -3655_0 -3675_0" intLanes=":2775_0_0 :2775_1_0 :2775_12_0 :2775_3_0 :2775_4_0 :2775_13_0 :2775_6_0 :2775_7_0 :2775_14_0 :2775_9_0 :2775_10_0 :2775_15_0" shape="766.80,447.20 773.20,447.20 773.64,444.98 774.20,444.20 774.98,443.64 775.98,443.31 777.20,443.20 777.20,436.80 774.98,436.36 774.20,435.80 773.64,435.02 773.31,434.02 773.20,432.80 766.80,432.80 766.36,435.02 765.80,435.80 765.02,436.36 764.02,436.69 762.80,436.80 762.80,443.20 765.02,443.64 765.80,444.20 766.36,444.98 766.69,445.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="2778" type="priority" x="1100.00" y="550.00" incLanes="2779_0 -3128_0 -3129_0" intLanes=":2778_0_0 :2778_1_0 :2778_2_0 :2778_3_0 :2778_4_0 :2778_6_0" shape="1096.80,557.20 1103.20,557.20 1103.64,554.98 1104.20,554.20 1104.98,553.64 1105.98,553.31 1107.20,553.20 1107.20,546.80 1092.80,546.80 1092.80,553.20 1095.02,553.64 1095.80,554.20 1096.36,554.98 1096.69,555.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="2888" type="priority" x="550.00" y="660.00" incLanes="2889_0 -3960_0" intLanes=":2888_0_0 :2888_1_0" shape="546.80,660.00 553.20,660.00 546.80,660.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="289" type="priority" x="770.00" y="1430.00" incLanes="-305_0 290_0 -307_0" intLanes=":289_0_0 :289_6_0 :289_2_0 :289_3_0 :289_4_0 :289_5_0" shape="777.20,1433.20 777.20,1426.80 774.98,1426.36 774.20,1425.80 773.64,1425.02 773.31,1424.02 773.20,1422.80 766.80,1422.80 766.36,1425.02 765.80,1425.80 765.02,1426.36 764.02,1426.69 762.80,1426.80 762.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="29" type="priority" x="990.00" y="1540.00" incLanes="-2261_0 30_0 1222_0" intLanes=":29_0_0 :29_6_0 :29_2_0 :29_3_0 :29_4_0 :29_5_0" shape="997.20,1543.20 997.20,1536.80 994.98,1536.36 994.20,1535.80 993.64,1535.02 993.31,1534.02 993.20,1532.80 986.80,1532.80 986.36,1535.02 985.80,1535.80 985.02,1536.36 984.02,1536.69 982.80,1536.80 982.80,1543.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="298" type="priority" x="1100.00" y="1100.00" incLanes="299_0 -2496_0 412_0" intLanes=":298_0_0 :298_1_0 :298_2_0 :298_3_0 :298_4_0 :298_6_0" shape="1096.80,1107.20 1103.20,1107.20 1103.64,1104.98 1104.20,1104.20 1104.98,1103.64 1105.98,1103.31 1107.20,1103.20 1107.20,1096.80 1092.80,1096.80 1092.80,1103.20 1095.02,1103.64 1095.80,1104.20 1096.36,1104.98 1096.69,1105.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="2992" type="dead_end" x="770.00" y="1100.00" incLanes="2993_0" intLanes="" shape="770.00,1100.00 770.00,1096.80 770.00,1100.00"/>
    <junction id="3007" type="priority" x="220.00" y="1320.00" incLanes="3008_0 -3532_0 -3538_0" intLanes=":3007_0_0 :3007_6_0 :3007_2_0 :3007_3_0 :3007_4_0 :3007_5_0" shape="216.80,1327.20 223.20,1327.20 223.64,1324.98 224.20,1324.20 224.98,1323.64 225.98,1323.31 227.20,1323.20 227.20,1316.80 224.98,1316.36 224.20,1315.80 223.64,1315.02 223.31,1314.02 223.20,1312.80 216.80,1312.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3017" type="priority" x="110.00" y="1430.00" incLanes="3018_0 -3546_0 -3540_0" intLanes=":3017_0_0 :3017_6_0 :3017_2_0 :3017_3_0 :3017_4_0 :3017_5_0" shape="117.20,1433.20 117.20,1426.80 114.98,1426.36 114.20,1425.80 113.64,1425.02 113.31,1424.02 113.20,1422.80 106.80,1422.80 106.36,1425.02 105.80,1425.80 105.02,1426.36 104.02,1426.69 102.80,1426.80 102.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="304" type="dead_end" x="880.00" y="1430.00" incLanes="305_0" intLanes="" shape="880.00,1430.00 880.00,1426.80 880.00,1430.00"/>
    <junction id="306" type="priority" x="660.00" y="1430.00" incLanes="307_0 -558_0 -552_0" intLanes=":306_0_0 :306_6_0 :306_2_0 :306_3_0 :306_4_0 :306_5_0" shape="667.20,1433.20 667.20,1426.80 664.98,1426.36 664.20,1425.80 663.64,1425.02 663.31,1424.02 663.20,1422.80 656.80,1422.80 656.36,1425.02 655.80,1425.80 655.02,1426.36 654.02,1426.69 652.80,1426.80 652.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3127" type="traffic_light" x="1210.00" y="550.00" incLanes="-3366_0 -3392_0 -3372_0 3128_0" intLanes=":3127_0_0 :3127_1_0 :3127_12_0 :3127_3_0 :3127_4_0 :3127_13_0 :3127_6_0 :3127_7_0 :3127_14_0 :3127_9_0 :3127_10_0 :3127_15_0" shape="1206.80,557.20 1213.20,557.20 1213.64,554.98 1214.20,554.20 1214.98,553.64 1215.98,553.31 1217.20,553.20 1217.20,546.80 1214.98,546.36 1214.20,545.80 1213.64,545.02 1213.31,544.02 1213.20,542.80 1206.80,542.80 1206.36,545.02 1205.80,545.80 1205.02,546.36 1204.02,546.69 1202.80,546.80 1202.80,553.20 1205.02,553.64 1205.80,554.20 1206.36,554.98 1206.69,555.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3136" type="priority" x="1210.00" y="770.00" incLanes="-3398_0 3366_0 3137_0" intLanes=":3136_0_0 :3136_1_0 :3136_2_0 :3136_6_0 :3136_4_0 :3136_5_0" shape="1206.80,777.20 1213.20,777.20 1213.20,762.80 1206.80,762.80 1206.36,765.02 1205.80,765.80 1205.02,766.36 1204.02,766.69 1202.80,766.80 1202.80,773.20 1205.02,773.64 1205.80,774.20 1206.36,774.98 1206.69,775.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3247" type="priority" x="550.00" y="1100.00" incLanes="-3404_0 3402_0 3248_0" intLanes=":3247_0_0 :3247_6_0 :3247_2_0 :3247_3_0 :3247_4_0 :3247_5_0" shape="546.80,1107.20 553.20,1107.20 553.64,1104.98 554.20,1104.20 554.98,1103.64 555.98,1103.31 557.20,1103.20 557.20,1096.80 554.98,1096.36 554.20,1095.80 553.64,1095.02 553.31,1094.02 553.20,1092.80 546.80,1092.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3371" type="priority" x="1210.00" y="440.00" incLanes="3372_0 -5852_0" intLanes=":3371_0_0 :3371_1_0" shape="1206.80,440.00 1213.20,440.00 1206.80,440.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3391" type="priority" x="1320.00" y="550.00" incLanes="-5493_0 3392_0" intLanes=":3391_0_0 :3391_1_0" shape="1320.00,553.20 1320.00,546.80 1320.00,553.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3397" type="priority" x="1210.00" y="880.00" incLanes="3514_0 3398_0" intLanes=":3397_0_0 :3397_1_0" shape="1206.80,880.00 1213.20,880.00 1206.80,880.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3507" type="priority" x="1430.00" y="1210.00" incLanes="3508_0 -3888_0 3883_0" intLanes=":3507_0_0 :3507_1_0 :3507_2_0 :3507_6_0 :3507_4_0 :3507_5_0" shape="1426.80,1217.20 1433.20,1217.20 1433.20,1202.80 1426.80,1202.80 1426.36,1205.02 1425.80,1205.80 1425.02,1206.36 1424.02,1206.69 1422.80,1206.80 1422.80,1213.20 1425.02,1213.64 1425.80,1214.20 1426.36,1214.98 1426.69,1215.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3511" type="priority" x="1430.00" y="1430.00" incLanes="-3892_0 3512_0 -3890_0" intLanes=":3511_0_0 :3511_1_0 :3511_2_0 :3511_6_0 :3511_4_0 :3511_5_0" shape="1426.80,1437.20 1433.20,1437.20 1433.20,1422.80 1426.80,1422.80 1426.36,1425.02 1425.80,1425.80 1425.02,1426.36 1424.02,1426.69 1422.80,1426.80 1422.80,1433.20 1425.02,1433.64 1425.80,1434.20 1426.36,1434.98 1426.69,1435.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3531" type="priority" x="330.00" y="1320.00" incLanes="4892_0 -5352_0 3532_0" intLanes=":3531_0_0 :3531_6_0 :3531_2_0 :3531_3_0 :3531_4_0 :3531_5_0" shape="337.20,1323.20 337.20,1316.80 334.98,1316.36 334.20,1315.80 333.64,1315.02 333.31,1314.02 333.20,1312.80 326.80,1312.80 326.36,1315.02 325.80,1315.80 325.02,1316.36 324.02,1316.69 322.80,1316.80 322.80,1323.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3537" type="priority" x="220.00" y="1210.00" incLanes="3538_0 5611_0" intLanes=":3537_0_0 :3537_1_0" shape="216.80,1213.20 223.20,1213.20 223.20,1206.80 219.64,1207.51 218.40,1208.40 217.51,1209.64 216.98,1211.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3539" type="dead_end" x="0.00" y="1430.00" incLanes="3540_0" intLanes="" shape="0.00,1430.00 0.00,1433.20 0.00,1430.00" fringe="outer"/>
    <junction id="3545" type="dead_end" x="110.00" y="1320.00" incLanes="3546_0" intLanes="" shape="110.00,1320.00 106.80,1320.00 110.00,1320.00" fringe="outer"/>
    <junction id="3654" type="priority" x="770.00" y="330.00" incLanes="3655_0 -3946_0 -4646_0" intLanes=":3654_0_0 :3654_6_0 :3654_2_0 :3654_3_0 :3654_4_0 :3654_5_0" shape="766.80,337.20 773.20,337.20 773.64,334.98 774.20,334.20 774.98,333.64 775.98,333.31 777.20,333.20 777.20,326.80 774.98,326.36 774.20,325.80 773.64,325.02 773.31,324.02 773.20,322.80 766.80,322.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3656" type="priority" x="880.00" y="440.00" incLanes="-4203_0 -3910_0 3657_0" intLanes=":3656_0_0 :3656_6_0 :3656_2_0 :3656_3_0 :3656_4_0 :3656_5_0" shape="887.20,443.20 887.20,436.80 884.98,436.36 884.20,435.80 883.64,435.02 883.31,434.02 883.20,432.80 876.80,432.80 876.36,435.02 875.80,435.80 875.02,436.36 874.02,436.69 872.80,436.80 872.80,443.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3674" type="priority" x="660.00" y="440.00" incLanes="3675_0 -4206_0 -4204_0" intLanes=":3674_0_0 :3674_6_0 :3674_2_0 :3674_3_0 :3674_4_0 :3674_5_0" shape="667.20,443.20 667.20,436.80 664.98,436.36 664.20,435.80 663.64,435.02 663.31,434.02 663.20,432.80 656.80,432.80 656.49,436.38 656.09,437.91 655.54,439.28 654.84,440.48 653.97,441.50 658.50,446.03 660.72,444.46 662.09,443.91 663.62,443.51 665.33,443.28">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3887" type="traffic_light" x="1430.00" y="1100.00" incLanes="3888_0 -4523_0 -3927_0 -3919_0" intLanes=":3887_0_0 :3887_1_0 :3887_12_0 :3887_3_0 :3887_4_0 :3887_13_0 :3887_6_0 :3887_7_0 :3887_14_0 :3887_9_0 :3887_10_0 :3887_15_0" shape="1426.80,1107.20 1433.20,1107.20 1433.64,1104.98 1434.20,1104.20 1434.98,1103.64 1435.98,1103.31 1437.20,1103.20 1437.20,1096.80 1434.98,1096.36 1434.20,1095.80 1433.64,1095.02 1433.31,1094.02 1433.20,1092.80 1426.80,1092.80 1426.36,1095.02 1425.80,1095.80 1425.02,1096.36 1424.02,1096.69 1422.80,1096.80 1422.80,1103.20 1425.02,1103.64 1425.80,1104.20 1426.36,1104.98 1426.69,1105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3889" type="priority" x="1320.00" y="1430.00" incLanes="-5228_0 3890_0 3899_0" intLanes=":3889_0_0 :3889_1_0 :3889_2_0 :3889_3_0 :3889_4_0 :3889_6_0" shape="1316.80,1437.20 1323.20,1437.20 1323.64,1434.98 1324.20,1434.20 1324.98,1433.64 1325.98,1433.31 1327.20,1433.20 1327.20,1426.80 1312.80,1426.80 1312.80,1433.20 1315.02,1433.64 1315.80,1434.20 1316.36,1434.98 1316.69,1435.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="3891" type="priority" x="1430.00" y="1540.00" incLanes="3892_0 -4775_0" intLanes=":3891_0_0 :3891_1_0" shape="1433.20,1536.80 1426.80,1536.80 1426.80,1543.20 1430.36,1542.49 1431.60,1541.60 1432.49,1540.36 1433.02,1538.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="39" type="traffic_light" x="1100.00" y="1430.00" incLanes="-1733_0 -3899_0 279_0 40_0" intLanes=":39_0_0 :39_1_0 :39_12_0 :39_3_0 :39_4_0 :39_13_0 :39_6_0 :39_7_0 :39_14_0 :39_9_0 :39_10_0 :39_15_0" shape="1096.80,1437.20 1103.20,1437.20 1103.64,1434.98 1104.20,1434.20 1104.98,1433.64 1105.98,1433.31 1107.20,1433.20 1107.20,1426.80 1104.98,1426.36 1104.20,1425.80 1103.64,1425.02 1103.31,1424.02 1103.20,1422.80 1096.80,1422.80 1096.36,1425.02 1095.80,1425.80 1095.02,1426.36 1094.02,1426.69 1092.80,1426.80 1092.80,1433.20 1095.02,1433.64 1095.80,1434.20 1096.36,1434.98 1096.69,1435.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3909" type="priority" x="880.00" y="330.00" incLanes="3910_0 -3953_0 3946_0" intLanes=":3909_0_0 :3909_1_0 :3909_2_0 :3909_3_0 :3909_4_0 :3909_6_0" shape="876.80,337.20 883.20,337.20 883.64,334.98 884.20,334.20 884.98,333.64 885.98,333.31 887.20,333.20 887.20,326.80 872.80,326.80 872.80,333.20 875.02,333.64 875.80,334.20 876.36,334.98 876.69,335.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="3926" type="traffic_light" x="1430.00" y="990.00" incLanes="3927_0 -3971_0 -3969_0 -3967_0" intLanes=":3926_0_0 :3926_1_0 :3926_12_0 :3926_3_0 :3926_4_0 :3926_13_0 :3926_6_0 :3926_7_0 :3926_14_0 :3926_9_0 :3926_10_0 :3926_15_0" shape="1426.80,997.20 1433.20,997.20 1433.64,994.98 1434.20,994.20 1434.98,993.64 1435.98,993.31 1437.20,993.20 1437.20,986.80 1434.98,986.36 1434.20,985.80 1433.64,985.02 1433.31,984.02 1433.20,982.80 1426.80,982.80 1426.36,985.02 1425.80,985.80 1425.02,986.36 1424.02,986.69 1422.80,986.80 1422.80,993.20 1425.02,993.64 1425.80,994.20 1426.36,994.98 1426.69,995.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3933" type="traffic_light" x="880.00" y="1760.00" incLanes="-3982_0 -3986_0 3934_0 -3980_0" intLanes=":3933_0_0 :3933_1_0 :3933_12_0 :3933_3_0 :3933_4_0 :3933_13_0 :3933_6_0 :3933_7_0 :3933_14_0 :3933_9_0 :3933_10_0 :3933_15_0" shape="876.80,1767.20 883.20,1767.20 883.64,1764.98 884.20,1764.20 884.98,1763.64 885.98,1763.31 887.20,1763.20 887.20,1756.80 884.98,1756.36 884.20,1755.80 883.64,1755.02 883.31,1754.02 883.20,1752.80 876.80,1752.80 876.36,1755.02 875.80,1755.80 875.02,1756.36 874.02,1756.69 872.80,1756.80 872.80,1763.20 875.02,1763.64 875.80,1764.20 876.36,1764.98 876.69,1765.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3952" type="traffic_light" x="990.00" y="330.00" incLanes="-4647_0 -4659_0 -4651_0 3953_0" intLanes=":3952_0_0 :3952_1_0 :3952_12_0 :3952_3_0 :3952_4_0 :3952_13_0 :3952_6_0 :3952_7_0 :3952_14_0 :3952_9_0 :3952_10_0 :3952_15_0" shape="986.80,337.20 993.20,337.20 993.64,334.98 994.20,334.20 994.98,333.64 995.98,333.31 997.20,333.20 997.20,326.80 994.98,326.36 994.20,325.80 993.64,325.02 993.31,324.02 993.20,322.80 986.80,322.80 986.36,325.02 985.80,325.80 985.02,326.36 984.02,326.69 982.80,326.80 982.80,333.20 985.02,333.64 985.80,334.20 986.36,334.98 986.69,335.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="3959" type="priority" x="550.00" y="550.00" incLanes="3960_0 4204_0" intLanes=":3959_0_0 :3959_1_0" shape="546.80,551.33 553.20,551.33 548.67,546.80 547.63,548.14 547.27,548.87 547.01,549.64 546.85,550.46">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3966" type="dead_end" x="1320.00" y="990.00" incLanes="3967_0" intLanes="" shape="1320.00,990.00 1320.00,993.20 1320.00,990.00"/>
    <junction id="3968" type="priority" x="1430.00" y="880.00" incLanes="3969_0 -5224_0" intLanes=":3968_0_0 :3968_1_0" shape="1426.80,883.20 1433.20,883.20 1432.49,879.64 1431.60,878.40 1430.36,877.51 1428.76,876.98 1426.80,876.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3970" type="priority" x="1540.00" y="990.00" incLanes="-4769_0 3971_0" intLanes=":3970_0_0 :3970_1_0" shape="1536.80,993.20 1543.20,993.20 1542.49,989.64 1541.60,988.40 1540.36,987.51 1538.76,986.98 1536.80,986.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3979" type="dead_end" x="770.00" y="1760.00" incLanes="3980_0" intLanes="" shape="770.00,1760.00 770.00,1763.20 770.00,1760.00" fringe="outer"/>
    <junction id="3981" type="priority" x="880.00" y="1870.00" incLanes="-5608_0 -5345_0 3982_0" intLanes=":3981_0_0 :3981_6_0 :3981_2_0 :3981_3_0 :3981_4_0 :3981_5_0" shape="876.80,1877.20 883.20,1877.20 883.64,1874.98 884.20,1874.20 884.98,1873.64 885.98,1873.31 887.20,1873.20 887.20,1866.80 884.98,1866.36 884.20,1865.80 883.64,1865.02 883.31,1864.02 883.20,1862.80 876.80,1862.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="3985" type="priority" x="990.00" y="1760.00" incLanes="-4533_0 3986_0" intLanes=":3985_0_0 :3985_1_0" shape="990.00,1763.20 990.00,1756.80 990.00,1763.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="990.00" y="1320.00" incLanes="-22_0 280_0 5_0 -159_0" intLanes=":4_0_0 :4_1_0 :4_12_0 :4_3_0 :4_4_0 :4_13_0 :4_6_0 :4_7_0 :4_14_0 :4_9_0 :4_10_0 :4_15_0" shape="986.80,1327.20 993.20,1327.20 993.64,1324.98 994.20,1324.20 994.98,1323.64 995.98,1323.31 997.20,1323.20 997.20,1316.80 994.98,1316.36 994.20,1315.80 993.64,1315.02 993.31,1314.02 993.20,1312.80 986.80,1312.80 986.36,1315.02 985.80,1315.80 985.02,1316.36 984.02,1316.69 982.80,1316.80 982.80,1323.20 985.02,1323.64 985.80,1324.20 986.36,1324.98 986.69,1325.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="410" type="traffic_light" x="770.00" y="1210.00" incLanes="436_0 411_0 -793_0 -1468_0" intLanes=":410_0_0 :410_1_0 :410_12_0 :410_3_0 :410_4_0 :410_13_0 :410_6_0 :410_7_0 :410_14_0 :410_9_0 :410_10_0 :410_15_0" shape="766.80,1217.20 773.20,1217.20 773.64,1214.98 774.20,1214.20 774.98,1213.64 775.98,1213.31 777.20,1213.20 777.20,1206.80 774.98,1206.36 774.20,1205.80 773.64,1205.02 773.31,1204.02 773.20,1202.80 766.80,1202.80 766.36,1205.02 765.80,1205.80 765.02,1206.36 764.02,1206.69 762.80,1206.80 762.80,1213.20 765.02,1213.64 765.80,1214.20 766.36,1214.98 766.69,1215.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="4202" type="priority" x="990.00" y="440.00" incLanes="-5847_0 4647_0 4203_0" intLanes=":4202_0_0 :4202_6_0 :4202_2_0 :4202_3_0 :4202_4_0 :4202_5_0" shape="997.20,443.20 997.20,436.80 994.98,436.36 994.20,435.80 993.64,435.02 993.31,434.02 993.20,432.80 986.80,432.80 986.36,435.02 985.80,435.80 985.02,436.36 984.02,436.69 982.80,436.80 982.80,443.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4205" type="priority" x="660.00" y="330.00" incLanes="4206_0 -5016_0" intLanes=":4205_0_0 :4205_1_0" shape="656.80,333.20 663.20,333.20 662.49,329.64 661.60,328.40 660.36,327.51 658.76,326.98 656.80,326.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="421" type="priority" x="990.00" y="990.00" incLanes="422_0 -701_0 -703_0" intLanes=":421_0_0 :421_1_0 :421_2_0 :421_6_0 :421_4_0 :421_5_0" shape="986.80,997.20 993.20,997.20 993.20,982.80 986.80,982.80 986.36,985.02 985.80,985.80 985.02,986.36 984.02,986.69 982.80,986.80 982.80,993.20 985.02,993.64 985.80,994.20 986.36,994.98 986.69,995.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="425" type="priority" x="880.00" y="1100.00" incLanes="426_0 719_0 -807_0" intLanes=":425_0_0 :425_6_0 :425_2_0 :425_3_0 :425_4_0 :425_5_0" shape="887.20,1103.20 887.20,1096.80 884.98,1096.36 884.20,1095.80 883.64,1095.02 883.31,1094.02 883.20,1092.80 876.80,1092.80 876.36,1095.02 875.80,1095.80 875.02,1096.36 874.02,1096.69 872.80,1096.80 872.80,1103.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4522" type="priority" x="1540.00" y="1100.00" incLanes="-4772_0 4769_0 4523_0" intLanes=":4522_0_0 :4522_6_0 :4522_2_0 :4522_3_0 :4522_4_0 :4522_5_0" shape="1547.20,1103.20 1547.20,1096.80 1544.98,1096.36 1544.20,1095.80 1543.64,1095.02 1543.31,1094.02 1543.20,1092.80 1536.80,1092.80 1536.36,1095.02 1535.80,1095.80 1535.02,1096.36 1534.02,1096.69 1532.80,1096.80 1532.80,1103.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4532" type="priority" x="1100.00" y="1760.00" incLanes="-4785_0 -4781_0 4533_0" intLanes=":4532_0_0 :4532_1_0 :4532_2_0 :4532_6_0 :4532_4_0 :4532_5_0" shape="1096.80,1767.20 1103.20,1767.20 1103.20,1752.80 1096.80,1752.80 1096.36,1755.02 1095.80,1755.80 1095.02,1756.36 1094.02,1756.69 1092.80,1756.80 1092.80,1763.20 1095.02,1763.64 1095.80,1764.20 1096.36,1764.98 1096.69,1765.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="4643" type="dead_end" x="440.00" y="1210.00" incLanes="4644_0" intLanes="" shape="440.00,1210.00 440.00,1213.20 440.00,1210.00"/>
    <junction id="4645" type="priority" x="770.00" y="220.00" incLanes="4646_0 -5005_0 -5001_0" intLanes=":4645_0_0 :4645_6_0 :4645_2_0 :4645_3_0 :4645_4_0 :4645_5_0" shape="766.80,227.20 773.20,227.20 773.64,224.98 774.20,224.20 774.98,223.64 775.98,223.31 777.20,223.20 777.20,216.80 774.98,216.36 774.20,215.80 773.64,215.02 773.31,214.02 773.20,212.80 766.80,212.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4650" type="priority" x="990.00" y="220.00" incLanes="4651_0 5459_0" intLanes=":4650_0_0 :4650_1_0" shape="986.80,223.20 993.20,223.20 992.49,219.64 991.60,218.40 990.36,217.51 988.76,216.98 986.80,216.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4658" type="dead_end" x="1100.00" y="330.00" incLanes="4659_0" intLanes="" shape="1100.00,330.00 1100.00,326.80 1100.00,330.00"/>
    <junction id="4771" type="dead_end" x="1650.00" y="1100.00" incLanes="4772_0" intLanes="" shape="1650.00,1100.00 1650.00,1096.80 1650.00,1100.00" fringe="outer"/>
    <junction id="4774" type="priority" x="1320.00" y="1540.00" incLanes="-5239_0 4775_0 5228_0" intLanes=":4774_0_0 :4774_6_0 :4774_2_0 :4774_3_0 :4774_4_0 :4774_5_0" shape="1316.80,1547.20 1323.20,1547.20 1323.64,1544.98 1324.20,1544.20 1324.98,1543.64 1325.98,1543.31 1327.20,1543.20 1327.20,1536.80 1324.98,1536.36 1324.20,1535.80 1323.64,1535.02 1323.31,1534.02 1323.20,1532.80 1316.80,1532.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="4784" type="priority" x="1100.00" y="1870.00" incLanes="4785_0 5345_0" intLanes=":4784_0_0 :4784_1_0" shape="1103.20,1866.80 1096.80,1866.80 1096.80,1873.20 1100.36,1872.49 1101.60,1871.60 1102.49,1870.36 1103.02,1868.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5000" type="priority" x="770.00" y="110.00" incLanes="5001_0 -5721_0 -5723_0" intLanes=":5000_0_0 :5000_6_0 :5000_2_0 :5000_3_0 :5000_4_0 :5000_5_0" shape="766.80,117.20 773.20,117.20 773.64,114.98 774.20,114.20 774.98,113.64 775.98,113.31 777.20,113.20 777.20,106.80 774.98,106.36 774.20,105.80 773.64,105.02 773.31,104.02 773.20,102.80 766.80,102.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5004" type="priority" x="880.00" y="220.00" incLanes="-5459_0 -5479_0 5005_0" intLanes=":5004_0_0 :5004_6_0 :5004_2_0 :5004_3_0 :5004_4_0 :5004_5_0" shape="887.20,223.20 887.20,216.80 884.98,216.36 884.20,215.80 883.64,215.02 883.31,214.02 883.20,212.80 876.80,212.80 876.36,215.02 875.80,215.80 875.02,216.36 874.02,216.69 872.80,216.80 872.80,223.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5015" type="priority" x="550.00" y="330.00" incLanes="5016_0 -5484_0 -5488_0" intLanes=":5015_0_0 :5015_6_0 :5015_2_0 :5015_3_0 :5015_4_0 :5015_5_0" shape="557.20,333.20 557.20,326.80 554.98,326.36 554.20,325.80 553.64,325.02 553.31,324.02 553.20,322.80 546.80,322.80 546.36,325.02 545.80,325.80 545.02,326.36 544.02,326.69 542.80,326.80 542.80,333.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="5223" type="dead_end" x="1320.00" y="880.00" incLanes="5224_0" intLanes="" shape="1320.00,880.00 1320.00,883.20 1320.00,880.00"/>
    <junction id="5238" type="dead_end" x="1320.00" y="1650.00" incLanes="5239_0" intLanes="" shape="1320.00,1650.00 1323.20,1650.00 1320.00,1650.00" fringe="outer"/>
    <junction id="5351" type="priority" x="330.00" y="1210.00" incLanes="5352_0 -5615_0 -5611_0" intLanes=":5351_0_0 :5351_1_0 :5351_2_0 :5351_6_0 :5351_4_0 :5351_5_0" shape="326.80,1217.20 333.20,1217.20 333.20,1202.80 326.80,1202.80 326.36,1205.02 325.80,1205.80 325.02,1206.36 324.02,1206.69 322.80,1206.80 322.80,1213.20 325.02,1213.64 325.80,1214.20 326.36,1214.98 326.69,1215.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="5478" type="priority" x="880.00" y="110.00" incLanes="5479_0 5721_0" intLanes=":5478_0_0 :5478_1_0" shape="876.80,113.20 883.20,113.20 882.49,109.64 881.60,108.40 880.36,107.51 878.76,106.98 876.80,106.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5483" type="dead_end" x="550.00" y="220.00" incLanes="5484_0" intLanes="" shape="550.00,220.00 546.80,220.00 550.00,220.00" fringe="outer"/>
    <junction id="5487" type="dead_end" x="440.00" y="330.00" incLanes="5488_0" intLanes="" shape="440.00,330.00 440.00,333.20 440.00,330.00" fringe="outer"/>
    <junction id="5492" type="dead_end" x="1430.00" y="550.00" incLanes="5493_0" intLanes="" shape="1430.00,550.00 1430.00,546.80 1430.00,550.00" fringe="outer"/>
    <junction id="551" type="priority" x="550.00" y="1430.00" incLanes="552_0 -2367_0 -2373_0" intLanes=":551_0_0 :551_6_0 :551_2_0 :551_3_0 :551_4_0 :551_5_0" shape="557.20,1433.20 557.20,1426.80 554.98,1426.36 554.20,1425.80 553.64,1425.02 553.31,1424.02 553.20,1422.80 546.80,1422.80 546.36,1425.02 545.80,1425.80 545.02,1426.36 544.02,1426.69 542.80,1426.80 542.80,1433.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="557" type="dead_end" x="660.00" y="1320.00" incLanes="558_0" intLanes="" shape="660.00,1320.00 656.80,1320.00 660.00,1320.00"/>
    <junction id="5607" type="dead_end" x="880.00" y="1980.00" incLanes="5608_0" intLanes="" shape="880.00,1980.00 883.20,1980.00 880.00,1980.00" fringe="outer"/>
    <junction id="5614" type="dead_end" x="330.00" y="1100.00" incLanes="5615_0" intLanes="" shape="330.00,1100.00 326.80,1100.00 330.00,1100.00" fringe="outer"/>
    <junction id="5722" type="dead_end" x="770.00" y="0.00" incLanes="5723_0" intLanes="" shape="770.00,0.00 766.80,0.00 770.00,0.00" fringe="outer"/>
    <junction id="5846" type="dead_end" x="1100.00" y="440.00" incLanes="5847_0" intLanes="" shape="1100.00,440.00 1100.00,436.80 1100.00,440.00"/>
    <junction id="5851" type="dead_end" x="1210.00" y="330.00" incLanes="5852_0" intLanes="" shape="1210.00,330.00 1206.80,330.00 1210.00,330.00" fringe="outer"/>
    <junction id="6" type="priority" x="880.00" y="1210.00" incLanes="-144_0 7_0 -411_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_6_0" shape="876.80,1217.20 883.20,1217.20 883.64,1214.98 884.20,1214.20 884.98,1213.64 885.98,1213.31 887.20,1213.20 887.20,1206.80 872.80,1206.80 872.80,1213.20 875.02,1213.64 875.80,1214.20 876.36,1214.98 876.69,1215.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="700" type="priority" x="990.00" y="880.00" incLanes="701_0 -927_0 -749_0" intLanes=":700_0_0 :700_1_0 :700_2_0 :700_6_0 :700_4_0 :700_5_0" shape="986.80,887.20 993.20,887.20 993.20,872.80 986.80,872.80 986.36,875.02 985.80,875.80 985.02,876.36 984.02,876.69 982.80,876.80 982.80,883.20 985.02,883.64 985.80,884.20 986.36,884.98 986.69,885.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="702" type="traffic_light" x="880.00" y="990.00" incLanes="-719_0 703_0 -718_0 -735_0" intLanes=":702_0_0 :702_1_0 :702_12_0 :702_3_0 :702_4_0 :702_13_0 :702_6_0 :702_7_0 :702_14_0 :702_9_0 :702_10_0 :702_15_0" shape="876.80,997.20 883.20,997.20 883.64,994.98 884.20,994.20 884.98,993.64 885.98,993.31 887.20,993.20 887.20,986.80 884.98,986.36 884.20,985.80 883.64,985.02 883.31,984.02 883.20,982.80 876.80,982.80 876.36,985.02 875.80,985.80 875.02,986.36 874.02,986.69 872.80,986.80 872.80,993.20 875.02,993.64 875.80,994.20 876.36,994.98 876.69,995.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="717" type="priority" x="880.00" y="880.00" incLanes="718_0 749_0 -752_0" intLanes=":717_0_0 :717_1_0 :717_2_0 :717_3_0 :717_4_0 :717_6_0" shape="876.80,887.20 883.20,887.20 883.64,884.98 884.20,884.20 884.98,883.64 885.98,883.31 887.20,883.20 887.20,876.80 872.80,876.80 872.80,883.20 875.02,883.64 875.80,884.20 876.36,884.98 876.69,885.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="734" type="priority" x="770.00" y="990.00" incLanes="735_0 796_0 -805_0" intLanes=":734_0_0 :734_6_0 :734_2_0 :734_3_0 :734_4_0 :734_5_0" shape="777.20,993.20 777.20,986.80 774.98,986.36 774.20,985.80 773.64,985.02 773.31,984.02 773.20,982.80 766.80,982.80 766.36,985.02 765.80,985.80 765.02,986.36 764.02,986.69 762.80,986.80 762.80,993.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="751" type="priority" x="770.00" y="880.00" incLanes="-796_0 752_0 -802_0" intLanes=":751_0_0 :751_1_0 :751_2_0 :751_3_0 :751_4_0 :751_6_0" shape="766.80,887.20 773.20,887.20 773.64,884.98 774.20,884.20 774.98,883.64 775.98,883.31 777.20,883.20 777.20,876.80 762.80,876.80 762.80,883.20 765.02,883.64 765.80,884.20 766.36,884.98 766.69,885.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="781" type="priority" x="1210.00" y="1320.00" incLanes="-1454_0 972_0 782_0" intLanes=":781_0_0 :781_6_0 :781_2_0 :781_3_0 :781_4_0 :781_5_0" shape="1217.20,1323.20 1217.20,1316.80 1214.98,1316.36 1214.20,1315.80 1213.64,1315.02 1213.31,1314.02 1213.20,1312.80 1206.80,1312.80 1206.36,1315.02 1205.80,1315.80 1205.02,1316.36 1204.02,1316.69 1202.80,1316.80 1202.80,1323.20">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="792" type="priority" x="770.00" y="1100.00" incLanes="793_0 807_0" intLanes=":792_0_0 :792_1_0" shape="766.80,1103.20 773.20,1103.20 773.20,1096.80 769.64,1097.51 768.40,1098.40 767.51,1099.64 766.98,1101.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="801" type="traffic_light" x="660.00" y="880.00" incLanes="-928_0 802_0 -934_0 -968_0" intLanes=":801_0_0 :801_1_0 :801_12_0 :801_3_0 :801_4_0 :801_13_0 :801_6_0 :801_7_0 :801_14_0 :801_9_0 :801_10_0 :801_15_0" shape="656.80,887.20 663.20,887.20 663.64,884.98 664.20,884.20 664.98,883.64 665.98,883.31 667.20,883.20 667.20,876.80 664.98,876.36 664.20,875.80 663.64,875.02 663.31,874.02 663.20,872.80 656.80,872.80 656.36,875.02 655.80,875.80 655.02,876.36 654.02,876.69 652.80,876.80 652.80,883.20 655.02,883.64 655.80,884.20 656.36,884.98 656.69,885.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="804" type="traffic_light" x="660.00" y="990.00" incLanes="-1485_0 805_0 928_0 -1951_0" intLanes=":804_0_0 :804_1_0 :804_12_0 :804_3_0 :804_4_0 :804_13_0 :804_6_0 :804_7_0 :804_14_0 :804_9_0 :804_10_0 :804_15_0" shape="656.80,997.20 663.20,997.20 663.64,994.98 664.20,994.20 664.98,993.64 665.98,993.31 667.20,993.20 667.20,986.80 664.98,986.36 664.20,985.80 663.64,985.02 663.31,984.02 663.20,982.80 656.80,982.80 656.36,985.02 655.80,985.80 655.02,986.36 654.02,986.69 652.80,986.80 652.80,993.20 655.02,993.64 655.80,994.20 656.36,994.98 656.69,995.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="926" type="traffic_light" x="990.00" y="770.00" incLanes="927_0 -1111_0 -1105_0 -1095_0" intLanes=":926_0_0 :926_1_0 :926_12_0 :926_3_0 :926_4_0 :926_13_0 :926_6_0 :926_7_0 :926_14_0 :926_9_0 :926_10_0 :926_15_0" shape="986.80,777.20 993.20,777.20 993.64,774.98 994.20,774.20 994.98,773.64 995.98,773.31 997.20,773.20 997.20,766.80 994.98,766.36 994.20,765.80 993.64,765.02 993.31,764.02 993.20,762.80 986.80,762.80 986.36,765.02 985.80,765.80 985.02,766.36 984.02,766.69 982.80,766.80 982.80,773.20 985.02,773.64 985.80,774.20 986.36,774.98 986.69,775.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="933" type="priority" x="660.00" y="770.00" incLanes="934_0 1942_0 -2882_0" intLanes=":933_0_0 :933_1_0 :933_2_0 :933_6_0 :933_4_0 :933_5_0" shape="656.80,777.20 663.20,777.20 663.51,773.62 663.91,772.09 664.46,770.72 665.16,769.52 666.03,768.50 661.50,763.97 659.28,765.54 657.91,766.09 656.38,766.49 654.67,766.72 652.80,766.80 652.80,773.20 655.02,773.64 655.80,774.20 656.36,774.98 656.69,775.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="967" type="priority" x="550.00" y="880.00" incLanes="-2483_0 968_0 -2731_0" intLanes=":967_0_0 :967_6_0 :967_2_0 :967_3_0 :967_4_0 :967_5_0" shape="546.80,887.20 553.20,887.20 553.64,884.98 554.20,884.20 554.98,883.64 555.98,883.31 557.20,883.20 557.20,876.80 554.98,876.36 554.20,875.80 553.64,875.02 553.31,874.02 553.20,872.80 546.80,872.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="983" type="priority" x="880.00" y="1540.00" incLanes="-1230_0 -1222_0 984_0" intLanes=":983_0_0 :983_6_0 :983_2_0 :983_3_0 :983_4_0 :983_5_0" shape="876.80,1547.20 883.20,1547.20 883.64,1544.98 884.20,1544.20 884.98,1543.64 885.98,1543.31 887.20,1543.20 887.20,1536.80 884.98,1536.36 884.20,1535.80 883.64,1535.02 883.31,1534.02 883.20,1532.80 876.80,1532.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>

    <junction id=":1_12_0" type="internal" x="989.04" y="1213.20" incLanes=":1_2_0 -17_0" intLanes=":1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_10_0 :1_11_0"/>
    <junction id=":1_13_0" type="internal" x="993.20" y="1210.96" incLanes=":1_5_0 -7_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0"/>
    <junction id=":1_14_0" type="internal" x="990.96" y="1206.80" incLanes=":1_8_0 -5_0" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_5_0 :1_10_0 :1_11_0"/>
    <junction id=":1_15_0" type="internal" x="986.80" y="1209.04" incLanes=":1_11_0 -3_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0"/>
    <junction id=":1104_6_0" type="internal" x="986.80" y="659.04" incLanes=":1104_5_0 -2777_0" intLanes=":1104_1_0 :1104_2_0 :1104_3_0"/>
    <junction id=":1110_6_0" type="internal" x="1103.20" y="770.96" incLanes=":1110_1_0 1111_0" intLanes=":1110_3_0 :1110_4_0 :1110_5_0"/>
    <junction id=":1229_6_0" type="internal" x="879.04" y="1653.20" incLanes=":1229_1_0 1230_0" intLanes=":1229_3_0 :1229_4_0 :1229_5_0"/>
    <junction id=":143_6_0" type="internal" x="883.20" y="1320.96" incLanes=":143_1_0 -174_0" intLanes=":143_3_0 :143_4_0 :143_5_0"/>
    <junction id=":1448_6_0" type="internal" x="1316.80" y="1209.04" incLanes=":1448_5_0 -3883_0" intLanes=":1448_1_0 :1448_2_0 :1448_3_0"/>
    <junction id=":1453_6_0" type="internal" x="1323.20" y="1320.96" incLanes=":1453_1_0 1454_0" intLanes=":1453_3_0 :1453_4_0 :1453_5_0"/>
    <junction id=":1467_6_0" type="internal" x="663.20" y="1210.96" incLanes=":1467_1_0 -1504_0" intLanes=":1467_3_0 :1467_4_0 :1467_5_0"/>
    <junction id=":1471_12_0" type="internal" x="879.04" y="663.20" incLanes=":1471_2_0 -1610_0" intLanes=":1471_4_0 :1471_5_0 :1471_6_0 :1471_7_0 :1471_10_0 :1471_11_0"/>
    <junction id=":1471_13_0" type="internal" x="883.20" y="660.96" incLanes=":1471_5_0 -1612_0" intLanes=":1471_1_0 :1471_2_0 :1471_7_0 :1471_8_0 :1471_9_0 :1471_10_0"/>
    <junction id=":1471_14_0" type="internal" x="880.96" y="656.80" incLanes=":1471_8_0 1607_0" intLanes=":1471_0_0 :1471_1_0 :1471_4_0 :1471_5_0 :1471_10_0 :1471_11_0"/>
    <junction id=":1471_15_0" type="internal" x="876.80" y="659.04" incLanes=":1471_11_0 1472_0" intLanes=":1471_1_0 :1471_2_0 :1471_3_0 :1471_4_0 :1471_7_0 :1471_8_0"/>
    <junction id=":1484_12_0" type="internal" x="659.04" y="1103.20" incLanes=":1484_2_0 1485_0" intLanes=":1484_4_0 :1484_5_0 :1484_6_0 :1484_7_0 :1484_10_0 :1484_11_0"/>
    <junction id=":1484_13_0" type="internal" x="663.20" y="1100.96" incLanes=":1484_5_0 -3402_0" intLanes=":1484_1_0 :1484_2_0 :1484_7_0 :1484_8_0 :1484_9_0 :1484_10_0"/>
    <junction id=":1484_14_0" type="internal" x="660.96" y="1096.80" incLanes=":1484_8_0 1502_0" intLanes=":1484_0_0 :1484_1_0 :1484_4_0 :1484_5_0 :1484_10_0 :1484_11_0"/>
    <junction id=":1484_15_0" type="internal" x="656.80" y="1099.04" incLanes=":1484_11_0 -2993_0" intLanes=":1484_1_0 :1484_2_0 :1484_3_0 :1484_4_0 :1484_7_0 :1484_8_0"/>
    <junction id=":1503_12_0" type="internal" x="549.04" y="1213.20" incLanes=":1503_2_0 3404_0" intLanes=":1503_4_0 :1503_5_0 :1503_6_0 :1503_7_0 :1503_10_0 :1503_11_0"/>
    <junction id=":1503_13_0" type="internal" x="553.20" y="1210.96" incLanes=":1503_5_0 -4644_0" intLanes=":1503_1_0 :1503_2_0 :1503_7_0 :1503_8_0 :1503_9_0 :1503_10_0"/>
    <junction id=":1503_14_0" type="internal" x="550.96" y="1206.80" incLanes=":1503_8_0 2367_0" intLanes=":1503_0_0 :1503_1_0 :1503_4_0 :1503_5_0 :1503_10_0 :1503_11_0"/>
    <junction id=":1503_15_0" type="internal" x="546.80" y="1209.04" incLanes=":1503_11_0 1504_0" intLanes=":1503_1_0 :1503_2_0 :1503_3_0 :1503_4_0 :1503_7_0 :1503_8_0"/>
    <junction id=":151_6_0" type="internal" x="1206.80" y="1209.04" incLanes=":151_5_0 -1449_0" intLanes=":151_1_0 :151_2_0 :151_3_0"/>
    <junction id=":153_12_0" type="internal" x="1099.04" y="1323.20" incLanes=":153_2_0 154_0" intLanes=":153_4_0 :153_5_0 :153_6_0 :153_7_0 :153_10_0 :153_11_0"/>
    <junction id=":153_13_0" type="internal" x="1103.20" y="1320.96" incLanes=":153_5_0 -280_0" intLanes=":153_1_0 :153_2_0 :153_7_0 :153_8_0 :153_9_0 :153_10_0"/>
    <junction id=":153_14_0" type="internal" x="1100.96" y="1316.80" incLanes=":153_8_0 -279_0" intLanes=":153_0_0 :153_1_0 :153_4_0 :153_5_0 :153_10_0 :153_11_0"/>
    <junction id=":153_15_0" type="internal" x="1096.80" y="1319.04" incLanes=":153_11_0 -782_0" intLanes=":153_1_0 :153_2_0 :153_3_0 :153_4_0 :153_7_0 :153_8_0"/>
    <junction id=":16_12_0" type="internal" x="989.04" y="1103.20" incLanes=":16_2_0 -422_0" intLanes=":16_4_0 :16_5_0 :16_6_0 :16_7_0 :16_10_0 :16_11_0"/>
    <junction id=":16_13_0" type="internal" x="993.20" y="1100.96" incLanes=":16_5_0 -426_0" intLanes=":16_1_0 :16_2_0 :16_7_0 :16_8_0 :16_9_0 :16_10_0"/>
    <junction id=":16_14_0" type="internal" x="990.96" y="1096.80" incLanes=":16_8_0 17_0" intLanes=":16_0_0 :16_1_0 :16_4_0 :16_5_0 :16_10_0 :16_11_0"/>
    <junction id=":16_15_0" type="internal" x="986.80" y="1099.04" incLanes=":16_11_0 -412_0" intLanes=":16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_7_0 :16_8_0"/>
    <junction id=":1609_6_0" type="internal" x="876.80" y="549.04" incLanes=":1609_5_0 3129_0" intLanes=":1609_1_0 :1609_2_0 :1609_3_0"/>
    <junction id=":1611_6_0" type="internal" x="773.87" y="661.12" incLanes=":1611_1_0 -1942_0" intLanes=":1611_3_0 :1611_4_0 :1611_5_0"/>
    <junction id=":1724_6_0" type="internal" x="1430.96" y="1316.80" incLanes=":1724_3_0 -3512_0" intLanes=":1724_0_0 :1724_1_0 :1724_5_0"/>
    <junction id=":173_6_0" type="internal" x="769.04" y="1323.20" incLanes=":173_1_0 -436_0" intLanes=":173_3_0 :173_4_0 :173_5_0"/>
    <junction id=":1732_6_0" type="internal" x="1100.96" y="1536.80" incLanes=":1732_3_0 -2264_0" intLanes=":1732_0_0 :1732_1_0 :1732_5_0"/>
    <junction id=":1950_6_0" type="internal" x="549.04" y="993.20" incLanes=":1950_1_0 2483_0" intLanes=":1950_3_0 :1950_4_0 :1950_5_0"/>
    <junction id=":2_12_0" type="internal" x="1099.04" y="1213.20" incLanes=":2_2_0 -299_0" intLanes=":2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_10_0 :2_11_0"/>
    <junction id=":2_13_0" type="internal" x="1103.20" y="1210.96" incLanes=":2_5_0 3_0" intLanes=":2_1_0 :2_2_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0"/>
    <junction id=":2_14_0" type="internal" x="1100.96" y="1206.80" incLanes=":2_8_0 -154_0" intLanes=":2_0_0 :2_1_0 :2_4_0 :2_5_0 :2_10_0 :2_11_0"/>
    <junction id=":2_15_0" type="internal" x="1096.80" y="1209.04" incLanes=":2_11_0 -152_0" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_7_0 :2_8_0"/>
    <junction id=":21_12_0" type="internal" x="989.04" y="1433.20" incLanes=":21_2_0 22_0" intLanes=":21_4_0 :21_5_0 :21_6_0 :21_7_0 :21_10_0 :21_11_0"/>
    <junction id=":21_13_0" type="internal" x="993.20" y="1430.96" incLanes=":21_5_0 -28_0" intLanes=":21_1_0 :21_2_0 :21_7_0 :21_8_0 :21_9_0 :21_10_0"/>
    <junction id=":21_14_0" type="internal" x="990.96" y="1426.80" incLanes=":21_8_0 -30_0" intLanes=":21_0_0 :21_1_0 :21_4_0 :21_5_0 :21_10_0 :21_11_0"/>
    <junction id=":21_15_0" type="internal" x="986.80" y="1429.04" incLanes=":21_11_0 -40_0" intLanes=":21_1_0 :21_2_0 :21_3_0 :21_4_0 :21_7_0 :21_8_0"/>
    <junction id=":2263_6_0" type="internal" x="1100.96" y="1646.80" incLanes=":2263_3_0 4781_0" intLanes=":2263_0_0 :2263_1_0 :2263_5_0"/>
    <junction id=":2372_6_0" type="internal" x="443.20" y="1430.96" incLanes=":2372_1_0 -2506_0" intLanes=":2372_3_0 :2372_4_0 :2372_5_0"/>
    <junction id=":2495_6_0" type="internal" x="1213.20" y="1100.96" incLanes=":2495_1_0 2496_0" intLanes=":2495_3_0 :2495_4_0 :2495_5_0"/>
    <junction id=":2618_6_0" type="internal" x="769.04" y="553.20" incLanes=":2618_1_0 -2776_0" intLanes=":2618_3_0 :2618_4_0 :2618_5_0"/>
    <junction id=":2724_6_0" type="internal" x="1100.96" y="656.80" incLanes=":2724_3_0 2725_0" intLanes=":2724_0_0 :2724_1_0 :2724_5_0"/>
    <junction id=":2730_6_0" type="internal" x="549.04" y="773.20" incLanes=":2730_1_0 -2889_0" intLanes=":2730_3_0 :2730_4_0 :2730_5_0"/>
    <junction id=":2744_6_0" type="internal" x="223.20" y="1430.96" incLanes=":2744_1_0 -3018_0" intLanes=":2744_3_0 :2744_4_0 :2744_5_0"/>
    <junction id=":2775_12_0" type="internal" x="769.04" y="443.20" incLanes=":2775_2_0 -3655_0" intLanes=":2775_4_0 :2775_5_0 :2775_6_0 :2775_7_0 :2775_10_0 :2775_11_0"/>
    <junction id=":2775_13_0" type="internal" x="773.20" y="440.96" incLanes=":2775_5_0 -3675_0" intLanes=":2775_1_0 :2775_2_0 :2775_7_0 :2775_8_0 :2775_9_0 :2775_10_0"/>
    <junction id=":2775_14_0" type="internal" x="770.96" y="436.80" incLanes=":2775_8_0 2776_0" intLanes=":2775_0_0 :2775_1_0 :2775_4_0 :2775_5_0 :2775_10_0 :2775_11_0"/>
    <junction id=":2775_15_0" type="internal" x="766.80" y="439.04" incLanes=":2775_11_0 -3657_0" intLanes=":2775_1_0 :2775_2_0 :2775_3_0 :2775_4_0 :2775_7_0 :2775_8_0"/>
    <junction id=":2778_6_0" type="internal" x="1096.80" y="549.04" incLanes=":2778_5_0 -3128_0" intLanes=":2778_1_0 :2778_2_0 :2778_3_0"/>
    <junction id=":289_6_0" type="internal" x="773.20" y="1430.96" incLanes=":289_1_0 -307_0" intLanes=":289_3_0 :289_4_0 :289_5_0"/>
    <junction id=":29_6_0" type="internal" x="993.20" y="1540.96" incLanes=":29_1_0 1222_0" intLanes=":29_3_0 :29_4_0 :29_5_0"/>
    <junction id=":298_6_0" type="internal" x="1096.80" y="1099.04" incLanes=":298_5_0 -2496_0" intLanes=":298_1_0 :298_2_0 :298_3_0"/>
    <junction id=":3007_6_0" type="internal" x="219.04" y="1323.20" incLanes=":3007_1_0 -3538_0" intLanes=":3007_3_0 :3007_4_0 :3007_5_0"/>
    <junction id=":3017_6_0" type="internal" x="113.20" y="1430.96" incLanes=":3017_1_0 -3540_0" intLanes=":3017_3_0 :3017_4_0 :3017_5_0"/>
    <junction id=":306_6_0" type="internal" x="663.20" y="1430.96" incLanes=":306_1_0 -552_0" intLanes=":306_3_0 :306_4_0 :306_5_0"/>
    <junction id=":3127_12_0" type="internal" x="1209.04" y="553.20" incLanes=":3127_2_0 -3372_0" intLanes=":3127_4_0 :3127_5_0 :3127_6_0 :3127_7_0 :3127_10_0 :3127_11_0"/>
    <junction id=":3127_13_0" type="internal" x="1213.20" y="550.96" incLanes=":3127_5_0 3128_0" intLanes=":3127_1_0 :3127_2_0 :3127_7_0 :3127_8_0 :3127_9_0 :3127_10_0"/>
    <junction id=":3127_14_0" type="internal" x="1210.96" y="546.80" incLanes=":3127_8_0 -3366_0" intLanes=":3127_0_0 :3127_1_0 :3127_4_0 :3127_5_0 :3127_10_0 :3127_11_0"/>
    <junction id=":3127_15_0" type="internal" x="1206.80" y="549.04" incLanes=":3127_11_0 -3392_0" intLanes=":3127_1_0 :3127_2_0 :3127_3_0 :3127_4_0 :3127_7_0 :3127_8_0"/>
    <junction id=":3136_6_0" type="internal" x="1210.96" y="766.80" incLanes=":3136_3_0 -3398_0" intLanes=":3136_0_0 :3136_1_0 :3136_5_0"/>
    <junction id=":3247_6_0" type="internal" x="549.04" y="1103.20" incLanes=":3247_1_0 3248_0" intLanes=":3247_3_0 :3247_4_0 :3247_5_0"/>
    <junction id=":3507_6_0" type="internal" x="1430.96" y="1206.80" incLanes=":3507_3_0 3508_0" intLanes=":3507_0_0 :3507_1_0 :3507_5_0"/>
    <junction id=":3511_6_0" type="internal" x="1430.96" y="1426.80" incLanes=":3511_3_0 -3892_0" intLanes=":3511_0_0 :3511_1_0 :3511_5_0"/>
    <junction id=":3531_6_0" type="internal" x="333.20" y="1320.96" incLanes=":3531_1_0 3532_0" intLanes=":3531_3_0 :3531_4_0 :3531_5_0"/>
    <junction id=":3654_6_0" type="internal" x="769.04" y="333.20" incLanes=":3654_1_0 -4646_0" intLanes=":3654_3_0 :3654_4_0 :3654_5_0"/>
    <junction id=":3656_6_0" type="internal" x="883.20" y="440.96" incLanes=":3656_1_0 3657_0" intLanes=":3656_3_0 :3656_4_0 :3656_5_0"/>
    <junction id=":3674_6_0" type="internal" x="663.59" y="441.08" incLanes=":3674_1_0 -4204_0" intLanes=":3674_3_0 :3674_4_0 :3674_5_0"/>
    <junction id=":3887_12_0" type="internal" x="1429.04" y="1103.20" incLanes=":3887_2_0 -3927_0" intLanes=":3887_4_0 :3887_5_0 :3887_6_0 :3887_7_0 :3887_10_0 :3887_11_0"/>
    <junction id=":3887_13_0" type="internal" x="1433.20" y="1100.96" incLanes=":3887_5_0 -3919_0" intLanes=":3887_1_0 :3887_2_0 :3887_7_0 :3887_8_0 :3887_9_0 :3887_10_0"/>
    <junction id=":3887_14_0" type="internal" x="1430.96" y="1096.80" incLanes=":3887_8_0 3888_0" intLanes=":3887_0_0 :3887_1_0 :3887_4_0 :3887_5_0 :3887_10_0 :3887_11_0"/>
    <junction id=":3887_15_0" type="internal" x="1426.80" y="1099.04" incLanes=":3887_11_0 -4523_0" intLanes=":3887_1_0 :3887_2_0 :3887_3_0 :3887_4_0 :3887_7_0 :3887_8_0"/>
    <junction id=":3889_6_0" type="internal" x="1316.80" y="1429.04" incLanes=":3889_5_0 3890_0" intLanes=":3889_1_0 :3889_2_0 :3889_3_0"/>
    <junction id=":39_12_0" type="internal" x="1099.04" y="1433.20" incLanes=":39_2_0 279_0" intLanes=":39_4_0 :39_5_0 :39_6_0 :39_7_0 :39_10_0 :39_11_0"/>
    <junction id=":39_13_0" type="internal" x="1103.20" y="1430.96" incLanes=":39_5_0 40_0" intLanes=":39_1_0 :39_2_0 :39_7_0 :39_8_0 :39_9_0 :39_10_0"/>
    <junction id=":39_14_0" type="internal" x="1100.96" y="1426.80" incLanes=":39_8_0 -1733_0" intLanes=":39_0_0 :39_1_0 :39_4_0 :39_5_0 :39_10_0 :39_11_0"/>
    <junction id=":39_15_0" type="internal" x="1096.80" y="1429.04" incLanes=":39_11_0 -3899_0" intLanes=":39_1_0 :39_2_0 :39_3_0 :39_4_0 :39_7_0 :39_8_0"/>
    <junction id=":3909_6_0" type="internal" x="876.80" y="329.04" incLanes=":3909_5_0 -3953_0" intLanes=":3909_1_0 :3909_2_0 :3909_3_0"/>
    <junction id=":3926_12_0" type="internal" x="1429.04" y="993.20" incLanes=":3926_2_0 -3969_0" intLanes=":3926_4_0 :3926_5_0 :3926_6_0 :3926_7_0 :3926_10_0 :3926_11_0"/>
    <junction id=":3926_13_0" type="internal" x="1433.20" y="990.96" incLanes=":3926_5_0 -3967_0" intLanes=":3926_1_0 :3926_2_0 :3926_7_0 :3926_8_0 :3926_9_0 :3926_10_0"/>
    <junction id=":3926_14_0" type="internal" x="1430.96" y="986.80" incLanes=":3926_8_0 3927_0" intLanes=":3926_0_0 :3926_1_0 :3926_4_0 :3926_5_0 :3926_10_0 :3926_11_0"/>
    <junction id=":3926_15_0" type="internal" x="1426.80" y="989.04" incLanes=":3926_11_0 -3971_0" intLanes=":3926_1_0 :3926_2_0 :3926_3_0 :3926_4_0 :3926_7_0 :3926_8_0"/>
    <junction id=":3933_12_0" type="internal" x="879.04" y="1763.20" incLanes=":3933_2_0 3934_0" intLanes=":3933_4_0 :3933_5_0 :3933_6_0 :3933_7_0 :3933_10_0 :3933_11_0"/>
    <junction id=":3933_13_0" type="internal" x="883.20" y="1760.96" incLanes=":3933_5_0 -3980_0" intLanes=":3933_1_0 :3933_2_0 :3933_7_0 :3933_8_0 :3933_9_0 :3933_10_0"/>
    <junction id=":3933_14_0" type="internal" x="880.96" y="1756.80" incLanes=":3933_8_0 -3982_0" intLanes=":3933_0_0 :3933_1_0 :3933_4_0 :3933_5_0 :3933_10_0 :3933_11_0"/>
    <junction id=":3933_15_0" type="internal" x="876.80" y="1759.04" incLanes=":3933_11_0 -3986_0" intLanes=":3933_1_0 :3933_2_0 :3933_3_0 :3933_4_0 :3933_7_0 :3933_8_0"/>
    <junction id=":3952_12_0" type="internal" x="989.04" y="333.20" incLanes=":3952_2_0 -4651_0" intLanes=":3952_4_0 :3952_5_0 :3952_6_0 :3952_7_0 :3952_10_0 :3952_11_0"/>
    <junction id=":3952_13_0" type="internal" x="993.20" y="330.96" incLanes=":3952_5_0 3953_0" intLanes=":3952_1_0 :3952_2_0 :3952_7_0 :3952_8_0 :3952_9_0 :3952_10_0"/>
    <junction id=":3952_14_0" type="internal" x="990.96" y="326.80" incLanes=":3952_8_0 -4647_0" intLanes=":3952_0_0 :3952_1_0 :3952_4_0 :3952_5_0 :3952_10_0 :3952_11_0"/>
    <junction id=":3952_15_0" type="internal" x="986.80" y="329.04" incLanes=":3952_11_0 -4659_0" intLanes=":3952_1_0 :3952_2_0 :3952_3_0 :3952_4_0 :3952_7_0 :3952_8_0"/>
    <junction id=":3981_6_0" type="internal" x="879.04" y="1873.20" incLanes=":3981_1_0 3982_0" intLanes=":3981_3_0 :3981_4_0 :3981_5_0"/>
    <junction id=":4_12_0" type="internal" x="989.04" y="1323.20" incLanes=":4_2_0 5_0" intLanes=":4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_10_0 :4_11_0"/>
    <junction id=":4_13_0" type="internal" x="993.20" y="1320.96" incLanes=":4_5_0 -159_0" intLanes=":4_1_0 :4_2_0 :4_7_0 :4_8_0 :4_9_0 :4_10_0"/>
    <junction id=":4_14_0" type="internal" x="990.96" y="1316.80" incLanes=":4_8_0 -22_0" intLanes=":4_0_0 :4_1_0 :4_4_0 :4_5_0 :4_10_0 :4_11_0"/>
    <junction id=":4_15_0" type="internal" x="986.80" y="1319.04" incLanes=":4_11_0 280_0" intLanes=":4_1_0 :4_2_0 :4_3_0 :4_4_0 :4_7_0 :4_8_0"/>
    <junction id=":410_12_0" type="internal" x="769.04" y="1213.20" incLanes=":410_2_0 -793_0" intLanes=":410_4_0 :410_5_0 :410_6_0 :410_7_0 :410_10_0 :410_11_0"/>
    <junction id=":410_13_0" type="internal" x="773.20" y="1210.96" incLanes=":410_5_0 -1468_0" intLanes=":410_1_0 :410_2_0 :410_7_0 :410_8_0 :410_9_0 :410_10_0"/>
    <junction id=":410_14_0" type="internal" x="770.96" y="1206.80" incLanes=":410_8_0 436_0" intLanes=":410_0_0 :410_1_0 :410_4_0 :410_5_0 :410_10_0 :410_11_0"/>
    <junction id=":410_15_0" type="internal" x="766.80" y="1209.04" incLanes=":410_11_0 411_0" intLanes=":410_1_0 :410_2_0 :410_3_0 :410_4_0 :410_7_0 :410_8_0"/>
    <junction id=":4202_6_0" type="internal" x="993.20" y="440.96" incLanes=":4202_1_0 4203_0" intLanes=":4202_3_0 :4202_4_0 :4202_5_0"/>
    <junction id=":421_6_0" type="internal" x="990.96" y="986.80" incLanes=":421_3_0 422_0" intLanes=":421_0_0 :421_1_0 :421_5_0"/>
    <junction id=":425_6_0" type="internal" x="883.20" y="1100.96" incLanes=":425_1_0 -807_0" intLanes=":425_3_0 :425_4_0 :425_5_0"/>
    <junction id=":4522_6_0" type="internal" x="1543.20" y="1100.96" incLanes=":4522_1_0 4523_0" intLanes=":4522_3_0 :4522_4_0 :4522_5_0"/>
    <junction id=":4532_6_0" type="internal" x="1100.96" y="1756.80" incLanes=":4532_3_0 -4785_0" intLanes=":4532_0_0 :4532_1_0 :4532_5_0"/>
    <junction id=":4645_6_0" type="internal" x="769.04" y="223.20" incLanes=":4645_1_0 -5001_0" intLanes=":4645_3_0 :4645_4_0 :4645_5_0"/>
    <junction id=":4774_6_0" type="internal" x="1319.04" y="1543.20" incLanes=":4774_1_0 5228_0" intLanes=":4774_3_0 :4774_4_0 :4774_5_0"/>
    <junction id=":5000_6_0" type="internal" x="769.04" y="113.20" incLanes=":5000_1_0 -5723_0" intLanes=":5000_3_0 :5000_4_0 :5000_5_0"/>
    <junction id=":5004_6_0" type="internal" x="883.20" y="220.96" incLanes=":5004_1_0 5005_0" intLanes=":5004_3_0 :5004_4_0 :5004_5_0"/>
    <junction id=":5015_6_0" type="internal" x="553.20" y="330.96" incLanes=":5015_1_0 -5488_0" intLanes=":5015_3_0 :5015_4_0 :5015_5_0"/>
    <junction id=":5351_6_0" type="internal" x="330.96" y="1206.80" incLanes=":5351_3_0 5352_0" intLanes=":5351_0_0 :5351_1_0 :5351_5_0"/>
    <junction id=":551_6_0" type="internal" x="553.20" y="1430.96" incLanes=":551_1_0 -2373_0" intLanes=":551_3_0 :551_4_0 :551_5_0"/>
    <junction id=":6_6_0" type="internal" x="876.80" y="1209.04" incLanes=":6_5_0 7_0" intLanes=":6_1_0 :6_2_0 :6_3_0"/>
    <junction id=":700_6_0" type="internal" x="990.96" y="876.80" incLanes=":700_3_0 701_0" intLanes=":700_0_0 :700_1_0 :700_5_0"/>
    <junction id=":702_12_0" type="internal" x="879.04" y="993.20" incLanes=":702_2_0 -718_0" intLanes=":702_4_0 :702_5_0 :702_6_0 :702_7_0 :702_10_0 :702_11_0"/>
    <junction id=":702_13_0" type="internal" x="883.20" y="990.96" incLanes=":702_5_0 -735_0" intLanes=":702_1_0 :702_2_0 :702_7_0 :702_8_0 :702_9_0 :702_10_0"/>
    <junction id=":702_14_0" type="internal" x="880.96" y="986.80" incLanes=":702_8_0 -719_0" intLanes=":702_0_0 :702_1_0 :702_4_0 :702_5_0 :702_10_0 :702_11_0"/>
    <junction id=":702_15_0" type="internal" x="876.80" y="989.04" incLanes=":702_11_0 703_0" intLanes=":702_1_0 :702_2_0 :702_3_0 :702_4_0 :702_7_0 :702_8_0"/>
    <junction id=":717_6_0" type="internal" x="876.80" y="879.04" incLanes=":717_5_0 749_0" intLanes=":717_1_0 :717_2_0 :717_3_0"/>
    <junction id=":734_6_0" type="internal" x="773.20" y="990.96" incLanes=":734_1_0 -805_0" intLanes=":734_3_0 :734_4_0 :734_5_0"/>
    <junction id=":751_6_0" type="internal" x="766.80" y="879.04" incLanes=":751_5_0 752_0" intLanes=":751_1_0 :751_2_0 :751_3_0"/>
    <junction id=":781_6_0" type="internal" x="1213.20" y="1320.96" incLanes=":781_1_0 782_0" intLanes=":781_3_0 :781_4_0 :781_5_0"/>
    <junction id=":801_12_0" type="internal" x="659.04" y="883.20" incLanes=":801_2_0 -934_0" intLanes=":801_4_0 :801_5_0 :801_6_0 :801_7_0 :801_10_0 :801_11_0"/>
    <junction id=":801_13_0" type="internal" x="663.20" y="880.96" incLanes=":801_5_0 -968_0" intLanes=":801_1_0 :801_2_0 :801_7_0 :801_8_0 :801_9_0 :801_10_0"/>
    <junction id=":801_14_0" type="internal" x="660.96" y="876.80" incLanes=":801_8_0 -928_0" intLanes=":801_0_0 :801_1_0 :801_4_0 :801_5_0 :801_10_0 :801_11_0"/>
    <junction id=":801_15_0" type="internal" x="656.80" y="879.04" incLanes=":801_11_0 802_0" intLanes=":801_1_0 :801_2_0 :801_3_0 :801_4_0 :801_7_0 :801_8_0"/>
    <junction id=":804_12_0" type="internal" x="659.04" y="993.20" incLanes=":804_2_0 928_0" intLanes=":804_4_0 :804_5_0 :804_6_0 :804_7_0 :804_10_0 :804_11_0"/>
    <junction id=":804_13_0" type="internal" x="663.20" y="990.96" incLanes=":804_5_0 -1951_0" intLanes=":804_1_0 :804_2_0 :804_7_0 :804_8_0 :804_9_0 :804_10_0"/>
    <junction id=":804_14_0" type="internal" x="660.96" y="986.80" incLanes=":804_8_0 -1485_0" intLanes=":804_0_0 :804_1_0 :804_4_0 :804_5_0 :804_10_0 :804_11_0"/>
    <junction id=":804_15_0" type="internal" x="656.80" y="989.04" incLanes=":804_11_0 805_0" intLanes=":804_1_0 :804_2_0 :804_3_0 :804_4_0 :804_7_0 :804_8_0"/>
    <junction id=":926_12_0" type="internal" x="989.04" y="773.20" incLanes=":926_2_0 -1105_0" intLanes=":926_4_0 :926_5_0 :926_6_0 :926_7_0 :926_10_0 :926_11_0"/>
    <junction id=":926_13_0" type="internal" x="993.20" y="770.96" incLanes=":926_5_0 -1095_0" intLanes=":926_1_0 :926_2_0 :926_7_0 :926_8_0 :926_9_0 :926_10_0"/>
    <junction id=":926_14_0" type="internal" x="990.96" y="766.80" incLanes=":926_8_0 927_0" intLanes=":926_0_0 :926_1_0 :926_4_0 :926_5_0 :926_10_0 :926_11_0"/>
    <junction id=":926_15_0" type="internal" x="986.80" y="769.04" incLanes=":926_11_0 -1111_0" intLanes=":926_1_0 :926_2_0 :926_3_0 :926_4_0 :926_7_0 :926_8_0"/>
    <junction id=":933_6_0" type="internal" x="662.64" y="769.15" incLanes=":933_3_0 934_0" intLanes=":933_0_0 :933_1_0 :933_5_0"/>
    <junction id=":967_6_0" type="internal" x="549.04" y="883.20" incLanes=":967_1_0 -2731_0" intLanes=":967_3_0 :967_4_0 :967_5_0"/>
    <junction id=":983_6_0" type="internal" x="879.04" y="1543.20" incLanes=":983_1_0 984_0" intLanes=":983_3_0 :983_4_0 :983_5_0"/>

    <connection from="-1095" to="1105" fromLane="0" toLane="0" via=":926_9_0" tl="926" linkIndex="9" dir="r" state="o"/>
    <connection from="-1095" to="1111" fromLane="0" toLane="0" via=":926_10_0" tl="926" linkIndex="10" dir="s" state="o"/>
    <connection from="-1095" to="-927" fromLane="0" toLane="0" via=":926_11_0" tl="926" linkIndex="11" dir="l" state="o"/>
    <connection from="-1105" to="1111" fromLane="0" toLane="0" via=":926_6_0" tl="926" linkIndex="6" dir="r" state="O"/>
    <connection from="-1105" to="-927" fromLane="0" toLane="0" via=":926_7_0" tl="926" linkIndex="7" dir="s" state="O"/>
    <connection from="-1105" to="1095" fromLane="0" toLane="0" via=":926_8_0" tl="926" linkIndex="8" dir="l" state="o"/>
    <connection from="-1111" to="-927" fromLane="0" toLane="0" via=":926_3_0" tl="926" linkIndex="3" dir="r" state="o"/>
    <connection from="-1111" to="1095" fromLane="0" toLane="0" via=":926_4_0" tl="926" linkIndex="4" dir="s" state="o"/>
    <connection from="-1111" to="1105" fromLane="0" toLane="0" via=":926_5_0" tl="926" linkIndex="5" dir="l" state="o"/>
    <connection from="-1222" to="1230" fromLane="0" toLane="0" via=":983_2_0" dir="r" state="m"/>
    <connection from="-1222" to="-984" fromLane="0" toLane="0" via=":983_3_0" dir="l" state="m"/>
    <connection from="-1230" to="-984" fromLane="0" toLane="0" via=":983_0_0" dir="s" state="M"/>
    <connection from="-1230" to="1222" fromLane="0" toLane="0" via=":983_1_0" dir="l" state="m"/>
    <connection from="-144" to="411" fromLane="0" toLane="0" via=":6_0_0" dir="r" state="m"/>
    <connection from="-144" to="-7" fromLane="0" toLane="0" via=":6_1_0" dir="l" state="m"/>
    <connection from="-1449" to="972" fromLane="0" toLane="0" via=":151_2_0" dir="r" state="M"/>
    <connection from="-1449" to="-152" fromLane="0" toLane="0" via=":151_3_0" dir="s" state="M"/>
    <connection from="-1454" to="-782" fromLane="0" toLane="0" via=":781_0_0" dir="s" state="M"/>
    <connection from="-1454" to="-972" fromLane="0" toLane="0" via=":781_1_0" dir="l" state="m"/>
    <connection from="-1468" to="793" fromLane="0" toLane="0" via=":410_9_0" tl="410" linkIndex="9" dir="r" state="o"/>
    <connection from="-1468" to="-411" fromLane="0" toLane="0" via=":410_10_0" tl="410" linkIndex="10" dir="s" state="o"/>
    <connection from="-1468" to="-436" fromLane="0" toLane="0" via=":410_11_0" tl="410" linkIndex="11" dir="l" state="o"/>
    <connection from="-1472" to="2777" fromLane="0" toLane="0" via=":1104_4_0" dir="s" state="M"/>
    <connection from="-1472" to="-1105" fromLane="0" toLane="0" via=":1104_5_0" dir="l" state="m"/>
    <connection from="-1485" to="1951" fromLane="0" toLane="0" via=":804_0_0" tl="804" linkIndex="0" dir="r" state="O"/>
    <connection from="-1485" to="-928" fromLane="0" toLane="0" via=":804_1_0" tl="804" linkIndex="1" dir="s" state="O"/>
    <connection from="-1485" to="-805" fromLane="0" toLane="0" via=":804_2_0" tl="804" linkIndex="2" dir="l" state="o"/>
    <connection from="-1488" to="-1449" fromLane="0" toLane="0" via=":1448_0_0" dir="r" state="m"/>
    <connection from="-1488" to="3883" fromLane="0" toLane="0" via=":1448_1_0" dir="l" state="m"/>
    <connection from="-1502" to="-1468" fromLane="0" toLane="0" via=":1467_2_0" dir="r" state="m"/>
    <connection from="-1502" to="1504" fromLane="0" toLane="0" via=":1467_3_0" dir="l" state="m"/>
    <connection from="-1504" to="1502" fromLane="0" toLane="0" via=":1467_4_0" dir="r" state="M"/>
    <connection from="-1504" to="-1468" fromLane="0" toLane="0" via=":1467_5_0" dir="s" state="M"/>
    <connection from="-152" to="154" fromLane="0" toLane="0" via=":2_3_0" tl="2" linkIndex="3" dir="r" state="o"/>
    <connection from="-152" to="-3" fromLane="0" toLane="0" via=":2_4_0" tl="2" linkIndex="4" dir="s" state="o"/>
    <connection from="-152" to="299" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="l" state="o"/>
    <connection from="-154" to="-3" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="O"/>
    <connection from="-154" to="299" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="O"/>
    <connection from="-154" to="152" fromLane="0" toLane="0" via=":2_2_0" tl="2" linkIndex="2" dir="l" state="o"/>
    <connection from="-159" to="-5" fromLane="0" toLane="0" via=":4_9_0" tl="4" linkIndex="9" dir="r" state="o"/>
    <connection from="-159" to="-280" fromLane="0" toLane="0" via=":4_10_0" tl="4" linkIndex="10" dir="s" state="o"/>
    <connection from="-159" to="22" fromLane="0" toLane="0" via=":4_11_0" tl="4" linkIndex="11" dir="l" state="o"/>
    <connection from="-1607" to="-1095" fromLane="0" toLane="0" via=":1094_1_0" dir="r" state="M"/>
    <connection from="-1610" to="-1472" fromLane="0" toLane="0" via=":1471_6_0" tl="1471" linkIndex="6" dir="r" state="O"/>
    <connection from="-1610" to="-1607" fromLane="0" toLane="0" via=":1471_7_0" tl="1471" linkIndex="7" dir="s" state="O"/>
    <connection from="-1610" to="1612" fromLane="0" toLane="0" via=":1471_8_0" tl="1471" linkIndex="8" dir="l" state="o"/>
    <connection from="-1612" to="1610" fromLane="0" toLane="0" via=":1471_9_0" tl="1471" linkIndex="9" dir="r" state="o"/>
    <connection from="-1612" to="-1472" fromLane="0" toLane="0" via=":1471_10_0" tl="1471" linkIndex="10" dir="s" state="o"/>
    <connection from="-1612" to="-1607" fromLane="0" toLane="0" via=":1471_11_0" tl="1471" linkIndex="11" dir="l" state="o"/>
    <connection from="-17" to="3" fromLane="0" toLane="0" via=":1_6_0" tl="1" linkIndex="6" dir="r" state="O"/>
    <connection from="-17" to="5" fromLane="0" toLane="0" via=":1_7_0" tl="1" linkIndex="7" dir="s" state="O"/>
    <connection from="-17" to="7" fromLane="0" toLane="0" via=":1_8_0" tl="1" linkIndex="8" dir="l" state="o"/>
    <connection from="-1725" to="-1454" fromLane="0" toLane="0" via=":1453_0_0" dir="s" state="M"/>
    <connection from="-1725" to="-1488" fromLane="0" toLane="0" via=":1453_1_0" dir="l" state="m"/>
    <connection from="-1733" to="-40" fromLane="0" toLane="0" via=":39_0_0" tl="39" linkIndex="0" dir="r" state="O"/>
    <connection from="-1733" to="-279" fromLane="0" toLane="0" via=":39_1_0" tl="39" linkIndex="1" dir="s" state="O"/>
    <connection from="-1733" to="3899" fromLane="0" toLane="0" via=":39_2_0" tl="39" linkIndex="2" dir="l" state="o"/>
    <connection from="-174" to="-144" fromLane="0" toLane="0" via=":143_4_0" dir="r" state="M"/>
    <connection from="-174" to="-159" fromLane="0" toLane="0" via=":143_5_0" dir="s" state="M"/>
    <connection from="-1942" to="2619" fromLane="0" toLane="0" via=":1611_4_0" dir="r" state="M"/>
    <connection from="-1942" to="-1612" fromLane="0" toLane="0" via=":1611_5_0" dir="l" state="M"/>
    <connection from="-1951" to="-928" fromLane="0" toLane="0" via=":804_9_0" tl="804" linkIndex="9" dir="r" state="o"/>
    <connection from="-1951" to="-805" fromLane="0" toLane="0" via=":804_10_0" tl="804" linkIndex="10" dir="s" state="o"/>
    <connection from="-1951" to="1485" fromLane="0" toLane="0" via=":804_11_0" tl="804" linkIndex="11" dir="l" state="o"/>
    <connection from="-22" to="159" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="O"/>
    <connection from="-22" to="-5" fromLane="0" toLane="0" via=":4_1_0" tl="4" linkIndex="1" dir="s" state="O"/>
    <connection from="-22" to="-280" fromLane="0" toLane="0" via=":4_2_0" tl="4" linkIndex="2" dir="l" state="o"/>
    <connection from="-2261" to="-1222" fromLane="0" toLane="0" via=":29_0_0" dir="s" state="M"/>
    <connection from="-2261" to="-30" fromLane="0" toLane="0" via=":29_1_0" dir="l" state="m"/>
    <connection from="-2264" to="-2261" fromLane="0" toLane="0" via=":1732_0_0" dir="r" state="M"/>
    <connection from="-2264" to="-1733" fromLane="0" toLane="0" via=":1732_1_0" dir="s" state="M"/>
    <connection from="-2367" to="-552" fromLane="0" toLane="0" via=":551_2_0" dir="r" state="m"/>
    <connection from="-2367" to="2373" fromLane="0" toLane="0" via=":551_3_0" dir="l" state="m"/>
    <connection from="-2373" to="2367" fromLane="0" toLane="0" via=":551_4_0" dir="r" state="M"/>
    <connection from="-2373" to="-552" fromLane="0" toLane="0" via=":551_5_0" dir="s" state="M"/>
    <connection from="-2483" to="2731" fromLane="0" toLane="0" via=":967_0_0" dir="s" state="M"/>
    <connection from="-2483" to="-968" fromLane="0" toLane="0" via=":967_1_0" dir="l" state="m"/>
    <connection from="-2496" to="-299" fromLane="0" toLane="0" via=":298_2_0" dir="r" state="M"/>
    <connection from="-2496" to="-412" fromLane="0" toLane="0" via=":298_3_0" dir="s" state="M"/>
    <connection from="-2500" to="-2264" fromLane="0" toLane="0" via=":2263_4_0" dir="r" state="m"/>
    <connection from="-2500" to="-4781" fromLane="0" toLane="0" via=":2263_5_0" dir="l" state="m"/>
    <connection from="-2506" to="2510" fromLane="0" toLane="0" via=":2372_4_0" dir="r" state="M"/>
    <connection from="-2506" to="-2373" fromLane="0" toLane="0" via=":2372_5_0" dir="s" state="M"/>
    <connection from="-2510" to="-2373" fromLane="0" toLane="0" via=":2372_2_0" dir="r" state="m"/>
    <connection from="-2510" to="2506" fromLane="0" toLane="0" via=":2372_3_0" dir="l" state="m"/>
    <connection from="-2619" to="-1612" fromLane="0" toLane="0" via=":1611_2_0" dir="r" state="m"/>
    <connection from="-2619" to="1942" fromLane="0" toLane="0" via=":1611_3_0" dir="l" state="m"/>
    <connection from="-2725" to="3137" fromLane="0" toLane="0" via=":1110_2_0" dir="r" state="m"/>
    <connection from="-2725" to="-1111" fromLane="0" toLane="0" via=":1110_3_0" dir="l" state="m"/>
    <connection from="-2731" to="-968" fromLane="0" toLane="0" via=":967_4_0" dir="r" state="M"/>
    <connection from="-2731" to="2483" fromLane="0" toLane="0" via=":967_5_0" dir="s" state="M"/>
    <connection from="-2745" to="-2506" fromLane="0" toLane="0" via=":2505_1_0" dir="s" state="M"/>
    <connection from="-2751" to="-3129" fromLane="0" toLane="0" via=":1609_4_0" dir="s" state="M"/>
    <connection from="-2751" to="-1610" fromLane="0" toLane="0" via=":1609_5_0" dir="l" state="m"/>
    <connection from="-2776" to="-2751" fromLane="0" toLane="0" via=":2618_4_0" dir="r" state="M"/>
    <connection from="-2776" to="-2619" fromLane="0" toLane="0" via=":2618_5_0" dir="s" state="M"/>
    <connection from="-2777" to="-1105" fromLane="0" toLane="0" via=":1104_2_0" dir="r" state="M"/>
    <connection from="-2777" to="1472" fromLane="0" toLane="0" via=":1104_3_0" dir="s" state="M"/>
    <connection from="-2779" to="-2725" fromLane="0" toLane="0" via=":2724_2_0" dir="s" state="M"/>
    <connection from="-2779" to="-2777" fromLane="0" toLane="0" via=":2724_3_0" dir="l" state="m"/>
    <connection from="-279" to="280" fromLane="0" toLane="0" via=":153_0_0" tl="153" linkIndex="0" dir="r" state="O"/>
    <connection from="-279" to="-154" fromLane="0" toLane="0" via=":153_1_0" tl="153" linkIndex="1" dir="s" state="O"/>
    <connection from="-279" to="782" fromLane="0" toLane="0" via=":153_2_0" tl="153" linkIndex="2" dir="l" state="o"/>
    <connection from="-28" to="-22" fromLane="0" toLane="0" via=":21_9_0" tl="21" linkIndex="9" dir="r" state="o"/>
    <connection from="-28" to="40" fromLane="0" toLane="0" via=":21_10_0" tl="21" linkIndex="10" dir="s" state="o"/>
    <connection from="-28" to="30" fromLane="0" toLane="0" via=":21_11_0" tl="21" linkIndex="11" dir="l" state="o"/>
    <connection from="-280" to="-154" fromLane="0" toLane="0" via=":153_9_0" tl="153" linkIndex="9" dir="r" state="o"/>
    <connection from="-280" to="782" fromLane="0" toLane="0" via=":153_10_0" tl="153" linkIndex="10" dir="s" state="o"/>
    <connection from="-280" to="279" fromLane="0" toLane="0" via=":153_11_0" tl="153" linkIndex="11" dir="l" state="o"/>
    <connection from="-2882" to="-1942" fromLane="0" toLane="0" via=":933_4_0" dir="r" state="m"/>
    <connection from="-2882" to="-934" fromLane="0" toLane="0" via=":933_5_0" dir="l" state="m"/>
    <connection from="-2889" to="-2882" fromLane="0" toLane="0" via=":2730_4_0" dir="r" state="M"/>
    <connection from="-2889" to="-2731" fromLane="0" toLane="0" via=":2730_5_0" dir="s" state="M"/>
    <connection from="-290" to="436" fromLane="0" toLane="0" via=":173_0_0" dir="s" state="M"/>
    <connection from="-290" to="-174" fromLane="0" toLane="0" via=":173_1_0" dir="l" state="m"/>
    <connection from="-299" to="152" fromLane="0" toLane="0" via=":2_6_0" tl="2" linkIndex="6" dir="r" state="O"/>
    <connection from="-299" to="154" fromLane="0" toLane="0" via=":2_7_0" tl="2" linkIndex="7" dir="s" state="O"/>
    <connection from="-299" to="-3" fromLane="0" toLane="0" via=":2_8_0" tl="2" linkIndex="8" dir="l" state="o"/>
    <connection from="-2993" to="-1502" fromLane="0" toLane="0" via=":1484_3_0" tl="1484" linkIndex="3" dir="r" state="o"/>
    <connection from="-2993" to="3402" fromLane="0" toLane="0" via=":1484_4_0" tl="1484" linkIndex="4" dir="s" state="o"/>
    <connection from="-2993" to="-1485" fromLane="0" toLane="0" via=":1484_5_0" tl="1484" linkIndex="5" dir="l" state="o"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="o"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="o"/>
    <connection from="-3" to="17" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="l" state="o"/>
    <connection from="-30" to="28" fromLane="0" toLane="0" via=":21_0_0" tl="21" linkIndex="0" dir="r" state="O"/>
    <connection from="-30" to="-22" fromLane="0" toLane="0" via=":21_1_0" tl="21" linkIndex="1" dir="s" state="O"/>
    <connection from="-30" to="40" fromLane="0" toLane="0" via=":21_2_0" tl="21" linkIndex="2" dir="l" state="o"/>
    <connection from="-3008" to="-2745" fromLane="0" toLane="0" via=":2744_2_0" dir="r" state="m"/>
    <connection from="-3008" to="3018" fromLane="0" toLane="0" via=":2744_3_0" dir="l" state="m"/>
    <connection from="-3018" to="3008" fromLane="0" toLane="0" via=":2744_4_0" dir="r" state="M"/>
    <connection from="-3018" to="-2745" fromLane="0" toLane="0" via=":2744_5_0" dir="s" state="M"/>
    <connection from="-305" to="307" fromLane="0" toLane="0" via=":289_0_0" dir="s" state="M"/>
    <connection from="-305" to="-290" fromLane="0" toLane="0" via=":289_1_0" dir="l" state="m"/>
    <connection from="-307" to="-290" fromLane="0" toLane="0" via=":289_4_0" dir="r" state="M"/>
    <connection from="-307" to="305" fromLane="0" toLane="0" via=":289_5_0" dir="s" state="M"/>
    <connection from="-3128" to="-2779" fromLane="0" toLane="0" via=":2778_2_0" dir="r" state="M"/>
    <connection from="-3128" to="3129" fromLane="0" toLane="0" via=":2778_3_0" dir="s" state="M"/>
    <connection from="-3129" to="3128" fromLane="0" toLane="0" via=":2778_4_0" dir="s" state="M"/>
    <connection from="-3129" to="-2779" fromLane="0" toLane="0" via=":2778_5_0" dir="l" state="m"/>
    <connection from="-3137" to="-1111" fromLane="0" toLane="0" via=":1110_0_0" dir="s" state="M"/>
    <connection from="-3137" to="2725" fromLane="0" toLane="0" via=":1110_1_0" dir="l" state="m"/>
    <connection from="-3248" to="-2483" fromLane="0" toLane="0" via=":1950_0_0" dir="s" state="M"/>
    <connection from="-3248" to="-1951" fromLane="0" toLane="0" via=":1950_1_0" dir="l" state="m"/>
    <connection from="-3366" to="-3128" fromLane="0" toLane="0" via=":3127_0_0" tl="3127" linkIndex="0" dir="r" state="O"/>
    <connection from="-3366" to="3372" fromLane="0" toLane="0" via=":3127_1_0" tl="3127" linkIndex="1" dir="s" state="O"/>
    <connection from="-3366" to="3392" fromLane="0" toLane="0" via=":3127_2_0" tl="3127" linkIndex="2" dir="l" state="o"/>
    <connection from="-3372" to="3392" fromLane="0" toLane="0" via=":3127_6_0" tl="3127" linkIndex="6" dir="r" state="O"/>
    <connection from="-3372" to="3366" fromLane="0" toLane="0" via=":3127_7_0" tl="3127" linkIndex="7" dir="s" state="O"/>
    <connection from="-3372" to="-3128" fromLane="0" toLane="0" via=":3127_8_0" tl="3127" linkIndex="8" dir="l" state="o"/>
    <connection from="-3392" to="3366" fromLane="0" toLane="0" via=":3127_3_0" tl="3127" linkIndex="3" dir="r" state="o"/>
    <connection from="-3392" to="-3128" fromLane="0" toLane="0" via=":3127_4_0" tl="3127" linkIndex="4" dir="s" state="o"/>
    <connection from="-3392" to="3372" fromLane="0" toLane="0" via=":3127_5_0" tl="3127" linkIndex="5" dir="l" state="o"/>
    <connection from="-3398" to="-3137" fromLane="0" toLane="0" via=":3136_0_0" dir="r" state="M"/>
    <connection from="-3398" to="-3366" fromLane="0" toLane="0" via=":3136_1_0" dir="s" state="M"/>
    <connection from="-3402" to="-1485" fromLane="0" toLane="0" via=":1484_9_0" tl="1484" linkIndex="9" dir="r" state="o"/>
    <connection from="-3402" to="2993" fromLane="0" toLane="0" via=":1484_10_0" tl="1484" linkIndex="10" dir="s" state="o"/>
    <connection from="-3402" to="-1502" fromLane="0" toLane="0" via=":1484_11_0" tl="1484" linkIndex="11" dir="l" state="o"/>
    <connection from="-3404" to="-3248" fromLane="0" toLane="0" via=":3247_0_0" dir="s" state="M"/>
    <connection from="-3404" to="-3402" fromLane="0" toLane="0" via=":3247_1_0" dir="l" state="m"/>
    <connection from="-3508" to="3512" fromLane="0" toLane="0" via=":1724_2_0" dir="s" state="M"/>
    <connection from="-3508" to="-1725" fromLane="0" toLane="0" via=":1724_3_0" dir="l" state="m"/>
    <connection from="-3512" to="-1725" fromLane="0" toLane="0" via=":1724_0_0" dir="r" state="M"/>
    <connection from="-3512" to="3508" fromLane="0" toLane="0" via=":1724_1_0" dir="s" state="M"/>
    <connection from="-3514" to="-3919" fromLane="0" toLane="0" via=":2495_2_0" dir="r" state="m"/>
    <connection from="-3514" to="-2496" fromLane="0" toLane="0" via=":2495_3_0" dir="l" state="m"/>
    <connection from="-3532" to="-3008" fromLane="0" toLane="0" via=":3007_2_0" dir="r" state="m"/>
    <connection from="-3532" to="3538" fromLane="0" toLane="0" via=":3007_3_0" dir="l" state="m"/>
    <connection from="-3538" to="3532" fromLane="0" toLane="0" via=":3007_4_0" dir="r" state="M"/>
    <connection from="-3538" to="-3008" fromLane="0" toLane="0" via=":3007_5_0" dir="s" state="M"/>
    <connection from="-3540" to="3546" fromLane="0" toLane="0" via=":3017_4_0" dir="r" state="M"/>
    <connection from="-3540" to="-3018" fromLane="0" toLane="0" via=":3017_5_0" dir="s" state="M"/>
    <connection from="-3546" to="-3018" fromLane="0" toLane="0" via=":3017_2_0" dir="r" state="m"/>
    <connection from="-3546" to="3540" fromLane="0" toLane="0" via=":3017_3_0" dir="l" state="m"/>
    <connection from="-3655" to="3657" fromLane="0" toLane="0" via=":2775_6_0" tl="2775" linkIndex="6" dir="r" state="O"/>
    <connection from="-3655" to="-2776" fromLane="0" toLane="0" via=":2775_7_0" tl="2775" linkIndex="7" dir="s" state="O"/>
    <connection from="-3655" to="3675" fromLane="0" toLane="0" via=":2775_8_0" tl="2775" linkIndex="8" dir="l" state="o"/>
    <connection from="-3657" to="-2776" fromLane="0" toLane="0" via=":2775_3_0" tl="2775" linkIndex="3" dir="r" state="o"/>
    <connection from="-3657" to="3675" fromLane="0" toLane="0" via=":2775_4_0" tl="2775" linkIndex="4" dir="s" state="o"/>
    <connection from="-3657" to="3655" fromLane="0" toLane="0" via=":2775_5_0" tl="2775" linkIndex="5" dir="l" state="o"/>
    <connection from="-3675" to="3655" fromLane="0" toLane="0" via=":2775_9_0" tl="2775" linkIndex="9" dir="r" state="o"/>
    <connection from="-3675" to="3657" fromLane="0" toLane="0" via=":2775_10_0" tl="2775" linkIndex="10" dir="s" state="o"/>
    <connection from="-3675" to="-2776" fromLane="0" toLane="0" via=":2775_11_0" tl="2775" linkIndex="11" dir="l" state="o"/>
    <connection from="-3883" to="1488" fromLane="0" toLane="0" via=":1448_2_0" dir="r" state="M"/>
    <connection from="-3883" to="-1449" fromLane="0" toLane="0" via=":1448_3_0" dir="s" state="M"/>
    <connection from="-3888" to="-3508" fromLane="0" toLane="0" via=":3507_2_0" dir="s" state="M"/>
    <connection from="-3888" to="-3883" fromLane="0" toLane="0" via=":3507_3_0" dir="l" state="m"/>
    <connection from="-3890" to="-3512" fromLane="0" toLane="0" via=":3511_4_0" dir="r" state="m"/>
    <connection from="-3890" to="3892" fromLane="0" toLane="0" via=":3511_5_0" dir="l" state="m"/>
    <connection from="-3892" to="3890" fromLane="0" toLane="0" via=":3511_0_0" dir="r" state="M"/>
    <connection from="-3892" to="-3512" fromLane="0" toLane="0" via=":3511_1_0" dir="s" state="M"/>
    <connection from="-3899" to="1733" fromLane="0" toLane="0" via=":39_3_0" tl="39" linkIndex="3" dir="r" state="o"/>
    <connection from="-3899" to="-40" fromLane="0" toLane="0" via=":39_4_0" tl="39" linkIndex="4" dir="s" state="o"/>
    <connection from="-3899" to="-279" fromLane="0" toLane="0" via=":39_5_0" tl="39" linkIndex="5" dir="l" state="o"/>
    <connection from="-3910" to="4203" fromLane="0" toLane="0" via=":3656_2_0" dir="r" state="m"/>
    <connection from="-3910" to="-3657" fromLane="0" toLane="0" via=":3656_3_0" dir="l" state="m"/>
    <connection from="-3919" to="3927" fromLane="0" toLane="0" via=":3887_9_0" tl="3887" linkIndex="9" dir="r" state="o"/>
    <connection from="-3919" to="4523" fromLane="0" toLane="0" via=":3887_10_0" tl="3887" linkIndex="10" dir="s" state="o"/>
    <connection from="-3919" to="-3888" fromLane="0" toLane="0" via=":3887_11_0" tl="3887" linkIndex="11" dir="l" state="o"/>
    <connection from="-3927" to="4523" fromLane="0" toLane="0" via=":3887_6_0" tl="3887" linkIndex="6" dir="r" state="O"/>
    <connection from="-3927" to="-3888" fromLane="0" toLane="0" via=":3887_7_0" tl="3887" linkIndex="7" dir="s" state="O"/>
    <connection from="-3927" to="3919" fromLane="0" toLane="0" via=":3887_8_0" tl="3887" linkIndex="8" dir="l" state="o"/>
    <connection from="-3934" to="-1230" fromLane="0" toLane="0" via=":1229_0_0" dir="s" state="M"/>
    <connection from="-3934" to="-2500" fromLane="0" toLane="0" via=":1229_1_0" dir="l" state="m"/>
    <connection from="-3946" to="-3655" fromLane="0" toLane="0" via=":3654_2_0" dir="r" state="m"/>
    <connection from="-3946" to="4646" fromLane="0" toLane="0" via=":3654_3_0" dir="l" state="m"/>
    <connection from="-3953" to="-3910" fromLane="0" toLane="0" via=":3909_2_0" dir="r" state="M"/>
    <connection from="-3953" to="-3946" fromLane="0" toLane="0" via=":3909_3_0" dir="s" state="M"/>
    <connection from="-3960" to="-2889" fromLane="0" toLane="0" via=":2888_1_0" dir="s" state="M"/>
    <connection from="-3967" to="3969" fromLane="0" toLane="0" via=":3926_9_0" tl="3926" linkIndex="9" dir="r" state="o"/>
    <connection from="-3967" to="3971" fromLane="0" toLane="0" via=":3926_10_0" tl="3926" linkIndex="10" dir="s" state="o"/>
    <connection from="-3967" to="-3927" fromLane="0" toLane="0" via=":3926_11_0" tl="3926" linkIndex="11" dir="l" state="o"/>
    <connection from="-3969" to="3971" fromLane="0" toLane="0" via=":3926_6_0" tl="3926" linkIndex="6" dir="r" state="O"/>
    <connection from="-3969" to="-3927" fromLane="0" toLane="0" via=":3926_7_0" tl="3926" linkIndex="7" dir="s" state="O"/>
    <connection from="-3969" to="3967" fromLane="0" toLane="0" via=":3926_8_0" tl="3926" linkIndex="8" dir="l" state="o"/>
    <connection from="-3971" to="-3927" fromLane="0" toLane="0" via=":3926_3_0" tl="3926" linkIndex="3" dir="r" state="o"/>
    <connection from="-3971" to="3967" fromLane="0" toLane="0" via=":3926_4_0" tl="3926" linkIndex="4" dir="s" state="o"/>
    <connection from="-3971" to="3969" fromLane="0" toLane="0" via=":3926_5_0" tl="3926" linkIndex="5" dir="l" state="o"/>
    <connection from="-3980" to="-3934" fromLane="0" toLane="0" via=":3933_9_0" tl="3933" linkIndex="9" dir="r" state="o"/>
    <connection from="-3980" to="3986" fromLane="0" toLane="0" via=":3933_10_0" tl="3933" linkIndex="10" dir="s" state="o"/>
    <connection from="-3980" to="3982" fromLane="0" toLane="0" via=":3933_11_0" tl="3933" linkIndex="11" dir="l" state="o"/>
    <connection from="-3982" to="3980" fromLane="0" toLane="0" via=":3933_0_0" tl="3933" linkIndex="0" dir="r" state="O"/>
    <connection from="-3982" to="-3934" fromLane="0" toLane="0" via=":3933_1_0" tl="3933" linkIndex="1" dir="s" state="O"/>
    <connection from="-3982" to="3986" fromLane="0" toLane="0" via=":3933_2_0" tl="3933" linkIndex="2" dir="l" state="o"/>
    <connection from="-3986" to="3982" fromLane="0" toLane="0" via=":3933_3_0" tl="3933" linkIndex="3" dir="r" state="o"/>
    <connection from="-3986" to="3980" fromLane="0" toLane="0" via=":3933_4_0" tl="3933" linkIndex="4" dir="s" state="o"/>
    <connection from="-3986" to="-3934" fromLane="0" toLane="0" via=":3933_5_0" tl="3933" linkIndex="5" dir="l" state="o"/>
    <connection from="-40" to="30" fromLane="0" toLane="0" via=":21_3_0" tl="21" linkIndex="3" dir="r" state="o"/>
    <connection from="-40" to="28" fromLane="0" toLane="0" via=":21_4_0" tl="21" linkIndex="4" dir="s" state="o"/>
    <connection from="-40" to="-22" fromLane="0" toLane="0" via=":21_5_0" tl="21" linkIndex="5" dir="l" state="o"/>
    <connection from="-411" to="-7" fromLane="0" toLane="0" via=":6_4_0" dir="s" state="M"/>
    <connection from="-411" to="144" fromLane="0" toLane="0" via=":6_5_0" dir="l" state="m"/>
    <connection from="-412" to="-17" fromLane="0" toLane="0" via=":16_3_0" tl="16" linkIndex="3" dir="r" state="o"/>
    <connection from="-412" to="426" fromLane="0" toLane="0" via=":16_4_0" tl="16" linkIndex="4" dir="s" state="o"/>
    <connection from="-412" to="422" fromLane="0" toLane="0" via=":16_5_0" tl="16" linkIndex="5" dir="l" state="o"/>
    <connection from="-4203" to="-3657" fromLane="0" toLane="0" via=":3656_0_0" dir="s" state="M"/>
    <connection from="-4203" to="3910" fromLane="0" toLane="0" via=":3656_1_0" dir="l" state="m"/>
    <connection from="-4204" to="4206" fromLane="0" toLane="0" via=":3674_4_0" dir="r" state="M"/>
    <connection from="-4204" to="-3675" fromLane="0" toLane="0" via=":3674_5_0" dir="l" state="M"/>
    <connection from="-4206" to="-3675" fromLane="0" toLane="0" via=":3674_2_0" dir="r" state="m"/>
    <connection from="-4206" to="4204" fromLane="0" toLane="0" via=":3674_3_0" dir="l" state="m"/>
    <connection from="-422" to="412" fromLane="0" toLane="0" via=":16_6_0" tl="16" linkIndex="6" dir="r" state="O"/>
    <connection from="-422" to="-17" fromLane="0" toLane="0" via=":16_7_0" tl="16" linkIndex="7" dir="s" state="O"/>
    <connection from="-422" to="426" fromLane="0" toLane="0" via=":16_8_0" tl="16" linkIndex="8" dir="l" state="o"/>
    <connection from="-426" to="422" fromLane="0" toLane="0" via=":16_9_0" tl="16" linkIndex="9" dir="r" state="o"/>
    <connection from="-426" to="412" fromLane="0" toLane="0" via=":16_10_0" tl="16" linkIndex="10" dir="s" state="o"/>
    <connection from="-426" to="-17" fromLane="0" toLane="0" via=":16_11_0" tl="16" linkIndex="11" dir="l" state="o"/>
    <connection from="-436" to="-174" fromLane="0" toLane="0" via=":173_4_0" dir="r" state="M"/>
    <connection from="-436" to="290" fromLane="0" toLane="0" via=":173_5_0" dir="s" state="M"/>
    <connection from="-4523" to="-3888" fromLane="0" toLane="0" via=":3887_3_0" tl="3887" linkIndex="3" dir="r" state="o"/>
    <connection from="-4523" to="3919" fromLane="0" toLane="0" via=":3887_4_0" tl="3887" linkIndex="4" dir="s" state="o"/>
    <connection from="-4523" to="3927" fromLane="0" toLane="0" via=":3887_5_0" tl="3887" linkIndex="5" dir="l" state="o"/>
    <connection from="-4533" to="-3986" fromLane="0" toLane="0" via=":3985_0_0" dir="s" state="M"/>
    <connection from="-4644" to="-3404" fromLane="0" toLane="0" via=":1503_9_0" tl="1503" linkIndex="9" dir="r" state="o"/>
    <connection from="-4644" to="-1504" fromLane="0" toLane="0" via=":1503_10_0" tl="1503" linkIndex="10" dir="s" state="o"/>
    <connection from="-4644" to="-2367" fromLane="0" toLane="0" via=":1503_11_0" tl="1503" linkIndex="11" dir="l" state="o"/>
    <connection from="-4646" to="3946" fromLane="0" toLane="0" via=":3654_4_0" dir="r" state="M"/>
    <connection from="-4646" to="-3655" fromLane="0" toLane="0" via=":3654_5_0" dir="s" state="M"/>
    <connection from="-4647" to="-3953" fromLane="0" toLane="0" via=":3952_0_0" tl="3952" linkIndex="0" dir="r" state="O"/>
    <connection from="-4647" to="4651" fromLane="0" toLane="0" via=":3952_1_0" tl="3952" linkIndex="1" dir="s" state="O"/>
    <connection from="-4647" to="4659" fromLane="0" toLane="0" via=":3952_2_0" tl="3952" linkIndex="2" dir="l" state="o"/>
    <connection from="-4651" to="4659" fromLane="0" toLane="0" via=":3952_6_0" tl="3952" linkIndex="6" dir="r" state="O"/>
    <connection from="-4651" to="4647" fromLane="0" toLane="0" via=":3952_7_0" tl="3952" linkIndex="7" dir="s" state="O"/>
    <connection from="-4651" to="-3953" fromLane="0" toLane="0" via=":3952_8_0" tl="3952" linkIndex="8" dir="l" state="o"/>
    <connection from="-4659" to="4647" fromLane="0" toLane="0" via=":3952_3_0" tl="3952" linkIndex="3" dir="r" state="o"/>
    <connection from="-4659" to="-3953" fromLane="0" toLane="0" via=":3952_4_0" tl="3952" linkIndex="4" dir="s" state="o"/>
    <connection from="-4659" to="4651" fromLane="0" toLane="0" via=":3952_5_0" tl="3952" linkIndex="5" dir="l" state="o"/>
    <connection from="-4769" to="-3971" fromLane="0" toLane="0" via=":3970_0_0" dir="r" state="M"/>
    <connection from="-4772" to="-4523" fromLane="0" toLane="0" via=":4522_0_0" dir="s" state="M"/>
    <connection from="-4772" to="-4769" fromLane="0" toLane="0" via=":4522_1_0" dir="l" state="m"/>
    <connection from="-4775" to="-3892" fromLane="0" toLane="0" via=":3891_1_0" dir="r" state="M"/>
    <connection from="-4781" to="4785" fromLane="0" toLane="0" via=":4532_2_0" dir="s" state="M"/>
    <connection from="-4781" to="-4533" fromLane="0" toLane="0" via=":4532_3_0" dir="l" state="m"/>
    <connection from="-4785" to="-4533" fromLane="0" toLane="0" via=":4532_0_0" dir="r" state="M"/>
    <connection from="-4785" to="4781" fromLane="0" toLane="0" via=":4532_1_0" dir="s" state="M"/>
    <connection from="-4892" to="-2510" fromLane="0" toLane="0" via=":2509_1_0" dir="l" state="M"/>
    <connection from="-5" to="7" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="O"/>
    <connection from="-5" to="17" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="O"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="-5001" to="5005" fromLane="0" toLane="0" via=":4645_4_0" dir="r" state="M"/>
    <connection from="-5001" to="-4646" fromLane="0" toLane="0" via=":4645_5_0" dir="s" state="M"/>
    <connection from="-5005" to="-4646" fromLane="0" toLane="0" via=":4645_2_0" dir="r" state="m"/>
    <connection from="-5005" to="5001" fromLane="0" toLane="0" via=":4645_3_0" dir="l" state="m"/>
    <connection from="-5016" to="-4206" fromLane="0" toLane="0" via=":4205_1_0" dir="l" state="M"/>
    <connection from="-5224" to="-3969" fromLane="0" toLane="0" via=":3968_1_0" dir="l" state="M"/>
    <connection from="-5228" to="-3899" fromLane="0" toLane="0" via=":3889_0_0" dir="r" state="m"/>
    <connection from="-5228" to="-3890" fromLane="0" toLane="0" via=":3889_1_0" dir="l" state="m"/>
    <connection from="-5239" to="-5228" fromLane="0" toLane="0" via=":4774_0_0" dir="s" state="M"/>
    <connection from="-5239" to="-4775" fromLane="0" toLane="0" via=":4774_1_0" dir="l" state="m"/>
    <connection from="-5345" to="5608" fromLane="0" toLane="0" via=":3981_2_0" dir="r" state="m"/>
    <connection from="-5345" to="-3982" fromLane="0" toLane="0" via=":3981_3_0" dir="l" state="m"/>
    <connection from="-5352" to="-4892" fromLane="0" toLane="0" via=":3531_2_0" dir="r" state="m"/>
    <connection from="-5352" to="-3532" fromLane="0" toLane="0" via=":3531_3_0" dir="l" state="m"/>
    <connection from="-5459" to="-5005" fromLane="0" toLane="0" via=":5004_0_0" dir="s" state="M"/>
    <connection from="-5459" to="5479" fromLane="0" toLane="0" via=":5004_1_0" dir="l" state="m"/>
    <connection from="-5479" to="5459" fromLane="0" toLane="0" via=":5004_2_0" dir="r" state="m"/>
    <connection from="-5479" to="-5005" fromLane="0" toLane="0" via=":5004_3_0" dir="l" state="m"/>
    <connection from="-5484" to="-5016" fromLane="0" toLane="0" via=":5015_2_0" dir="r" state="m"/>
    <connection from="-5484" to="5488" fromLane="0" toLane="0" via=":5015_3_0" dir="l" state="m"/>
    <connection from="-5488" to="5484" fromLane="0" toLane="0" via=":5015_4_0" dir="r" state="M"/>
    <connection from="-5488" to="-5016" fromLane="0" toLane="0" via=":5015_5_0" dir="s" state="M"/>
    <connection from="-5493" to="-3392" fromLane="0" toLane="0" via=":3391_0_0" dir="s" state="M"/>
    <connection from="-552" to="558" fromLane="0" toLane="0" via=":306_4_0" dir="r" state="M"/>
    <connection from="-552" to="-307" fromLane="0" toLane="0" via=":306_5_0" dir="s" state="M"/>
    <connection from="-558" to="-307" fromLane="0" toLane="0" via=":306_2_0" dir="r" state="m"/>
    <connection from="-558" to="552" fromLane="0" toLane="0" via=":306_3_0" dir="l" state="m"/>
    <connection from="-5608" to="-3982" fromLane="0" toLane="0" via=":3981_0_0" dir="s" state="M"/>
    <connection from="-5608" to="5345" fromLane="0" toLane="0" via=":3981_1_0" dir="l" state="m"/>
    <connection from="-5611" to="5615" fromLane="0" toLane="0" via=":5351_4_0" dir="r" state="m"/>
    <connection from="-5611" to="-5352" fromLane="0" toLane="0" via=":5351_5_0" dir="l" state="m"/>
    <connection from="-5615" to="-5352" fromLane="0" toLane="0" via=":5351_2_0" dir="s" state="M"/>
    <connection from="-5615" to="5611" fromLane="0" toLane="0" via=":5351_3_0" dir="l" state="m"/>
    <connection from="-5721" to="-5001" fromLane="0" toLane="0" via=":5000_2_0" dir="r" state="m"/>
    <connection from="-5721" to="5723" fromLane="0" toLane="0" via=":5000_3_0" dir="l" state="m"/>
    <connection from="-5723" to="5721" fromLane="0" toLane="0" via=":5000_4_0" dir="r" state="M"/>
    <connection from="-5723" to="-5001" fromLane="0" toLane="0" via=":5000_5_0" dir="s" state="M"/>
    <connection from="-5847" to="-4203" fromLane="0" toLane="0" via=":4202_0_0" dir="s" state="M"/>
    <connection from="-5847" to="-4647" fromLane="0" toLane="0" via=":4202_1_0" dir="l" state="m"/>
    <connection from="-5852" to="-3372" fromLane="0" toLane="0" via=":3371_1_0" dir="s" state="M"/>
    <connection from="-7" to="17" fromLane="0" toLane="0" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="o"/>
    <connection from="-7" to="3" fromLane="0" toLane="0" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="-7" to="5" fromLane="0" toLane="0" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-701" to="-422" fromLane="0" toLane="0" via=":421_2_0" dir="s" state="M"/>
    <connection from="-701" to="703" fromLane="0" toLane="0" via=":421_3_0" dir="l" state="m"/>
    <connection from="-703" to="701" fromLane="0" toLane="0" via=":421_4_0" dir="r" state="m"/>
    <connection from="-703" to="-422" fromLane="0" toLane="0" via=":421_5_0" dir="l" state="m"/>
    <connection from="-718" to="-703" fromLane="0" toLane="0" via=":702_6_0" tl="702" linkIndex="6" dir="r" state="O"/>
    <connection from="-718" to="719" fromLane="0" toLane="0" via=":702_7_0" tl="702" linkIndex="7" dir="s" state="O"/>
    <connection from="-718" to="735" fromLane="0" toLane="0" via=":702_8_0" tl="702" linkIndex="8" dir="l" state="o"/>
    <connection from="-719" to="735" fromLane="0" toLane="0" via=":702_0_0" tl="702" linkIndex="0" dir="r" state="O"/>
    <connection from="-719" to="718" fromLane="0" toLane="0" via=":702_1_0" tl="702" linkIndex="1" dir="s" state="O"/>
    <connection from="-719" to="-703" fromLane="0" toLane="0" via=":702_2_0" tl="702" linkIndex="2" dir="l" state="o"/>
    <connection from="-735" to="718" fromLane="0" toLane="0" via=":702_9_0" tl="702" linkIndex="9" dir="r" state="o"/>
    <connection from="-735" to="-703" fromLane="0" toLane="0" via=":702_10_0" tl="702" linkIndex="10" dir="s" state="o"/>
    <connection from="-735" to="719" fromLane="0" toLane="0" via=":702_11_0" tl="702" linkIndex="11" dir="l" state="o"/>
    <connection from="-749" to="927" fromLane="0" toLane="0" via=":700_4_0" dir="r" state="m"/>
    <connection from="-749" to="-701" fromLane="0" toLane="0" via=":700_5_0" dir="l" state="m"/>
    <connection from="-752" to="-749" fromLane="0" toLane="0" via=":717_4_0" dir="s" state="M"/>
    <connection from="-752" to="-718" fromLane="0" toLane="0" via=":717_5_0" dir="l" state="m"/>
    <connection from="-782" to="279" fromLane="0" toLane="0" via=":153_3_0" tl="153" linkIndex="3" dir="r" state="o"/>
    <connection from="-782" to="280" fromLane="0" toLane="0" via=":153_4_0" tl="153" linkIndex="4" dir="s" state="o"/>
    <connection from="-782" to="-154" fromLane="0" toLane="0" via=":153_5_0" tl="153" linkIndex="5" dir="l" state="o"/>
    <connection from="-793" to="-411" fromLane="0" toLane="0" via=":410_6_0" tl="410" linkIndex="6" dir="r" state="O"/>
    <connection from="-793" to="-436" fromLane="0" toLane="0" via=":410_7_0" tl="410" linkIndex="7" dir="s" state="O"/>
    <connection from="-793" to="1468" fromLane="0" toLane="0" via=":410_8_0" tl="410" linkIndex="8" dir="l" state="o"/>
    <connection from="-796" to="802" fromLane="0" toLane="0" via=":751_0_0" dir="r" state="m"/>
    <connection from="-796" to="-752" fromLane="0" toLane="0" via=":751_1_0" dir="l" state="m"/>
    <connection from="-802" to="-752" fromLane="0" toLane="0" via=":751_4_0" dir="s" state="M"/>
    <connection from="-802" to="796" fromLane="0" toLane="0" via=":751_5_0" dir="l" state="m"/>
    <connection from="-805" to="-796" fromLane="0" toLane="0" via=":734_4_0" dir="r" state="M"/>
    <connection from="-805" to="-735" fromLane="0" toLane="0" via=":734_5_0" dir="s" state="M"/>
    <connection from="-807" to="-719" fromLane="0" toLane="0" via=":425_4_0" dir="r" state="M"/>
    <connection from="-807" to="-426" fromLane="0" toLane="0" via=":425_5_0" dir="s" state="M"/>
    <connection from="-927" to="-701" fromLane="0" toLane="0" via=":700_2_0" dir="s" state="M"/>
    <connection from="-927" to="749" fromLane="0" toLane="0" via=":700_3_0" dir="l" state="m"/>
    <connection from="-928" to="968" fromLane="0" toLane="0" via=":801_0_0" tl="801" linkIndex="0" dir="r" state="O"/>
    <connection from="-928" to="934" fromLane="0" toLane="0" via=":801_1_0" tl="801" linkIndex="1" dir="s" state="O"/>
    <connection from="-928" to="-802" fromLane="0" toLane="0" via=":801_2_0" tl="801" linkIndex="2" dir="l" state="o"/>
    <connection from="-934" to="-802" fromLane="0" toLane="0" via=":801_6_0" tl="801" linkIndex="6" dir="r" state="O"/>
    <connection from="-934" to="928" fromLane="0" toLane="0" via=":801_7_0" tl="801" linkIndex="7" dir="s" state="O"/>
    <connection from="-934" to="968" fromLane="0" toLane="0" via=":801_8_0" tl="801" linkIndex="8" dir="l" state="o"/>
    <connection from="-968" to="934" fromLane="0" toLane="0" via=":801_9_0" tl="801" linkIndex="9" dir="r" state="o"/>
    <connection from="-968" to="-802" fromLane="0" toLane="0" via=":801_10_0" tl="801" linkIndex="10" dir="s" state="o"/>
    <connection from="-968" to="928" fromLane="0" toLane="0" via=":801_11_0" tl="801" linkIndex="11" dir="l" state="o"/>
    <connection from="-972" to="-152" fromLane="0" toLane="0" via=":151_0_0" dir="r" state="m"/>
    <connection from="-972" to="1449" fromLane="0" toLane="0" via=":151_1_0" dir="l" state="m"/>
    <connection from="-984" to="-28" fromLane="0" toLane="0" via=":27_0_0" dir="l" state="M"/>
    <connection from="1095" to="1607" fromLane="0" toLane="0" via=":1094_0_0" dir="l" state="M"/>
    <connection from="1105" to="1472" fromLane="0" toLane="0" via=":1104_0_0" dir="r" state="m"/>
    <connection from="1105" to="2777" fromLane="0" toLane="0" via=":1104_1_0" dir="l" state="m"/>
    <connection from="1111" to="2725" fromLane="0" toLane="0" via=":1110_4_0" dir="r" state="M"/>
    <connection from="1111" to="3137" fromLane="0" toLane="0" via=":1110_5_0" dir="s" state="M"/>
    <connection from="1222" to="-30" fromLane="0" toLane="0" via=":29_4_0" dir="r" state="M"/>
    <connection from="1222" to="2261" fromLane="0" toLane="0" via=":29_5_0" dir="s" state="M"/>
    <connection from="1230" to="-2500" fromLane="0" toLane="0" via=":1229_4_0" dir="r" state="M"/>
    <connection from="1230" to="3934" fromLane="0" toLane="0" via=":1229_5_0" dir="s" state="M"/>
    <connection from="144" to="-159" fromLane="0" toLane="0" via=":143_2_0" dir="r" state="m"/>
    <connection from="144" to="174" fromLane="0" toLane="0" via=":143_3_0" dir="l" state="m"/>
    <connection from="1449" to="3883" fromLane="0" toLane="0" via=":1448_4_0" dir="s" state="M"/>
    <connection from="1449" to="1488" fromLane="0" toLane="0" via=":1448_5_0" dir="l" state="m"/>
    <connection from="1454" to="-1488" fromLane="0" toLane="0" via=":1453_4_0" dir="r" state="M"/>
    <connection from="1454" to="1725" fromLane="0" toLane="0" via=":1453_5_0" dir="s" state="M"/>
    <connection from="1468" to="1504" fromLane="0" toLane="0" via=":1467_0_0" dir="s" state="M"/>
    <connection from="1468" to="1502" fromLane="0" toLane="0" via=":1467_1_0" dir="l" state="m"/>
    <connection from="1472" to="-1607" fromLane="0" toLane="0" via=":1471_3_0" tl="1471" linkIndex="3" dir="r" state="o"/>
    <connection from="1472" to="1612" fromLane="0" toLane="0" via=":1471_4_0" tl="1471" linkIndex="4" dir="s" state="o"/>
    <connection from="1472" to="1610" fromLane="0" toLane="0" via=":1471_5_0" tl="1471" linkIndex="5" dir="l" state="o"/>
    <connection from="1485" to="2993" fromLane="0" toLane="0" via=":1484_6_0" tl="1484" linkIndex="6" dir="r" state="O"/>
    <connection from="1485" to="-1502" fromLane="0" toLane="0" via=":1484_7_0" tl="1484" linkIndex="7" dir="s" state="O"/>
    <connection from="1485" to="3402" fromLane="0" toLane="0" via=":1484_8_0" tl="1484" linkIndex="8" dir="l" state="o"/>
    <connection from="1488" to="1725" fromLane="0" toLane="0" via=":1453_2_0" dir="r" state="m"/>
    <connection from="1488" to="-1454" fromLane="0" toLane="0" via=":1453_3_0" dir="l" state="m"/>
    <connection from="1502" to="3402" fromLane="0" toLane="0" via=":1484_0_0" tl="1484" linkIndex="0" dir="r" state="O"/>
    <connection from="1502" to="-1485" fromLane="0" toLane="0" via=":1484_1_0" tl="1484" linkIndex="1" dir="s" state="O"/>
    <connection from="1502" to="2993" fromLane="0" toLane="0" via=":1484_2_0" tl="1484" linkIndex="2" dir="l" state="o"/>
    <connection from="1504" to="-2367" fromLane="0" toLane="0" via=":1503_3_0" tl="1503" linkIndex="3" dir="r" state="o"/>
    <connection from="1504" to="4644" fromLane="0" toLane="0" via=":1503_4_0" tl="1503" linkIndex="4" dir="s" state="o"/>
    <connection from="1504" to="-3404" fromLane="0" toLane="0" via=":1503_5_0" tl="1503" linkIndex="5" dir="l" state="o"/>
    <connection from="152" to="1449" fromLane="0" toLane="0" via=":151_4_0" dir="s" state="M"/>
    <connection from="152" to="972" fromLane="0" toLane="0" via=":151_5_0" dir="l" state="m"/>
    <connection from="154" to="782" fromLane="0" toLane="0" via=":153_6_0" tl="153" linkIndex="6" dir="r" state="O"/>
    <connection from="154" to="279" fromLane="0" toLane="0" via=":153_7_0" tl="153" linkIndex="7" dir="s" state="O"/>
    <connection from="154" to="280" fromLane="0" toLane="0" via=":153_8_0" tl="153" linkIndex="8" dir="l" state="o"/>
    <connection from="159" to="174" fromLane="0" toLane="0" via=":143_0_0" dir="s" state="M"/>
    <connection from="159" to="-144" fromLane="0" toLane="0" via=":143_1_0" dir="l" state="m"/>
    <connection from="1607" to="1612" fromLane="0" toLane="0" via=":1471_0_0" tl="1471" linkIndex="0" dir="r" state="O"/>
    <connection from="1607" to="1610" fromLane="0" toLane="0" via=":1471_1_0" tl="1471" linkIndex="1" dir="s" state="O"/>
    <connection from="1607" to="-1472" fromLane="0" toLane="0" via=":1471_2_0" tl="1471" linkIndex="2" dir="l" state="o"/>
    <connection from="1610" to="2751" fromLane="0" toLane="0" via=":1609_0_0" dir="r" state="m"/>
    <connection from="1610" to="-3129" fromLane="0" toLane="0" via=":1609_1_0" dir="l" state="m"/>
    <connection from="1612" to="1942" fromLane="0" toLane="0" via=":1611_0_0" dir="r" state="M"/>
    <connection from="1612" to="2619" fromLane="0" toLane="0" via=":1611_1_0" dir="l" state="m"/>
    <connection from="17" to="426" fromLane="0" toLane="0" via=":16_0_0" tl="16" linkIndex="0" dir="r" state="O"/>
    <connection from="17" to="422" fromLane="0" toLane="0" via=":16_1_0" tl="16" linkIndex="1" dir="s" state="O"/>
    <connection from="17" to="412" fromLane="0" toLane="0" via=":16_2_0" tl="16" linkIndex="2" dir="l" state="o"/>
    <connection from="1725" to="3508" fromLane="0" toLane="0" via=":1724_4_0" dir="r" state="m"/>
    <connection from="1725" to="3512" fromLane="0" toLane="0" via=":1724_5_0" dir="l" state="m"/>
    <connection from="1733" to="2264" fromLane="0" toLane="0" via=":1732_2_0" dir="s" state="M"/>
    <connection from="1733" to="-2261" fromLane="0" toLane="0" via=":1732_3_0" dir="l" state="m"/>
    <connection from="174" to="290" fromLane="0" toLane="0" via=":173_2_0" dir="r" state="m"/>
    <connection from="174" to="436" fromLane="0" toLane="0" via=":173_3_0" dir="l" state="m"/>
    <connection from="1942" to="-934" fromLane="0" toLane="0" via=":933_2_0" dir="r" state="M"/>
    <connection from="1942" to="2882" fromLane="0" toLane="0" via=":933_3_0" dir="l" state="m"/>
    <connection from="1951" to="3248" fromLane="0" toLane="0" via=":1950_2_0" dir="r" state="m"/>
    <connection from="1951" to="-2483" fromLane="0" toLane="0" via=":1950_3_0" dir="l" state="m"/>
    <connection from="22" to="40" fromLane="0" toLane="0" via=":21_6_0" tl="21" linkIndex="6" dir="r" state="O"/>
    <connection from="22" to="30" fromLane="0" toLane="0" via=":21_7_0" tl="21" linkIndex="7" dir="s" state="O"/>
    <connection from="22" to="28" fromLane="0" toLane="0" via=":21_8_0" tl="21" linkIndex="8" dir="l" state="o"/>
    <connection from="2261" to="-1733" fromLane="0" toLane="0" via=":1732_4_0" dir="r" state="m"/>
    <connection from="2261" to="2264" fromLane="0" toLane="0" via=":1732_5_0" dir="l" state="m"/>
    <connection from="2264" to="-4781" fromLane="0" toLane="0" via=":2263_2_0" dir="s" state="M"/>
    <connection from="2264" to="2500" fromLane="0" toLane="0" via=":2263_3_0" dir="l" state="m"/>
    <connection from="2367" to="4644" fromLane="0" toLane="0" via=":1503_0_0" tl="1503" linkIndex="0" dir="r" state="O"/>
    <connection from="2367" to="-3404" fromLane="0" toLane="0" via=":1503_1_0" tl="1503" linkIndex="1" dir="s" state="O"/>
    <connection from="2367" to="-1504" fromLane="0" toLane="0" via=":1503_2_0" tl="1503" linkIndex="2" dir="l" state="o"/>
    <connection from="2373" to="2506" fromLane="0" toLane="0" via=":2372_0_0" dir="s" state="M"/>
    <connection from="2373" to="2510" fromLane="0" toLane="0" via=":2372_1_0" dir="l" state="m"/>
    <connection from="2483" to="-1951" fromLane="0" toLane="0" via=":1950_4_0" dir="r" state="M"/>
    <connection from="2483" to="3248" fromLane="0" toLane="0" via=":1950_5_0" dir="s" state="M"/>
    <connection from="2496" to="3514" fromLane="0" toLane="0" via=":2495_4_0" dir="r" state="M"/>
    <connection from="2496" to="-3919" fromLane="0" toLane="0" via=":2495_5_0" dir="s" state="M"/>
    <connection from="2500" to="3934" fromLane="0" toLane="0" via=":1229_2_0" dir="r" state="m"/>
    <connection from="2500" to="-1230" fromLane="0" toLane="0" via=":1229_3_0" dir="l" state="m"/>
    <connection from="2506" to="2745" fromLane="0" toLane="0" via=":2505_0_0" dir="s" state="M"/>
    <connection from="2510" to="4892" fromLane="0" toLane="0" via=":2509_0_0" dir="r" state="M"/>
    <connection from="2619" to="2776" fromLane="0" toLane="0" via=":2618_0_0" dir="s" state="M"/>
    <connection from="2619" to="-2751" fromLane="0" toLane="0" via=":2618_1_0" dir="l" state="m"/>
    <connection from="2725" to="-2777" fromLane="0" toLane="0" via=":2724_0_0" dir="r" state="M"/>
    <connection from="2725" to="2779" fromLane="0" toLane="0" via=":2724_1_0" dir="s" state="M"/>
    <connection from="2731" to="2889" fromLane="0" toLane="0" via=":2730_0_0" dir="s" state="M"/>
    <connection from="2731" to="-2882" fromLane="0" toLane="0" via=":2730_1_0" dir="l" state="m"/>
    <connection from="2745" to="3018" fromLane="0" toLane="0" via=":2744_0_0" dir="s" state="M"/>
    <connection from="2745" to="3008" fromLane="0" toLane="0" via=":2744_1_0" dir="l" state="m"/>
    <connection from="2751" to="-2619" fromLane="0" toLane="0" via=":2618_2_0" dir="r" state="m"/>
    <connection from="2751" to="2776" fromLane="0" toLane="0" via=":2618_3_0" dir="l" state="m"/>
    <connection from="2776" to="3675" fromLane="0" toLane="0" via=":2775_0_0" tl="2775" linkIndex="0" dir="r" state="O"/>
    <connection from="2776" to="3655" fromLane="0" toLane="0" via=":2775_1_0" tl="2775" linkIndex="1" dir="s" state="O"/>
    <connection from="2776" to="3657" fromLane="0" toLane="0" via=":2775_2_0" tl="2775" linkIndex="2" dir="l" state="o"/>
    <connection from="2777" to="2779" fromLane="0" toLane="0" via=":2724_4_0" dir="r" state="m"/>
    <connection from="2777" to="-2725" fromLane="0" toLane="0" via=":2724_5_0" dir="l" state="m"/>
    <connection from="2779" to="3129" fromLane="0" toLane="0" via=":2778_0_0" dir="r" state="m"/>
    <connection from="2779" to="3128" fromLane="0" toLane="0" via=":2778_1_0" dir="l" state="m"/>
    <connection from="279" to="3899" fromLane="0" toLane="0" via=":39_6_0" tl="39" linkIndex="6" dir="r" state="O"/>
    <connection from="279" to="1733" fromLane="0" toLane="0" via=":39_7_0" tl="39" linkIndex="7" dir="s" state="O"/>
    <connection from="279" to="-40" fromLane="0" toLane="0" via=":39_8_0" tl="39" linkIndex="8" dir="l" state="o"/>
    <connection from="28" to="984" fromLane="0" toLane="0" via=":27_1_0" dir="r" state="M"/>
    <connection from="280" to="22" fromLane="0" toLane="0" via=":4_3_0" tl="4" linkIndex="3" dir="r" state="o"/>
    <connection from="280" to="159" fromLane="0" toLane="0" via=":4_4_0" tl="4" linkIndex="4" dir="s" state="o"/>
    <connection from="280" to="-5" fromLane="0" toLane="0" via=":4_5_0" tl="4" linkIndex="5" dir="l" state="o"/>
    <connection from="2882" to="-2731" fromLane="0" toLane="0" via=":2730_2_0" dir="r" state="m"/>
    <connection from="2882" to="2889" fromLane="0" toLane="0" via=":2730_3_0" dir="l" state="m"/>
    <connection from="2889" to="3960" fromLane="0" toLane="0" via=":2888_0_0" dir="s" state="M"/>
    <connection from="290" to="305" fromLane="0" toLane="0" via=":289_2_0" dir="r" state="m"/>
    <connection from="290" to="307" fromLane="0" toLane="0" via=":289_3_0" dir="l" state="m"/>
    <connection from="299" to="-412" fromLane="0" toLane="0" via=":298_0_0" dir="r" state="m"/>
    <connection from="299" to="2496" fromLane="0" toLane="0" via=":298_1_0" dir="l" state="m"/>
    <connection from="3" to="299" fromLane="0" toLane="0" via=":2_9_0" tl="2" linkIndex="9" dir="r" state="o"/>
    <connection from="3" to="152" fromLane="0" toLane="0" via=":2_10_0" tl="2" linkIndex="10" dir="s" state="o"/>
    <connection from="3" to="154" fromLane="0" toLane="0" via=":2_11_0" tl="2" linkIndex="11" dir="l" state="o"/>
    <connection from="30" to="2261" fromLane="0" toLane="0" via=":29_2_0" dir="r" state="m"/>
    <connection from="30" to="-1222" fromLane="0" toLane="0" via=":29_3_0" dir="l" state="m"/>
    <connection from="3008" to="3538" fromLane="0" toLane="0" via=":3007_0_0" dir="s" state="M"/>
    <connection from="3008" to="3532" fromLane="0" toLane="0" via=":3007_1_0" dir="l" state="m"/>
    <connection from="3018" to="3540" fromLane="0" toLane="0" via=":3017_0_0" dir="s" state="M"/>
    <connection from="3018" to="3546" fromLane="0" toLane="0" via=":3017_1_0" dir="l" state="m"/>
    <connection from="307" to="552" fromLane="0" toLane="0" via=":306_0_0" dir="s" state="M"/>
    <connection from="307" to="558" fromLane="0" toLane="0" via=":306_1_0" dir="l" state="m"/>
    <connection from="3128" to="3372" fromLane="0" toLane="0" via=":3127_9_0" tl="3127" linkIndex="9" dir="r" state="o"/>
    <connection from="3128" to="3392" fromLane="0" toLane="0" via=":3127_10_0" tl="3127" linkIndex="10" dir="s" state="o"/>
    <connection from="3128" to="3366" fromLane="0" toLane="0" via=":3127_11_0" tl="3127" linkIndex="11" dir="l" state="o"/>
    <connection from="3129" to="-1610" fromLane="0" toLane="0" via=":1609_2_0" dir="r" state="M"/>
    <connection from="3129" to="2751" fromLane="0" toLane="0" via=":1609_3_0" dir="s" state="M"/>
    <connection from="3137" to="-3366" fromLane="0" toLane="0" via=":3136_4_0" dir="r" state="m"/>
    <connection from="3137" to="3398" fromLane="0" toLane="0" via=":3136_5_0" dir="l" state="m"/>
    <connection from="3248" to="-3402" fromLane="0" toLane="0" via=":3247_4_0" dir="r" state="M"/>
    <connection from="3248" to="3404" fromLane="0" toLane="0" via=":3247_5_0" dir="s" state="M"/>
    <connection from="3366" to="3398" fromLane="0" toLane="0" via=":3136_2_0" dir="s" state="M"/>
    <connection from="3366" to="-3137" fromLane="0" toLane="0" via=":3136_3_0" dir="l" state="m"/>
    <connection from="3372" to="5852" fromLane="0" toLane="0" via=":3371_0_0" dir="s" state="M"/>
    <connection from="3392" to="5493" fromLane="0" toLane="0" via=":3391_1_0" dir="s" state="M"/>
    <connection from="3398" to="-3514" fromLane="0" toLane="0" via=":3397_1_0" dir="s" state="M"/>
    <connection from="3402" to="3404" fromLane="0" toLane="0" via=":3247_2_0" dir="r" state="m"/>
    <connection from="3402" to="-3248" fromLane="0" toLane="0" via=":3247_3_0" dir="l" state="m"/>
    <connection from="3404" to="-1504" fromLane="0" toLane="0" via=":1503_6_0" tl="1503" linkIndex="6" dir="r" state="O"/>
    <connection from="3404" to="-2367" fromLane="0" toLane="0" via=":1503_7_0" tl="1503" linkIndex="7" dir="s" state="O"/>
    <connection from="3404" to="4644" fromLane="0" toLane="0" via=":1503_8_0" tl="1503" linkIndex="8" dir="l" state="o"/>
    <connection from="3508" to="-3883" fromLane="0" toLane="0" via=":3507_0_0" dir="r" state="M"/>
    <connection from="3508" to="3888" fromLane="0" toLane="0" via=":3507_1_0" dir="s" state="M"/>
    <connection from="3512" to="3892" fromLane="0" toLane="0" via=":3511_2_0" dir="s" state="M"/>
    <connection from="3512" to="3890" fromLane="0" toLane="0" via=":3511_3_0" dir="l" state="m"/>
    <connection from="3514" to="-3398" fromLane="0" toLane="0" via=":3397_0_0" dir="s" state="M"/>
    <connection from="3532" to="5352" fromLane="0" toLane="0" via=":3531_4_0" dir="r" state="M"/>
    <connection from="3532" to="-4892" fromLane="0" toLane="0" via=":3531_5_0" dir="s" state="M"/>
    <connection from="3538" to="-5611" fromLane="0" toLane="0" via=":3537_0_0" dir="l" state="M"/>
    <connection from="3655" to="4646" fromLane="0" toLane="0" via=":3654_0_0" dir="s" state="M"/>
    <connection from="3655" to="3946" fromLane="0" toLane="0" via=":3654_1_0" dir="l" state="m"/>
    <connection from="3657" to="3910" fromLane="0" toLane="0" via=":3656_4_0" dir="r" state="M"/>
    <connection from="3657" to="4203" fromLane="0" toLane="0" via=":3656_5_0" dir="s" state="M"/>
    <connection from="3675" to="4204" fromLane="0" toLane="0" via=":3674_0_0" dir="r" state="M"/>
    <connection from="3675" to="4206" fromLane="0" toLane="0" via=":3674_1_0" dir="l" state="m"/>
    <connection from="3883" to="3888" fromLane="0" toLane="0" via=":3507_4_0" dir="r" state="m"/>
    <connection from="3883" to="-3508" fromLane="0" toLane="0" via=":3507_5_0" dir="l" state="m"/>
    <connection from="3888" to="3919" fromLane="0" toLane="0" via=":3887_0_0" tl="3887" linkIndex="0" dir="r" state="O"/>
    <connection from="3888" to="3927" fromLane="0" toLane="0" via=":3887_1_0" tl="3887" linkIndex="1" dir="s" state="O"/>
    <connection from="3888" to="4523" fromLane="0" toLane="0" via=":3887_2_0" tl="3887" linkIndex="2" dir="l" state="o"/>
    <connection from="3890" to="5228" fromLane="0" toLane="0" via=":3889_2_0" dir="r" state="M"/>
    <connection from="3890" to="-3899" fromLane="0" toLane="0" via=":3889_3_0" dir="s" state="M"/>
    <connection from="3892" to="4775" fromLane="0" toLane="0" via=":3891_0_0" dir="l" state="M"/>
    <connection from="3899" to="-3890" fromLane="0" toLane="0" via=":3889_4_0" dir="s" state="M"/>
    <connection from="3899" to="5228" fromLane="0" toLane="0" via=":3889_5_0" dir="l" state="m"/>
    <connection from="3910" to="-3946" fromLane="0" toLane="0" via=":3909_0_0" dir="r" state="m"/>
    <connection from="3910" to="3953" fromLane="0" toLane="0" via=":3909_1_0" dir="l" state="m"/>
    <connection from="3919" to="-2496" fromLane="0" toLane="0" via=":2495_0_0" dir="s" state="M"/>
    <connection from="3919" to="3514" fromLane="0" toLane="0" via=":2495_1_0" dir="l" state="m"/>
    <connection from="3927" to="3967" fromLane="0" toLane="0" via=":3926_0_0" tl="3926" linkIndex="0" dir="r" state="O"/>
    <connection from="3927" to="3969" fromLane="0" toLane="0" via=":3926_1_0" tl="3926" linkIndex="1" dir="s" state="O"/>
    <connection from="3927" to="3971" fromLane="0" toLane="0" via=":3926_2_0" tl="3926" linkIndex="2" dir="l" state="o"/>
    <connection from="3934" to="3986" fromLane="0" toLane="0" via=":3933_6_0" tl="3933" linkIndex="6" dir="r" state="O"/>
    <connection from="3934" to="3982" fromLane="0" toLane="0" via=":3933_7_0" tl="3933" linkIndex="7" dir="s" state="O"/>
    <connection from="3934" to="3980" fromLane="0" toLane="0" via=":3933_8_0" tl="3933" linkIndex="8" dir="l" state="o"/>
    <connection from="3946" to="3953" fromLane="0" toLane="0" via=":3909_4_0" dir="s" state="M"/>
    <connection from="3946" to="-3910" fromLane="0" toLane="0" via=":3909_5_0" dir="l" state="m"/>
    <connection from="3953" to="4651" fromLane="0" toLane="0" via=":3952_9_0" tl="3952" linkIndex="9" dir="r" state="o"/>
    <connection from="3953" to="4659" fromLane="0" toLane="0" via=":3952_10_0" tl="3952" linkIndex="10" dir="s" state="o"/>
    <connection from="3953" to="4647" fromLane="0" toLane="0" via=":3952_11_0" tl="3952" linkIndex="11" dir="l" state="o"/>
    <connection from="3960" to="-4204" fromLane="0" toLane="0" via=":3959_0_0" dir="l" state="M"/>
    <connection from="3969" to="5224" fromLane="0" toLane="0" via=":3968_0_0" dir="r" state="M"/>
    <connection from="3971" to="4769" fromLane="0" toLane="0" via=":3970_1_0" dir="l" state="M"/>
    <connection from="3982" to="5345" fromLane="0" toLane="0" via=":3981_4_0" dir="r" state="M"/>
    <connection from="3982" to="5608" fromLane="0" toLane="0" via=":3981_5_0" dir="s" state="M"/>
    <connection from="3986" to="4533" fromLane="0" toLane="0" via=":3985_1_0" dir="s" state="M"/>
    <connection from="40" to="-279" fromLane="0" toLane="0" via=":39_9_0" tl="39" linkIndex="9" dir="r" state="o"/>
    <connection from="40" to="3899" fromLane="0" toLane="0" via=":39_10_0" tl="39" linkIndex="10" dir="s" state="o"/>
    <connection from="40" to="1733" fromLane="0" toLane="0" via=":39_11_0" tl="39" linkIndex="11" dir="l" state="o"/>
    <connection from="411" to="-436" fromLane="0" toLane="0" via=":410_3_0" tl="410" linkIndex="3" dir="r" state="o"/>
    <connection from="411" to="1468" fromLane="0" toLane="0" via=":410_4_0" tl="410" linkIndex="4" dir="s" state="o"/>
    <connection from="411" to="793" fromLane="0" toLane="0" via=":410_5_0" tl="410" linkIndex="5" dir="l" state="o"/>
    <connection from="412" to="2496" fromLane="0" toLane="0" via=":298_4_0" dir="s" state="M"/>
    <connection from="412" to="-299" fromLane="0" toLane="0" via=":298_5_0" dir="l" state="m"/>
    <connection from="4203" to="-4647" fromLane="0" toLane="0" via=":4202_4_0" dir="r" state="M"/>
    <connection from="4203" to="5847" fromLane="0" toLane="0" via=":4202_5_0" dir="s" state="M"/>
    <connection from="4204" to="-3960" fromLane="0" toLane="0" via=":3959_1_0" dir="r" state="M"/>
    <connection from="4206" to="5016" fromLane="0" toLane="0" via=":4205_0_0" dir="r" state="M"/>
    <connection from="422" to="703" fromLane="0" toLane="0" via=":421_0_0" dir="r" state="M"/>
    <connection from="422" to="701" fromLane="0" toLane="0" via=":421_1_0" dir="s" state="M"/>
    <connection from="426" to="807" fromLane="0" toLane="0" via=":425_0_0" dir="s" state="M"/>
    <connection from="426" to="-719" fromLane="0" toLane="0" via=":425_1_0" dir="l" state="m"/>
    <connection from="436" to="1468" fromLane="0" toLane="0" via=":410_0_0" tl="410" linkIndex="0" dir="r" state="O"/>
    <connection from="436" to="793" fromLane="0" toLane="0" via=":410_1_0" tl="410" linkIndex="1" dir="s" state="O"/>
    <connection from="436" to="-411" fromLane="0" toLane="0" via=":410_2_0" tl="410" linkIndex="2" dir="l" state="o"/>
    <connection from="4523" to="-4769" fromLane="0" toLane="0" via=":4522_4_0" dir="r" state="M"/>
    <connection from="4523" to="4772" fromLane="0" toLane="0" via=":4522_5_0" dir="s" state="M"/>
    <connection from="4533" to="4781" fromLane="0" toLane="0" via=":4532_4_0" dir="r" state="m"/>
    <connection from="4533" to="4785" fromLane="0" toLane="0" via=":4532_5_0" dir="l" state="m"/>
    <connection from="4646" to="5001" fromLane="0" toLane="0" via=":4645_0_0" dir="s" state="M"/>
    <connection from="4646" to="5005" fromLane="0" toLane="0" via=":4645_1_0" dir="l" state="m"/>
    <connection from="4647" to="5847" fromLane="0" toLane="0" via=":4202_2_0" dir="r" state="m"/>
    <connection from="4647" to="-4203" fromLane="0" toLane="0" via=":4202_3_0" dir="l" state="m"/>
    <connection from="4651" to="-5459" fromLane="0" toLane="0" via=":4650_0_0" dir="r" state="M"/>
    <connection from="4769" to="4772" fromLane="0" toLane="0" via=":4522_2_0" dir="r" state="m"/>
    <connection from="4769" to="-4523" fromLane="0" toLane="0" via=":4522_3_0" dir="l" state="m"/>
    <connection from="4775" to="5239" fromLane="0" toLane="0" via=":4774_2_0" dir="r" state="m"/>
    <connection from="4775" to="-5228" fromLane="0" toLane="0" via=":4774_3_0" dir="l" state="m"/>
    <connection from="4781" to="2500" fromLane="0" toLane="0" via=":2263_0_0" dir="r" state="M"/>
    <connection from="4781" to="-2264" fromLane="0" toLane="0" via=":2263_1_0" dir="s" state="M"/>
    <connection from="4785" to="-5345" fromLane="0" toLane="0" via=":4784_0_0" dir="l" state="M"/>
    <connection from="4892" to="-3532" fromLane="0" toLane="0" via=":3531_0_0" dir="s" state="M"/>
    <connection from="4892" to="5352" fromLane="0" toLane="0" via=":3531_1_0" dir="l" state="m"/>
    <connection from="5" to="-280" fromLane="0" toLane="0" via=":4_6_0" tl="4" linkIndex="6" dir="r" state="O"/>
    <connection from="5" to="22" fromLane="0" toLane="0" via=":4_7_0" tl="4" linkIndex="7" dir="s" state="O"/>
    <connection from="5" to="159" fromLane="0" toLane="0" via=":4_8_0" tl="4" linkIndex="8" dir="l" state="o"/>
    <connection from="5001" to="5723" fromLane="0" toLane="0" via=":5000_0_0" dir="s" state="M"/>
    <connection from="5001" to="5721" fromLane="0" toLane="0" via=":5000_1_0" dir="l" state="m"/>
    <connection from="5005" to="5479" fromLane="0" toLane="0" via=":5004_4_0" dir="r" state="M"/>
    <connection from="5005" to="5459" fromLane="0" toLane="0" via=":5004_5_0" dir="s" state="M"/>
    <connection from="5016" to="5488" fromLane="0" toLane="0" via=":5015_0_0" dir="s" state="M"/>
    <connection from="5016" to="5484" fromLane="0" toLane="0" via=":5015_1_0" dir="l" state="m"/>
    <connection from="5228" to="-4775" fromLane="0" toLane="0" via=":4774_4_0" dir="r" state="M"/>
    <connection from="5228" to="5239" fromLane="0" toLane="0" via=":4774_5_0" dir="s" state="M"/>
    <connection from="5345" to="-4785" fromLane="0" toLane="0" via=":4784_1_0" dir="r" state="M"/>
    <connection from="5352" to="5611" fromLane="0" toLane="0" via=":5351_0_0" dir="r" state="M"/>
    <connection from="5352" to="5615" fromLane="0" toLane="0" via=":5351_1_0" dir="s" state="M"/>
    <connection from="5459" to="-4651" fromLane="0" toLane="0" via=":4650_1_0" dir="l" state="M"/>
    <connection from="5479" to="-5721" fromLane="0" toLane="0" via=":5478_0_0" dir="r" state="M"/>
    <connection from="552" to="2373" fromLane="0" toLane="0" via=":551_0_0" dir="s" state="M"/>
    <connection from="552" to="2367" fromLane="0" toLane="0" via=":551_1_0" dir="l" state="m"/>
    <connection from="5611" to="-3538" fromLane="0" toLane="0" via=":3537_1_0" dir="r" state="M"/>
    <connection from="5721" to="-5479" fromLane="0" toLane="0" via=":5478_1_0" dir="l" state="M"/>
    <connection from="7" to="144" fromLane="0" toLane="0" via=":6_2_0" dir="r" state="M"/>
    <connection from="7" to="411" fromLane="0" toLane="0" via=":6_3_0" dir="s" state="M"/>
    <connection from="701" to="749" fromLane="0" toLane="0" via=":700_0_0" dir="r" state="M"/>
    <connection from="701" to="927" fromLane="0" toLane="0" via=":700_1_0" dir="s" state="M"/>
    <connection from="703" to="719" fromLane="0" toLane="0" via=":702_3_0" tl="702" linkIndex="3" dir="r" state="o"/>
    <connection from="703" to="735" fromLane="0" toLane="0" via=":702_4_0" tl="702" linkIndex="4" dir="s" state="o"/>
    <connection from="703" to="718" fromLane="0" toLane="0" via=":702_5_0" tl="702" linkIndex="5" dir="l" state="o"/>
    <connection from="718" to="752" fromLane="0" toLane="0" via=":717_0_0" dir="r" state="m"/>
    <connection from="718" to="-749" fromLane="0" toLane="0" via=":717_1_0" dir="l" state="m"/>
    <connection from="719" to="-426" fromLane="0" toLane="0" via=":425_2_0" dir="r" state="m"/>
    <connection from="719" to="807" fromLane="0" toLane="0" via=":425_3_0" dir="l" state="m"/>
    <connection from="735" to="805" fromLane="0" toLane="0" via=":734_0_0" dir="s" state="M"/>
    <connection from="735" to="-796" fromLane="0" toLane="0" via=":734_1_0" dir="l" state="m"/>
    <connection from="749" to="-718" fromLane="0" toLane="0" via=":717_2_0" dir="r" state="M"/>
    <connection from="749" to="752" fromLane="0" toLane="0" via=":717_3_0" dir="s" state="M"/>
    <connection from="752" to="796" fromLane="0" toLane="0" via=":751_2_0" dir="r" state="M"/>
    <connection from="752" to="802" fromLane="0" toLane="0" via=":751_3_0" dir="s" state="M"/>
    <connection from="782" to="-972" fromLane="0" toLane="0" via=":781_4_0" dir="r" state="M"/>
    <connection from="782" to="1454" fromLane="0" toLane="0" via=":781_5_0" dir="s" state="M"/>
    <connection from="793" to="-807" fromLane="0" toLane="0" via=":792_0_0" dir="l" state="M"/>
    <connection from="796" to="-735" fromLane="0" toLane="0" via=":734_2_0" dir="r" state="m"/>
    <connection from="796" to="805" fromLane="0" toLane="0" via=":734_3_0" dir="l" state="m"/>
    <connection from="802" to="928" fromLane="0" toLane="0" via=":801_3_0" tl="801" linkIndex="3" dir="r" state="o"/>
    <connection from="802" to="968" fromLane="0" toLane="0" via=":801_4_0" tl="801" linkIndex="4" dir="s" state="o"/>
    <connection from="802" to="934" fromLane="0" toLane="0" via=":801_5_0" tl="801" linkIndex="5" dir="l" state="o"/>
    <connection from="805" to="1485" fromLane="0" toLane="0" via=":804_3_0" tl="804" linkIndex="3" dir="r" state="o"/>
    <connection from="805" to="1951" fromLane="0" toLane="0" via=":804_4_0" tl="804" linkIndex="4" dir="s" state="o"/>
    <connection from="805" to="-928" fromLane="0" toLane="0" via=":804_5_0" tl="804" linkIndex="5" dir="l" state="o"/>
    <connection from="807" to="-793" fromLane="0" toLane="0" via=":792_1_0" dir="r" state="M"/>
    <connection from="927" to="1095" fromLane="0" toLane="0" via=":926_0_0" tl="926" linkIndex="0" dir="r" state="O"/>
    <connection from="927" to="1105" fromLane="0" toLane="0" via=":926_1_0" tl="926" linkIndex="1" dir="s" state="O"/>
    <connection from="927" to="1111" fromLane="0" toLane="0" via=":926_2_0" tl="926" linkIndex="2" dir="l" state="o"/>
    <connection from="928" to="-805" fromLane="0" toLane="0" via=":804_6_0" tl="804" linkIndex="6" dir="r" state="O"/>
    <connection from="928" to="1485" fromLane="0" toLane="0" via=":804_7_0" tl="804" linkIndex="7" dir="s" state="O"/>
    <connection from="928" to="1951" fromLane="0" toLane="0" via=":804_8_0" tl="804" linkIndex="8" dir="l" state="o"/>
    <connection from="934" to="2882" fromLane="0" toLane="0" via=":933_0_0" dir="r" state="M"/>
    <connection from="934" to="-1942" fromLane="0" toLane="0" via=":933_1_0" dir="l" state="M"/>
    <connection from="968" to="2483" fromLane="0" toLane="0" via=":967_2_0" dir="r" state="m"/>
    <connection from="968" to="2731" fromLane="0" toLane="0" via=":967_3_0" dir="l" state="m"/>
    <connection from="972" to="1454" fromLane="0" toLane="0" via=":781_2_0" dir="r" state="m"/>
    <connection from="972" to="-782" fromLane="0" toLane="0" via=":781_3_0" dir="l" state="m"/>
    <connection from="984" to="1222" fromLane="0" toLane="0" via=":983_4_0" dir="r" state="M"/>
    <connection from="984" to="1230" fromLane="0" toLane="0" via=":983_5_0" dir="s" state="M"/>

    <connection from=":1_0" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_2" to="3" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from=":1_12" to="3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="17" fromLane="0" toLane="0" via=":1_13_0" dir="l" state="m"/>
    <connection from=":1_13" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_8" to="7" fromLane="0" toLane="0" via=":1_14_0" dir="l" state="m"/>
    <connection from=":1_14" to="7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_9" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="5" fromLane="0" toLane="0" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1094_0" to="1607" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1094_1" to="-1095" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_0" to="1472" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_1" to="2777" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1104_2" to="-1105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1104_3" to="1472" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_4" to="2777" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1104_5" to="-1105" fromLane="0" toLane="0" via=":1104_6_0" dir="l" state="m"/>
    <connection from=":1104_6" to="-1105" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1110_0" to="-1111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110_1" to="2725" fromLane="0" toLane="0" via=":1110_6_0" dir="l" state="m"/>
    <connection from=":1110_6" to="2725" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1110_2" to="3137" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1110_3" to="-1111" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1110_4" to="2725" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1110_5" to="3137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1229_0" to="-1230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1229_1" to="-2500" fromLane="0" toLane="0" via=":1229_6_0" dir="l" state="m"/>
    <connection from=":1229_6" to="-2500" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1229_2" to="3934" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1229_3" to="-1230" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1229_4" to="-2500" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1229_5" to="3934" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_0" to="174" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_1" to="-144" fromLane="0" toLane="0" via=":143_6_0" dir="l" state="m"/>
    <connection from=":143_6" to="-144" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":143_2" to="-159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":143_3" to="174" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":143_4" to="-144" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":143_5" to="-159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1448_0" to="-1449" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1448_1" to="3883" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1448_2" to="1488" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1448_3" to="-1449" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1448_4" to="3883" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1448_5" to="1488" fromLane="0" toLane="0" via=":1448_6_0" dir="l" state="m"/>
    <connection from=":1448_6" to="1488" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1453_0" to="-1454" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1453_1" to="-1488" fromLane="0" toLane="0" via=":1453_6_0" dir="l" state="m"/>
    <connection from=":1453_6" to="-1488" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1453_2" to="1725" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1453_3" to="-1454" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1453_4" to="-1488" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1453_5" to="1725" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1467_0" to="1504" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1467_1" to="1502" fromLane="0" toLane="0" via=":1467_6_0" dir="l" state="m"/>
    <connection from=":1467_6" to="1502" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1467_2" to="-1468" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1467_3" to="1504" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1467_4" to="1502" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1467_5" to="-1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1471_0" to="1612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1471_1" to="1610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1471_2" to="-1472" fromLane="0" toLane="0" via=":1471_12_0" dir="l" state="m"/>
    <connection from=":1471_12" to="-1472" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1471_3" to="-1607" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1471_4" to="1612" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1471_5" to="1610" fromLane="0" toLane="0" via=":1471_13_0" dir="l" state="m"/>
    <connection from=":1471_13" to="1610" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1471_6" to="-1472" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1471_7" to="-1607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1471_8" to="1612" fromLane="0" toLane="0" via=":1471_14_0" dir="l" state="m"/>
    <connection from=":1471_14" to="1612" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1471_9" to="1610" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1471_10" to="-1472" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1471_11" to="-1607" fromLane="0" toLane="0" via=":1471_15_0" dir="l" state="m"/>
    <connection from=":1471_15" to="-1607" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1484_0" to="3402" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1484_1" to="-1485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1484_2" to="2993" fromLane="0" toLane="0" via=":1484_12_0" dir="l" state="m"/>
    <connection from=":1484_12" to="2993" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1484_3" to="-1502" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1484_4" to="3402" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1484_5" to="-1485" fromLane="0" toLane="0" via=":1484_13_0" dir="l" state="m"/>
    <connection from=":1484_13" to="-1485" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1484_6" to="2993" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1484_7" to="-1502" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1484_8" to="3402" fromLane="0" toLane="0" via=":1484_14_0" dir="l" state="m"/>
    <connection from=":1484_14" to="3402" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1484_9" to="-1485" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1484_10" to="2993" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1484_11" to="-1502" fromLane="0" toLane="0" via=":1484_15_0" dir="l" state="m"/>
    <connection from=":1484_15" to="-1502" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1503_0" to="4644" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1503_1" to="-3404" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1503_2" to="-1504" fromLane="0" toLane="0" via=":1503_12_0" dir="l" state="m"/>
    <connection from=":1503_12" to="-1504" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1503_3" to="-2367" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1503_4" to="4644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1503_5" to="-3404" fromLane="0" toLane="0" via=":1503_13_0" dir="l" state="m"/>
    <connection from=":1503_13" to="-3404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1503_6" to="-1504" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1503_7" to="-2367" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1503_8" to="4644" fromLane="0" toLane="0" via=":1503_14_0" dir="l" state="m"/>
    <connection from=":1503_14" to="4644" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1503_9" to="-3404" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1503_10" to="-1504" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1503_11" to="-2367" fromLane="0" toLane="0" via=":1503_15_0" dir="l" state="m"/>
    <connection from=":1503_15" to="-2367" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":151_0" to="-152" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":151_1" to="1449" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":151_2" to="972" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":151_3" to="-152" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_4" to="1449" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_5" to="972" fromLane="0" toLane="0" via=":151_6_0" dir="l" state="m"/>
    <connection from=":151_6" to="972" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_0" to="280" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_1" to="-154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_2" to="782" fromLane="0" toLane="0" via=":153_12_0" dir="l" state="m"/>
    <connection from=":153_12" to="782" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_3" to="279" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_4" to="280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_5" to="-154" fromLane="0" toLane="0" via=":153_13_0" dir="l" state="m"/>
    <connection from=":153_13" to="-154" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_6" to="782" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_7" to="279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_8" to="280" fromLane="0" toLane="0" via=":153_14_0" dir="l" state="m"/>
    <connection from=":153_14" to="280" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_9" to="-154" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_10" to="782" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_11" to="279" fromLane="0" toLane="0" via=":153_15_0" dir="l" state="m"/>
    <connection from=":153_15" to="279" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_0" to="426" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_2" to="412" fromLane="0" toLane="0" via=":16_12_0" dir="l" state="m"/>
    <connection from=":16_12" to="412" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_3" to="-17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_4" to="426" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_5" to="422" fromLane="0" toLane="0" via=":16_13_0" dir="l" state="m"/>
    <connection from=":16_13" to="422" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_6" to="412" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_7" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_8" to="426" fromLane="0" toLane="0" via=":16_14_0" dir="l" state="m"/>
    <connection from=":16_14" to="426" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_9" to="422" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_10" to="412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_11" to="-17" fromLane="0" toLane="0" via=":16_15_0" dir="l" state="m"/>
    <connection from=":16_15" to="-17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1609_0" to="2751" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1609_1" to="-3129" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1609_2" to="-1610" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1609_3" to="2751" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1609_4" to="-3129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1609_5" to="-1610" fromLane="0" toLane="0" via=":1609_6_0" dir="l" state="m"/>
    <connection from=":1609_6" to="-1610" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1611_0" to="1942" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1611_1" to="2619" fromLane="0" toLane="0" via=":1611_6_0" dir="l" state="m"/>
    <connection from=":1611_6" to="2619" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1611_2" to="-1612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1611_3" to="1942" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1611_4" to="2619" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1611_5" to="-1612" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1724_0" to="-1725" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1724_1" to="3508" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1724_2" to="3512" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1724_3" to="-1725" fromLane="0" toLane="0" via=":1724_6_0" dir="l" state="m"/>
    <connection from=":1724_6" to="-1725" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1724_4" to="3508" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1724_5" to="3512" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_0" to="436" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":173_1" to="-174" fromLane="0" toLane="0" via=":173_6_0" dir="l" state="m"/>
    <connection from=":173_6" to="-174" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_2" to="290" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":173_3" to="436" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":173_4" to="-174" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":173_5" to="290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1732_0" to="-2261" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1732_1" to="-1733" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1732_2" to="2264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1732_3" to="-2261" fromLane="0" toLane="0" via=":1732_6_0" dir="l" state="m"/>
    <connection from=":1732_6" to="-2261" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1732_4" to="-1733" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1732_5" to="2264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1950_0" to="-2483" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1950_1" to="-1951" fromLane="0" toLane="0" via=":1950_6_0" dir="l" state="m"/>
    <connection from=":1950_6" to="-1951" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1950_2" to="3248" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1950_3" to="-2483" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1950_4" to="-1951" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1950_5" to="3248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="299" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="152" fromLane="0" toLane="0" via=":2_12_0" dir="l" state="m"/>
    <connection from=":2_12" to="152" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_3" to="154" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="299" fromLane="0" toLane="0" via=":2_13_0" dir="l" state="m"/>
    <connection from=":2_13" to="299" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_6" to="152" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_7" to="154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="-3" fromLane="0" toLane="0" via=":2_14_0" dir="l" state="m"/>
    <connection from=":2_14" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_9" to="299" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_10" to="152" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_11" to="154" fromLane="0" toLane="0" via=":2_15_0" dir="l" state="m"/>
    <connection from=":2_15" to="154" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_0" to="28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_1" to="-22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_2" to="40" fromLane="0" toLane="0" via=":21_12_0" dir="l" state="m"/>
    <connection from=":21_12" to="40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_3" to="30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_4" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_5" to="-22" fromLane="0" toLane="0" via=":21_13_0" dir="l" state="m"/>
    <connection from=":21_13" to="-22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_6" to="40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_7" to="30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_8" to="28" fromLane="0" toLane="0" via=":21_14_0" dir="l" state="m"/>
    <connection from=":21_14" to="28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_9" to="-22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_10" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_11" to="30" fromLane="0" toLane="0" via=":21_15_0" dir="l" state="m"/>
    <connection from=":21_15" to="30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2263_0" to="2500" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2263_1" to="-2264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2263_2" to="-4781" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2263_3" to="2500" fromLane="0" toLane="0" via=":2263_6_0" dir="l" state="m"/>
    <connection from=":2263_6" to="2500" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2263_4" to="-2264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2263_5" to="-4781" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2372_0" to="2506" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2372_1" to="2510" fromLane="0" toLane="0" via=":2372_6_0" dir="l" state="m"/>
    <connection from=":2372_6" to="2510" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2372_2" to="-2373" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2372_3" to="2506" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2372_4" to="2510" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2372_5" to="-2373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2495_0" to="-2496" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2495_1" to="3514" fromLane="0" toLane="0" via=":2495_6_0" dir="l" state="m"/>
    <connection from=":2495_6" to="3514" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2495_2" to="-3919" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2495_3" to="-2496" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2495_4" to="3514" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2495_5" to="-3919" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2505_0" to="2745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2505_1" to="-2506" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2509_0" to="4892" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2509_1" to="-2510" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2618_0" to="2776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2618_1" to="-2751" fromLane="0" toLane="0" via=":2618_6_0" dir="l" state="m"/>
    <connection from=":2618_6" to="-2751" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2618_2" to="-2619" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2618_3" to="2776" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2618_4" to="-2751" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2618_5" to="-2619" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_0" to="-28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_1" to="984" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2724_0" to="-2777" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2724_1" to="2779" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2724_2" to="-2725" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2724_3" to="-2777" fromLane="0" toLane="0" via=":2724_6_0" dir="l" state="m"/>
    <connection from=":2724_6" to="-2777" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2724_4" to="2779" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2724_5" to="-2725" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2730_0" to="2889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2730_1" to="-2882" fromLane="0" toLane="0" via=":2730_6_0" dir="l" state="m"/>
    <connection from=":2730_6" to="-2882" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2730_2" to="-2731" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2730_3" to="2889" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2730_4" to="-2882" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2730_5" to="-2731" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2744_0" to="3018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2744_1" to="3008" fromLane="0" toLane="0" via=":2744_6_0" dir="l" state="m"/>
    <connection from=":2744_6" to="3008" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2744_2" to="-2745" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2744_3" to="3018" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2744_4" to="3008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2744_5" to="-2745" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2775_0" to="3675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2775_1" to="3655" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2775_2" to="3657" fromLane="0" toLane="0" via=":2775_12_0" dir="l" state="m"/>
    <connection from=":2775_12" to="3657" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2775_3" to="-2776" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2775_4" to="3675" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2775_5" to="3655" fromLane="0" toLane="0" via=":2775_13_0" dir="l" state="m"/>
    <connection from=":2775_13" to="3655" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2775_6" to="3657" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2775_7" to="-2776" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2775_8" to="3675" fromLane="0" toLane="0" via=":2775_14_0" dir="l" state="m"/>
    <connection from=":2775_14" to="3675" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2775_9" to="3655" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2775_10" to="3657" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2775_11" to="-2776" fromLane="0" toLane="0" via=":2775_15_0" dir="l" state="m"/>
    <connection from=":2775_15" to="-2776" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2778_0" to="3129" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2778_1" to="3128" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2778_2" to="-2779" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2778_3" to="3129" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2778_4" to="3128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2778_5" to="-2779" fromLane="0" toLane="0" via=":2778_6_0" dir="l" state="m"/>
    <connection from=":2778_6" to="-2779" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2888_0" to="3960" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2888_1" to="-2889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_0" to="307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289_1" to="-290" fromLane="0" toLane="0" via=":289_6_0" dir="l" state="m"/>
    <connection from=":289_6" to="-290" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289_2" to="305" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289_3" to="307" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289_4" to="-290" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289_5" to="305" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="-1222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_1" to="-30" fromLane="0" toLane="0" via=":29_6_0" dir="l" state="m"/>
    <connection from=":29_6" to="-30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_2" to="2261" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_3" to="-1222" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_4" to="-30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_5" to="2261" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_0" to="-412" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":298_1" to="2496" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":298_2" to="-299" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":298_3" to="-412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_4" to="2496" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":298_5" to="-299" fromLane="0" toLane="0" via=":298_6_0" dir="l" state="m"/>
    <connection from=":298_6" to="-299" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3007_0" to="3538" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3007_1" to="3532" fromLane="0" toLane="0" via=":3007_6_0" dir="l" state="m"/>
    <connection from=":3007_6" to="3532" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3007_2" to="-3008" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3007_3" to="3538" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3007_4" to="3532" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3007_5" to="-3008" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3017_0" to="3540" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3017_1" to="3546" fromLane="0" toLane="0" via=":3017_6_0" dir="l" state="m"/>
    <connection from=":3017_6" to="3546" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3017_2" to="-3018" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3017_3" to="3540" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3017_4" to="3546" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3017_5" to="-3018" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_0" to="552" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_1" to="558" fromLane="0" toLane="0" via=":306_6_0" dir="l" state="m"/>
    <connection from=":306_6" to="558" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":306_2" to="-307" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":306_3" to="552" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":306_4" to="558" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":306_5" to="-307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3127_0" to="-3128" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3127_1" to="3372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3127_2" to="3392" fromLane="0" toLane="0" via=":3127_12_0" dir="l" state="m"/>
    <connection from=":3127_12" to="3392" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3127_3" to="3366" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3127_4" to="-3128" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3127_5" to="3372" fromLane="0" toLane="0" via=":3127_13_0" dir="l" state="m"/>
    <connection from=":3127_13" to="3372" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3127_6" to="3392" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3127_7" to="3366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3127_8" to="-3128" fromLane="0" toLane="0" via=":3127_14_0" dir="l" state="m"/>
    <connection from=":3127_14" to="-3128" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3127_9" to="3372" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3127_10" to="3392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3127_11" to="3366" fromLane="0" toLane="0" via=":3127_15_0" dir="l" state="m"/>
    <connection from=":3127_15" to="3366" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3136_0" to="-3137" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3136_1" to="-3366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3136_2" to="3398" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3136_3" to="-3137" fromLane="0" toLane="0" via=":3136_6_0" dir="l" state="m"/>
    <connection from=":3136_6" to="-3137" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3136_4" to="-3366" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3136_5" to="3398" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3247_0" to="-3248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3247_1" to="-3402" fromLane="0" toLane="0" via=":3247_6_0" dir="l" state="m"/>
    <connection from=":3247_6" to="-3402" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3247_2" to="3404" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3247_3" to="-3248" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3247_4" to="-3402" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3247_5" to="3404" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3371_0" to="5852" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3371_1" to="-3372" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3391_0" to="-3392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3391_1" to="5493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3397_0" to="-3398" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3397_1" to="-3514" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3507_0" to="-3883" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3507_1" to="3888" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3507_2" to="-3508" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3507_3" to="-3883" fromLane="0" toLane="0" via=":3507_6_0" dir="l" state="m"/>
    <connection from=":3507_6" to="-3883" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3507_4" to="3888" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3507_5" to="-3508" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3511_0" to="3890" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3511_1" to="-3512" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3511_2" to="3892" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3511_3" to="3890" fromLane="0" toLane="0" via=":3511_6_0" dir="l" state="m"/>
    <connection from=":3511_6" to="3890" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3511_4" to="-3512" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3511_5" to="3892" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3531_0" to="-3532" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3531_1" to="5352" fromLane="0" toLane="0" via=":3531_6_0" dir="l" state="m"/>
    <connection from=":3531_6" to="5352" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3531_2" to="-4892" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3531_3" to="-3532" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3531_4" to="5352" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3531_5" to="-4892" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3537_0" to="-5611" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3537_1" to="-3538" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3654_0" to="4646" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3654_1" to="3946" fromLane="0" toLane="0" via=":3654_6_0" dir="l" state="m"/>
    <connection from=":3654_6" to="3946" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3654_2" to="-3655" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3654_3" to="4646" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3654_4" to="3946" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3654_5" to="-3655" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3656_0" to="-3657" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3656_1" to="3910" fromLane="0" toLane="0" via=":3656_6_0" dir="l" state="m"/>
    <connection from=":3656_6" to="3910" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3656_2" to="4203" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3656_3" to="-3657" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3656_4" to="3910" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3656_5" to="4203" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3674_0" to="4204" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3674_1" to="4206" fromLane="0" toLane="0" via=":3674_6_0" dir="l" state="m"/>
    <connection from=":3674_6" to="4206" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3674_2" to="-3675" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3674_3" to="4204" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3674_4" to="4206" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3674_5" to="-3675" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3887_0" to="3919" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3887_1" to="3927" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3887_2" to="4523" fromLane="0" toLane="0" via=":3887_12_0" dir="l" state="m"/>
    <connection from=":3887_12" to="4523" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3887_3" to="-3888" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3887_4" to="3919" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3887_5" to="3927" fromLane="0" toLane="0" via=":3887_13_0" dir="l" state="m"/>
    <connection from=":3887_13" to="3927" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3887_6" to="4523" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3887_7" to="-3888" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3887_8" to="3919" fromLane="0" toLane="0" via=":3887_14_0" dir="l" state="m"/>
    <connection from=":3887_14" to="3919" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3887_9" to="3927" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3887_10" to="4523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3887_11" to="-3888" fromLane="0" toLane="0" via=":3887_15_0" dir="l" state="m"/>
    <connection from=":3887_15" to="-3888" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3889_0" to="-3899" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3889_1" to="-3890" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3889_2" to="5228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3889_3" to="-3899" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3889_4" to="-3890" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3889_5" to="5228" fromLane="0" toLane="0" via=":3889_6_0" dir="l" state="m"/>
    <connection from=":3889_6" to="5228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3891_0" to="4775" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3891_1" to="-3892" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_0" to="-40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_1" to="-279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_2" to="3899" fromLane="0" toLane="0" via=":39_12_0" dir="l" state="m"/>
    <connection from=":39_12" to="3899" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":39_3" to="1733" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_4" to="-40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_5" to="-279" fromLane="0" toLane="0" via=":39_13_0" dir="l" state="m"/>
    <connection from=":39_13" to="-279" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":39_6" to="3899" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_7" to="1733" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_8" to="-40" fromLane="0" toLane="0" via=":39_14_0" dir="l" state="m"/>
    <connection from=":39_14" to="-40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":39_9" to="-279" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_10" to="3899" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_11" to="1733" fromLane="0" toLane="0" via=":39_15_0" dir="l" state="m"/>
    <connection from=":39_15" to="1733" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3909_0" to="-3946" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3909_1" to="3953" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3909_2" to="-3910" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3909_3" to="-3946" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3909_4" to="3953" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3909_5" to="-3910" fromLane="0" toLane="0" via=":3909_6_0" dir="l" state="m"/>
    <connection from=":3909_6" to="-3910" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3926_0" to="3967" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3926_1" to="3969" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3926_2" to="3971" fromLane="0" toLane="0" via=":3926_12_0" dir="l" state="m"/>
    <connection from=":3926_12" to="3971" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3926_3" to="-3927" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3926_4" to="3967" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3926_5" to="3969" fromLane="0" toLane="0" via=":3926_13_0" dir="l" state="m"/>
    <connection from=":3926_13" to="3969" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3926_6" to="3971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3926_7" to="-3927" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3926_8" to="3967" fromLane="0" toLane="0" via=":3926_14_0" dir="l" state="m"/>
    <connection from=":3926_14" to="3967" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3926_9" to="3969" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3926_10" to="3971" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3926_11" to="-3927" fromLane="0" toLane="0" via=":3926_15_0" dir="l" state="m"/>
    <connection from=":3926_15" to="-3927" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3933_0" to="3980" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3933_1" to="-3934" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3933_2" to="3986" fromLane="0" toLane="0" via=":3933_12_0" dir="l" state="m"/>
    <connection from=":3933_12" to="3986" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3933_3" to="3982" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3933_4" to="3980" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3933_5" to="-3934" fromLane="0" toLane="0" via=":3933_13_0" dir="l" state="m"/>
    <connection from=":3933_13" to="-3934" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3933_6" to="3986" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3933_7" to="3982" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3933_8" to="3980" fromLane="0" toLane="0" via=":3933_14_0" dir="l" state="m"/>
    <connection from=":3933_14" to="3980" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3933_9" to="-3934" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3933_10" to="3986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3933_11" to="3982" fromLane="0" toLane="0" via=":3933_15_0" dir="l" state="m"/>
    <connection from=":3933_15" to="3982" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3952_0" to="-3953" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3952_1" to="4651" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3952_2" to="4659" fromLane="0" toLane="0" via=":3952_12_0" dir="l" state="m"/>
    <connection from=":3952_12" to="4659" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3952_3" to="4647" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3952_4" to="-3953" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3952_5" to="4651" fromLane="0" toLane="0" via=":3952_13_0" dir="l" state="m"/>
    <connection from=":3952_13" to="4651" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3952_6" to="4659" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3952_7" to="4647" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3952_8" to="-3953" fromLane="0" toLane="0" via=":3952_14_0" dir="l" state="m"/>
    <connection from=":3952_14" to="-3953" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3952_9" to="4651" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3952_10" to="4659" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3952_11" to="4647" fromLane="0" toLane="0" via=":3952_15_0" dir="l" state="m"/>
    <connection from=":3952_15" to="4647" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3959_0" to="-4204" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3959_1" to="-3960" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3968_0" to="5224" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3968_1" to="-3969" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3970_0" to="-3971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3970_1" to="4769" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3981_0" to="-3982" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3981_1" to="5345" fromLane="0" toLane="0" via=":3981_6_0" dir="l" state="m"/>
    <connection from=":3981_6" to="5345" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3981_2" to="5608" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3981_3" to="-3982" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3981_4" to="5345" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3981_5" to="5608" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3985_0" to="-3986" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3985_1" to="4533" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_0" to="159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_2" to="-280" fromLane="0" toLane="0" via=":4_12_0" dir="l" state="m"/>
    <connection from=":4_12" to="-280" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_3" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_4" to="159" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_5" to="-5" fromLane="0" toLane="0" via=":4_13_0" dir="l" state="m"/>
    <connection from=":4_13" to="-5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_6" to="-280" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_7" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_8" to="159" fromLane="0" toLane="0" via=":4_14_0" dir="l" state="m"/>
    <connection from=":4_14" to="159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_9" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_10" to="-280" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_11" to="22" fromLane="0" toLane="0" via=":4_15_0" dir="l" state="m"/>
    <connection from=":4_15" to="22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":410_0" to="1468" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":410_1" to="793" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_2" to="-411" fromLane="0" toLane="0" via=":410_12_0" dir="l" state="m"/>
    <connection from=":410_12" to="-411" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":410_3" to="-436" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":410_4" to="1468" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_5" to="793" fromLane="0" toLane="0" via=":410_13_0" dir="l" state="m"/>
    <connection from=":410_13" to="793" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":410_6" to="-411" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":410_7" to="-436" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_8" to="1468" fromLane="0" toLane="0" via=":410_14_0" dir="l" state="m"/>
    <connection from=":410_14" to="1468" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":410_9" to="793" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":410_10" to="-411" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":410_11" to="-436" fromLane="0" toLane="0" via=":410_15_0" dir="l" state="m"/>
    <connection from=":410_15" to="-436" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4202_0" to="-4203" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4202_1" to="-4647" fromLane="0" toLane="0" via=":4202_6_0" dir="l" state="m"/>
    <connection from=":4202_6" to="-4647" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4202_2" to="5847" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4202_3" to="-4203" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4202_4" to="-4647" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4202_5" to="5847" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4205_0" to="5016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4205_1" to="-4206" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":421_0" to="703" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":421_1" to="701" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":421_2" to="-422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":421_3" to="703" fromLane="0" toLane="0" via=":421_6_0" dir="l" state="m"/>
    <connection from=":421_6" to="703" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":421_4" to="701" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":421_5" to="-422" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":425_0" to="807" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":425_1" to="-719" fromLane="0" toLane="0" via=":425_6_0" dir="l" state="m"/>
    <connection from=":425_6" to="-719" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":425_2" to="-426" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":425_3" to="807" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":425_4" to="-719" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":425_5" to="-426" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4522_0" to="-4523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4522_1" to="-4769" fromLane="0" toLane="0" via=":4522_6_0" dir="l" state="m"/>
    <connection from=":4522_6" to="-4769" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4522_2" to="4772" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4522_3" to="-4523" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4522_4" to="-4769" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4522_5" to="4772" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4532_0" to="-4533" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4532_1" to="4781" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4532_2" to="4785" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4532_3" to="-4533" fromLane="0" toLane="0" via=":4532_6_0" dir="l" state="m"/>
    <connection from=":4532_6" to="-4533" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4532_4" to="4781" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4532_5" to="4785" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4645_0" to="5001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4645_1" to="5005" fromLane="0" toLane="0" via=":4645_6_0" dir="l" state="m"/>
    <connection from=":4645_6" to="5005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4645_2" to="-4646" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4645_3" to="5001" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4645_4" to="5005" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4645_5" to="-4646" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4650_0" to="-5459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4650_1" to="-4651" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4774_0" to="-5228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4774_1" to="-4775" fromLane="0" toLane="0" via=":4774_6_0" dir="l" state="m"/>
    <connection from=":4774_6" to="-4775" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4774_2" to="5239" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4774_3" to="-5228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4774_4" to="-4775" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4774_5" to="5239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4784_0" to="-5345" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4784_1" to="-4785" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5000_0" to="5723" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5000_1" to="5721" fromLane="0" toLane="0" via=":5000_6_0" dir="l" state="m"/>
    <connection from=":5000_6" to="5721" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5000_2" to="-5001" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5000_3" to="5723" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5000_4" to="5721" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5000_5" to="-5001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5004_0" to="-5005" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5004_1" to="5479" fromLane="0" toLane="0" via=":5004_6_0" dir="l" state="m"/>
    <connection from=":5004_6" to="5479" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5004_2" to="5459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5004_3" to="-5005" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5004_4" to="5479" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5004_5" to="5459" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5015_0" to="5488" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5015_1" to="5484" fromLane="0" toLane="0" via=":5015_6_0" dir="l" state="m"/>
    <connection from=":5015_6" to="5484" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5015_2" to="-5016" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5015_3" to="5488" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5015_4" to="5484" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5015_5" to="-5016" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5351_0" to="5611" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5351_1" to="5615" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5351_2" to="-5352" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5351_3" to="5611" fromLane="0" toLane="0" via=":5351_6_0" dir="l" state="m"/>
    <connection from=":5351_6" to="5611" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5351_4" to="5615" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5351_5" to="-5352" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5478_0" to="-5721" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5478_1" to="-5479" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":551_0" to="2373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":551_1" to="2367" fromLane="0" toLane="0" via=":551_6_0" dir="l" state="m"/>
    <connection from=":551_6" to="2367" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":551_2" to="-552" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":551_3" to="2373" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":551_4" to="2367" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":551_5" to="-552" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_0" to="411" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_2" to="144" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_3" to="411" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_4" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="144" fromLane="0" toLane="0" via=":6_6_0" dir="l" state="m"/>
    <connection from=":6_6" to="144" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":700_0" to="749" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":700_1" to="927" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":700_2" to="-701" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":700_3" to="749" fromLane="0" toLane="0" via=":700_6_0" dir="l" state="m"/>
    <connection from=":700_6" to="749" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":700_4" to="927" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":700_5" to="-701" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":702_0" to="735" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":702_1" to="718" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702_2" to="-703" fromLane="0" toLane="0" via=":702_12_0" dir="l" state="m"/>
    <connection from=":702_12" to="-703" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":702_3" to="719" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":702_4" to="735" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702_5" to="718" fromLane="0" toLane="0" via=":702_13_0" dir="l" state="m"/>
    <connection from=":702_13" to="718" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":702_6" to="-703" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":702_7" to="719" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702_8" to="735" fromLane="0" toLane="0" via=":702_14_0" dir="l" state="m"/>
    <connection from=":702_14" to="735" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":702_9" to="718" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":702_10" to="-703" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702_11" to="719" fromLane="0" toLane="0" via=":702_15_0" dir="l" state="m"/>
    <connection from=":702_15" to="719" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":717_0" to="752" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":717_1" to="-749" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":717_2" to="-718" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":717_3" to="752" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":717_4" to="-749" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":717_5" to="-718" fromLane="0" toLane="0" via=":717_6_0" dir="l" state="m"/>
    <connection from=":717_6" to="-718" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":734_0" to="805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":734_1" to="-796" fromLane="0" toLane="0" via=":734_6_0" dir="l" state="m"/>
    <connection from=":734_6" to="-796" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":734_2" to="-735" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":734_3" to="805" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":734_4" to="-796" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":734_5" to="-735" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":751_0" to="802" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":751_1" to="-752" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":751_2" to="796" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":751_3" to="802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":751_4" to="-752" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":751_5" to="796" fromLane="0" toLane="0" via=":751_6_0" dir="l" state="m"/>
    <connection from=":751_6" to="796" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":781_0" to="-782" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":781_1" to="-972" fromLane="0" toLane="0" via=":781_6_0" dir="l" state="m"/>
    <connection from=":781_6" to="-972" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":781_2" to="1454" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":781_3" to="-782" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":781_4" to="-972" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":781_5" to="1454" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":792_0" to="-807" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":792_1" to="-793" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":801_0" to="968" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":801_1" to="934" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_2" to="-802" fromLane="0" toLane="0" via=":801_12_0" dir="l" state="m"/>
    <connection from=":801_12" to="-802" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":801_3" to="928" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":801_4" to="968" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_5" to="934" fromLane="0" toLane="0" via=":801_13_0" dir="l" state="m"/>
    <connection from=":801_13" to="934" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":801_6" to="-802" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":801_7" to="928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_8" to="968" fromLane="0" toLane="0" via=":801_14_0" dir="l" state="m"/>
    <connection from=":801_14" to="968" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":801_9" to="934" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":801_10" to="-802" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":801_11" to="928" fromLane="0" toLane="0" via=":801_15_0" dir="l" state="m"/>
    <connection from=":801_15" to="928" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_0" to="1951" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_1" to="-928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_2" to="-805" fromLane="0" toLane="0" via=":804_12_0" dir="l" state="m"/>
    <connection from=":804_12" to="-805" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_3" to="1485" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_4" to="1951" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_5" to="-928" fromLane="0" toLane="0" via=":804_13_0" dir="l" state="m"/>
    <connection from=":804_13" to="-928" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_6" to="-805" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_7" to="1485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_8" to="1951" fromLane="0" toLane="0" via=":804_14_0" dir="l" state="m"/>
    <connection from=":804_14" to="1951" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_9" to="-928" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_10" to="-805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_11" to="1485" fromLane="0" toLane="0" via=":804_15_0" dir="l" state="m"/>
    <connection from=":804_15" to="1485" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":926_0" to="1095" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":926_1" to="1105" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":926_2" to="1111" fromLane="0" toLane="0" via=":926_12_0" dir="l" state="m"/>
    <connection from=":926_12" to="1111" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":926_3" to="-927" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":926_4" to="1095" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":926_5" to="1105" fromLane="0" toLane="0" via=":926_13_0" dir="l" state="m"/>
    <connection from=":926_13" to="1105" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":926_6" to="1111" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":926_7" to="-927" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":926_8" to="1095" fromLane="0" toLane="0" via=":926_14_0" dir="l" state="m"/>
    <connection from=":926_14" to="1095" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":926_9" to="1105" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":926_10" to="1111" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":926_11" to="-927" fromLane="0" toLane="0" via=":926_15_0" dir="l" state="m"/>
    <connection from=":926_15" to="-927" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":933_0" to="2882" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":933_1" to="-1942" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":933_2" to="-934" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":933_3" to="2882" fromLane="0" toLane="0" via=":933_6_0" dir="l" state="m"/>
    <connection from=":933_6" to="2882" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":933_4" to="-1942" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":933_5" to="-934" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":967_0" to="2731" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":967_1" to="-968" fromLane="0" toLane="0" via=":967_6_0" dir="l" state="m"/>
    <connection from=":967_6" to="-968" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":967_2" to="2483" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":967_3" to="2731" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":967_4" to="-968" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":967_5" to="2483" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":983_0" to="-984" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":983_1" to="1222" fromLane="0" toLane="0" via=":983_6_0" dir="l" state="m"/>
    <connection from=":983_6" to="1222" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":983_2" to="1230" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":983_3" to="-984" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":983_4" to="1222" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":983_5" to="1230" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
