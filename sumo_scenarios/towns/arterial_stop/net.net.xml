<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="150.00,320.00" convBoundary="0.00,0.00,1900.00,640.00" origBoundary="-150.00,-320.00,1750.00,320.00" projParameter="!"/>

    <edge id=":a0_0" function="internal">
        <lane id=":a0_0_0" index="0" speed="6.51" length="9.03" shape="148.40,330.40 148.05,327.95 147.00,326.20 145.25,325.15 142.80,324.80"/>
    </edge>
    <edge id=":a0_1" function="internal">
        <lane id=":a0_1_0" index="0" speed="13.89" length="20.80" shape="148.40,330.40 148.40,309.60"/>
    </edge>
    <edge id=":a0_2" function="internal">
        <lane id=":a0_2_0" index="0" speed="8.67" length="16.85" shape="148.40,330.40 148.95,325.15 150.60,321.40 153.35,319.15 157.20,318.40"/>
    </edge>
    <edge id=":a0_3" function="internal">
        <lane id=":a0_3_0" index="0" speed="6.51" length="9.03" shape="157.20,324.80 154.75,325.15 153.00,326.20 151.95,327.95 151.60,330.40"/>
    </edge>
    <edge id=":a0_4" function="internal">
        <lane id=":a0_4_0" index="0" speed="13.89" length="14.40" shape="157.20,324.80 142.80,324.80"/>
        <lane id=":a0_4_1" index="1" speed="13.89" length="14.40" shape="157.20,321.60 142.80,321.60"/>
    </edge>
    <edge id=":a0_6" function="internal">
        <lane id=":a0_6_0" index="0" speed="8.67" length="3.71" shape="157.20,321.60 153.56,320.89"/>
    </edge>
    <edge id=":a0_14" function="internal">
        <lane id=":a0_14_0" index="0" speed="8.67" length="13.14" shape="153.56,320.89 153.35,320.85 150.60,318.60 148.95,314.85 148.40,309.60"/>
    </edge>
    <edge id=":a0_7" function="internal">
        <lane id=":a0_7_0" index="0" speed="6.51" length="9.03" shape="151.60,309.60 151.95,312.05 153.00,313.80 154.75,314.85 157.20,315.20"/>
    </edge>
    <edge id=":a0_8" function="internal">
        <lane id=":a0_8_0" index="0" speed="13.89" length="20.80" shape="151.60,309.60 151.60,330.40"/>
    </edge>
    <edge id=":a0_9" function="internal">
        <lane id=":a0_9_0" index="0" speed="8.67" length="16.85" shape="151.60,309.60 151.05,314.85 149.40,318.60 146.65,320.85 142.80,321.60"/>
    </edge>
    <edge id=":a0_10" function="internal">
        <lane id=":a0_10_0" index="0" speed="6.51" length="9.03" shape="142.80,315.20 145.25,314.85 147.00,313.80 148.05,312.05 148.40,309.60"/>
    </edge>
    <edge id=":a0_11" function="internal">
        <lane id=":a0_11_0" index="0" speed="13.89" length="14.40" shape="142.80,315.20 157.20,315.20"/>
        <lane id=":a0_11_1" index="1" speed="13.89" length="14.40" shape="142.80,318.40 157.20,318.40"/>
    </edge>
    <edge id=":a0_13" function="internal">
        <lane id=":a0_13_0" index="0" speed="8.67" length="3.71" shape="142.80,318.40 146.44,319.11"/>
    </edge>
    <edge id=":a0_15" function="internal">
        <lane id=":a0_15_0" index="0" speed="8.67" length="13.14" shape="146.44,319.11 146.65,319.15 149.40,321.40 151.05,325.15 151.60,330.40"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" speed="6.51" length="9.03" shape="348.40,330.40 348.05,327.95 347.00,326.20 345.25,325.15 342.80,324.80"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" speed="13.89" length="20.80" shape="348.40,330.40 348.40,309.60"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" speed="8.67" length="16.85" shape="348.40,330.40 348.95,325.15 350.60,321.40 353.35,319.15 357.20,318.40"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" speed="6.51" length="9.03" shape="357.20,324.80 354.75,325.15 353.00,326.20 351.95,327.95 351.60,330.40"/>
    </edge>
    <edge id=":a1_4" function="internal">
        <lane id=":a1_4_0" index="0" speed="13.89" length="14.40" shape="357.20,324.80 342.80,324.80"/>
        <lane id=":a1_4_1" index="1" speed="13.89" length="14.40" shape="357.20,321.60 342.80,321.60"/>
    </edge>
    <edge id=":a1_6" function="internal">
        <lane id=":a1_6_0" index="0" speed="8.67" length="3.71" shape="357.20,321.60 353.56,320.89"/>
    </edge>
    <edge id=":a1_14" function="internal">
        <lane id=":a1_14_0" index="0" speed="8.67" length="13.14" shape="353.56,320.89 353.35,320.85 350.60,318.60 348.95,314.85 348.40,309.60"/>
    </edge>
    <edge id=":a1_7" function="internal">
        <lane id=":a1_7_0" index="0" speed="6.51" length="9.03" shape="351.60,309.60 351.95,312.05 353.00,313.80 354.75,314.85 357.20,315.20"/>
    </edge>
    <edge id=":a1_8" function="internal">
        <lane id=":a1_8_0" index="0" speed="13.89" length="20.80" shape="351.60,309.60 351.60,330.40"/>
    </edge>
    <edge id=":a1_9" function="internal">
        <lane id=":a1_9_0" index="0" speed="8.67" length="16.85" shape="351.60,309.60 351.05,314.85 349.40,318.60 346.65,320.85 342.80,321.60"/>
    </edge>
    <edge id=":a1_10" function="internal">
        <lane id=":a1_10_0" index="0" speed="6.51" length="9.03" shape="342.80,315.20 345.25,314.85 347.00,313.80 348.05,312.05 348.40,309.60"/>
    </edge>
    <edge id=":a1_11" function="internal">
        <lane id=":a1_11_0" index="0" speed="13.89" length="14.40" shape="342.80,315.20 357.20,315.20"/>
        <lane id=":a1_11_1" index="1" speed="13.89" length="14.40" shape="342.80,318.40 357.20,318.40"/>
    </edge>
    <edge id=":a1_13" function="internal">
        <lane id=":a1_13_0" index="0" speed="8.67" length="3.71" shape="342.80,318.40 346.44,319.11"/>
    </edge>
    <edge id=":a1_15" function="internal">
        <lane id=":a1_15_0" index="0" speed="8.67" length="13.14" shape="346.44,319.11 346.65,319.15 349.40,321.40 351.05,325.15 351.60,330.40"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" speed="6.51" length="9.03" shape="548.40,330.40 548.05,327.95 547.00,326.20 545.25,325.15 542.80,324.80"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" speed="13.89" length="20.80" shape="548.40,330.40 548.40,309.60"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" speed="8.67" length="16.85" shape="548.40,330.40 548.95,325.15 550.60,321.40 553.35,319.15 557.20,318.40"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" speed="6.51" length="9.03" shape="557.20,324.80 554.75,325.15 553.00,326.20 551.95,327.95 551.60,330.40"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" speed="13.89" length="14.40" shape="557.20,324.80 542.80,324.80"/>
        <lane id=":a2_4_1" index="1" speed="13.89" length="14.40" shape="557.20,321.60 542.80,321.60"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" speed="8.67" length="3.71" shape="557.20,321.60 553.56,320.89"/>
    </edge>
    <edge id=":a2_14" function="internal">
        <lane id=":a2_14_0" index="0" speed="8.67" length="13.14" shape="553.56,320.89 553.35,320.85 550.60,318.60 548.95,314.85 548.40,309.60"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" speed="6.51" length="9.03" shape="551.60,309.60 551.95,312.05 553.00,313.80 554.75,314.85 557.20,315.20"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" speed="13.89" length="20.80" shape="551.60,309.60 551.60,330.40"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" speed="8.67" length="16.85" shape="551.60,309.60 551.05,314.85 549.40,318.60 546.65,320.85 542.80,321.60"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" speed="6.51" length="9.03" shape="542.80,315.20 545.25,314.85 547.00,313.80 548.05,312.05 548.40,309.60"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" speed="13.89" length="14.40" shape="542.80,315.20 557.20,315.20"/>
        <lane id=":a2_11_1" index="1" speed="13.89" length="14.40" shape="542.80,318.40 557.20,318.40"/>
    </edge>
    <edge id=":a2_13" function="internal">
        <lane id=":a2_13_0" index="0" speed="8.67" length="3.71" shape="542.80,318.40 546.44,319.11"/>
    </edge>
    <edge id=":a2_15" function="internal">
        <lane id=":a2_15_0" index="0" speed="8.67" length="13.14" shape="546.44,319.11 546.65,319.15 549.40,321.40 551.05,325.15 551.60,330.40"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" speed="6.51" length="9.03" shape="748.40,330.40 748.05,327.95 747.00,326.20 745.25,325.15 742.80,324.80"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" speed="13.89" length="20.80" shape="748.40,330.40 748.40,309.60"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" speed="8.67" length="16.85" shape="748.40,330.40 748.95,325.15 750.60,321.40 753.35,319.15 757.20,318.40"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" speed="6.51" length="9.03" shape="757.20,324.80 754.75,325.15 753.00,326.20 751.95,327.95 751.60,330.40"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" speed="13.89" length="14.40" shape="757.20,324.80 742.80,324.80"/>
        <lane id=":a3_4_1" index="1" speed="13.89" length="14.40" shape="757.20,321.60 742.80,321.60"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" speed="8.67" length="3.71" shape="757.20,321.60 753.56,320.89"/>
    </edge>
    <edge id=":a3_14" function="internal">
        <lane id=":a3_14_0" index="0" speed="8.67" length="13.14" shape="753.56,320.89 753.35,320.85 750.60,318.60 748.95,314.85 748.40,309.60"/>
    </edge>
    <edge id=":a3_7" function="internal">
        <lane id=":a3_7_0" index="0" speed="6.51" length="9.03" shape="751.60,309.60 751.95,312.05 753.00,313.80 754.75,314.85 757.20,315.20"/>
    </edge>
    <edge id=":a3_8" function="internal">
        <lane id=":a3_8_0" index="0" speed="13.89" length="20.80" shape="751.60,309.60 751.60,330.40"/>
    </edge>
    <edge id=":a3_9" function="internal">
        <lane id=":a3_9_0" index="0" speed="8.67" length="16.85" shape="751.60,309.60 751.05,314.85 749.40,318.60 746.65,320.85 742.80,321.60"/>
    </edge>
    <edge id=":a3_10" function="internal">
        <lane id=":a3_10_0" index="0" speed="6.51" length="9.03" shape="742.80,315.20 745.25,314.85 747.00,313.80 748.05,312.05 748.40,309.60"/>
    </edge>
    <edge id=":a3_11" function="internal">
        <lane id=":a3_11_0" index="0" speed="13.89" length="14.40" shape="742.80,315.20 757.20,315.20"/>
        <lane id=":a3_11_1" index="1" speed="13.89" length="14.40" shape="742.80,318.40 757.20,318.40"/>
    </edge>
    <edge id=":a3_13" function="internal">
        <lane id=":a3_13_0" index="0" speed="8.67" length="3.71" shape="742.80,318.40 746.44,319.11"/>
    </edge>
    <edge id=":a3_15" function="internal">
        <lane id=":a3_15_0" index="0" speed="8.67" length="13.14" shape="746.44,319.11 746.65,319.15 749.40,321.40 751.05,325.15 751.60,330.40"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" speed="6.51" length="9.03" shape="948.40,330.40 948.05,327.95 947.00,326.20 945.25,325.15 942.80,324.80"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" speed="13.89" length="20.80" shape="948.40,330.40 948.40,309.60"/>
    </edge>
    <edge id=":a4_2" function="internal">
        <lane id=":a4_2_0" index="0" speed="8.67" length="5.56" shape="948.40,330.40 948.95,325.15 949.06,324.89"/>
    </edge>
    <edge id=":a4_14" function="internal">
        <lane id=":a4_14_0" index="0" speed="8.67" length="11.29" shape="949.06,324.89 950.60,321.40 953.35,319.15 957.20,318.40"/>
    </edge>
    <edge id=":a4_3" function="internal">
        <lane id=":a4_3_0" index="0" speed="6.51" length="9.03" shape="957.20,324.80 954.75,325.15 953.00,326.20 951.95,327.95 951.60,330.40"/>
    </edge>
    <edge id=":a4_4" function="internal">
        <lane id=":a4_4_0" index="0" speed="13.89" length="14.40" shape="957.20,324.80 942.80,324.80"/>
        <lane id=":a4_4_1" index="1" speed="13.89" length="14.40" shape="957.20,321.60 942.80,321.60"/>
    </edge>
    <edge id=":a4_6" function="internal">
        <lane id=":a4_6_0" index="0" speed="8.67" length="3.71" shape="957.20,321.60 953.56,320.89"/>
    </edge>
    <edge id=":a4_15" function="internal">
        <lane id=":a4_15_0" index="0" speed="8.67" length="13.14" shape="953.56,320.89 953.35,320.85 950.60,318.60 948.95,314.85 948.40,309.60"/>
    </edge>
    <edge id=":a4_7" function="internal">
        <lane id=":a4_7_0" index="0" speed="6.51" length="9.03" shape="951.60,309.60 951.95,312.05 953.00,313.80 954.75,314.85 957.20,315.20"/>
    </edge>
    <edge id=":a4_8" function="internal">
        <lane id=":a4_8_0" index="0" speed="13.89" length="20.80" shape="951.60,309.60 951.60,330.40"/>
    </edge>
    <edge id=":a4_9" function="internal">
        <lane id=":a4_9_0" index="0" speed="8.67" length="5.56" shape="951.60,309.60 951.05,314.85 950.94,315.11"/>
    </edge>
    <edge id=":a4_16" function="internal">
        <lane id=":a4_16_0" index="0" speed="8.67" length="11.29" shape="950.94,315.11 949.40,318.60 946.65,320.85 942.80,321.60"/>
    </edge>
    <edge id=":a4_10" function="internal">
        <lane id=":a4_10_0" index="0" speed="6.51" length="9.03" shape="942.80,315.20 945.25,314.85 947.00,313.80 948.05,312.05 948.40,309.60"/>
    </edge>
    <edge id=":a4_11" function="internal">
        <lane id=":a4_11_0" index="0" speed="13.89" length="14.40" shape="942.80,315.20 957.20,315.20"/>
        <lane id=":a4_11_1" index="1" speed="13.89" length="14.40" shape="942.80,318.40 957.20,318.40"/>
    </edge>
    <edge id=":a4_13" function="internal">
        <lane id=":a4_13_0" index="0" speed="8.67" length="3.71" shape="942.80,318.40 946.44,319.11"/>
    </edge>
    <edge id=":a4_17" function="internal">
        <lane id=":a4_17_0" index="0" speed="8.67" length="13.14" shape="946.44,319.11 946.65,319.15 949.40,321.40 951.05,325.15 951.60,330.40"/>
    </edge>
    <edge id=":a5_0" function="internal">
        <lane id=":a5_0_0" index="0" speed="6.51" length="9.03" shape="1148.40,330.40 1148.05,327.95 1147.00,326.20 1145.25,325.15 1142.80,324.80"/>
    </edge>
    <edge id=":a5_1" function="internal">
        <lane id=":a5_1_0" index="0" speed="13.89" length="20.80" shape="1148.40,330.40 1148.40,309.60"/>
    </edge>
    <edge id=":a5_2" function="internal">
        <lane id=":a5_2_0" index="0" speed="8.67" length="16.85" shape="1148.40,330.40 1148.95,325.15 1150.60,321.40 1153.35,319.15 1157.20,318.40"/>
    </edge>
    <edge id=":a5_3" function="internal">
        <lane id=":a5_3_0" index="0" speed="6.51" length="9.03" shape="1157.20,324.80 1154.75,325.15 1153.00,326.20 1151.95,327.95 1151.60,330.40"/>
    </edge>
    <edge id=":a5_4" function="internal">
        <lane id=":a5_4_0" index="0" speed="13.89" length="14.40" shape="1157.20,324.80 1142.80,324.80"/>
        <lane id=":a5_4_1" index="1" speed="13.89" length="14.40" shape="1157.20,321.60 1142.80,321.60"/>
    </edge>
    <edge id=":a5_6" function="internal">
        <lane id=":a5_6_0" index="0" speed="8.67" length="3.71" shape="1157.20,321.60 1153.56,320.89"/>
    </edge>
    <edge id=":a5_14" function="internal">
        <lane id=":a5_14_0" index="0" speed="8.67" length="13.14" shape="1153.56,320.89 1153.35,320.85 1150.60,318.60 1148.95,314.85 1148.40,309.60"/>
    </edge>
    <edge id=":a5_7" function="internal">
        <lane id=":a5_7_0" index="0" speed="6.51" length="9.03" shape="1151.60,309.60 1151.95,312.05 1153.00,313.80 1154.75,314.85 1157.20,315.20"/>
    </edge>
    <edge id=":a5_8" function="internal">
        <lane id=":a5_8_0" index="0" speed="13.89" length="20.80" shape="1151.60,309.60 1151.60,330.40"/>
    </edge>
    <edge id=":a5_9" function="internal">
        <lane id=":a5_9_0" index="0" speed="8.67" length="16.85" shape="1151.60,309.60 1151.05,314.85 1149.40,318.60 1146.65,320.85 1142.80,321.60"/>
    </edge>
    <edge id=":a5_10" function="internal">
        <lane id=":a5_10_0" index="0" speed="6.51" length="9.03" shape="1142.80,315.20 1145.25,314.85 1147.00,313.80 1148.05,312.05 1148.40,309.60"/>
    </edge>
    <edge id=":a5_11" function="internal">
        <lane id=":a5_11_0" index="0" speed="13.89" length="14.40" shape="1142.80,315.20 1157.20,315.20"/>
        <lane id=":a5_11_1" index="1" speed="13.89" length="14.40" shape="1142.80,318.40 1157.20,318.40"/>
    </edge>
    <edge id=":a5_13" function="internal">
        <lane id=":a5_13_0" index="0" speed="8.67" length="3.71" shape="1142.80,318.40 1146.44,319.11"/>
    </edge>
    <edge id=":a5_15" function="internal">
        <lane id=":a5_15_0" index="0" speed="8.67" length="13.14" shape="1146.44,319.11 1146.65,319.15 1149.40,321.40 1151.05,325.15 1151.60,330.40"/>
    </edge>
    <edge id=":a6_0" function="internal">
        <lane id=":a6_0_0" index="0" speed="6.51" length="9.03" shape="1348.40,330.40 1348.05,327.95 1347.00,326.20 1345.25,325.15 1342.80,324.80"/>
    </edge>
    <edge id=":a6_1" function="internal">
        <lane id=":a6_1_0" index="0" speed="13.89" length="20.80" shape="1348.40,330.40 1348.40,309.60"/>
    </edge>
    <edge id=":a6_2" function="internal">
        <lane id=":a6_2_0" index="0" speed="8.67" length="16.85" shape="1348.40,330.40 1348.95,325.15 1350.60,321.40 1353.35,319.15 1357.20,318.40"/>
    </edge>
    <edge id=":a6_3" function="internal">
        <lane id=":a6_3_0" index="0" speed="6.51" length="9.03" shape="1357.20,324.80 1354.75,325.15 1353.00,326.20 1351.95,327.95 1351.60,330.40"/>
    </edge>
    <edge id=":a6_4" function="internal">
        <lane id=":a6_4_0" index="0" speed="13.89" length="14.40" shape="1357.20,324.80 1342.80,324.80"/>
        <lane id=":a6_4_1" index="1" speed="13.89" length="14.40" shape="1357.20,321.60 1342.80,321.60"/>
    </edge>
    <edge id=":a6_6" function="internal">
        <lane id=":a6_6_0" index="0" speed="8.67" length="3.71" shape="1357.20,321.60 1353.56,320.89"/>
    </edge>
    <edge id=":a6_14" function="internal">
        <lane id=":a6_14_0" index="0" speed="8.67" length="13.14" shape="1353.56,320.89 1353.35,320.85 1350.60,318.60 1348.95,314.85 1348.40,309.60"/>
    </edge>
    <edge id=":a6_7" function="internal">
        <lane id=":a6_7_0" index="0" speed="6.51" length="9.03" shape="1351.60,309.60 1351.95,312.05 1353.00,313.80 1354.75,314.85 1357.20,315.20"/>
    </edge>
    <edge id=":a6_8" function="internal">
        <lane id=":a6_8_0" index="0" speed="13.89" length="20.80" shape="1351.60,309.60 1351.60,330.40"/>
    </edge>
    <edge id=":a6_9" function="internal">
        <lane id=":a6_9_0" index="0" speed="8.67" length="16.85" shape="1351.60,309.60 1351.05,314.85 1349.40,318.60 1346.65,320.85 1342.80,321.60"/>
    </edge>
    <edge id=":a6_10" function="internal">
        <lane id=":a6_10_0" index="0" speed="6.51" length="9.03" shape="1342.80,315.20 1345.25,314.85 1347.00,313.80 1348.05,312.05 1348.40,309.60"/>
    </edge>
    <edge id=":a6_11" function="internal">
        <lane id=":a6_11_0" index="0" speed="13.89" length="14.40" shape="1342.80,315.20 1357.20,315.20"/>
        <lane id=":a6_11_1" index="1" speed="13.89" length="14.40" shape="1342.80,318.40 1357.20,318.40"/>
    </edge>
    <edge id=":a6_13" function="internal">
        <lane id=":a6_13_0" index="0" speed="8.67" length="3.71" shape="1342.80,318.40 1346.44,319.11"/>
    </edge>
    <edge id=":a6_15" function="internal">
        <lane id=":a6_15_0" index="0" speed="8.67" length="13.14" shape="1346.44,319.11 1346.65,319.15 1349.40,321.40 1351.05,325.15 1351.60,330.40"/>
    </edge>
    <edge id=":a7_0" function="internal">
        <lane id=":a7_0_0" index="0" speed="6.51" length="9.03" shape="1548.40,330.40 1548.05,327.95 1547.00,326.20 1545.25,325.15 1542.80,324.80"/>
    </edge>
    <edge id=":a7_1" function="internal">
        <lane id=":a7_1_0" index="0" speed="13.89" length="20.80" shape="1548.40,330.40 1548.40,309.60"/>
    </edge>
    <edge id=":a7_2" function="internal">
        <lane id=":a7_2_0" index="0" speed="8.67" length="16.85" shape="1548.40,330.40 1548.95,325.15 1550.60,321.40 1553.35,319.15 1557.20,318.40"/>
    </edge>
    <edge id=":a7_3" function="internal">
        <lane id=":a7_3_0" index="0" speed="6.51" length="9.03" shape="1557.20,324.80 1554.75,325.15 1553.00,326.20 1551.95,327.95 1551.60,330.40"/>
    </edge>
    <edge id=":a7_4" function="internal">
        <lane id=":a7_4_0" index="0" speed="13.89" length="14.40" shape="1557.20,324.80 1542.80,324.80"/>
        <lane id=":a7_4_1" index="1" speed="13.89" length="14.40" shape="1557.20,321.60 1542.80,321.60"/>
    </edge>
    <edge id=":a7_6" function="internal">
        <lane id=":a7_6_0" index="0" speed="8.67" length="3.71" shape="1557.20,321.60 1553.56,320.89"/>
    </edge>
    <edge id=":a7_14" function="internal">
        <lane id=":a7_14_0" index="0" speed="8.67" length="13.14" shape="1553.56,320.89 1553.35,320.85 1550.60,318.60 1548.95,314.85 1548.40,309.60"/>
    </edge>
    <edge id=":a7_7" function="internal">
        <lane id=":a7_7_0" index="0" speed="6.51" length="9.03" shape="1551.60,309.60 1551.95,312.05 1553.00,313.80 1554.75,314.85 1557.20,315.20"/>
    </edge>
    <edge id=":a7_8" function="internal">
        <lane id=":a7_8_0" index="0" speed="13.89" length="20.80" shape="1551.60,309.60 1551.60,330.40"/>
    </edge>
    <edge id=":a7_9" function="internal">
        <lane id=":a7_9_0" index="0" speed="8.67" length="16.85" shape="1551.60,309.60 1551.05,314.85 1549.40,318.60 1546.65,320.85 1542.80,321.60"/>
    </edge>
    <edge id=":a7_10" function="internal">
        <lane id=":a7_10_0" index="0" speed="6.51" length="9.03" shape="1542.80,315.20 1545.25,314.85 1547.00,313.80 1548.05,312.05 1548.40,309.60"/>
    </edge>
    <edge id=":a7_11" function="internal">
        <lane id=":a7_11_0" index="0" speed="13.89" length="14.40" shape="1542.80,315.20 1557.20,315.20"/>
        <lane id=":a7_11_1" index="1" speed="13.89" length="14.40" shape="1542.80,318.40 1557.20,318.40"/>
    </edge>
    <edge id=":a7_13" function="internal">
        <lane id=":a7_13_0" index="0" speed="8.67" length="3.71" shape="1542.80,318.40 1546.44,319.11"/>
    </edge>
    <edge id=":a7_15" function="internal">
        <lane id=":a7_15_0" index="0" speed="8.67" length="13.14" shape="1546.44,319.11 1546.65,319.15 1549.40,321.40 1551.05,325.15 1551.60,330.40"/>
    </edge>
    <edge id=":a8_0" function="internal">
        <lane id=":a8_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,330.40 1748.05,327.95 1747.00,326.20 1745.25,325.15 1742.80,324.80"/>
    </edge>
    <edge id=":a8_1" function="internal">
        <lane id=":a8_1_0" index="0" speed="13.89" length="20.80" shape="1748.40,330.40 1748.40,309.60"/>
    </edge>
    <edge id=":a8_2" function="internal">
        <lane id=":a8_2_0" index="0" speed="8.67" length="16.85" shape="1748.40,330.40 1748.95,325.15 1750.60,321.40 1753.35,319.15 1757.20,318.40"/>
    </edge>
    <edge id=":a8_3" function="internal">
        <lane id=":a8_3_0" index="0" speed="6.51" length="9.03" shape="1757.20,324.80 1754.75,325.15 1753.00,326.20 1751.95,327.95 1751.60,330.40"/>
    </edge>
    <edge id=":a8_4" function="internal">
        <lane id=":a8_4_0" index="0" speed="13.89" length="14.40" shape="1757.20,324.80 1742.80,324.80"/>
        <lane id=":a8_4_1" index="1" speed="13.89" length="14.40" shape="1757.20,321.60 1742.80,321.60"/>
    </edge>
    <edge id=":a8_6" function="internal">
        <lane id=":a8_6_0" index="0" speed="8.67" length="3.71" shape="1757.20,321.60 1753.56,320.89"/>
    </edge>
    <edge id=":a8_14" function="internal">
        <lane id=":a8_14_0" index="0" speed="8.67" length="13.14" shape="1753.56,320.89 1753.35,320.85 1750.60,318.60 1748.95,314.85 1748.40,309.60"/>
    </edge>
    <edge id=":a8_7" function="internal">
        <lane id=":a8_7_0" index="0" speed="6.51" length="9.03" shape="1751.60,309.60 1751.95,312.05 1753.00,313.80 1754.75,314.85 1757.20,315.20"/>
    </edge>
    <edge id=":a8_8" function="internal">
        <lane id=":a8_8_0" index="0" speed="13.89" length="20.80" shape="1751.60,309.60 1751.60,330.40"/>
    </edge>
    <edge id=":a8_9" function="internal">
        <lane id=":a8_9_0" index="0" speed="8.67" length="16.85" shape="1751.60,309.60 1751.05,314.85 1749.40,318.60 1746.65,320.85 1742.80,321.60"/>
    </edge>
    <edge id=":a8_10" function="internal">
        <lane id=":a8_10_0" index="0" speed="6.51" length="9.03" shape="1742.80,315.20 1745.25,314.85 1747.00,313.80 1748.05,312.05 1748.40,309.60"/>
    </edge>
    <edge id=":a8_11" function="internal">
        <lane id=":a8_11_0" index="0" speed="13.89" length="14.40" shape="1742.80,315.20 1757.20,315.20"/>
        <lane id=":a8_11_1" index="1" speed="13.89" length="14.40" shape="1742.80,318.40 1757.20,318.40"/>
    </edge>
    <edge id=":a8_13" function="internal">
        <lane id=":a8_13_0" index="0" speed="8.67" length="3.71" shape="1742.80,318.40 1746.44,319.11"/>
    </edge>
    <edge id=":a8_15" function="internal">
        <lane id=":a8_15_0" index="0" speed="8.67" length="13.14" shape="1746.44,319.11 1746.65,319.15 1749.40,321.40 1751.05,325.15 1751.60,330.40"/>
    </edge>
    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="6.08" length="7.74" shape="153.20,521.60 151.10,521.30 149.60,520.40 148.70,518.90 148.40,516.80"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" speed="3.90" length="2.58" shape="151.60,516.80 151.70,517.50 152.00,518.00 152.50,518.30 153.20,518.40"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="6.51" length="9.03" shape="348.40,527.20 348.05,524.75 347.00,523.00 345.25,521.95 342.80,521.60"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" speed="13.89" length="14.40" shape="348.40,527.20 348.40,512.80"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" speed="8.00" length="14.19" shape="348.40,527.20 348.95,523.35 350.60,520.60 353.35,518.95 357.20,518.40"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" speed="6.51" length="9.03" shape="357.20,521.60 354.75,521.95 353.00,523.00 351.95,524.75 351.60,527.20"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" speed="13.89" length="14.40" shape="357.20,521.60 342.80,521.60"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" speed="8.00" length="14.19" shape="357.20,521.60 353.35,521.05 350.60,519.40 348.95,516.65 348.40,512.80"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" speed="6.51" length="9.03" shape="351.60,512.80 351.95,515.25 353.00,517.00 354.75,518.05 357.20,518.40"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" speed="13.89" length="14.40" shape="351.60,512.80 351.60,527.20"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" speed="8.00" length="14.19" shape="351.60,512.80 351.05,516.65 349.40,519.40 346.65,521.05 342.80,521.60"/>
    </edge>
    <edge id=":n1_9" function="internal">
        <lane id=":n1_9_0" index="0" speed="6.51" length="9.03" shape="342.80,518.40 345.25,518.05 347.00,517.00 348.05,515.25 348.40,512.80"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" speed="13.89" length="14.40" shape="342.80,518.40 357.20,518.40"/>
    </edge>
    <edge id=":n1_11" function="internal">
        <lane id=":n1_11_0" index="0" speed="8.00" length="14.19" shape="342.80,518.40 346.65,518.95 349.40,520.60 351.05,523.35 351.60,527.20"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="13.89" length="14.40" shape="557.20,521.60 542.80,521.60"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" speed="8.00" length="14.19" shape="557.20,521.60 553.35,521.05 550.60,519.40 548.95,516.65 548.40,512.80"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" speed="6.51" length="9.03" shape="551.60,512.80 551.95,515.25 553.00,517.00 554.75,518.05 557.20,518.40"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" speed="8.00" length="14.19" shape="551.60,512.80 551.05,516.65 549.40,519.40 546.65,521.05 542.80,521.60"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" speed="6.51" length="9.03" shape="542.80,518.40 545.25,518.05 547.00,517.00 548.05,515.25 548.40,512.80"/>
    </edge>
    <edge id=":n2_5" function="internal">
        <lane id=":n2_5_0" index="0" speed="13.89" length="14.40" shape="542.80,518.40 557.20,518.40"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="6.51" length="9.03" shape="748.40,527.20 748.05,524.75 747.00,523.00 745.25,521.95 742.80,521.60"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" speed="13.89" length="14.40" shape="748.40,527.20 748.40,512.80"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" speed="8.00" length="14.19" shape="748.40,527.20 748.95,523.35 750.60,520.60 753.35,518.95 757.20,518.40"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" speed="6.51" length="9.03" shape="757.20,521.60 754.75,521.95 753.00,523.00 751.95,524.75 751.60,527.20"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" speed="13.89" length="14.40" shape="757.20,521.60 742.80,521.60"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" speed="8.00" length="14.19" shape="757.20,521.60 753.35,521.05 750.60,519.40 748.95,516.65 748.40,512.80"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" speed="6.51" length="9.03" shape="751.60,512.80 751.95,515.25 753.00,517.00 754.75,518.05 757.20,518.40"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" speed="13.89" length="14.40" shape="751.60,512.80 751.60,527.20"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" speed="8.00" length="14.19" shape="751.60,512.80 751.05,516.65 749.40,519.40 746.65,521.05 742.80,521.60"/>
    </edge>
    <edge id=":n3_9" function="internal">
        <lane id=":n3_9_0" index="0" speed="6.51" length="9.03" shape="742.80,518.40 745.25,518.05 747.00,517.00 748.05,515.25 748.40,512.80"/>
    </edge>
    <edge id=":n3_10" function="internal">
        <lane id=":n3_10_0" index="0" speed="13.89" length="14.40" shape="742.80,518.40 757.20,518.40"/>
    </edge>
    <edge id=":n3_11" function="internal">
        <lane id=":n3_11_0" index="0" speed="8.00" length="14.19" shape="742.80,518.40 746.65,518.95 749.40,520.60 751.05,523.35 751.60,527.20"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="13.89" length="14.40" shape="957.20,521.60 942.80,521.60"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" speed="8.00" length="14.19" shape="957.20,521.60 953.35,521.05 950.60,519.40 948.95,516.65 948.40,512.80"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" speed="6.51" length="9.03" shape="951.60,512.80 951.95,515.25 953.00,517.00 954.75,518.05 957.20,518.40"/>
    </edge>
    <edge id=":n4_3" function="internal">
        <lane id=":n4_3_0" index="0" speed="8.00" length="14.19" shape="951.60,512.80 951.05,516.65 949.40,519.40 946.65,521.05 942.80,521.60"/>
    </edge>
    <edge id=":n4_4" function="internal">
        <lane id=":n4_4_0" index="0" speed="6.51" length="9.03" shape="942.80,518.40 945.25,518.05 947.00,517.00 948.05,515.25 948.40,512.80"/>
    </edge>
    <edge id=":n4_5" function="internal">
        <lane id=":n4_5_0" index="0" speed="13.89" length="14.40" shape="942.80,518.40 957.20,518.40"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="6.51" length="9.03" shape="1148.40,527.20 1148.05,524.75 1147.00,523.00 1145.25,521.95 1142.80,521.60"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" speed="13.89" length="14.40" shape="1148.40,527.20 1148.40,512.80"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" speed="8.00" length="14.19" shape="1148.40,527.20 1148.95,523.35 1150.60,520.60 1153.35,518.95 1157.20,518.40"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" speed="6.51" length="9.03" shape="1157.20,521.60 1154.75,521.95 1153.00,523.00 1151.95,524.75 1151.60,527.20"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" speed="13.89" length="14.40" shape="1157.20,521.60 1142.80,521.60"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" speed="8.00" length="14.19" shape="1157.20,521.60 1153.35,521.05 1150.60,519.40 1148.95,516.65 1148.40,512.80"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" speed="6.51" length="9.03" shape="1151.60,512.80 1151.95,515.25 1153.00,517.00 1154.75,518.05 1157.20,518.40"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" speed="13.89" length="14.40" shape="1151.60,512.80 1151.60,527.20"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" speed="8.00" length="14.19" shape="1151.60,512.80 1151.05,516.65 1149.40,519.40 1146.65,521.05 1142.80,521.60"/>
    </edge>
    <edge id=":n5_9" function="internal">
        <lane id=":n5_9_0" index="0" speed="6.51" length="9.03" shape="1142.80,518.40 1145.25,518.05 1147.00,517.00 1148.05,515.25 1148.40,512.80"/>
    </edge>
    <edge id=":n5_10" function="internal">
        <lane id=":n5_10_0" index="0" speed="13.89" length="14.40" shape="1142.80,518.40 1157.20,518.40"/>
    </edge>
    <edge id=":n5_11" function="internal">
        <lane id=":n5_11_0" index="0" speed="8.00" length="14.19" shape="1142.80,518.40 1146.65,518.95 1149.40,520.60 1151.05,523.35 1151.60,527.20"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="13.89" length="14.40" shape="1357.20,521.60 1342.80,521.60"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" speed="8.00" length="14.19" shape="1357.20,521.60 1353.35,521.05 1350.60,519.40 1348.95,516.65 1348.40,512.80"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" speed="6.51" length="9.03" shape="1351.60,512.80 1351.95,515.25 1353.00,517.00 1354.75,518.05 1357.20,518.40"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" speed="8.00" length="14.19" shape="1351.60,512.80 1351.05,516.65 1349.40,519.40 1346.65,521.05 1342.80,521.60"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" speed="6.51" length="9.03" shape="1342.80,518.40 1345.25,518.05 1347.00,517.00 1348.05,515.25 1348.40,512.80"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" speed="13.89" length="14.40" shape="1342.80,518.40 1357.20,518.40"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="6.51" length="9.03" shape="1548.40,527.20 1548.05,524.75 1547.00,523.00 1545.25,521.95 1542.80,521.60"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" speed="13.89" length="14.40" shape="1548.40,527.20 1548.40,512.80"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" speed="8.00" length="14.19" shape="1548.40,527.20 1548.95,523.35 1550.60,520.60 1553.35,518.95 1557.20,518.40"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" speed="6.51" length="9.03" shape="1557.20,521.60 1554.75,521.95 1553.00,523.00 1551.95,524.75 1551.60,527.20"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" speed="13.89" length="14.40" shape="1557.20,521.60 1542.80,521.60"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" speed="8.00" length="14.19" shape="1557.20,521.60 1553.35,521.05 1550.60,519.40 1548.95,516.65 1548.40,512.80"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" speed="6.51" length="9.03" shape="1551.60,512.80 1551.95,515.25 1553.00,517.00 1554.75,518.05 1557.20,518.40"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" speed="13.89" length="14.40" shape="1551.60,512.80 1551.60,527.20"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" speed="8.00" length="14.19" shape="1551.60,512.80 1551.05,516.65 1549.40,519.40 1546.65,521.05 1542.80,521.60"/>
    </edge>
    <edge id=":n7_9" function="internal">
        <lane id=":n7_9_0" index="0" speed="6.51" length="9.03" shape="1542.80,518.40 1545.25,518.05 1547.00,517.00 1548.05,515.25 1548.40,512.80"/>
    </edge>
    <edge id=":n7_10" function="internal">
        <lane id=":n7_10_0" index="0" speed="13.89" length="14.40" shape="1542.80,518.40 1557.20,518.40"/>
    </edge>
    <edge id=":n7_11" function="internal">
        <lane id=":n7_11_0" index="0" speed="8.00" length="14.19" shape="1542.80,518.40 1546.65,518.95 1549.40,520.60 1551.05,523.35 1551.60,527.20"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" speed="6.08" length="7.74" shape="1751.60,516.80 1751.30,518.90 1750.40,520.40 1748.90,521.30 1746.80,521.60"/>
    </edge>
    <edge id=":n8_1" function="internal">
        <lane id=":n8_1_0" index="0" speed="3.90" length="2.58" shape="1746.80,518.40 1747.50,518.30 1748.00,518.00 1748.30,517.50 1748.40,516.80"/>
    </edge>
    <edge id=":s0_0" function="internal">
        <lane id=":s0_0_0" index="0" speed="13.89" length="14.40" shape="148.40,127.20 148.40,112.80"/>
    </edge>
    <edge id=":s0_1" function="internal">
        <lane id=":s0_1_0" index="0" speed="8.00" length="14.19" shape="148.40,127.20 148.95,123.35 150.60,120.60 153.35,118.95 157.20,118.40"/>
    </edge>
    <edge id=":s0_2" function="internal">
        <lane id=":s0_2_0" index="0" speed="6.51" length="9.03" shape="157.20,121.60 154.75,121.95 153.00,123.00 151.95,124.75 151.60,127.20"/>
    </edge>
    <edge id=":s0_3" function="internal">
        <lane id=":s0_3_0" index="0" speed="8.00" length="2.51" shape="157.20,121.60 154.71,121.24"/>
    </edge>
    <edge id=":s0_6" function="internal">
        <lane id=":s0_6_0" index="0" speed="8.00" length="11.68" shape="154.71,121.24 153.35,121.05 150.60,119.40 148.95,116.65 148.40,112.80"/>
    </edge>
    <edge id=":s0_4" function="internal">
        <lane id=":s0_4_0" index="0" speed="6.51" length="9.03" shape="151.60,112.80 151.95,115.25 153.00,117.00 154.75,118.05 157.20,118.40"/>
    </edge>
    <edge id=":s0_5" function="internal">
        <lane id=":s0_5_0" index="0" speed="13.89" length="14.40" shape="151.60,112.80 151.60,127.20"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" speed="6.51" length="9.03" shape="348.40,127.20 348.05,124.75 347.00,123.00 345.25,121.95 342.80,121.60"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" speed="8.00" length="14.19" shape="348.40,127.20 348.95,123.35 350.60,120.60 353.35,118.95 357.20,118.40"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" speed="6.51" length="9.03" shape="357.20,121.60 354.75,121.95 353.00,123.00 351.95,124.75 351.60,127.20"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" speed="13.89" length="14.40" shape="357.20,121.60 342.80,121.60"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" speed="13.89" length="14.40" shape="342.80,118.40 357.20,118.40"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" speed="8.00" length="4.07" shape="342.80,118.40 346.65,118.95 346.80,119.04"/>
    </edge>
    <edge id=":s1_6" function="internal">
        <lane id=":s1_6_0" index="0" speed="8.00" length="10.13" shape="346.80,119.04 349.40,120.60 351.05,123.35 351.60,127.20"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" speed="6.51" length="9.03" shape="548.40,127.20 548.05,124.75 547.00,123.00 545.25,121.95 542.80,121.60"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" speed="13.89" length="14.40" shape="548.40,127.20 548.40,112.80"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" speed="8.00" length="14.19" shape="548.40,127.20 548.95,123.35 550.60,120.60 553.35,118.95 557.20,118.40"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" speed="6.51" length="9.03" shape="557.20,121.60 554.75,121.95 553.00,123.00 551.95,124.75 551.60,127.20"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" speed="13.89" length="14.40" shape="557.20,121.60 542.80,121.60"/>
    </edge>
    <edge id=":s2_5" function="internal">
        <lane id=":s2_5_0" index="0" speed="8.00" length="14.19" shape="557.20,121.60 553.35,121.05 550.60,119.40 548.95,116.65 548.40,112.80"/>
    </edge>
    <edge id=":s2_6" function="internal">
        <lane id=":s2_6_0" index="0" speed="6.51" length="9.03" shape="551.60,112.80 551.95,115.25 553.00,117.00 554.75,118.05 557.20,118.40"/>
    </edge>
    <edge id=":s2_7" function="internal">
        <lane id=":s2_7_0" index="0" speed="13.89" length="14.40" shape="551.60,112.80 551.60,127.20"/>
    </edge>
    <edge id=":s2_8" function="internal">
        <lane id=":s2_8_0" index="0" speed="8.00" length="14.19" shape="551.60,112.80 551.05,116.65 549.40,119.40 546.65,121.05 542.80,121.60"/>
    </edge>
    <edge id=":s2_9" function="internal">
        <lane id=":s2_9_0" index="0" speed="6.51" length="9.03" shape="542.80,118.40 545.25,118.05 547.00,117.00 548.05,115.25 548.40,112.80"/>
    </edge>
    <edge id=":s2_10" function="internal">
        <lane id=":s2_10_0" index="0" speed="13.89" length="14.40" shape="542.80,118.40 557.20,118.40"/>
    </edge>
    <edge id=":s2_11" function="internal">
        <lane id=":s2_11_0" index="0" speed="8.00" length="14.19" shape="542.80,118.40 546.65,118.95 549.40,120.60 551.05,123.35 551.60,127.20"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" speed="6.51" length="9.03" shape="748.40,127.20 748.05,124.75 747.00,123.00 745.25,121.95 742.80,121.60"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" speed="8.00" length="14.19" shape="748.40,127.20 748.95,123.35 750.60,120.60 753.35,118.95 757.20,118.40"/>
    </edge>
    <edge id=":s3_2" function="internal">
        <lane id=":s3_2_0" index="0" speed="6.51" length="9.03" shape="757.20,121.60 754.75,121.95 753.00,123.00 751.95,124.75 751.60,127.20"/>
    </edge>
    <edge id=":s3_3" function="internal">
        <lane id=":s3_3_0" index="0" speed="13.89" length="14.40" shape="757.20,121.60 742.80,121.60"/>
    </edge>
    <edge id=":s3_4" function="internal">
        <lane id=":s3_4_0" index="0" speed="13.89" length="14.40" shape="742.80,118.40 757.20,118.40"/>
    </edge>
    <edge id=":s3_5" function="internal">
        <lane id=":s3_5_0" index="0" speed="8.00" length="4.07" shape="742.80,118.40 746.65,118.95 746.80,119.04"/>
    </edge>
    <edge id=":s3_6" function="internal">
        <lane id=":s3_6_0" index="0" speed="8.00" length="10.13" shape="746.80,119.04 749.40,120.60 751.05,123.35 751.60,127.20"/>
    </edge>
    <edge id=":s4_0" function="internal">
        <lane id=":s4_0_0" index="0" speed="6.51" length="9.03" shape="948.40,127.20 948.05,124.75 947.00,123.00 945.25,121.95 942.80,121.60"/>
    </edge>
    <edge id=":s4_1" function="internal">
        <lane id=":s4_1_0" index="0" speed="13.89" length="14.40" shape="948.40,127.20 948.40,112.80"/>
    </edge>
    <edge id=":s4_2" function="internal">
        <lane id=":s4_2_0" index="0" speed="8.00" length="14.19" shape="948.40,127.20 948.95,123.35 950.60,120.60 953.35,118.95 957.20,118.40"/>
    </edge>
    <edge id=":s4_3" function="internal">
        <lane id=":s4_3_0" index="0" speed="6.51" length="9.03" shape="957.20,121.60 954.75,121.95 953.00,123.00 951.95,124.75 951.60,127.20"/>
    </edge>
    <edge id=":s4_4" function="internal">
        <lane id=":s4_4_0" index="0" speed="13.89" length="14.40" shape="957.20,121.60 942.80,121.60"/>
    </edge>
    <edge id=":s4_5" function="internal">
        <lane id=":s4_5_0" index="0" speed="8.00" length="14.19" shape="957.20,121.60 953.35,121.05 950.60,119.40 948.95,116.65 948.40,112.80"/>
    </edge>
    <edge id=":s4_6" function="internal">
        <lane id=":s4_6_0" index="0" speed="6.51" length="9.03" shape="951.60,112.80 951.95,115.25 953.00,117.00 954.75,118.05 957.20,118.40"/>
    </edge>
    <edge id=":s4_7" function="internal">
        <lane id=":s4_7_0" index="0" speed="13.89" length="14.40" shape="951.60,112.80 951.60,127.20"/>
    </edge>
    <edge id=":s4_8" function="internal">
        <lane id=":s4_8_0" index="0" speed="8.00" length="14.19" shape="951.60,112.80 951.05,116.65 949.40,119.40 946.65,121.05 942.80,121.60"/>
    </edge>
    <edge id=":s4_9" function="internal">
        <lane id=":s4_9_0" index="0" speed="6.51" length="9.03" shape="942.80,118.40 945.25,118.05 947.00,117.00 948.05,115.25 948.40,112.80"/>
    </edge>
    <edge id=":s4_10" function="internal">
        <lane id=":s4_10_0" index="0" speed="13.89" length="14.40" shape="942.80,118.40 957.20,118.40"/>
    </edge>
    <edge id=":s4_11" function="internal">
        <lane id=":s4_11_0" index="0" speed="8.00" length="14.19" shape="942.80,118.40 946.65,118.95 949.40,120.60 951.05,123.35 951.60,127.20"/>
    </edge>
    <edge id=":s5_0" function="internal">
        <lane id=":s5_0_0" index="0" speed="6.51" length="9.03" shape="1148.40,127.20 1148.05,124.75 1147.00,123.00 1145.25,121.95 1142.80,121.60"/>
    </edge>
    <edge id=":s5_1" function="internal">
        <lane id=":s5_1_0" index="0" speed="8.00" length="14.19" shape="1148.40,127.20 1148.95,123.35 1150.60,120.60 1153.35,118.95 1157.20,118.40"/>
    </edge>
    <edge id=":s5_2" function="internal">
        <lane id=":s5_2_0" index="0" speed="6.51" length="9.03" shape="1157.20,121.60 1154.75,121.95 1153.00,123.00 1151.95,124.75 1151.60,127.20"/>
    </edge>
    <edge id=":s5_3" function="internal">
        <lane id=":s5_3_0" index="0" speed="13.89" length="14.40" shape="1157.20,121.60 1142.80,121.60"/>
    </edge>
    <edge id=":s5_4" function="internal">
        <lane id=":s5_4_0" index="0" speed="13.89" length="14.40" shape="1142.80,118.40 1157.20,118.40"/>
    </edge>
    <edge id=":s5_5" function="internal">
        <lane id=":s5_5_0" index="0" speed="8.00" length="4.07" shape="1142.80,118.40 1146.65,118.95 1146.80,119.04"/>
    </edge>
    <edge id=":s5_6" function="internal">
        <lane id=":s5_6_0" index="0" speed="8.00" length="10.13" shape="1146.80,119.04 1149.40,120.60 1151.05,123.35 1151.60,127.20"/>
    </edge>
    <edge id=":s6_0" function="internal">
        <lane id=":s6_0_0" index="0" speed="6.51" length="9.03" shape="1348.40,127.20 1348.05,124.75 1347.00,123.00 1345.25,121.95 1342.80,121.60"/>
    </edge>
    <edge id=":s6_1" function="internal">
        <lane id=":s6_1_0" index="0" speed="13.89" length="14.40" shape="1348.40,127.20 1348.40,112.80"/>
    </edge>
    <edge id=":s6_2" function="internal">
        <lane id=":s6_2_0" index="0" speed="8.00" length="14.19" shape="1348.40,127.20 1348.95,123.35 1350.60,120.60 1353.35,118.95 1357.20,118.40"/>
    </edge>
    <edge id=":s6_3" function="internal">
        <lane id=":s6_3_0" index="0" speed="6.51" length="9.03" shape="1357.20,121.60 1354.75,121.95 1353.00,123.00 1351.95,124.75 1351.60,127.20"/>
    </edge>
    <edge id=":s6_4" function="internal">
        <lane id=":s6_4_0" index="0" speed="13.89" length="14.40" shape="1357.20,121.60 1342.80,121.60"/>
    </edge>
    <edge id=":s6_5" function="internal">
        <lane id=":s6_5_0" index="0" speed="8.00" length="14.19" shape="1357.20,121.60 1353.35,121.05 1350.60,119.40 1348.95,116.65 1348.40,112.80"/>
    </edge>
    <edge id=":s6_6" function="internal">
        <lane id=":s6_6_0" index="0" speed="6.51" length="9.03" shape="1351.60,112.80 1351.95,115.25 1353.00,117.00 1354.75,118.05 1357.20,118.40"/>
    </edge>
    <edge id=":s6_7" function="internal">
        <lane id=":s6_7_0" index="0" speed="13.89" length="14.40" shape="1351.60,112.80 1351.60,127.20"/>
    </edge>
    <edge id=":s6_8" function="internal">
        <lane id=":s6_8_0" index="0" speed="8.00" length="14.19" shape="1351.60,112.80 1351.05,116.65 1349.40,119.40 1346.65,121.05 1342.80,121.60"/>
    </edge>
    <edge id=":s6_9" function="internal">
        <lane id=":s6_9_0" index="0" speed="6.51" length="9.03" shape="1342.80,118.40 1345.25,118.05 1347.00,117.00 1348.05,115.25 1348.40,112.80"/>
    </edge>
    <edge id=":s6_10" function="internal">
        <lane id=":s6_10_0" index="0" speed="13.89" length="14.40" shape="1342.80,118.40 1357.20,118.40"/>
    </edge>
    <edge id=":s6_11" function="internal">
        <lane id=":s6_11_0" index="0" speed="8.00" length="14.19" shape="1342.80,118.40 1346.65,118.95 1349.40,120.60 1351.05,123.35 1351.60,127.20"/>
    </edge>
    <edge id=":s7_0" function="internal">
        <lane id=":s7_0_0" index="0" speed="6.51" length="9.03" shape="1548.40,127.20 1548.05,124.75 1547.00,123.00 1545.25,121.95 1542.80,121.60"/>
    </edge>
    <edge id=":s7_1" function="internal">
        <lane id=":s7_1_0" index="0" speed="8.00" length="14.19" shape="1548.40,127.20 1548.95,123.35 1550.60,120.60 1553.35,118.95 1557.20,118.40"/>
    </edge>
    <edge id=":s7_2" function="internal">
        <lane id=":s7_2_0" index="0" speed="6.51" length="9.03" shape="1557.20,121.60 1554.75,121.95 1553.00,123.00 1551.95,124.75 1551.60,127.20"/>
    </edge>
    <edge id=":s7_3" function="internal">
        <lane id=":s7_3_0" index="0" speed="13.89" length="14.40" shape="1557.20,121.60 1542.80,121.60"/>
    </edge>
    <edge id=":s7_4" function="internal">
        <lane id=":s7_4_0" index="0" speed="13.89" length="14.40" shape="1542.80,118.40 1557.20,118.40"/>
    </edge>
    <edge id=":s7_5" function="internal">
        <lane id=":s7_5_0" index="0" speed="8.00" length="4.07" shape="1542.80,118.40 1546.65,118.95 1546.80,119.04"/>
    </edge>
    <edge id=":s7_6" function="internal">
        <lane id=":s7_6_0" index="0" speed="8.00" length="10.13" shape="1546.80,119.04 1549.40,120.60 1551.05,123.35 1551.60,127.20"/>
    </edge>
    <edge id=":s8_0" function="internal">
        <lane id=":s8_0_0" index="0" speed="6.51" length="9.03" shape="1748.40,127.20 1748.05,124.75 1747.00,123.00 1745.25,121.95 1742.80,121.60"/>
    </edge>
    <edge id=":s8_1" function="internal">
        <lane id=":s8_1_0" index="0" speed="13.89" length="14.40" shape="1748.40,127.20 1748.40,112.80"/>
    </edge>
    <edge id=":s8_2" function="internal">
        <lane id=":s8_2_0" index="0" speed="13.89" length="14.40" shape="1751.60,112.80 1751.60,127.20"/>
    </edge>
    <edge id=":s8_3" function="internal">
        <lane id=":s8_3_0" index="0" speed="8.00" length="14.19" shape="1751.60,112.80 1751.05,116.65 1749.40,119.40 1746.65,121.05 1742.80,121.60"/>
    </edge>
    <edge id=":s8_4" function="internal">
        <lane id=":s8_4_0" index="0" speed="6.51" length="9.03" shape="1742.80,118.40 1745.25,118.05 1747.00,117.00 1748.05,115.25 1748.40,112.80"/>
    </edge>
    <edge id=":s8_5" function="internal">
        <lane id=":s8_5_0" index="0" speed="8.00" length="14.19" shape="1742.80,118.40 1746.65,118.95 1749.40,120.60 1751.05,123.35 1751.60,127.20"/>
    </edge>

    <edge id="a0_a1" from="a0" to="a1" priority="10">
        <lane id="a0_a1_0" index="0" speed="13.89" length="185.60" shape="157.20,315.20 342.80,315.20"/>
        <lane id="a0_a1_1" index="1" speed="13.89" length="185.60" shape="157.20,318.40 342.80,318.40"/>
    </edge>
    <edge id="a0_aW" from="a0" to="aW" priority="10">
        <lane id="a0_aW_0" index="0" speed="13.89" length="142.80" shape="142.80,324.80 0.00,324.80"/>
        <lane id="a0_aW_1" index="1" speed="13.89" length="142.80" shape="142.80,321.60 0.00,321.60"/>
    </edge>
    <edge id="a0_n0" from="a0" to="n0" priority="2">
        <lane id="a0_n0_0" index="0" speed="13.89" length="186.40" shape="151.60,330.40 151.60,516.80"/>
    </edge>
    <edge id="a0_s0" from="a0" to="s0" priority="2">
        <lane id="a0_s0_0" index="0" speed="13.89" length="182.40" shape="148.40,309.60 148.40,127.20"/>
    </edge>
    <edge id="a1_a0" from="a1" to="a0" priority="10">
        <lane id="a1_a0_0" index="0" speed="13.89" length="185.60" shape="342.80,324.80 157.20,324.80"/>
        <lane id="a1_a0_1" index="1" speed="13.89" length="185.60" shape="342.80,321.60 157.20,321.60"/>
    </edge>
    <edge id="a1_a2" from="a1" to="a2" priority="10">
        <lane id="a1_a2_0" index="0" speed="13.89" length="185.60" shape="357.20,315.20 542.80,315.20"/>
        <lane id="a1_a2_1" index="1" speed="13.89" length="185.60" shape="357.20,318.40 542.80,318.40"/>
    </edge>
    <edge id="a1_n1" from="a1" to="n1" priority="2">
        <lane id="a1_n1_0" index="0" speed="13.89" length="182.40" shape="351.60,330.40 351.60,512.80"/>
    </edge>
    <edge id="a1_s1" from="a1" to="s1" priority="2">
        <lane id="a1_s1_0" index="0" speed="13.89" length="182.40" shape="348.40,309.60 348.40,127.20"/>
    </edge>
    <edge id="a2_a1" from="a2" to="a1" priority="10">
        <lane id="a2_a1_0" index="0" speed="13.89" length="185.60" shape="542.80,324.80 357.20,324.80"/>
        <lane id="a2_a1_1" index="1" speed="13.89" length="185.60" shape="542.80,321.60 357.20,321.60"/>
    </edge>
    <edge id="a2_a3" from="a2" to="a3" priority="10">
        <lane id="a2_a3_0" index="0" speed="13.89" length="185.60" shape="557.20,315.20 742.80,315.20"/>
        <lane id="a2_a3_1" index="1" speed="13.89" length="185.60" shape="557.20,318.40 742.80,318.40"/>
    </edge>
    <edge id="a2_n2" from="a2" to="n2" priority="2">
        <lane id="a2_n2_0" index="0" speed="13.89" length="182.40" shape="551.60,330.40 551.60,512.80"/>
    </edge>
    <edge id="a2_s2" from="a2" to="s2" priority="2">
        <lane id="a2_s2_0" index="0" speed="13.89" length="182.40" shape="548.40,309.60 548.40,127.20"/>
    </edge>
    <edge id="a3_a2" from="a3" to="a2" priority="10">
        <lane id="a3_a2_0" index="0" speed="13.89" length="185.60" shape="742.80,324.80 557.20,324.80"/>
        <lane id="a3_a2_1" index="1" speed="13.89" length="185.60" shape="742.80,321.60 557.20,321.60"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="10">
        <lane id="a3_a4_0" index="0" speed="13.89" length="185.60" shape="757.20,315.20 942.80,315.20"/>
        <lane id="a3_a4_1" index="1" speed="13.89" length="185.60" shape="757.20,318.40 942.80,318.40"/>
    </edge>
    <edge id="a3_n3" from="a3" to="n3" priority="2">
        <lane id="a3_n3_0" index="0" speed="13.89" length="182.40" shape="751.60,330.40 751.60,512.80"/>
    </edge>
    <edge id="a3_s3" from="a3" to="s3" priority="2">
        <lane id="a3_s3_0" index="0" speed="13.89" length="182.40" shape="748.40,309.60 748.40,127.20"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="10">
        <lane id="a4_a3_0" index="0" speed="13.89" length="185.60" shape="942.80,324.80 757.20,324.80"/>
        <lane id="a4_a3_1" index="1" speed="13.89" length="185.60" shape="942.80,321.60 757.20,321.60"/>
    </edge>
    <edge id="a4_a5" from="a4" to="a5" priority="10">
        <lane id="a4_a5_0" index="0" speed="13.89" length="185.60" shape="957.20,315.20 1142.80,315.20"/>
        <lane id="a4_a5_1" index="1" speed="13.89" length="185.60" shape="957.20,318.40 1142.80,318.40"/>
    </edge>
    <edge id="a4_n4" from="a4" to="n4" priority="2">
        <lane id="a4_n4_0" index="0" speed="13.89" length="182.40" shape="951.60,330.40 951.60,512.80"/>
    </edge>
    <edge id="a4_s4" from="a4" to="s4" priority="2">
        <lane id="a4_s4_0" index="0" speed="13.89" length="182.40" shape="948.40,309.60 948.40,127.20"/>
    </edge>
    <edge id="a5_a4" from="a5" to="a4" priority="10">
        <lane id="a5_a4_0" index="0" speed="13.89" length="185.60" shape="1142.80,324.80 957.20,324.80"/>
        <lane id="a5_a4_1" index="1" speed="13.89" length="185.60" shape="1142.80,321.60 957.20,321.60"/>
    </edge>
    <edge id="a5_a6" from="a5" to="a6" priority="10">
        <lane id="a5_a6_0" index="0" speed="13.89" length="185.60" shape="1157.20,315.20 1342.80,315.20"/>
        <lane id="a5_a6_1" index="1" speed="13.89" length="185.60" shape="1157.20,318.40 1342.80,318.40"/>
    </edge>
    <edge id="a5_n5" from="a5" to="n5" priority="2">
        <lane id="a5_n5_0" index="0" speed="13.89" length="182.40" shape="1151.60,330.40 1151.60,512.80"/>
    </edge>
    <edge id="a5_s5" from="a5" to="s5" priority="2">
        <lane id="a5_s5_0" index="0" speed="13.89" length="182.40" shape="1148.40,309.60 1148.40,127.20"/>
    </edge>
    <edge id="a6_a5" from="a6" to="a5" priority="10">
        <lane id="a6_a5_0" index="0" speed="13.89" length="185.60" shape="1342.80,324.80 1157.20,324.80"/>
        <lane id="a6_a5_1" index="1" speed="13.89" length="185.60" shape="1342.80,321.60 1157.20,321.60"/>
    </edge>
    <edge id="a6_a7" from="a6" to="a7" priority="10">
        <lane id="a6_a7_0" index="0" speed="13.89" length="185.60" shape="1357.20,315.20 1542.80,315.20"/>
        <lane id="a6_a7_1" index="1" speed="13.89" length="185.60" shape="1357.20,318.40 1542.80,318.40"/>
    </edge>
    <edge id="a6_n6" from="a6" to="n6" priority="2">
        <lane id="a6_n6_0" index="0" speed="13.89" length="182.40" shape="1351.60,330.40 1351.60,512.80"/>
    </edge>
    <edge id="a6_s6" from="a6" to="s6" priority="2">
        <lane id="a6_s6_0" index="0" speed="13.89" length="182.40" shape="1348.40,309.60 1348.40,127.20"/>
    </edge>
    <edge id="a7_a6" from="a7" to="a6" priority="10">
        <lane id="a7_a6_0" index="0" speed="13.89" length="185.60" shape="1542.80,324.80 1357.20,324.80"/>
        <lane id="a7_a6_1" index="1" speed="13.89" length="185.60" shape="1542.80,321.60 1357.20,321.60"/>
    </edge>
    <edge id="a7_a8" from="a7" to="a8" priority="10">
        <lane id="a7_a8_0" index="0" speed="13.89" length="185.60" shape="1557.20,315.20 1742.80,315.20"/>
        <lane id="a7_a8_1" index="1" speed="13.89" length="185.60" shape="1557.20,318.40 1742.80,318.40"/>
    </edge>
    <edge id="a7_n7" from="a7" to="n7" priority="2">
        <lane id="a7_n7_0" index="0" speed="13.89" length="182.40" shape="1551.60,330.40 1551.60,512.80"/>
    </edge>
    <edge id="a7_s7" from="a7" to="s7" priority="2">
        <lane id="a7_s7_0" index="0" speed="13.89" length="182.40" shape="1548.40,309.60 1548.40,127.20"/>
    </edge>
    <edge id="a8_a7" from="a8" to="a7" priority="10">
        <lane id="a8_a7_0" index="0" speed="13.89" length="185.60" shape="1742.80,324.80 1557.20,324.80"/>
        <lane id="a8_a7_1" index="1" speed="13.89" length="185.60" shape="1742.80,321.60 1557.20,321.60"/>
    </edge>
    <edge id="a8_aE" from="a8" to="aE" priority="10">
        <lane id="a8_aE_0" index="0" speed="13.89" length="142.80" shape="1757.20,315.20 1900.00,315.20"/>
        <lane id="a8_aE_1" index="1" speed="13.89" length="142.80" shape="1757.20,318.40 1900.00,318.40"/>
    </edge>
    <edge id="a8_n8" from="a8" to="n8" priority="2">
        <lane id="a8_n8_0" index="0" speed="13.89" length="186.40" shape="1751.60,330.40 1751.60,516.80"/>
    </edge>
    <edge id="a8_s8" from="a8" to="s8" priority="2">
        <lane id="a8_s8_0" index="0" speed="13.89" length="182.40" shape="1748.40,309.60 1748.40,127.20"/>
    </edge>
    <edge id="aE_a8" from="aE" to="a8" priority="10">
        <lane id="aE_a8_0" index="0" speed="13.89" length="142.80" shape="1900.00,324.80 1757.20,324.80"/>
        <lane id="aE_a8_1" index="1" speed="13.89" length="142.80" shape="1900.00,321.60 1757.20,321.60"/>
    </edge>
    <edge id="aW_a0" from="aW" to="a0" priority="10">
        <lane id="aW_a0_0" index="0" speed="13.89" length="142.80" shape="0.00,315.20 142.80,315.20"/>
        <lane id="aW_a0_1" index="1" speed="13.89" length="142.80" shape="0.00,318.40 142.80,318.40"/>
    </edge>
    <edge id="n0_a0" from="n0" to="a0" priority="2">
        <lane id="n0_a0_0" index="0" speed="13.89" length="186.40" shape="148.40,516.80 148.40,330.40"/>
    </edge>
    <edge id="n0_n1" from="n0" to="n1" priority="2">
        <lane id="n0_n1_0" index="0" speed="13.89" length="189.60" shape="153.20,518.40 342.80,518.40"/>
    </edge>
    <edge id="n1_a1" from="n1" to="a1" priority="2">
        <lane id="n1_a1_0" index="0" speed="13.89" length="182.40" shape="348.40,512.80 348.40,330.40"/>
    </edge>
    <edge id="n1_n0" from="n1" to="n0" priority="2">
        <lane id="n1_n0_0" index="0" speed="13.89" length="189.60" shape="342.80,521.60 153.20,521.60"/>
    </edge>
    <edge id="n1_n2" from="n1" to="n2" priority="2">
        <lane id="n1_n2_0" index="0" speed="13.89" length="185.60" shape="357.20,518.40 542.80,518.40"/>
    </edge>
    <edge id="n1_nn1" from="n1" to="nn1" priority="1">
        <lane id="n1_nn1_0" index="0" speed="13.89" length="112.80" shape="351.60,527.20 351.60,640.00"/>
    </edge>
    <edge id="n2_a2" from="n2" to="a2" priority="2">
        <lane id="n2_a2_0" index="0" speed="13.89" length="182.40" shape="548.40,512.80 548.40,330.40"/>
    </edge>
    <edge id="n2_n1" from="n2" to="n1" priority="2">
        <lane id="n2_n1_0" index="0" speed="13.89" length="185.60" shape="542.80,521.60 357.20,521.60"/>
    </edge>
    <edge id="n2_n3" from="n2" to="n3" priority="2">
        <lane id="n2_n3_0" index="0" speed="13.89" length="185.60" shape="557.20,518.40 742.80,518.40"/>
    </edge>
    <edge id="n3_a3" from="n3" to="a3" priority="2">
        <lane id="n3_a3_0" index="0" speed="13.89" length="182.40" shape="748.40,512.80 748.40,330.40"/>
    </edge>
    <edge id="n3_n2" from="n3" to="n2" priority="2">
        <lane id="n3_n2_0" index="0" speed="13.89" length="185.60" shape="742.80,521.60 557.20,521.60"/>
    </edge>
    <edge id="n3_n4" from="n3" to="n4" priority="2">
        <lane id="n3_n4_0" index="0" speed="13.89" length="185.60" shape="757.20,518.40 942.80,518.40"/>
    </edge>
    <edge id="n3_nn3" from="n3" to="nn3" priority="1">
        <lane id="n3_nn3_0" index="0" speed="13.89" length="112.80" shape="751.60,527.20 751.60,640.00"/>
    </edge>
    <edge id="n4_a4" from="n4" to="a4" priority="2">
        <lane id="n4_a4_0" index="0" speed="13.89" length="182.40" shape="948.40,512.80 948.40,330.40"/>
    </edge>
    <edge id="n4_n3" from="n4" to="n3" priority="2">
        <lane id="n4_n3_0" index="0" speed="13.89" length="185.60" shape="942.80,521.60 757.20,521.60"/>
    </edge>
    <edge id="n4_n5" from="n4" to="n5" priority="2">
        <lane id="n4_n5_0" index="0" speed="13.89" length="185.60" shape="957.20,518.40 1142.80,518.40"/>
    </edge>
    <edge id="n5_a5" from="n5" to="a5" priority="2">
        <lane id="n5_a5_0" index="0" speed="13.89" length="182.40" shape="1148.40,512.80 1148.40,330.40"/>
    </edge>
    <edge id="n5_n4" from="n5" to="n4" priority="2">
        <lane id="n5_n4_0" index="0" speed="13.89" length="185.60" shape="1142.80,521.60 957.20,521.60"/>
    </edge>
    <edge id="n5_n6" from="n5" to="n6" priority="2">
        <lane id="n5_n6_0" index="0" speed="13.89" length="185.60" shape="1157.20,518.40 1342.80,518.40"/>
    </edge>
    <edge id="n5_nn5" from="n5" to="nn5" priority="1">
        <lane id="n5_nn5_0" index="0" speed="13.89" length="112.80" shape="1151.60,527.20 1151.60,640.00"/>
    </edge>
    <edge id="n6_a6" from="n6" to="a6" priority="2">
        <lane id="n6_a6_0" index="0" speed="13.89" length="182.40" shape="1348.40,512.80 1348.40,330.40"/>
    </edge>
    <edge id="n6_n5" from="n6" to="n5" priority="2">
        <lane id="n6_n5_0" index="0" speed="13.89" length="185.60" shape="1342.80,521.60 1157.20,521.60"/>
    </edge>
    <edge id="n6_n7" from="n6" to="n7" priority="2">
        <lane id="n6_n7_0" index="0" speed="13.89" length="185.60" shape="1357.20,518.40 1542.80,518.40"/>
    </edge>
    <edge id="n7_a7" from="n7" to="a7" priority="2">
        <lane id="n7_a7_0" index="0" speed="13.89" length="182.40" shape="1548.40,512.80 1548.40,330.40"/>
    </edge>
    <edge id="n7_n6" from="n7" to="n6" priority="2">
        <lane id="n7_n6_0" index="0" speed="13.89" length="185.60" shape="1542.80,521.60 1357.20,521.60"/>
    </edge>
    <edge id="n7_n8" from="n7" to="n8" priority="2">
        <lane id="n7_n8_0" index="0" speed="13.89" length="189.60" shape="1557.20,518.40 1746.80,518.40"/>
    </edge>
    <edge id="n7_nn7" from="n7" to="nn7" priority="1">
        <lane id="n7_nn7_0" index="0" speed="13.89" length="112.80" shape="1551.60,527.20 1551.60,640.00"/>
    </edge>
    <edge id="n8_a8" from="n8" to="a8" priority="2">
        <lane id="n8_a8_0" index="0" speed="13.89" length="186.40" shape="1748.40,516.80 1748.40,330.40"/>
    </edge>
    <edge id="n8_n7" from="n8" to="n7" priority="2">
        <lane id="n8_n7_0" index="0" speed="13.89" length="189.60" shape="1746.80,521.60 1557.20,521.60"/>
    </edge>
    <edge id="nn1_n1" from="nn1" to="n1" priority="1">
        <lane id="nn1_n1_0" index="0" speed="13.89" length="112.80" shape="348.40,640.00 348.40,527.20"/>
    </edge>
    <edge id="nn3_n3" from="nn3" to="n3" priority="1">
        <lane id="nn3_n3_0" index="0" speed="13.89" length="112.80" shape="748.40,640.00 748.40,527.20"/>
    </edge>
    <edge id="nn5_n5" from="nn5" to="n5" priority="1">
        <lane id="nn5_n5_0" index="0" speed="13.89" length="112.80" shape="1148.40,640.00 1148.40,527.20"/>
    </edge>
    <edge id="nn7_n7" from="nn7" to="n7" priority="1">
        <lane id="nn7_n7_0" index="0" speed="13.89" length="112.80" shape="1548.40,640.00 1548.40,527.20"/>
    </edge>
    <edge id="s0_a0" from="s0" to="a0" priority="2">
        <lane id="s0_a0_0" index="0" speed="13.89" length="182.40" shape="151.60,127.20 151.60,309.60"/>
    </edge>
    <edge id="s0_s1" from="s0" to="s1" priority="2">
        <lane id="s0_s1_0" index="0" speed="13.89" length="185.60" shape="157.20,118.40 342.80,118.40"/>
    </edge>
    <edge id="s0_ss0" from="s0" to="ss0" priority="1">
        <lane id="s0_ss0_0" index="0" speed="13.89" length="112.80" shape="148.40,112.80 148.40,0.00"/>
    </edge>
    <edge id="s1_a1" from="s1" to="a1" priority="2">
        <lane id="s1_a1_0" index="0" speed="13.89" length="182.40" shape="351.60,127.20 351.60,309.60"/>
    </edge>
    <edge id="s1_s0" from="s1" to="s0" priority="2">
        <lane id="s1_s0_0" index="0" speed="13.89" length="185.60" shape="342.80,121.60 157.20,121.60"/>
    </edge>
    <edge id="s1_s2" from="s1" to="s2" priority="2">
        <lane id="s1_s2_0" index="0" speed="13.89" length="185.60" shape="357.20,118.40 542.80,118.40"/>
    </edge>
    <edge id="s2_a2" from="s2" to="a2" priority="2">
        <lane id="s2_a2_0" index="0" speed="13.89" length="182.40" shape="551.60,127.20 551.60,309.60"/>
    </edge>
    <edge id="s2_s1" from="s2" to="s1" priority="2">
        <lane id="s2_s1_0" index="0" speed="13.89" length="185.60" shape="542.80,121.60 357.20,121.60"/>
    </edge>
    <edge id="s2_s3" from="s2" to="s3" priority="2">
        <lane id="s2_s3_0" index="0" speed="13.89" length="185.60" shape="557.20,118.40 742.80,118.40"/>
    </edge>
    <edge id="s2_ss2" from="s2" to="ss2" priority="1">
        <lane id="s2_ss2_0" index="0" speed="13.89" length="112.80" shape="548.40,112.80 548.40,0.00"/>
    </edge>
    <edge id="s3_a3" from="s3" to="a3" priority="2">
        <lane id="s3_a3_0" index="0" speed="13.89" length="182.40" shape="751.60,127.20 751.60,309.60"/>
    </edge>
    <edge id="s3_s2" from="s3" to="s2" priority="2">
        <lane id="s3_s2_0" index="0" speed="13.89" length="185.60" shape="742.80,121.60 557.20,121.60"/>
    </edge>
    <edge id="s3_s4" from="s3" to="s4" priority="2">
        <lane id="s3_s4_0" index="0" speed="13.89" length="185.60" shape="757.20,118.40 942.80,118.40"/>
    </edge>
    <edge id="s4_a4" from="s4" to="a4" priority="2">
        <lane id="s4_a4_0" index="0" speed="13.89" length="182.40" shape="951.60,127.20 951.60,309.60"/>
    </edge>
    <edge id="s4_s3" from="s4" to="s3" priority="2">
        <lane id="s4_s3_0" index="0" speed="13.89" length="185.60" shape="942.80,121.60 757.20,121.60"/>
    </edge>
    <edge id="s4_s5" from="s4" to="s5" priority="2">
        <lane id="s4_s5_0" index="0" speed="13.89" length="185.60" shape="957.20,118.40 1142.80,118.40"/>
    </edge>
    <edge id="s4_ss4" from="s4" to="ss4" priority="1">
        <lane id="s4_ss4_0" index="0" speed="13.89" length="112.80" shape="948.40,112.80 948.40,0.00"/>
    </edge>
    <edge id="s5_a5" from="s5" to="a5" priority="2">
        <lane id="s5_a5_0" index="0" speed="13.89" length="182.40" shape="1151.60,127.20 1151.60,309.60"/>
    </edge>
    <edge id="s5_s4" from="s5" to="s4" priority="2">
        <lane id="s5_s4_0" index="0" speed="13.89" length="185.60" shape="1142.80,121.60 957.20,121.60"/>
    </edge>
    <edge id="s5_s6" from="s5" to="s6" priority="2">
        <lane id="s5_s6_0" index="0" speed="13.89" length="185.60" shape="1157.20,118.40 1342.80,118.40"/>
    </edge>
    <edge id="s6_a6" from="s6" to="a6" priority="2">
        <lane id="s6_a6_0" index="0" speed="13.89" length="182.40" shape="1351.60,127.20 1351.60,309.60"/>
    </edge>
    <edge id="s6_s5" from="s6" to="s5" priority="2">
        <lane id="s6_s5_0" index="0" speed="13.89" length="185.60" shape="1342.80,121.60 1157.20,121.60"/>
    </edge>
    <edge id="s6_s7" from="s6" to="s7" priority="2">
        <lane id="s6_s7_0" index="0" speed="13.89" length="185.60" shape="1357.20,118.40 1542.80,118.40"/>
    </edge>
    <edge id="s6_ss6" from="s6" to="ss6" priority="1">
        <lane id="s6_ss6_0" index="0" speed="13.89" length="112.80" shape="1348.40,112.80 1348.40,0.00"/>
    </edge>
    <edge id="s7_a7" from="s7" to="a7" priority="2">
        <lane id="s7_a7_0" index="0" speed="13.89" length="182.40" shape="1551.60,127.20 1551.60,309.60"/>
    </edge>
    <edge id="s7_s6" from="s7" to="s6" priority="2">
        <lane id="s7_s6_0" index="0" speed="13.89" length="185.60" shape="1542.80,121.60 1357.20,121.60"/>
    </edge>
    <edge id="s7_s8" from="s7" to="s8" priority="2">
        <lane id="s7_s8_0" index="0" speed="13.89" length="185.60" shape="1557.20,118.40 1742.80,118.40"/>
    </edge>
    <edge id="s8_a8" from="s8" to="a8" priority="2">
        <lane id="s8_a8_0" index="0" speed="13.89" length="182.40" shape="1751.60,127.20 1751.60,309.60"/>
    </edge>
    <edge id="s8_s7" from="s8" to="s7" priority="2">
        <lane id="s8_s7_0" index="0" speed="13.89" length="185.60" shape="1742.80,121.60 1557.20,121.60"/>
    </edge>
    <edge id="s8_ss8" from="s8" to="ss8" priority="1">
        <lane id="s8_ss8_0" index="0" speed="13.89" length="112.80" shape="1748.40,112.80 1748.40,0.00"/>
    </edge>
    <edge id="ss0_s0" from="ss0" to="s0" priority="1">
        <lane id="ss0_s0_0" index="0" speed="13.89" length="112.80" shape="151.60,0.00 151.60,112.80"/>
    </edge>
    <edge id="ss2_s2" from="ss2" to="s2" priority="1">
        <lane id="ss2_s2_0" index="0" speed="13.89" length="112.80" shape="551.60,0.00 551.60,112.80"/>
    </edge>
    <edge id="ss4_s4" from="ss4" to="s4" priority="1">
        <lane id="ss4_s4_0" index="0" speed="13.89" length="112.80" shape="951.60,0.00 951.60,112.80"/>
    </edge>
    <edge id="ss6_s6" from="ss6" to="s6" priority="1">
        <lane id="ss6_s6_0" index="0" speed="13.89" length="112.80" shape="1351.60,0.00 1351.60,112.80"/>
    </edge>
    <edge id="ss8_s8" from="ss8" to="s8" priority="1">
        <lane id="ss8_s8_0" index="0" speed="13.89" length="112.80" shape="1751.60,0.00 1751.60,112.80"/>
    </edge>

    <tlLogic id="a4" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="a0" type="priority_stop" x="150.00" y="320.00" incLanes="n0_a0_0 a1_a0_0 a1_a0_1 s0_a0_0 aW_a0_0 aW_a0_1" intLanes=":a0_0_0 :a0_1_0 :a0_2_0 :a0_3_0 :a0_4_0 :a0_4_1 :a0_14_0 :a0_7_0 :a0_8_0 :a0_9_0 :a0_10_0 :a0_11_0 :a0_11_1 :a0_15_0" shape="146.80,330.40 153.20,330.40 153.64,328.18 154.20,327.40 154.98,326.84 155.98,326.51 157.20,326.40 157.20,313.60 154.98,313.16 154.20,312.60 153.64,311.82 153.31,310.82 153.20,309.60 146.80,309.60 146.36,311.82 145.80,312.60 145.02,313.16 144.02,313.49 142.80,313.60 142.80,326.40 145.02,326.84 145.80,327.40 146.36,328.18 146.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a1" type="priority_stop" x="350.00" y="320.00" incLanes="n1_a1_0 a2_a1_0 a2_a1_1 s1_a1_0 a0_a1_0 a0_a1_1" intLanes=":a1_0_0 :a1_1_0 :a1_2_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_14_0 :a1_7_0 :a1_8_0 :a1_9_0 :a1_10_0 :a1_11_0 :a1_11_1 :a1_15_0" shape="346.80,330.40 353.20,330.40 353.64,328.18 354.20,327.40 354.98,326.84 355.98,326.51 357.20,326.40 357.20,313.60 354.98,313.16 354.20,312.60 353.64,311.82 353.31,310.82 353.20,309.60 346.80,309.60 346.36,311.82 345.80,312.60 345.02,313.16 344.02,313.49 342.80,313.60 342.80,326.40 345.02,326.84 345.80,327.40 346.36,328.18 346.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a2" type="priority_stop" x="550.00" y="320.00" incLanes="n2_a2_0 a3_a2_0 a3_a2_1 s2_a2_0 a1_a2_0 a1_a2_1" intLanes=":a2_0_0 :a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_14_0 :a2_7_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1 :a2_15_0" shape="546.80,330.40 553.20,330.40 553.64,328.18 554.20,327.40 554.98,326.84 555.98,326.51 557.20,326.40 557.20,313.60 554.98,313.16 554.20,312.60 553.64,311.82 553.31,310.82 553.20,309.60 546.80,309.60 546.36,311.82 545.80,312.60 545.02,313.16 544.02,313.49 542.80,313.60 542.80,326.40 545.02,326.84 545.80,327.40 546.36,328.18 546.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a3" type="priority_stop" x="750.00" y="320.00" incLanes="n3_a3_0 a4_a3_0 a4_a3_1 s3_a3_0 a2_a3_0 a2_a3_1" intLanes=":a3_0_0 :a3_1_0 :a3_2_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_14_0 :a3_7_0 :a3_8_0 :a3_9_0 :a3_10_0 :a3_11_0 :a3_11_1 :a3_15_0" shape="746.80,330.40 753.20,330.40 753.64,328.18 754.20,327.40 754.98,326.84 755.98,326.51 757.20,326.40 757.20,313.60 754.98,313.16 754.20,312.60 753.64,311.82 753.31,310.82 753.20,309.60 746.80,309.60 746.36,311.82 745.80,312.60 745.02,313.16 744.02,313.49 742.80,313.60 742.80,326.40 745.02,326.84 745.80,327.40 746.36,328.18 746.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a4" type="traffic_light" x="950.00" y="320.00" incLanes="n4_a4_0 a5_a4_0 a5_a4_1 s4_a4_0 a3_a4_0 a3_a4_1" intLanes=":a4_0_0 :a4_1_0 :a4_14_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_15_0 :a4_7_0 :a4_8_0 :a4_16_0 :a4_10_0 :a4_11_0 :a4_11_1 :a4_17_0" shape="946.80,330.40 953.20,330.40 953.64,328.18 954.20,327.40 954.98,326.84 955.98,326.51 957.20,326.40 957.20,313.60 954.98,313.16 954.20,312.60 953.64,311.82 953.31,310.82 953.20,309.60 946.80,309.60 946.36,311.82 945.80,312.60 945.02,313.16 944.02,313.49 942.80,313.60 942.80,326.40 945.02,326.84 945.80,327.40 946.36,328.18 946.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a5" type="priority_stop" x="1150.00" y="320.00" incLanes="n5_a5_0 a6_a5_0 a6_a5_1 s5_a5_0 a4_a5_0 a4_a5_1" intLanes=":a5_0_0 :a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_14_0 :a5_7_0 :a5_8_0 :a5_9_0 :a5_10_0 :a5_11_0 :a5_11_1 :a5_15_0" shape="1146.80,330.40 1153.20,330.40 1153.64,328.18 1154.20,327.40 1154.98,326.84 1155.98,326.51 1157.20,326.40 1157.20,313.60 1154.98,313.16 1154.20,312.60 1153.64,311.82 1153.31,310.82 1153.20,309.60 1146.80,309.60 1146.36,311.82 1145.80,312.60 1145.02,313.16 1144.02,313.49 1142.80,313.60 1142.80,326.40 1145.02,326.84 1145.80,327.40 1146.36,328.18 1146.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a6" type="priority_stop" x="1350.00" y="320.00" incLanes="n6_a6_0 a7_a6_0 a7_a6_1 s6_a6_0 a5_a6_0 a5_a6_1" intLanes=":a6_0_0 :a6_1_0 :a6_2_0 :a6_3_0 :a6_4_0 :a6_4_1 :a6_14_0 :a6_7_0 :a6_8_0 :a6_9_0 :a6_10_0 :a6_11_0 :a6_11_1 :a6_15_0" shape="1346.80,330.40 1353.20,330.40 1353.64,328.18 1354.20,327.40 1354.98,326.84 1355.98,326.51 1357.20,326.40 1357.20,313.60 1354.98,313.16 1354.20,312.60 1353.64,311.82 1353.31,310.82 1353.20,309.60 1346.80,309.60 1346.36,311.82 1345.80,312.60 1345.02,313.16 1344.02,313.49 1342.80,313.60 1342.80,326.40 1345.02,326.84 1345.80,327.40 1346.36,328.18 1346.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a7" type="priority_stop" x="1550.00" y="320.00" incLanes="n7_a7_0 a8_a7_0 a8_a7_1 s7_a7_0 a6_a7_0 a6_a7_1" intLanes=":a7_0_0 :a7_1_0 :a7_2_0 :a7_3_0 :a7_4_0 :a7_4_1 :a7_14_0 :a7_7_0 :a7_8_0 :a7_9_0 :a7_10_0 :a7_11_0 :a7_11_1 :a7_15_0" shape="1546.80,330.40 1553.20,330.40 1553.64,328.18 1554.20,327.40 1554.98,326.84 1555.98,326.51 1557.20,326.40 1557.20,313.60 1554.98,313.16 1554.20,312.60 1553.64,311.82 1553.31,310.82 1553.20,309.60 1546.80,309.60 1546.36,311.82 1545.80,312.60 1545.02,313.16 1544.02,313.49 1542.80,313.60 1542.80,326.40 1545.02,326.84 1545.80,327.40 1546.36,328.18 1546.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a8" type="priority_stop" x="1750.00" y="320.00" incLanes="n8_a8_0 aE_a8_0 aE_a8_1 s8_a8_0 a7_a8_0 a7_a8_1" intLanes=":a8_0_0 :a8_1_0 :a8_2_0 :a8_3_0 :a8_4_0 :a8_4_1 :a8_14_0 :a8_7_0 :a8_8_0 :a8_9_0 :a8_10_0 :a8_11_0 :a8_11_1 :a8_15_0" shape="1746.80,330.40 1753.20,330.40 1753.64,328.18 1754.20,327.40 1754.98,326.84 1755.98,326.51 1757.20,326.40 1757.20,313.60 1754.98,313.16 1754.20,312.60 1753.64,311.82 1753.31,310.82 1753.20,309.60 1746.80,309.60 1746.36,311.82 1745.80,312.60 1745.02,313.16 1744.02,313.49 1742.80,313.60 1742.80,326.40 1745.02,326.84 1745.80,327.40 1746.36,328.18 1746.69,329.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="aE" type="dead_end" x="1900.00" y="320.00" incLanes="a8_aE_0 a8_aE_1" intLanes="" shape="1900.00,320.00 1900.00,313.60 1900.00,320.00"/>
    <junction id="aW" type="dead_end" x="0.00" y="320.00" incLanes="a0_aW_0 a0_aW_1" intLanes="" shape="0.00,320.00 0.00,326.40 0.00,320.00"/>
    <junction id="n0" type="priority" x="150.00" y="520.00" incLanes="n1_n0_0 a0_n0_0" intLanes=":n0_0_0 :n0_1_0" shape="153.20,523.20 153.20,516.80 146.80,516.80 147.51,520.36 148.40,521.60 149.64,522.49 151.24,523.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1" type="allway_stop" x="350.00" y="520.00" incLanes="nn1_n1_0 n2_n1_0 a1_n1_0 n0_n1_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0 :n1_9_0 :n1_10_0 :n1_11_0" shape="346.80,527.20 353.20,527.20 353.64,524.98 354.20,524.20 354.98,523.64 355.98,523.31 357.20,523.20 357.20,516.80 354.98,516.36 354.20,515.80 353.64,515.02 353.31,514.02 353.20,512.80 346.80,512.80 346.36,515.02 345.80,515.80 345.02,516.36 344.02,516.69 342.80,516.80 342.80,523.20 345.02,523.64 345.80,524.20 346.36,524.98 346.69,525.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n2" type="allway_stop" x="550.00" y="520.00" incLanes="n3_n2_0 a2_n2_0 n1_n2_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0 :n2_4_0 :n2_5_0" shape="557.20,523.20 557.20,516.80 554.98,516.36 554.20,515.80 553.64,515.02 553.31,514.02 553.20,512.80 546.80,512.80 546.36,515.02 545.80,515.80 545.02,516.36 544.02,516.69 542.80,516.80 542.80,523.20">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n3" type="allway_stop" x="750.00" y="520.00" incLanes="nn3_n3_0 n4_n3_0 a3_n3_0 n2_n3_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0 :n3_9_0 :n3_10_0 :n3_11_0" shape="746.80,527.20 753.20,527.20 753.64,524.98 754.20,524.20 754.98,523.64 755.98,523.31 757.20,523.20 757.20,516.80 754.98,516.36 754.20,515.80 753.64,515.02 753.31,514.02 753.20,512.80 746.80,512.80 746.36,515.02 745.80,515.80 745.02,516.36 744.02,516.69 742.80,516.80 742.80,523.20 745.02,523.64 745.80,524.20 746.36,524.98 746.69,525.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n4" type="allway_stop" x="950.00" y="520.00" incLanes="n5_n4_0 a4_n4_0 n3_n4_0" intLanes=":n4_0_0 :n4_1_0 :n4_2_0 :n4_3_0 :n4_4_0 :n4_5_0" shape="957.20,523.20 957.20,516.80 954.98,516.36 954.20,515.80 953.64,515.02 953.31,514.02 953.20,512.80 946.80,512.80 946.36,515.02 945.80,515.80 945.02,516.36 944.02,516.69 942.80,516.80 942.80,523.20">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n5" type="allway_stop" x="1150.00" y="520.00" incLanes="nn5_n5_0 n6_n5_0 a5_n5_0 n4_n5_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0 :n5_9_0 :n5_10_0 :n5_11_0" shape="1146.80,527.20 1153.20,527.20 1153.64,524.98 1154.20,524.20 1154.98,523.64 1155.98,523.31 1157.20,523.20 1157.20,516.80 1154.98,516.36 1154.20,515.80 1153.64,515.02 1153.31,514.02 1153.20,512.80 1146.80,512.80 1146.36,515.02 1145.80,515.80 1145.02,516.36 1144.02,516.69 1142.80,516.80 1142.80,523.20 1145.02,523.64 1145.80,524.20 1146.36,524.98 1146.69,525.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n6" type="allway_stop" x="1350.00" y="520.00" incLanes="n7_n6_0 a6_n6_0 n5_n6_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0" shape="1357.20,523.20 1357.20,516.80 1354.98,516.36 1354.20,515.80 1353.64,515.02 1353.31,514.02 1353.20,512.80 1346.80,512.80 1346.36,515.02 1345.80,515.80 1345.02,516.36 1344.02,516.69 1342.80,516.80 1342.80,523.20">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n7" type="allway_stop" x="1550.00" y="520.00" incLanes="nn7_n7_0 n8_n7_0 a7_n7_0 n6_n7_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0 :n7_9_0 :n7_10_0 :n7_11_0" shape="1546.80,527.20 1553.20,527.20 1553.64,524.98 1554.20,524.20 1554.98,523.64 1555.98,523.31 1557.20,523.20 1557.20,516.80 1554.98,516.36 1554.20,515.80 1553.64,515.02 1553.31,514.02 1553.20,512.80 1546.80,512.80 1546.36,515.02 1545.80,515.80 1545.02,516.36 1544.02,516.69 1542.80,516.80 1542.80,523.20 1545.02,523.64 1545.80,524.20 1546.36,524.98 1546.69,525.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="n8" type="priority" x="1750.00" y="520.00" incLanes="a8_n8_0 n7_n8_0" intLanes=":n8_0_0 :n8_1_0" shape="1753.20,516.80 1746.80,516.80 1746.80,523.20 1750.36,522.49 1751.60,521.60 1752.49,520.36 1753.02,518.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="nn1" type="dead_end" x="350.00" y="640.00" incLanes="n1_nn1_0" intLanes="" shape="350.00,640.00 353.20,640.00 350.00,640.00"/>
    <junction id="nn3" type="dead_end" x="750.00" y="640.00" incLanes="n3_nn3_0" intLanes="" shape="750.00,640.00 753.20,640.00 750.00,640.00"/>
    <junction id="nn5" type="dead_end" x="1150.00" y="640.00" incLanes="n5_nn5_0" intLanes="" shape="1150.00,640.00 1153.20,640.00 1150.00,640.00"/>
    <junction id="nn7" type="dead_end" x="1550.00" y="640.00" incLanes="n7_nn7_0" intLanes="" shape="1550.00,640.00 1553.20,640.00 1550.00,640.00"/>
    <junction id="s0" type="priority" x="150.00" y="120.00" incLanes="a0_s0_0 s1_s0_0 ss0_s0_0" intLanes=":s0_0_0 :s0_1_0 :s0_2_0 :s0_6_0 :s0_4_0 :s0_5_0" shape="146.80,127.20 153.20,127.20 153.64,124.98 154.20,124.20 154.98,123.64 155.98,123.31 157.20,123.20 157.20,116.80 154.98,116.36 154.20,115.80 153.64,115.02 153.31,114.02 153.20,112.80 146.80,112.80">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="350.00" y="120.00" incLanes="a1_s1_0 s2_s1_0 s0_s1_0" intLanes=":s1_0_0 :s1_1_0 :s1_2_0 :s1_3_0 :s1_4_0 :s1_6_0" shape="346.80,127.20 353.20,127.20 353.64,124.98 354.20,124.20 354.98,123.64 355.98,123.31 357.20,123.20 357.20,116.80 342.80,116.80 342.80,123.20 345.02,123.64 345.80,124.20 346.36,124.98 346.69,125.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s2" type="allway_stop" x="550.00" y="120.00" incLanes="a2_s2_0 s3_s2_0 ss2_s2_0 s1_s2_0" intLanes=":s2_0_0 :s2_1_0 :s2_2_0 :s2_3_0 :s2_4_0 :s2_5_0 :s2_6_0 :s2_7_0 :s2_8_0 :s2_9_0 :s2_10_0 :s2_11_0" shape="546.80,127.20 553.20,127.20 553.64,124.98 554.20,124.20 554.98,123.64 555.98,123.31 557.20,123.20 557.20,116.80 554.98,116.36 554.20,115.80 553.64,115.02 553.31,114.02 553.20,112.80 546.80,112.80 546.36,115.02 545.80,115.80 545.02,116.36 544.02,116.69 542.80,116.80 542.80,123.20 545.02,123.64 545.80,124.20 546.36,124.98 546.69,125.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="s3" type="priority" x="750.00" y="120.00" incLanes="a3_s3_0 s4_s3_0 s2_s3_0" intLanes=":s3_0_0 :s3_1_0 :s3_2_0 :s3_3_0 :s3_4_0 :s3_6_0" shape="746.80,127.20 753.20,127.20 753.64,124.98 754.20,124.20 754.98,123.64 755.98,123.31 757.20,123.20 757.20,116.80 742.80,116.80 742.80,123.20 745.02,123.64 745.80,124.20 746.36,124.98 746.69,125.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s4" type="allway_stop" x="950.00" y="120.00" incLanes="a4_s4_0 s5_s4_0 ss4_s4_0 s3_s4_0" intLanes=":s4_0_0 :s4_1_0 :s4_2_0 :s4_3_0 :s4_4_0 :s4_5_0 :s4_6_0 :s4_7_0 :s4_8_0 :s4_9_0 :s4_10_0 :s4_11_0" shape="946.80,127.20 953.20,127.20 953.64,124.98 954.20,124.20 954.98,123.64 955.98,123.31 957.20,123.20 957.20,116.80 954.98,116.36 954.20,115.80 953.64,115.02 953.31,114.02 953.20,112.80 946.80,112.80 946.36,115.02 945.80,115.80 945.02,116.36 944.02,116.69 942.80,116.80 942.80,123.20 945.02,123.64 945.80,124.20 946.36,124.98 946.69,125.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="s5" type="priority" x="1150.00" y="120.00" incLanes="a5_s5_0 s6_s5_0 s4_s5_0" intLanes=":s5_0_0 :s5_1_0 :s5_2_0 :s5_3_0 :s5_4_0 :s5_6_0" shape="1146.80,127.20 1153.20,127.20 1153.64,124.98 1154.20,124.20 1154.98,123.64 1155.98,123.31 1157.20,123.20 1157.20,116.80 1142.80,116.80 1142.80,123.20 1145.02,123.64 1145.80,124.20 1146.36,124.98 1146.69,125.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s6" type="allway_stop" x="1350.00" y="120.00" incLanes="a6_s6_0 s7_s6_0 ss6_s6_0 s5_s6_0" intLanes=":s6_0_0 :s6_1_0 :s6_2_0 :s6_3_0 :s6_4_0 :s6_5_0 :s6_6_0 :s6_7_0 :s6_8_0 :s6_9_0 :s6_10_0 :s6_11_0" shape="1346.80,127.20 1353.20,127.20 1353.64,124.98 1354.20,124.20 1354.98,123.64 1355.98,123.31 1357.20,123.20 1357.20,116.80 1354.98,116.36 1354.20,115.80 1353.64,115.02 1353.31,114.02 1353.20,112.80 1346.80,112.80 1346.36,115.02 1345.80,115.80 1345.02,116.36 1344.02,116.69 1342.80,116.80 1342.80,123.20 1345.02,123.64 1345.80,124.20 1346.36,124.98 1346.69,125.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="s7" type="priority" x="1550.00" y="120.00" incLanes="a7_s7_0 s8_s7_0 s6_s7_0" intLanes=":s7_0_0 :s7_1_0 :s7_2_0 :s7_3_0 :s7_4_0 :s7_6_0" shape="1546.80,127.20 1553.20,127.20 1553.64,124.98 1554.20,124.20 1554.98,123.64 1555.98,123.31 1557.20,123.20 1557.20,116.80 1542.80,116.80 1542.80,123.20 1545.02,123.64 1545.80,124.20 1546.36,124.98 1546.69,125.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s8" type="priority" x="1750.00" y="120.00" incLanes="a8_s8_0 ss8_s8_0 s7_s8_0" intLanes=":s8_0_0 :s8_1_0 :s8_2_0 :s8_3_0 :s8_4_0 :s8_5_0" shape="1746.80,127.20 1753.20,127.20 1753.20,112.80 1746.80,112.80 1746.36,115.02 1745.80,115.80 1745.02,116.36 1744.02,116.69 1742.80,116.80 1742.80,123.20 1745.02,123.64 1745.80,124.20 1746.36,124.98 1746.69,125.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="ss0" type="dead_end" x="150.00" y="0.00" incLanes="s0_ss0_0" intLanes="" shape="150.00,0.00 146.80,0.00 150.00,0.00"/>
    <junction id="ss2" type="dead_end" x="550.00" y="0.00" incLanes="s2_ss2_0" intLanes="" shape="550.00,0.00 546.80,0.00 550.00,0.00"/>
    <junction id="ss4" type="dead_end" x="950.00" y="0.00" incLanes="s4_ss4_0" intLanes="" shape="950.00,0.00 946.80,0.00 950.00,0.00"/>
    <junction id="ss6" type="dead_end" x="1350.00" y="0.00" incLanes="s6_ss6_0" intLanes="" shape="1350.00,0.00 1346.80,0.00 1350.00,0.00"/>
    <junction id="ss8" type="dead_end" x="1750.00" y="0.00" incLanes="s8_ss8_0" intLanes="" shape="1750.00,0.00 1746.80,0.00 1750.00,0.00"/>

    <junction id=":a0_14_0" type="internal" x="153.56" y="320.89" incLanes=":a0_6_0 aW_a0_0 aW_a0_1" intLanes=":a0_1_0 :a0_2_0 :a0_8_0 :a0_9_0 :a0_10_0 :a0_11_0 :a0_11_1"/>
    <junction id=":a0_15_0" type="internal" x="146.44" y="319.11" incLanes=":a0_13_0 a1_a0_0 a1_a0_1" intLanes=":a0_1_0 :a0_2_0 :a0_3_0 :a0_4_0 :a0_4_1 :a0_8_0 :a0_9_0"/>
    <junction id=":a1_14_0" type="internal" x="353.56" y="320.89" incLanes=":a1_6_0 a0_a1_0 a0_a1_1" intLanes=":a1_1_0 :a1_2_0 :a1_8_0 :a1_9_0 :a1_10_0 :a1_11_0 :a1_11_1"/>
    <junction id=":a1_15_0" type="internal" x="346.44" y="319.11" incLanes=":a1_13_0 a2_a1_0 a2_a1_1" intLanes=":a1_1_0 :a1_2_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_8_0 :a1_9_0"/>
    <junction id=":a2_14_0" type="internal" x="553.56" y="320.89" incLanes=":a2_6_0 a1_a2_0 a1_a2_1" intLanes=":a2_1_0 :a2_2_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1"/>
    <junction id=":a2_15_0" type="internal" x="546.44" y="319.11" incLanes=":a2_13_0 a3_a2_0 a3_a2_1" intLanes=":a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_8_0 :a2_9_0"/>
    <junction id=":a3_14_0" type="internal" x="753.56" y="320.89" incLanes=":a3_6_0 a2_a3_0 a2_a3_1" intLanes=":a3_1_0 :a3_2_0 :a3_8_0 :a3_9_0 :a3_10_0 :a3_11_0 :a3_11_1"/>
    <junction id=":a3_15_0" type="internal" x="746.44" y="319.11" incLanes=":a3_13_0 a4_a3_0 a4_a3_1" intLanes=":a3_1_0 :a3_2_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_8_0 :a3_9_0"/>
    <junction id=":a4_14_0" type="internal" x="949.06" y="324.89" incLanes=":a4_2_0 s4_a4_0" intLanes=":a4_4_0 :a4_4_1 :a4_6_0 :a4_7_0 :a4_8_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_15_0" type="internal" x="953.56" y="320.89" incLanes=":a4_6_0 a3_a4_0 a3_a4_1" intLanes=":a4_1_0 :a4_2_0 :a4_8_0 :a4_9_0 :a4_10_0 :a4_11_0 :a4_11_1"/>
    <junction id=":a4_16_0" type="internal" x="950.94" y="315.11" incLanes=":a4_9_0 n4_a4_0" intLanes=":a4_0_0 :a4_1_0 :a4_4_0 :a4_4_1 :a4_6_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_17_0" type="internal" x="946.44" y="319.11" incLanes=":a4_13_0 a5_a4_0 a5_a4_1" intLanes=":a4_1_0 :a4_2_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_8_0 :a4_9_0"/>
    <junction id=":a5_14_0" type="internal" x="1153.56" y="320.89" incLanes=":a5_6_0 a4_a5_0 a4_a5_1" intLanes=":a5_1_0 :a5_2_0 :a5_8_0 :a5_9_0 :a5_10_0 :a5_11_0 :a5_11_1"/>
    <junction id=":a5_15_0" type="internal" x="1146.44" y="319.11" incLanes=":a5_13_0 a6_a5_0 a6_a5_1" intLanes=":a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_8_0 :a5_9_0"/>
    <junction id=":a6_14_0" type="internal" x="1353.56" y="320.89" incLanes=":a6_6_0 a5_a6_0 a5_a6_1" intLanes=":a6_1_0 :a6_2_0 :a6_8_0 :a6_9_0 :a6_10_0 :a6_11_0 :a6_11_1"/>
    <junction id=":a6_15_0" type="internal" x="1346.44" y="319.11" incLanes=":a6_13_0 a7_a6_0 a7_a6_1" intLanes=":a6_1_0 :a6_2_0 :a6_3_0 :a6_4_0 :a6_4_1 :a6_8_0 :a6_9_0"/>
    <junction id=":a7_14_0" type="internal" x="1553.56" y="320.89" incLanes=":a7_6_0 a6_a7_0 a6_a7_1" intLanes=":a7_1_0 :a7_2_0 :a7_8_0 :a7_9_0 :a7_10_0 :a7_11_0 :a7_11_1"/>
    <junction id=":a7_15_0" type="internal" x="1546.44" y="319.11" incLanes=":a7_13_0 a8_a7_0 a8_a7_1" intLanes=":a7_1_0 :a7_2_0 :a7_3_0 :a7_4_0 :a7_4_1 :a7_8_0 :a7_9_0"/>
    <junction id=":a8_14_0" type="internal" x="1753.56" y="320.89" incLanes=":a8_6_0 a7_a8_0 a7_a8_1" intLanes=":a8_1_0 :a8_2_0 :a8_8_0 :a8_9_0 :a8_10_0 :a8_11_0 :a8_11_1"/>
    <junction id=":a8_15_0" type="internal" x="1746.44" y="319.11" incLanes=":a8_13_0 aE_a8_0 aE_a8_1" intLanes=":a8_1_0 :a8_2_0 :a8_3_0 :a8_4_0 :a8_4_1 :a8_8_0 :a8_9_0"/>
    <junction id=":s0_6_0" type="internal" x="154.71" y="121.24" incLanes=":s0_3_0 a0_s0_0" intLanes=":s0_0_0 :s0_1_0 :s0_5_0"/>
    <junction id=":s1_6_0" type="internal" x="346.80" y="119.04" incLanes=":s1_5_0 s2_s1_0" intLanes=":s1_1_0 :s1_2_0 :s1_3_0"/>
    <junction id=":s3_6_0" type="internal" x="746.80" y="119.04" incLanes=":s3_5_0 s4_s3_0" intLanes=":s3_1_0 :s3_2_0 :s3_3_0"/>
    <junction id=":s5_6_0" type="internal" x="1146.80" y="119.04" incLanes=":s5_5_0 s6_s5_0" intLanes=":s5_1_0 :s5_2_0 :s5_3_0"/>
    <junction id=":s7_6_0" type="internal" x="1546.80" y="119.04" incLanes=":s7_5_0 s8_s7_0" intLanes=":s7_1_0 :s7_2_0 :s7_3_0"/>

    <connection from="a0_a1" to="a1_s1" fromLane="0" toLane="0" via=":a1_10_0" dir="r" state="M"/>
    <connection from="a0_a1" to="a1_a2" fromLane="0" toLane="0" via=":a1_11_0" dir="s" state="M"/>
    <connection from="a0_a1" to="a1_a2" fromLane="1" toLane="1" via=":a1_11_1" dir="s" state="M"/>
    <connection from="a0_a1" to="a1_n1" fromLane="1" toLane="0" via=":a1_13_0" dir="l" state="m"/>
    <connection from="a0_n0" to="n0_n1" fromLane="0" toLane="0" via=":n0_1_0" dir="r" state="M"/>
    <connection from="a0_s0" to="s0_ss0" fromLane="0" toLane="0" via=":s0_0_0" dir="s" state="M"/>
    <connection from="a0_s0" to="s0_s1" fromLane="0" toLane="0" via=":s0_1_0" dir="l" state="M"/>
    <connection from="a1_a0" to="a0_n0" fromLane="0" toLane="0" via=":a0_3_0" dir="r" state="M"/>
    <connection from="a1_a0" to="a0_aW" fromLane="0" toLane="0" via=":a0_4_0" dir="s" state="M"/>
    <connection from="a1_a0" to="a0_aW" fromLane="1" toLane="1" via=":a0_4_1" dir="s" state="M"/>
    <connection from="a1_a0" to="a0_s0" fromLane="1" toLane="0" via=":a0_6_0" dir="l" state="m"/>
    <connection from="a1_a2" to="a2_s2" fromLane="0" toLane="0" via=":a2_10_0" dir="r" state="M"/>
    <connection from="a1_a2" to="a2_a3" fromLane="0" toLane="0" via=":a2_11_0" dir="s" state="M"/>
    <connection from="a1_a2" to="a2_a3" fromLane="1" toLane="1" via=":a2_11_1" dir="s" state="M"/>
    <connection from="a1_a2" to="a2_n2" fromLane="1" toLane="0" via=":a2_13_0" dir="l" state="m"/>
    <connection from="a1_n1" to="n1_n2" fromLane="0" toLane="0" via=":n1_6_0" dir="r" state="w"/>
    <connection from="a1_n1" to="n1_nn1" fromLane="0" toLane="0" via=":n1_7_0" dir="s" state="w"/>
    <connection from="a1_n1" to="n1_n0" fromLane="0" toLane="0" via=":n1_8_0" dir="l" state="w"/>
    <connection from="a1_s1" to="s1_s0" fromLane="0" toLane="0" via=":s1_0_0" dir="r" state="m"/>
    <connection from="a1_s1" to="s1_s2" fromLane="0" toLane="0" via=":s1_1_0" dir="l" state="m"/>
    <connection from="a2_a1" to="a1_n1" fromLane="0" toLane="0" via=":a1_3_0" dir="r" state="M"/>
    <connection from="a2_a1" to="a1_a0" fromLane="0" toLane="0" via=":a1_4_0" dir="s" state="M"/>
    <connection from="a2_a1" to="a1_a0" fromLane="1" toLane="1" via=":a1_4_1" dir="s" state="M"/>
    <connection from="a2_a1" to="a1_s1" fromLane="1" toLane="0" via=":a1_6_0" dir="l" state="m"/>
    <connection from="a2_a3" to="a3_s3" fromLane="0" toLane="0" via=":a3_10_0" dir="r" state="M"/>
    <connection from="a2_a3" to="a3_a4" fromLane="0" toLane="0" via=":a3_11_0" dir="s" state="M"/>
    <connection from="a2_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_11_1" dir="s" state="M"/>
    <connection from="a2_a3" to="a3_n3" fromLane="1" toLane="0" via=":a3_13_0" dir="l" state="m"/>
    <connection from="a2_n2" to="n2_n3" fromLane="0" toLane="0" via=":n2_2_0" dir="r" state="w"/>
    <connection from="a2_n2" to="n2_n1" fromLane="0" toLane="0" via=":n2_3_0" dir="l" state="w"/>
    <connection from="a2_s2" to="s2_s1" fromLane="0" toLane="0" via=":s2_0_0" dir="r" state="w"/>
    <connection from="a2_s2" to="s2_ss2" fromLane="0" toLane="0" via=":s2_1_0" dir="s" state="w"/>
    <connection from="a2_s2" to="s2_s3" fromLane="0" toLane="0" via=":s2_2_0" dir="l" state="w"/>
    <connection from="a3_a2" to="a2_n2" fromLane="0" toLane="0" via=":a2_3_0" dir="r" state="M"/>
    <connection from="a3_a2" to="a2_a1" fromLane="0" toLane="0" via=":a2_4_0" dir="s" state="M"/>
    <connection from="a3_a2" to="a2_a1" fromLane="1" toLane="1" via=":a2_4_1" dir="s" state="M"/>
    <connection from="a3_a2" to="a2_s2" fromLane="1" toLane="0" via=":a2_6_0" dir="l" state="m"/>
    <connection from="a3_a4" to="a4_s4" fromLane="0" toLane="0" via=":a4_10_0" tl="a4" linkIndex="10" dir="r" state="O"/>
    <connection from="a3_a4" to="a4_a5" fromLane="0" toLane="0" via=":a4_11_0" tl="a4" linkIndex="11" dir="s" state="O"/>
    <connection from="a3_a4" to="a4_a5" fromLane="1" toLane="1" via=":a4_11_1" tl="a4" linkIndex="12" dir="s" state="O"/>
    <connection from="a3_a4" to="a4_n4" fromLane="1" toLane="0" via=":a4_13_0" tl="a4" linkIndex="13" dir="l" state="o"/>
    <connection from="a3_n3" to="n3_n4" fromLane="0" toLane="0" via=":n3_6_0" dir="r" state="w"/>
    <connection from="a3_n3" to="n3_nn3" fromLane="0" toLane="0" via=":n3_7_0" dir="s" state="w"/>
    <connection from="a3_n3" to="n3_n2" fromLane="0" toLane="0" via=":n3_8_0" dir="l" state="w"/>
    <connection from="a3_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_0_0" dir="r" state="m"/>
    <connection from="a3_s3" to="s3_s4" fromLane="0" toLane="0" via=":s3_1_0" dir="l" state="m"/>
    <connection from="a4_a3" to="a3_n3" fromLane="0" toLane="0" via=":a3_3_0" dir="r" state="M"/>
    <connection from="a4_a3" to="a3_a2" fromLane="0" toLane="0" via=":a3_4_0" dir="s" state="M"/>
    <connection from="a4_a3" to="a3_a2" fromLane="1" toLane="1" via=":a3_4_1" dir="s" state="M"/>
    <connection from="a4_a3" to="a3_s3" fromLane="1" toLane="0" via=":a3_6_0" dir="l" state="m"/>
    <connection from="a4_a5" to="a5_s5" fromLane="0" toLane="0" via=":a5_10_0" dir="r" state="M"/>
    <connection from="a4_a5" to="a5_a6" fromLane="0" toLane="0" via=":a5_11_0" dir="s" state="M"/>
    <connection from="a4_a5" to="a5_a6" fromLane="1" toLane="1" via=":a5_11_1" dir="s" state="M"/>
    <connection from="a4_a5" to="a5_n5" fromLane="1" toLane="0" via=":a5_13_0" dir="l" state="m"/>
    <connection from="a4_n4" to="n4_n5" fromLane="0" toLane="0" via=":n4_2_0" dir="r" state="w"/>
    <connection from="a4_n4" to="n4_n3" fromLane="0" toLane="0" via=":n4_3_0" dir="l" state="w"/>
    <connection from="a4_s4" to="s4_s3" fromLane="0" toLane="0" via=":s4_0_0" dir="r" state="w"/>
    <connection from="a4_s4" to="s4_ss4" fromLane="0" toLane="0" via=":s4_1_0" dir="s" state="w"/>
    <connection from="a4_s4" to="s4_s5" fromLane="0" toLane="0" via=":s4_2_0" dir="l" state="w"/>
    <connection from="a5_a4" to="a4_n4" fromLane="0" toLane="0" via=":a4_3_0" tl="a4" linkIndex="3" dir="r" state="O"/>
    <connection from="a5_a4" to="a4_a3" fromLane="0" toLane="0" via=":a4_4_0" tl="a4" linkIndex="4" dir="s" state="O"/>
    <connection from="a5_a4" to="a4_a3" fromLane="1" toLane="1" via=":a4_4_1" tl="a4" linkIndex="5" dir="s" state="O"/>
    <connection from="a5_a4" to="a4_s4" fromLane="1" toLane="0" via=":a4_6_0" tl="a4" linkIndex="6" dir="l" state="o"/>
    <connection from="a5_a6" to="a6_s6" fromLane="0" toLane="0" via=":a6_10_0" dir="r" state="M"/>
    <connection from="a5_a6" to="a6_a7" fromLane="0" toLane="0" via=":a6_11_0" dir="s" state="M"/>
    <connection from="a5_a6" to="a6_a7" fromLane="1" toLane="1" via=":a6_11_1" dir="s" state="M"/>
    <connection from="a5_a6" to="a6_n6" fromLane="1" toLane="0" via=":a6_13_0" dir="l" state="m"/>
    <connection from="a5_n5" to="n5_n6" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="w"/>
    <connection from="a5_n5" to="n5_nn5" fromLane="0" toLane="0" via=":n5_7_0" dir="s" state="w"/>
    <connection from="a5_n5" to="n5_n4" fromLane="0" toLane="0" via=":n5_8_0" dir="l" state="w"/>
    <connection from="a5_s5" to="s5_s4" fromLane="0" toLane="0" via=":s5_0_0" dir="r" state="m"/>
    <connection from="a5_s5" to="s5_s6" fromLane="0" toLane="0" via=":s5_1_0" dir="l" state="m"/>
    <connection from="a6_a5" to="a5_n5" fromLane="0" toLane="0" via=":a5_3_0" dir="r" state="M"/>
    <connection from="a6_a5" to="a5_a4" fromLane="0" toLane="0" via=":a5_4_0" dir="s" state="M"/>
    <connection from="a6_a5" to="a5_a4" fromLane="1" toLane="1" via=":a5_4_1" dir="s" state="M"/>
    <connection from="a6_a5" to="a5_s5" fromLane="1" toLane="0" via=":a5_6_0" dir="l" state="m"/>
    <connection from="a6_a7" to="a7_s7" fromLane="0" toLane="0" via=":a7_10_0" dir="r" state="M"/>
    <connection from="a6_a7" to="a7_a8" fromLane="0" toLane="0" via=":a7_11_0" dir="s" state="M"/>
    <connection from="a6_a7" to="a7_a8" fromLane="1" toLane="1" via=":a7_11_1" dir="s" state="M"/>
    <connection from="a6_a7" to="a7_n7" fromLane="1" toLane="0" via=":a7_13_0" dir="l" state="m"/>
    <connection from="a6_n6" to="n6_n7" fromLane="0" toLane="0" via=":n6_2_0" dir="r" state="w"/>
    <connection from="a6_n6" to="n6_n5" fromLane="0" toLane="0" via=":n6_3_0" dir="l" state="w"/>
    <connection from="a6_s6" to="s6_s5" fromLane="0" toLane="0" via=":s6_0_0" dir="r" state="w"/>
    <connection from="a6_s6" to="s6_ss6" fromLane="0" toLane="0" via=":s6_1_0" dir="s" state="w"/>
    <connection from="a6_s6" to="s6_s7" fromLane="0" toLane="0" via=":s6_2_0" dir="l" state="w"/>
    <connection from="a7_a6" to="a6_n6" fromLane="0" toLane="0" via=":a6_3_0" dir="r" state="M"/>
    <connection from="a7_a6" to="a6_a5" fromLane="0" toLane="0" via=":a6_4_0" dir="s" state="M"/>
    <connection from="a7_a6" to="a6_a5" fromLane="1" toLane="1" via=":a6_4_1" dir="s" state="M"/>
    <connection from="a7_a6" to="a6_s6" fromLane="1" toLane="0" via=":a6_6_0" dir="l" state="m"/>
    <connection from="a7_a8" to="a8_s8" fromLane="0" toLane="0" via=":a8_10_0" dir="r" state="M"/>
    <connection from="a7_a8" to="a8_aE" fromLane="0" toLane="0" via=":a8_11_0" dir="s" state="M"/>
    <connection from="a7_a8" to="a8_aE" fromLane="1" toLane="1" via=":a8_11_1" dir="s" state="M"/>
    <connection from="a7_a8" to="a8_n8" fromLane="1" toLane="0" via=":a8_13_0" dir="l" state="m"/>
    <connection from="a7_n7" to="n7_n8" fromLane="0" toLane="0" via=":n7_6_0" dir="r" state="w"/>
    <connection from="a7_n7" to="n7_nn7" fromLane="0" toLane="0" via=":n7_7_0" dir="s" state="w"/>
    <connection from="a7_n7" to="n7_n6" fromLane="0" toLane="0" via=":n7_8_0" dir="l" state="w"/>
    <connection from="a7_s7" to="s7_s6" fromLane="0" toLane="0" via=":s7_0_0" dir="r" state="m"/>
    <connection from="a7_s7" to="s7_s8" fromLane="0" toLane="0" via=":s7_1_0" dir="l" state="m"/>
    <connection from="a8_a7" to="a7_n7" fromLane="0" toLane="0" via=":a7_3_0" dir="r" state="M"/>
    <connection from="a8_a7" to="a7_a6" fromLane="0" toLane="0" via=":a7_4_0" dir="s" state="M"/>
    <connection from="a8_a7" to="a7_a6" fromLane="1" toLane="1" via=":a7_4_1" dir="s" state="M"/>
    <connection from="a8_a7" to="a7_s7" fromLane="1" toLane="0" via=":a7_6_0" dir="l" state="m"/>
    <connection from="a8_n8" to="n8_n7" fromLane="0" toLane="0" via=":n8_0_0" dir="l" state="M"/>
    <connection from="a8_s8" to="s8_s7" fromLane="0" toLane="0" via=":s8_0_0" dir="r" state="M"/>
    <connection from="a8_s8" to="s8_ss8" fromLane="0" toLane="0" via=":s8_1_0" dir="s" state="m"/>
    <connection from="aE_a8" to="a8_n8" fromLane="0" toLane="0" via=":a8_3_0" dir="r" state="M"/>
    <connection from="aE_a8" to="a8_a7" fromLane="0" toLane="0" via=":a8_4_0" dir="s" state="M"/>
    <connection from="aE_a8" to="a8_a7" fromLane="1" toLane="1" via=":a8_4_1" dir="s" state="M"/>
    <connection from="aE_a8" to="a8_s8" fromLane="1" toLane="0" via=":a8_6_0" dir="l" state="m"/>
    <connection from="aW_a0" to="a0_s0" fromLane="0" toLane="0" via=":a0_10_0" dir="r" state="M"/>
    <connection from="aW_a0" to="a0_a1" fromLane="0" toLane="0" via=":a0_11_0" dir="s" state="M"/>
    <connection from="aW_a0" to="a0_a1" fromLane="1" toLane="1" via=":a0_11_1" dir="s" state="M"/>
    <connection from="aW_a0" to="a0_n0" fromLane="1" toLane="0" via=":a0_13_0" dir="l" state="m"/>
    <connection from="n0_a0" to="a0_aW" fromLane="0" toLane="0" via=":a0_0_0" dir="r" state="s"/>
    <connection from="n0_a0" to="a0_s0" fromLane="0" toLane="0" via=":a0_1_0" dir="s" state="s"/>
    <connection from="n0_a0" to="a0_a1" fromLane="0" toLane="1" via=":a0_2_0" dir="l" state="s"/>
    <connection from="n0_n1" to="n1_a1" fromLane="0" toLane="0" via=":n1_9_0" dir="r" state="w"/>
    <connection from="n0_n1" to="n1_n2" fromLane="0" toLane="0" via=":n1_10_0" dir="s" state="w"/>
    <connection from="n0_n1" to="n1_nn1" fromLane="0" toLane="0" via=":n1_11_0" dir="l" state="w"/>
    <connection from="n1_a1" to="a1_a0" fromLane="0" toLane="0" via=":a1_0_0" dir="r" state="s"/>
    <connection from="n1_a1" to="a1_s1" fromLane="0" toLane="0" via=":a1_1_0" dir="s" state="s"/>
    <connection from="n1_a1" to="a1_a2" fromLane="0" toLane="1" via=":a1_2_0" dir="l" state="s"/>
    <connection from="n1_n0" to="n0_a0" fromLane="0" toLane="0" via=":n0_0_0" dir="l" state="M"/>
    <connection from="n1_n2" to="n2_a2" fromLane="0" toLane="0" via=":n2_4_0" dir="r" state="w"/>
    <connection from="n1_n2" to="n2_n3" fromLane="0" toLane="0" via=":n2_5_0" dir="s" state="w"/>
    <connection from="n2_a2" to="a2_a1" fromLane="0" toLane="0" via=":a2_0_0" dir="r" state="s"/>
    <connection from="n2_a2" to="a2_s2" fromLane="0" toLane="0" via=":a2_1_0" dir="s" state="s"/>
    <connection from="n2_a2" to="a2_a3" fromLane="0" toLane="1" via=":a2_2_0" dir="l" state="s"/>
    <connection from="n2_n1" to="n1_nn1" fromLane="0" toLane="0" via=":n1_3_0" dir="r" state="w"/>
    <connection from="n2_n1" to="n1_n0" fromLane="0" toLane="0" via=":n1_4_0" dir="s" state="w"/>
    <connection from="n2_n1" to="n1_a1" fromLane="0" toLane="0" via=":n1_5_0" dir="l" state="w"/>
    <connection from="n2_n3" to="n3_a3" fromLane="0" toLane="0" via=":n3_9_0" dir="r" state="w"/>
    <connection from="n2_n3" to="n3_n4" fromLane="0" toLane="0" via=":n3_10_0" dir="s" state="w"/>
    <connection from="n2_n3" to="n3_nn3" fromLane="0" toLane="0" via=":n3_11_0" dir="l" state="w"/>
    <connection from="n3_a3" to="a3_a2" fromLane="0" toLane="0" via=":a3_0_0" dir="r" state="s"/>
    <connection from="n3_a3" to="a3_s3" fromLane="0" toLane="0" via=":a3_1_0" dir="s" state="s"/>
    <connection from="n3_a3" to="a3_a4" fromLane="0" toLane="1" via=":a3_2_0" dir="l" state="s"/>
    <connection from="n3_n2" to="n2_n1" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="w"/>
    <connection from="n3_n2" to="n2_a2" fromLane="0" toLane="0" via=":n2_1_0" dir="l" state="w"/>
    <connection from="n3_n4" to="n4_a4" fromLane="0" toLane="0" via=":n4_4_0" dir="r" state="w"/>
    <connection from="n3_n4" to="n4_n5" fromLane="0" toLane="0" via=":n4_5_0" dir="s" state="w"/>
    <connection from="n4_a4" to="a4_a3" fromLane="0" toLane="0" via=":a4_0_0" tl="a4" linkIndex="0" dir="r" state="o"/>
    <connection from="n4_a4" to="a4_s4" fromLane="0" toLane="0" via=":a4_1_0" tl="a4" linkIndex="1" dir="s" state="o"/>
    <connection from="n4_a4" to="a4_a5" fromLane="0" toLane="1" via=":a4_2_0" tl="a4" linkIndex="2" dir="l" state="o"/>
    <connection from="n4_n3" to="n3_nn3" fromLane="0" toLane="0" via=":n3_3_0" dir="r" state="w"/>
    <connection from="n4_n3" to="n3_n2" fromLane="0" toLane="0" via=":n3_4_0" dir="s" state="w"/>
    <connection from="n4_n3" to="n3_a3" fromLane="0" toLane="0" via=":n3_5_0" dir="l" state="w"/>
    <connection from="n4_n5" to="n5_a5" fromLane="0" toLane="0" via=":n5_9_0" dir="r" state="w"/>
    <connection from="n4_n5" to="n5_n6" fromLane="0" toLane="0" via=":n5_10_0" dir="s" state="w"/>
    <connection from="n4_n5" to="n5_nn5" fromLane="0" toLane="0" via=":n5_11_0" dir="l" state="w"/>
    <connection from="n5_a5" to="a5_a4" fromLane="0" toLane="0" via=":a5_0_0" dir="r" state="s"/>
    <connection from="n5_a5" to="a5_s5" fromLane="0" toLane="0" via=":a5_1_0" dir="s" state="s"/>
    <connection from="n5_a5" to="a5_a6" fromLane="0" toLane="1" via=":a5_2_0" dir="l" state="s"/>
    <connection from="n5_n4" to="n4_n3" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="w"/>
    <connection from="n5_n4" to="n4_a4" fromLane="0" toLane="0" via=":n4_1_0" dir="l" state="w"/>
    <connection from="n5_n6" to="n6_a6" fromLane="0" toLane="0" via=":n6_4_0" dir="r" state="w"/>
    <connection from="n5_n6" to="n6_n7" fromLane="0" toLane="0" via=":n6_5_0" dir="s" state="w"/>
    <connection from="n6_a6" to="a6_a5" fromLane="0" toLane="0" via=":a6_0_0" dir="r" state="s"/>
    <connection from="n6_a6" to="a6_s6" fromLane="0" toLane="0" via=":a6_1_0" dir="s" state="s"/>
    <connection from="n6_a6" to="a6_a7" fromLane="0" toLane="1" via=":a6_2_0" dir="l" state="s"/>
    <connection from="n6_n5" to="n5_nn5" fromLane="0" toLane="0" via=":n5_3_0" dir="r" state="w"/>
    <connection from="n6_n5" to="n5_n4" fromLane="0" toLane="0" via=":n5_4_0" dir="s" state="w"/>
    <connection from="n6_n5" to="n5_a5" fromLane="0" toLane="0" via=":n5_5_0" dir="l" state="w"/>
    <connection from="n6_n7" to="n7_a7" fromLane="0" toLane="0" via=":n7_9_0" dir="r" state="w"/>
    <connection from="n6_n7" to="n7_n8" fromLane="0" toLane="0" via=":n7_10_0" dir="s" state="w"/>
    <connection from="n6_n7" to="n7_nn7" fromLane="0" toLane="0" via=":n7_11_0" dir="l" state="w"/>
    <connection from="n7_a7" to="a7_a6" fromLane="0" toLane="0" via=":a7_0_0" dir="r" state="s"/>
    <connection from="n7_a7" to="a7_s7" fromLane="0" toLane="0" via=":a7_1_0" dir="s" state="s"/>
    <connection from="n7_a7" to="a7_a8" fromLane="0" toLane="1" via=":a7_2_0" dir="l" state="s"/>
    <connection from="n7_n6" to="n6_n5" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="w"/>
    <connection from="n7_n6" to="n6_a6" fromLane="0" toLane="0" via=":n6_1_0" dir="l" state="w"/>
    <connection from="n7_n8" to="n8_a8" fromLane="0" toLane="0" via=":n8_1_0" dir="r" state="M"/>
    <connection from="n8_a8" to="a8_a7" fromLane="0" toLane="0" via=":a8_0_0" dir="r" state="s"/>
    <connection from="n8_a8" to="a8_s8" fromLane="0" toLane="0" via=":a8_1_0" dir="s" state="s"/>
    <connection from="n8_a8" to="a8_aE" fromLane="0" toLane="1" via=":a8_2_0" dir="l" state="s"/>
    <connection from="n8_n7" to="n7_nn7" fromLane="0" toLane="0" via=":n7_3_0" dir="r" state="w"/>
    <connection from="n8_n7" to="n7_n6" fromLane="0" toLane="0" via=":n7_4_0" dir="s" state="w"/>
    <connection from="n8_n7" to="n7_a7" fromLane="0" toLane="0" via=":n7_5_0" dir="l" state="w"/>
    <connection from="nn1_n1" to="n1_n0" fromLane="0" toLane="0" via=":n1_0_0" dir="r" state="w"/>
    <connection from="nn1_n1" to="n1_a1" fromLane="0" toLane="0" via=":n1_1_0" dir="s" state="w"/>
    <connection from="nn1_n1" to="n1_n2" fromLane="0" toLane="0" via=":n1_2_0" dir="l" state="w"/>
    <connection from="nn3_n3" to="n3_n2" fromLane="0" toLane="0" via=":n3_0_0" dir="r" state="w"/>
    <connection from="nn3_n3" to="n3_a3" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="w"/>
    <connection from="nn3_n3" to="n3_n4" fromLane="0" toLane="0" via=":n3_2_0" dir="l" state="w"/>
    <connection from="nn5_n5" to="n5_n4" fromLane="0" toLane="0" via=":n5_0_0" dir="r" state="w"/>
    <connection from="nn5_n5" to="n5_a5" fromLane="0" toLane="0" via=":n5_1_0" dir="s" state="w"/>
    <connection from="nn5_n5" to="n5_n6" fromLane="0" toLane="0" via=":n5_2_0" dir="l" state="w"/>
    <connection from="nn7_n7" to="n7_n6" fromLane="0" toLane="0" via=":n7_0_0" dir="r" state="w"/>
    <connection from="nn7_n7" to="n7_a7" fromLane="0" toLane="0" via=":n7_1_0" dir="s" state="w"/>
    <connection from="nn7_n7" to="n7_n8" fromLane="0" toLane="0" via=":n7_2_0" dir="l" state="w"/>
    <connection from="s0_a0" to="a0_a1" fromLane="0" toLane="0" via=":a0_7_0" dir="r" state="s"/>
    <connection from="s0_a0" to="a0_n0" fromLane="0" toLane="0" via=":a0_8_0" dir="s" state="s"/>
    <connection from="s0_a0" to="a0_aW" fromLane="0" toLane="1" via=":a0_9_0" dir="l" state="s"/>
    <connection from="s0_s1" to="s1_s2" fromLane="0" toLane="0" via=":s1_4_0" dir="s" state="M"/>
    <connection from="s0_s1" to="s1_a1" fromLane="0" toLane="0" via=":s1_5_0" dir="l" state="m"/>
    <connection from="s1_a1" to="a1_a2" fromLane="0" toLane="0" via=":a1_7_0" dir="r" state="s"/>
    <connection from="s1_a1" to="a1_n1" fromLane="0" toLane="0" via=":a1_8_0" dir="s" state="s"/>
    <connection from="s1_a1" to="a1_a0" fromLane="0" toLane="1" via=":a1_9_0" dir="l" state="s"/>
    <connection from="s1_s0" to="s0_a0" fromLane="0" toLane="0" via=":s0_2_0" dir="r" state="M"/>
    <connection from="s1_s0" to="s0_ss0" fromLane="0" toLane="0" via=":s0_3_0" dir="l" state="m"/>
    <connection from="s1_s2" to="s2_ss2" fromLane="0" toLane="0" via=":s2_9_0" dir="r" state="w"/>
    <connection from="s1_s2" to="s2_s3" fromLane="0" toLane="0" via=":s2_10_0" dir="s" state="w"/>
    <connection from="s1_s2" to="s2_a2" fromLane="0" toLane="0" via=":s2_11_0" dir="l" state="w"/>
    <connection from="s2_a2" to="a2_a3" fromLane="0" toLane="0" via=":a2_7_0" dir="r" state="s"/>
    <connection from="s2_a2" to="a2_n2" fromLane="0" toLane="0" via=":a2_8_0" dir="s" state="s"/>
    <connection from="s2_a2" to="a2_a1" fromLane="0" toLane="1" via=":a2_9_0" dir="l" state="s"/>
    <connection from="s2_s1" to="s1_a1" fromLane="0" toLane="0" via=":s1_2_0" dir="r" state="M"/>
    <connection from="s2_s1" to="s1_s0" fromLane="0" toLane="0" via=":s1_3_0" dir="s" state="M"/>
    <connection from="s2_s3" to="s3_s4" fromLane="0" toLane="0" via=":s3_4_0" dir="s" state="M"/>
    <connection from="s2_s3" to="s3_a3" fromLane="0" toLane="0" via=":s3_5_0" dir="l" state="m"/>
    <connection from="s3_a3" to="a3_a4" fromLane="0" toLane="0" via=":a3_7_0" dir="r" state="s"/>
    <connection from="s3_a3" to="a3_n3" fromLane="0" toLane="0" via=":a3_8_0" dir="s" state="s"/>
    <connection from="s3_a3" to="a3_a2" fromLane="0" toLane="1" via=":a3_9_0" dir="l" state="s"/>
    <connection from="s3_s2" to="s2_a2" fromLane="0" toLane="0" via=":s2_3_0" dir="r" state="w"/>
    <connection from="s3_s2" to="s2_s1" fromLane="0" toLane="0" via=":s2_4_0" dir="s" state="w"/>
    <connection from="s3_s2" to="s2_ss2" fromLane="0" toLane="0" via=":s2_5_0" dir="l" state="w"/>
    <connection from="s3_s4" to="s4_ss4" fromLane="0" toLane="0" via=":s4_9_0" dir="r" state="w"/>
    <connection from="s3_s4" to="s4_s5" fromLane="0" toLane="0" via=":s4_10_0" dir="s" state="w"/>
    <connection from="s3_s4" to="s4_a4" fromLane="0" toLane="0" via=":s4_11_0" dir="l" state="w"/>
    <connection from="s4_a4" to="a4_a5" fromLane="0" toLane="0" via=":a4_7_0" tl="a4" linkIndex="7" dir="r" state="o"/>
    <connection from="s4_a4" to="a4_n4" fromLane="0" toLane="0" via=":a4_8_0" tl="a4" linkIndex="8" dir="s" state="o"/>
    <connection from="s4_a4" to="a4_a3" fromLane="0" toLane="1" via=":a4_9_0" tl="a4" linkIndex="9" dir="l" state="o"/>
    <connection from="s4_s3" to="s3_a3" fromLane="0" toLane="0" via=":s3_2_0" dir="r" state="M"/>
    <connection from="s4_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_3_0" dir="s" state="M"/>
    <connection from="s4_s5" to="s5_s6" fromLane="0" toLane="0" via=":s5_4_0" dir="s" state="M"/>
    <connection from="s4_s5" to="s5_a5" fromLane="0" toLane="0" via=":s5_5_0" dir="l" state="m"/>
    <connection from="s5_a5" to="a5_a6" fromLane="0" toLane="0" via=":a5_7_0" dir="r" state="s"/>
    <connection from="s5_a5" to="a5_n5" fromLane="0" toLane="0" via=":a5_8_0" dir="s" state="s"/>
    <connection from="s5_a5" to="a5_a4" fromLane="0" toLane="1" via=":a5_9_0" dir="l" state="s"/>
    <connection from="s5_s4" to="s4_a4" fromLane="0" toLane="0" via=":s4_3_0" dir="r" state="w"/>
    <connection from="s5_s4" to="s4_s3" fromLane="0" toLane="0" via=":s4_4_0" dir="s" state="w"/>
    <connection from="s5_s4" to="s4_ss4" fromLane="0" toLane="0" via=":s4_5_0" dir="l" state="w"/>
    <connection from="s5_s6" to="s6_ss6" fromLane="0" toLane="0" via=":s6_9_0" dir="r" state="w"/>
    <connection from="s5_s6" to="s6_s7" fromLane="0" toLane="0" via=":s6_10_0" dir="s" state="w"/>
    <connection from="s5_s6" to="s6_a6" fromLane="0" toLane="0" via=":s6_11_0" dir="l" state="w"/>
    <connection from="s6_a6" to="a6_a7" fromLane="0" toLane="0" via=":a6_7_0" dir="r" state="s"/>
    <connection from="s6_a6" to="a6_n6" fromLane="0" toLane="0" via=":a6_8_0" dir="s" state="s"/>
    <connection from="s6_a6" to="a6_a5" fromLane="0" toLane="1" via=":a6_9_0" dir="l" state="s"/>
    <connection from="s6_s5" to="s5_a5" fromLane="0" toLane="0" via=":s5_2_0" dir="r" state="M"/>
    <connection from="s6_s5" to="s5_s4" fromLane="0" toLane="0" via=":s5_3_0" dir="s" state="M"/>
    <connection from="s6_s7" to="s7_s8" fromLane="0" toLane="0" via=":s7_4_0" dir="s" state="M"/>
    <connection from="s6_s7" to="s7_a7" fromLane="0" toLane="0" via=":s7_5_0" dir="l" state="m"/>
    <connection from="s7_a7" to="a7_a8" fromLane="0" toLane="0" via=":a7_7_0" dir="r" state="s"/>
    <connection from="s7_a7" to="a7_n7" fromLane="0" toLane="0" via=":a7_8_0" dir="s" state="s"/>
    <connection from="s7_a7" to="a7_a6" fromLane="0" toLane="1" via=":a7_9_0" dir="l" state="s"/>
    <connection from="s7_s6" to="s6_a6" fromLane="0" toLane="0" via=":s6_3_0" dir="r" state="w"/>
    <connection from="s7_s6" to="s6_s5" fromLane="0" toLane="0" via=":s6_4_0" dir="s" state="w"/>
    <connection from="s7_s6" to="s6_ss6" fromLane="0" toLane="0" via=":s6_5_0" dir="l" state="w"/>
    <connection from="s7_s8" to="s8_ss8" fromLane="0" toLane="0" via=":s8_4_0" dir="r" state="M"/>
    <connection from="s7_s8" to="s8_a8" fromLane="0" toLane="0" via=":s8_5_0" dir="l" state="M"/>
    <connection from="s8_a8" to="a8_aE" fromLane="0" toLane="0" via=":a8_7_0" dir="r" state="s"/>
    <connection from="s8_a8" to="a8_n8" fromLane="0" toLane="0" via=":a8_8_0" dir="s" state="s"/>
    <connection from="s8_a8" to="a8_a7" fromLane="0" toLane="1" via=":a8_9_0" dir="l" state="s"/>
    <connection from="s8_s7" to="s7_a7" fromLane="0" toLane="0" via=":s7_2_0" dir="r" state="M"/>
    <connection from="s8_s7" to="s7_s6" fromLane="0" toLane="0" via=":s7_3_0" dir="s" state="M"/>
    <connection from="ss0_s0" to="s0_s1" fromLane="0" toLane="0" via=":s0_4_0" dir="r" state="m"/>
    <connection from="ss0_s0" to="s0_a0" fromLane="0" toLane="0" via=":s0_5_0" dir="s" state="m"/>
    <connection from="ss2_s2" to="s2_s3" fromLane="0" toLane="0" via=":s2_6_0" dir="r" state="w"/>
    <connection from="ss2_s2" to="s2_a2" fromLane="0" toLane="0" via=":s2_7_0" dir="s" state="w"/>
    <connection from="ss2_s2" to="s2_s1" fromLane="0" toLane="0" via=":s2_8_0" dir="l" state="w"/>
    <connection from="ss4_s4" to="s4_s5" fromLane="0" toLane="0" via=":s4_6_0" dir="r" state="w"/>
    <connection from="ss4_s4" to="s4_a4" fromLane="0" toLane="0" via=":s4_7_0" dir="s" state="w"/>
    <connection from="ss4_s4" to="s4_s3" fromLane="0" toLane="0" via=":s4_8_0" dir="l" state="w"/>
    <connection from="ss6_s6" to="s6_s7" fromLane="0" toLane="0" via=":s6_6_0" dir="r" state="w"/>
    <connection from="ss6_s6" to="s6_a6" fromLane="0" toLane="0" via=":s6_7_0" dir="s" state="w"/>
    <connection from="ss6_s6" to="s6_s5" fromLane="0" toLane="0" via=":s6_8_0" dir="l" state="w"/>
    <connection from="ss8_s8" to="s8_a8" fromLane="0" toLane="0" via=":s8_2_0" dir="s" state="m"/>
    <connection from="ss8_s8" to="s8_s7" fromLane="0" toLane="0" via=":s8_3_0" dir="l" state="m"/>

    <connection from=":a0_0" to="a0_aW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a0_1" to="a0_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_2" to="a0_a1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a0_3" to="a0_n0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a0_4" to="a0_aW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_4" to="a0_aW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a0_6" to="a0_s0" fromLane="0" toLane="0" via=":a0_14_0" dir="l" state="m"/>
    <connection from=":a0_14" to="a0_s0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a0_7" to="a0_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a0_8" to="a0_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_9" to="a0_aW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a0_10" to="a0_s0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a0_11" to="a0_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_11" to="a0_a1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a0_13" to="a0_n0" fromLane="0" toLane="0" via=":a0_15_0" dir="l" state="m"/>
    <connection from=":a0_15" to="a0_n0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a1_0" to="a1_a0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_1" to="a1_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_2" to="a1_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a1_3" to="a1_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_4" to="a1_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_4" to="a1_a0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a1_6" to="a1_s1" fromLane="0" toLane="0" via=":a1_14_0" dir="l" state="m"/>
    <connection from=":a1_14" to="a1_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a1_7" to="a1_a2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_8" to="a1_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_9" to="a1_a0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a1_10" to="a1_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_11" to="a1_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_11" to="a1_a2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a1_13" to="a1_n1" fromLane="0" toLane="0" via=":a1_15_0" dir="l" state="m"/>
    <connection from=":a1_15" to="a1_n1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a2_0" to="a2_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_1" to="a2_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_2" to="a2_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_3" to="a2_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_4" to="a2_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_4" to="a2_a1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a2_6" to="a2_s2" fromLane="0" toLane="0" via=":a2_14_0" dir="l" state="m"/>
    <connection from=":a2_14" to="a2_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a2_7" to="a2_a3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_8" to="a2_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_9" to="a2_a1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_10" to="a2_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_11" to="a2_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_11" to="a2_a3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a2_13" to="a2_n2" fromLane="0" toLane="0" via=":a2_15_0" dir="l" state="m"/>
    <connection from=":a2_15" to="a2_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a3_0" to="a3_a2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_1" to="a3_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_2" to="a3_a4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_3" to="a3_n3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_4" to="a3_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_4" to="a3_a2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a3_6" to="a3_s3" fromLane="0" toLane="0" via=":a3_14_0" dir="l" state="m"/>
    <connection from=":a3_14" to="a3_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a3_7" to="a3_a4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_8" to="a3_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_9" to="a3_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_10" to="a3_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_11" to="a3_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_11" to="a3_a4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a3_13" to="a3_n3" fromLane="0" toLane="0" via=":a3_15_0" dir="l" state="m"/>
    <connection from=":a3_15" to="a3_n3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a4_0" to="a4_a3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_1" to="a4_s4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_2" to="a4_a5" fromLane="0" toLane="1" via=":a4_14_0" dir="l" state="m"/>
    <connection from=":a4_14" to="a4_a5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_3" to="a4_n4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_4" to="a4_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_4" to="a4_a3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a4_6" to="a4_s4" fromLane="0" toLane="0" via=":a4_15_0" dir="l" state="m"/>
    <connection from=":a4_15" to="a4_s4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a4_7" to="a4_a5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_8" to="a4_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_9" to="a4_a3" fromLane="0" toLane="1" via=":a4_16_0" dir="l" state="m"/>
    <connection from=":a4_16" to="a4_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_10" to="a4_s4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_11" to="a4_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_11" to="a4_a5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a4_13" to="a4_n4" fromLane="0" toLane="0" via=":a4_17_0" dir="l" state="m"/>
    <connection from=":a4_17" to="a4_n4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a5_0" to="a5_a4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_1" to="a5_s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_2" to="a5_a6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a5_3" to="a5_n5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_4" to="a5_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_4" to="a5_a4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a5_6" to="a5_s5" fromLane="0" toLane="0" via=":a5_14_0" dir="l" state="m"/>
    <connection from=":a5_14" to="a5_s5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a5_7" to="a5_a6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_8" to="a5_n5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_9" to="a5_a4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a5_10" to="a5_s5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_11" to="a5_a6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_11" to="a5_a6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a5_13" to="a5_n5" fromLane="0" toLane="0" via=":a5_15_0" dir="l" state="m"/>
    <connection from=":a5_15" to="a5_n5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a6_0" to="a6_a5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a6_1" to="a6_s6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_2" to="a6_a7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a6_3" to="a6_n6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a6_4" to="a6_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_4" to="a6_a5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a6_6" to="a6_s6" fromLane="0" toLane="0" via=":a6_14_0" dir="l" state="m"/>
    <connection from=":a6_14" to="a6_s6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a6_7" to="a6_a7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a6_8" to="a6_n6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_9" to="a6_a5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a6_10" to="a6_s6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a6_11" to="a6_a7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_11" to="a6_a7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a6_13" to="a6_n6" fromLane="0" toLane="0" via=":a6_15_0" dir="l" state="m"/>
    <connection from=":a6_15" to="a6_n6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a7_0" to="a7_a6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a7_1" to="a7_s7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a7_2" to="a7_a8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a7_3" to="a7_n7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a7_4" to="a7_a6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a7_4" to="a7_a6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a7_6" to="a7_s7" fromLane="0" toLane="0" via=":a7_14_0" dir="l" state="m"/>
    <connection from=":a7_14" to="a7_s7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a7_7" to="a7_a8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a7_8" to="a7_n7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a7_9" to="a7_a6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a7_10" to="a7_s7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a7_11" to="a7_a8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a7_11" to="a7_a8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a7_13" to="a7_n7" fromLane="0" toLane="0" via=":a7_15_0" dir="l" state="m"/>
    <connection from=":a7_15" to="a7_n7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a8_0" to="a8_a7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a8_1" to="a8_s8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a8_2" to="a8_aE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a8_3" to="a8_n8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a8_4" to="a8_a7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a8_4" to="a8_a7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a8_6" to="a8_s8" fromLane="0" toLane="0" via=":a8_14_0" dir="l" state="m"/>
    <connection from=":a8_14" to="a8_s8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a8_7" to="a8_aE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a8_8" to="a8_n8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a8_9" to="a8_a7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a8_10" to="a8_s8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a8_11" to="a8_aE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a8_11" to="a8_aE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a8_13" to="a8_n8" fromLane="0" toLane="0" via=":a8_15_0" dir="l" state="m"/>
    <connection from=":a8_15" to="a8_n8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_0" to="n0_a0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_1" to="n0_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0" to="n1_n0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1" to="n1_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2" to="n1_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_3" to="n1_nn1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4" to="n1_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_5" to="n1_a1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_6" to="n1_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_7" to="n1_nn1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_8" to="n1_n0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_9" to="n1_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_10" to="n1_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_11" to="n1_nn1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0" to="n2_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1" to="n2_a2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2" to="n2_n3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3" to="n2_n1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4" to="n2_a2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5" to="n2_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="n3_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1" to="n3_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2" to="n3_n4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3" to="n3_nn3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4" to="n3_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_5" to="n3_a3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_6" to="n3_n4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_7" to="n3_nn3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_8" to="n3_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_9" to="n3_a3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_10" to="n3_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_11" to="n3_nn3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_0" to="n4_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1" to="n4_a4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_2" to="n4_n5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3" to="n4_n3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4" to="n4_a4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_5" to="n4_n5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="n5_n4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_1" to="n5_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_2" to="n5_n6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_3" to="n5_nn5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4" to="n5_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_5" to="n5_a5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_6" to="n5_n6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_7" to="n5_nn5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_8" to="n5_n4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_9" to="n5_a5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_10" to="n5_n6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_11" to="n5_nn5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_0" to="n6_n5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="n6_a6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_2" to="n6_n7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_3" to="n6_n5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_4" to="n6_a6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_5" to="n6_n7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="n7_n6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_1" to="n7_a7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_2" to="n7_n8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_3" to="n7_nn7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_4" to="n7_n6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_5" to="n7_a7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_6" to="n7_n8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_7" to="n7_nn7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_8" to="n7_n6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_9" to="n7_a7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_10" to="n7_n8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_11" to="n7_nn7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n8_0" to="n8_n7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n8_1" to="n8_a8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s0_0" to="s0_ss0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s0_1" to="s0_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s0_2" to="s0_a0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s0_3" to="s0_ss0" fromLane="0" toLane="0" via=":s0_6_0" dir="l" state="m"/>
    <connection from=":s0_6" to="s0_ss0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s0_4" to="s0_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s0_5" to="s0_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_0" to="s1_s0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_1" to="s1_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s1_2" to="s1_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_3" to="s1_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_4" to="s1_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_5" to="s1_a1" fromLane="0" toLane="0" via=":s1_6_0" dir="l" state="m"/>
    <connection from=":s1_6" to="s1_a1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_0" to="s2_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_1" to="s2_ss2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_2" to="s2_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_3" to="s2_a2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_4" to="s2_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_5" to="s2_ss2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_6" to="s2_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_7" to="s2_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_8" to="s2_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_9" to="s2_ss2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_10" to="s2_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_11" to="s2_a2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_0" to="s3_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_1" to="s3_s4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_2" to="s3_a3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_3" to="s3_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_4" to="s3_s4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_5" to="s3_a3" fromLane="0" toLane="0" via=":s3_6_0" dir="l" state="m"/>
    <connection from=":s3_6" to="s3_a3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4_0" to="s4_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4_1" to="s4_ss4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4_2" to="s4_s5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4_3" to="s4_a4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4_4" to="s4_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4_5" to="s4_ss4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4_6" to="s4_s5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4_7" to="s4_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4_8" to="s4_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s4_9" to="s4_ss4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s4_10" to="s4_s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s4_11" to="s4_a4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s5_0" to="s5_s4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s5_1" to="s5_s6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s5_2" to="s5_a5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s5_3" to="s5_s4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s5_4" to="s5_s6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s5_5" to="s5_a5" fromLane="0" toLane="0" via=":s5_6_0" dir="l" state="m"/>
    <connection from=":s5_6" to="s5_a5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s6_0" to="s6_s5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s6_1" to="s6_ss6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s6_2" to="s6_s7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s6_3" to="s6_a6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s6_4" to="s6_s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s6_5" to="s6_ss6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s6_6" to="s6_s7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s6_7" to="s6_a6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s6_8" to="s6_s5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s6_9" to="s6_ss6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s6_10" to="s6_s7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s6_11" to="s6_a6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s7_0" to="s7_s6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s7_1" to="s7_s8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s7_2" to="s7_a7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s7_3" to="s7_s6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s7_4" to="s7_s8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s7_5" to="s7_a7" fromLane="0" toLane="0" via=":s7_6_0" dir="l" state="m"/>
    <connection from=":s7_6" to="s7_a7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s8_0" to="s8_s7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s8_1" to="s8_ss8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s8_2" to="s8_a8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s8_3" to="s8_s7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s8_4" to="s8_ss8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s8_5" to="s8_a8" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
