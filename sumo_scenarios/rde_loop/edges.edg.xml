<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="row0_0" from="g0_0" to="g1_0" numLanes="2" speed="13.889" priority="3" shape="0.00,0.00,115.00 250.00,0.00,115.95">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_0_r" from="g1_0" to="g0_0" numLanes="2" speed="13.889" priority="3" shape="250.00,0.00,115.95 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_1" from="g1_0" to="g2_0" numLanes="2" speed="13.889" priority="3" shape="250.00,0.00,115.95 500.00,0.00,116.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_1_r" from="g2_0" to="g1_0" numLanes="2" speed="13.889" priority="3" shape="500.00,0.00,116.90 250.00,0.00,115.95">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_2" from="g2_0" to="g3_0" numLanes="2" speed="13.889" priority="3" shape="500.00,0.00,116.90 750.00,0.00,117.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_2_r" from="g3_0" to="g2_0" numLanes="2" speed="13.889" priority="3" shape="750.00,0.00,117.86 500.00,0.00,116.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_3" from="g3_0" to="g4_0" numLanes="2" speed="13.889" priority="3" shape="750.00,0.00,117.86 1000.00,0.00,118.81">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_3_r" from="g4_0" to="g3_0" numLanes="2" speed="13.889" priority="3" shape="1000.00,0.00,118.81 750.00,0.00,117.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_4" from="g4_0" to="g5_0" numLanes="2" speed="13.889" priority="3" shape="1000.00,0.00,118.81 1250.00,0.00,119.76">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_4_r" from="g5_0" to="g4_0" numLanes="2" speed="13.889" priority="3" shape="1250.00,0.00,119.76 1000.00,0.00,118.81">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_5" from="g5_0" to="g6_0" numLanes="2" speed="13.889" priority="3" shape="1250.00,0.00,119.76 1500.00,0.00,120.71">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_5_r" from="g6_0" to="g5_0" numLanes="2" speed="13.889" priority="3" shape="1500.00,0.00,120.71 1250.00,0.00,119.76">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_6" from="g6_0" to="g7_0" numLanes="2" speed="13.889" priority="3" shape="1500.00,0.00,120.71 1750.00,0.00,121.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_6_r" from="g7_0" to="g6_0" numLanes="2" speed="13.889" priority="3" shape="1750.00,0.00,121.67 1500.00,0.00,120.71">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_7" from="g7_0" to="g8_0" numLanes="2" speed="13.889" priority="3" shape="1750.00,0.00,121.67 2000.00,0.00,122.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_7_r" from="g8_0" to="g7_0" numLanes="2" speed="13.889" priority="3" shape="2000.00,0.00,122.62 1750.00,0.00,121.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_8" from="g8_0" to="g9_0" numLanes="2" speed="13.889" priority="3" shape="2000.00,0.00,122.62 2250.00,0.00,123.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_8_r" from="g9_0" to="g8_0" numLanes="2" speed="13.889" priority="3" shape="2250.00,0.00,123.57 2000.00,0.00,122.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_9" from="g9_0" to="g10_0" numLanes="2" speed="13.889" priority="3" shape="2250.00,0.00,123.57 2500.00,0.00,124.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_9_r" from="g10_0" to="g9_0" numLanes="2" speed="13.889" priority="3" shape="2500.00,0.00,124.52 2250.00,0.00,123.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_10" from="g10_0" to="g11_0" numLanes="2" speed="13.889" priority="3" shape="2500.00,0.00,124.52 2750.00,0.00,125.48">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_10_r" from="g11_0" to="g10_0" numLanes="2" speed="13.889" priority="3" shape="2750.00,0.00,125.48 2500.00,0.00,124.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_0" from="g0_1" to="g1_1" numLanes="2" speed="13.889" priority="3" shape="0.00,250.00,116.84 250.00,250.00,117.79">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_0_r" from="g1_1" to="g0_1" numLanes="2" speed="13.889" priority="3" shape="250.00,250.00,117.79 0.00,250.00,116.84">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_1" from="g1_1" to="g2_1" numLanes="2" speed="13.889" priority="3" shape="250.00,250.00,117.79 500.00,250.00,118.74">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_1_r" from="g2_1" to="g1_1" numLanes="2" speed="13.889" priority="3" shape="500.00,250.00,118.74 250.00,250.00,117.79">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_2" from="g2_1" to="g3_1" numLanes="2" speed="13.889" priority="3" shape="500.00,250.00,118.74 750.00,250.00,119.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_2_r" from="g3_1" to="g2_1" numLanes="2" speed="13.889" priority="3" shape="750.00,250.00,119.70 500.00,250.00,118.74">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_3" from="g3_1" to="g4_1" numLanes="2" speed="13.889" priority="3" shape="750.00,250.00,119.70 1000.00,250.00,120.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_3_r" from="g4_1" to="g3_1" numLanes="2" speed="13.889" priority="3" shape="1000.00,250.00,120.65 750.00,250.00,119.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_4" from="g4_1" to="g5_1" numLanes="2" speed="13.889" priority="3" shape="1000.00,250.00,120.65 1250.00,250.00,121.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_4_r" from="g5_1" to="g4_1" numLanes="2" speed="13.889" priority="3" shape="1250.00,250.00,121.60 1000.00,250.00,120.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_5" from="g5_1" to="g6_1" numLanes="2" speed="13.889" priority="3" shape="1250.00,250.00,121.60 1500.00,250.00,122.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_5_r" from="g6_1" to="g5_1" numLanes="2" speed="13.889" priority="3" shape="1500.00,250.00,122.55 1250.00,250.00,121.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_6" from="g6_1" to="g7_1" numLanes="2" speed="13.889" priority="3" shape="1500.00,250.00,122.55 1750.00,250.00,123.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_6_r" from="g7_1" to="g6_1" numLanes="2" speed="13.889" priority="3" shape="1750.00,250.00,123.51 1500.00,250.00,122.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_7" from="g7_1" to="g8_1" numLanes="2" speed="13.889" priority="3" shape="1750.00,250.00,123.51 2000.00,250.00,124.46">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_7_r" from="g8_1" to="g7_1" numLanes="2" speed="13.889" priority="3" shape="2000.00,250.00,124.46 1750.00,250.00,123.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_8" from="g8_1" to="g9_1" numLanes="2" speed="13.889" priority="3" shape="2000.00,250.00,124.46 2250.00,250.00,125.41">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_8_r" from="g9_1" to="g8_1" numLanes="2" speed="13.889" priority="3" shape="2250.00,250.00,125.41 2000.00,250.00,124.46">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_9" from="g9_1" to="g10_1" numLanes="2" speed="13.889" priority="3" shape="2250.00,250.00,125.41 2500.00,250.00,126.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_9_r" from="g10_1" to="g9_1" numLanes="2" speed="13.889" priority="3" shape="2500.00,250.00,126.36 2250.00,250.00,125.41">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_10" from="g10_1" to="g11_1" numLanes="2" speed="13.889" priority="3" shape="2500.00,250.00,126.36 2750.00,250.00,127.32">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_10_r" from="g11_1" to="g10_1" numLanes="2" speed="13.889" priority="3" shape="2750.00,250.00,127.32 2500.00,250.00,126.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_0" from="g0_2" to="g1_2" numLanes="1" speed="8.333" priority="3" shape="0.00,500.00,118.68 250.00,500.00,119.63">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_0_r" from="g1_2" to="g0_2" numLanes="1" speed="8.333" priority="3" shape="250.00,500.00,119.63 0.00,500.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_1" from="g1_2" to="g2_2" numLanes="1" speed="8.333" priority="3" shape="250.00,500.00,119.63 500.00,500.00,120.58">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_1_r" from="g2_2" to="g1_2" numLanes="1" speed="8.333" priority="3" shape="500.00,500.00,120.58 250.00,500.00,119.63">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_2" from="g2_2" to="g3_2" numLanes="1" speed="8.333" priority="3" shape="500.00,500.00,120.58 750.00,500.00,121.54">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_2_r" from="g3_2" to="g2_2" numLanes="1" speed="8.333" priority="3" shape="750.00,500.00,121.54 500.00,500.00,120.58">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_3" from="g3_2" to="g4_2" numLanes="1" speed="8.333" priority="3" shape="750.00,500.00,121.54 1000.00,500.00,122.49">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_3_r" from="g4_2" to="g3_2" numLanes="1" speed="8.333" priority="3" shape="1000.00,500.00,122.49 750.00,500.00,121.54">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_4" from="g4_2" to="g5_2" numLanes="1" speed="8.333" priority="3" shape="1000.00,500.00,122.49 1250.00,500.00,123.44">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_4_r" from="g5_2" to="g4_2" numLanes="1" speed="8.333" priority="3" shape="1250.00,500.00,123.44 1000.00,500.00,122.49">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_5" from="g5_2" to="g6_2" numLanes="1" speed="8.333" priority="3" shape="1250.00,500.00,123.44 1500.00,500.00,124.39">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_5_r" from="g6_2" to="g5_2" numLanes="1" speed="8.333" priority="3" shape="1500.00,500.00,124.39 1250.00,500.00,123.44">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_6" from="g6_2" to="g7_2" numLanes="1" speed="8.333" priority="3" shape="1500.00,500.00,124.39 1750.00,500.00,125.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_6_r" from="g7_2" to="g6_2" numLanes="1" speed="8.333" priority="3" shape="1750.00,500.00,125.35 1500.00,500.00,124.39">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_7" from="g7_2" to="g8_2" numLanes="1" speed="8.333" priority="3" shape="1750.00,500.00,125.35 2000.00,500.00,126.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_7_r" from="g8_2" to="g7_2" numLanes="1" speed="8.333" priority="3" shape="2000.00,500.00,126.30 1750.00,500.00,125.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_8" from="g8_2" to="g9_2" numLanes="1" speed="8.333" priority="3" shape="2000.00,500.00,126.30 2250.00,500.00,127.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_8_r" from="g9_2" to="g8_2" numLanes="1" speed="8.333" priority="3" shape="2250.00,500.00,127.25 2000.00,500.00,126.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_9" from="g9_2" to="g10_2" numLanes="1" speed="8.333" priority="3" shape="2250.00,500.00,127.25 2500.00,500.00,128.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_9_r" from="g10_2" to="g9_2" numLanes="1" speed="8.333" priority="3" shape="2500.00,500.00,128.20 2250.00,500.00,127.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_10" from="g10_2" to="g11_2" numLanes="1" speed="8.333" priority="3" shape="2500.00,500.00,128.20 2750.00,500.00,129.16">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_10_r" from="g11_2" to="g10_2" numLanes="1" speed="8.333" priority="3" shape="2750.00,500.00,129.16 2500.00,500.00,128.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_0" from="g0_3" to="g1_3" numLanes="2" speed="13.889" priority="3" shape="0.00,750.00,120.52 250.00,750.00,121.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_0_r" from="g1_3" to="g0_3" numLanes="2" speed="13.889" priority="3" shape="250.00,750.00,121.47 0.00,750.00,120.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_1" from="g1_3" to="g2_3" numLanes="2" speed="13.889" priority="3" shape="250.00,750.00,121.47 500.00,750.00,122.42">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_1_r" from="g2_3" to="g1_3" numLanes="2" speed="13.889" priority="3" shape="500.00,750.00,122.42 250.00,750.00,121.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_2" from="g2_3" to="g3_3" numLanes="2" speed="13.889" priority="3" shape="500.00,750.00,122.42 750.00,750.00,123.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_2_r" from="g3_3" to="g2_3" numLanes="2" speed="13.889" priority="3" shape="750.00,750.00,123.38 500.00,750.00,122.42">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_3" from="g3_3" to="g4_3" numLanes="2" speed="13.889" priority="3" shape="750.00,750.00,123.38 1000.00,750.00,124.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_3_r" from="g4_3" to="g3_3" numLanes="2" speed="13.889" priority="3" shape="1000.00,750.00,124.33 750.00,750.00,123.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_4" from="g4_3" to="g5_3" numLanes="2" speed="13.889" priority="3" shape="1000.00,750.00,124.33 1250.00,750.00,125.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_4_r" from="g5_3" to="g4_3" numLanes="2" speed="13.889" priority="3" shape="1250.00,750.00,125.28 1000.00,750.00,124.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_5" from="g5_3" to="g6_3" numLanes="2" speed="13.889" priority="3" shape="1250.00,750.00,125.28 1500.00,750.00,126.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_5_r" from="g6_3" to="g5_3" numLanes="2" speed="13.889" priority="3" shape="1500.00,750.00,126.23 1250.00,750.00,125.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_6" from="g6_3" to="g7_3" numLanes="2" speed="13.889" priority="3" shape="1500.00,750.00,126.23 1750.00,750.00,127.19">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_6_r" from="g7_3" to="g6_3" numLanes="2" speed="13.889" priority="3" shape="1750.00,750.00,127.19 1500.00,750.00,126.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_7" from="g7_3" to="g8_3" numLanes="2" speed="13.889" priority="3" shape="1750.00,750.00,127.19 2000.00,750.00,128.14">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_7_r" from="g8_3" to="g7_3" numLanes="2" speed="13.889" priority="3" shape="2000.00,750.00,128.14 1750.00,750.00,127.19">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_8" from="g8_3" to="g9_3" numLanes="2" speed="13.889" priority="3" shape="2000.00,750.00,128.14 2250.00,750.00,129.09">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_8_r" from="g9_3" to="g8_3" numLanes="2" speed="13.889" priority="3" shape="2250.00,750.00,129.09 2000.00,750.00,128.14">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_9" from="g9_3" to="g10_3" numLanes="2" speed="13.889" priority="3" shape="2250.00,750.00,129.09 2500.00,750.00,130.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_9_r" from="g10_3" to="g9_3" numLanes="2" speed="13.889" priority="3" shape="2500.00,750.00,130.04 2250.00,750.00,129.09">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_10" from="g10_3" to="g11_3" numLanes="2" speed="13.889" priority="3" shape="2500.00,750.00,130.04 2750.00,750.00,131.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_10_r" from="g11_3" to="g10_3" numLanes="2" speed="13.889" priority="3" shape="2750.00,750.00,131.00 2500.00,750.00,130.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_0" from="g0_4" to="g1_4" numLanes="2" speed="13.889" priority="3" shape="0.00,1000.00,122.36 250.00,1000.00,123.31">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_0_r" from="g1_4" to="g0_4" numLanes="2" speed="13.889" priority="3" shape="250.00,1000.00,123.31 0.00,1000.00,122.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_1" from="g1_4" to="g2_4" numLanes="2" speed="13.889" priority="3" shape="250.00,1000.00,123.31 500.00,1000.00,124.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_1_r" from="g2_4" to="g1_4" numLanes="2" speed="13.889" priority="3" shape="500.00,1000.00,124.26 250.00,1000.00,123.31">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_2" from="g2_4" to="g3_4" numLanes="2" speed="13.889" priority="3" shape="500.00,1000.00,124.26 750.00,1000.00,125.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_2_r" from="g3_4" to="g2_4" numLanes="2" speed="13.889" priority="3" shape="750.00,1000.00,125.22 500.00,1000.00,124.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_3" from="g3_4" to="g4_4" numLanes="2" speed="13.889" priority="3" shape="750.00,1000.00,125.22 1000.00,1000.00,126.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_3_r" from="g4_4" to="g3_4" numLanes="2" speed="13.889" priority="3" shape="1000.00,1000.00,126.17 750.00,1000.00,125.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_4" from="g4_4" to="g5_4" numLanes="2" speed="13.889" priority="3" shape="1000.00,1000.00,126.17 1250.00,1000.00,127.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_4_r" from="g5_4" to="g4_4" numLanes="2" speed="13.889" priority="3" shape="1250.00,1000.00,127.12 1000.00,1000.00,126.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_5" from="g5_4" to="g6_4" numLanes="2" speed="13.889" priority="3" shape="1250.00,1000.00,127.12 1500.00,1000.00,128.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_5_r" from="g6_4" to="g5_4" numLanes="2" speed="13.889" priority="3" shape="1500.00,1000.00,128.07 1250.00,1000.00,127.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_6" from="g6_4" to="g7_4" numLanes="2" speed="13.889" priority="3" shape="1500.00,1000.00,128.07 1750.00,1000.00,129.03">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_6_r" from="g7_4" to="g6_4" numLanes="2" speed="13.889" priority="3" shape="1750.00,1000.00,129.03 1500.00,1000.00,128.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_7" from="g7_4" to="g8_4" numLanes="2" speed="13.889" priority="3" shape="1750.00,1000.00,129.03 2000.00,1000.00,129.98">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_7_r" from="g8_4" to="g7_4" numLanes="2" speed="13.889" priority="3" shape="2000.00,1000.00,129.98 1750.00,1000.00,129.03">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_8" from="g8_4" to="g9_4" numLanes="2" speed="13.889" priority="3" shape="2000.00,1000.00,129.98 2250.00,1000.00,130.93">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_8_r" from="g9_4" to="g8_4" numLanes="2" speed="13.889" priority="3" shape="2250.00,1000.00,130.93 2000.00,1000.00,129.98">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_9" from="g9_4" to="g10_4" numLanes="2" speed="13.889" priority="3" shape="2250.00,1000.00,130.93 2500.00,1000.00,131.88">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_9_r" from="g10_4" to="g9_4" numLanes="2" speed="13.889" priority="3" shape="2500.00,1000.00,131.88 2250.00,1000.00,130.93">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_10" from="g10_4" to="g11_4" numLanes="2" speed="13.889" priority="3" shape="2500.00,1000.00,131.88 2750.00,1000.00,132.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_10_r" from="g11_4" to="g10_4" numLanes="2" speed="13.889" priority="3" shape="2750.00,1000.00,132.83 2500.00,1000.00,131.88">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_0" from="g0_5" to="g1_5" numLanes="1" speed="8.333" priority="3" shape="0.00,1250.00,124.20 250.00,1250.00,125.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_0_r" from="g1_5" to="g0_5" numLanes="1" speed="8.333" priority="3" shape="250.00,1250.00,125.15 0.00,1250.00,124.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_1" from="g1_5" to="g2_5" numLanes="1" speed="8.333" priority="3" shape="250.00,1250.00,125.15 500.00,1250.00,126.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_1_r" from="g2_5" to="g1_5" numLanes="1" speed="8.333" priority="3" shape="500.00,1250.00,126.10 250.00,1250.00,125.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_2" from="g2_5" to="g3_5" numLanes="1" speed="8.333" priority="3" shape="500.00,1250.00,126.10 750.00,1250.00,127.06">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_2_r" from="g3_5" to="g2_5" numLanes="1" speed="8.333" priority="3" shape="750.00,1250.00,127.06 500.00,1250.00,126.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_3" from="g3_5" to="g4_5" numLanes="1" speed="8.333" priority="3" shape="750.00,1250.00,127.06 1000.00,1250.00,128.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_3_r" from="g4_5" to="g3_5" numLanes="1" speed="8.333" priority="3" shape="1000.00,1250.00,128.01 750.00,1250.00,127.06">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_4" from="g4_5" to="g5_5" numLanes="1" speed="8.333" priority="3" shape="1000.00,1250.00,128.01 1250.00,1250.00,128.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_4_r" from="g5_5" to="g4_5" numLanes="1" speed="8.333" priority="3" shape="1250.00,1250.00,128.96 1000.00,1250.00,128.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_5" from="g5_5" to="g6_5" numLanes="1" speed="8.333" priority="3" shape="1250.00,1250.00,128.96 1500.00,1250.00,129.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_5_r" from="g6_5" to="g5_5" numLanes="1" speed="8.333" priority="3" shape="1500.00,1250.00,129.91 1250.00,1250.00,128.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_6" from="g6_5" to="g7_5" numLanes="1" speed="8.333" priority="3" shape="1500.00,1250.00,129.91 1750.00,1250.00,130.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_6_r" from="g7_5" to="g6_5" numLanes="1" speed="8.333" priority="3" shape="1750.00,1250.00,130.86 1500.00,1250.00,129.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_7" from="g7_5" to="g8_5" numLanes="1" speed="8.333" priority="3" shape="1750.00,1250.00,130.86 2000.00,1250.00,131.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_7_r" from="g8_5" to="g7_5" numLanes="1" speed="8.333" priority="3" shape="2000.00,1250.00,131.82 1750.00,1250.00,130.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_8" from="g8_5" to="g9_5" numLanes="1" speed="8.333" priority="3" shape="2000.00,1250.00,131.82 2250.00,1250.00,132.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_8_r" from="g9_5" to="g8_5" numLanes="1" speed="8.333" priority="3" shape="2250.00,1250.00,132.77 2000.00,1250.00,131.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_9" from="g9_5" to="g10_5" numLanes="1" speed="8.333" priority="3" shape="2250.00,1250.00,132.77 2500.00,1250.00,133.72">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_9_r" from="g10_5" to="g9_5" numLanes="1" speed="8.333" priority="3" shape="2500.00,1250.00,133.72 2250.00,1250.00,132.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_10" from="g10_5" to="g11_5" numLanes="1" speed="8.333" priority="3" shape="2500.00,1250.00,133.72 2750.00,1250.00,134.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_10_r" from="g11_5" to="g10_5" numLanes="1" speed="8.333" priority="3" shape="2750.00,1250.00,134.67 2500.00,1250.00,133.72">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_0" from="g0_6" to="g1_6" numLanes="2" speed="13.889" priority="3" shape="0.00,1500.00,126.04 250.00,1500.00,126.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_0_r" from="g1_6" to="g0_6" numLanes="2" speed="13.889" priority="3" shape="250.00,1500.00,126.99 0.00,1500.00,126.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_1" from="g1_6" to="g2_6" numLanes="2" speed="13.889" priority="3" shape="250.00,1500.00,126.99 500.00,1500.00,127.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_1_r" from="g2_6" to="g1_6" numLanes="2" speed="13.889" priority="3" shape="500.00,1500.00,127.94 250.00,1500.00,126.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_2" from="g2_6" to="g3_6" numLanes="2" speed="13.889" priority="3" shape="500.00,1500.00,127.94 750.00,1500.00,128.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_2_r" from="g3_6" to="g2_6" numLanes="2" speed="13.889" priority="3" shape="750.00,1500.00,128.90 500.00,1500.00,127.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_3" from="g3_6" to="g4_6" numLanes="2" speed="13.889" priority="3" shape="750.00,1500.00,128.90 1000.00,1500.00,129.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_3_r" from="g4_6" to="g3_6" numLanes="2" speed="13.889" priority="3" shape="1000.00,1500.00,129.85 750.00,1500.00,128.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_4" from="g4_6" to="g5_6" numLanes="2" speed="13.889" priority="3" shape="1000.00,1500.00,129.85 1250.00,1500.00,130.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_4_r" from="g5_6" to="g4_6" numLanes="2" speed="13.889" priority="3" shape="1250.00,1500.00,130.80 1000.00,1500.00,129.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_5" from="g5_6" to="g6_6" numLanes="2" speed="13.889" priority="3" shape="1250.00,1500.00,130.80 1500.00,1500.00,131.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_5_r" from="g6_6" to="g5_6" numLanes="2" speed="13.889" priority="3" shape="1500.00,1500.00,131.75 1250.00,1500.00,130.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_6" from="g6_6" to="g7_6" numLanes="2" speed="13.889" priority="3" shape="1500.00,1500.00,131.75 1750.00,1500.00,132.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_6_r" from="g7_6" to="g6_6" numLanes="2" speed="13.889" priority="3" shape="1750.00,1500.00,132.70 1500.00,1500.00,131.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_7" from="g7_6" to="g8_6" numLanes="2" speed="13.889" priority="3" shape="1750.00,1500.00,132.70 2000.00,1500.00,133.66">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_7_r" from="g8_6" to="g7_6" numLanes="2" speed="13.889" priority="3" shape="2000.00,1500.00,133.66 1750.00,1500.00,132.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_8" from="g8_6" to="g9_6" numLanes="2" speed="13.889" priority="3" shape="2000.00,1500.00,133.66 2250.00,1500.00,134.61">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_8_r" from="g9_6" to="g8_6" numLanes="2" speed="13.889" priority="3" shape="2250.00,1500.00,134.61 2000.00,1500.00,133.66">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_9" from="g9_6" to="g10_6" numLanes="2" speed="13.889" priority="3" shape="2250.00,1500.00,134.61 2500.00,1500.00,135.56">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_9_r" from="g10_6" to="g9_6" numLanes="2" speed="13.889" priority="3" shape="2500.00,1500.00,135.56 2250.00,1500.00,134.61">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_10" from="g10_6" to="g11_6" numLanes="2" speed="13.889" priority="3" shape="2500.00,1500.00,135.56 2750.00,1500.00,136.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_10_r" from="g11_6" to="g10_6" numLanes="2" speed="13.889" priority="3" shape="2750.00,1500.00,136.51 2500.00,1500.00,135.56">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_0" from="g0_0" to="g0_1" numLanes="1" speed="13.889" priority="3" shape="0.00,0.00,115.00 0.00,250.00,116.84">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_0_r" from="g0_1" to="g0_0" numLanes="1" speed="13.889" priority="3" shape="0.00,250.00,116.84 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_1" from="g0_1" to="g0_2" numLanes="1" speed="13.889" priority="3" shape="0.00,250.00,116.84 0.00,500.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_1_r" from="g0_2" to="g0_1" numLanes="1" speed="13.889" priority="3" shape="0.00,500.00,118.68 0.00,250.00,116.84">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_2" from="g0_2" to="g0_3" numLanes="1" speed="13.889" priority="3" shape="0.00,500.00,118.68 0.00,750.00,120.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_2_r" from="g0_3" to="g0_2" numLanes="1" speed="13.889" priority="3" shape="0.00,750.00,120.52 0.00,500.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_3" from="g0_3" to="g0_4" numLanes="1" speed="13.889" priority="3" shape="0.00,750.00,120.52 0.00,1000.00,122.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_3_r" from="g0_4" to="g0_3" numLanes="1" speed="13.889" priority="3" shape="0.00,1000.00,122.36 0.00,750.00,120.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_4" from="g0_4" to="g0_5" numLanes="1" speed="13.889" priority="3" shape="0.00,1000.00,122.36 0.00,1250.00,124.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_4_r" from="g0_5" to="g0_4" numLanes="1" speed="13.889" priority="3" shape="0.00,1250.00,124.20 0.00,1000.00,122.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_5" from="g0_5" to="g0_6" numLanes="1" speed="13.889" priority="3" shape="0.00,1250.00,124.20 0.00,1500.00,126.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_5_r" from="g0_6" to="g0_5" numLanes="1" speed="13.889" priority="3" shape="0.00,1500.00,126.04 0.00,1250.00,124.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_0" from="g1_0" to="g1_1" numLanes="1" speed="13.889" priority="2" shape="250.00,0.00,115.95 250.00,250.00,117.79">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_0_r" from="g1_1" to="g1_0" numLanes="1" speed="13.889" priority="2" shape="250.00,250.00,117.79 250.00,0.00,115.95">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_1" from="g1_1" to="g1_2" numLanes="1" speed="13.889" priority="2" shape="250.00,250.00,117.79 250.00,500.00,119.63">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_1_r" from="g1_2" to="g1_1" numLanes="1" speed="13.889" priority="2" shape="250.00,500.00,119.63 250.00,250.00,117.79">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_2" from="g1_2" to="g1_3" numLanes="1" speed="13.889" priority="2" shape="250.00,500.00,119.63 250.00,750.00,121.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_2_r" from="g1_3" to="g1_2" numLanes="1" speed="13.889" priority="2" shape="250.00,750.00,121.47 250.00,500.00,119.63">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_3" from="g1_3" to="g1_4" numLanes="1" speed="8.333" priority="2" shape="250.00,750.00,121.47 250.00,1000.00,123.31">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_3_r" from="g1_4" to="g1_3" numLanes="1" speed="8.333" priority="2" shape="250.00,1000.00,123.31 250.00,750.00,121.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_4" from="g1_4" to="g1_5" numLanes="1" speed="13.889" priority="2" shape="250.00,1000.00,123.31 250.00,1250.00,125.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_4_r" from="g1_5" to="g1_4" numLanes="1" speed="13.889" priority="2" shape="250.00,1250.00,125.15 250.00,1000.00,123.31">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_5" from="g1_5" to="g1_6" numLanes="1" speed="13.889" priority="2" shape="250.00,1250.00,125.15 250.00,1500.00,126.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_5_r" from="g1_6" to="g1_5" numLanes="1" speed="13.889" priority="2" shape="250.00,1500.00,126.99 250.00,1250.00,125.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_0" from="g2_0" to="g2_1" numLanes="1" speed="13.889" priority="2" shape="500.00,0.00,116.90 500.00,250.00,118.74">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_0_r" from="g2_1" to="g2_0" numLanes="1" speed="13.889" priority="2" shape="500.00,250.00,118.74 500.00,0.00,116.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_1" from="g2_1" to="g2_2" numLanes="1" speed="13.889" priority="2" shape="500.00,250.00,118.74 500.00,500.00,120.58">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_1_r" from="g2_2" to="g2_1" numLanes="1" speed="13.889" priority="2" shape="500.00,500.00,120.58 500.00,250.00,118.74">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_2" from="g2_2" to="g2_3" numLanes="1" speed="8.333" priority="2" shape="500.00,500.00,120.58 500.00,750.00,122.42">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_2_r" from="g2_3" to="g2_2" numLanes="1" speed="8.333" priority="2" shape="500.00,750.00,122.42 500.00,500.00,120.58">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_3" from="g2_3" to="g2_4" numLanes="1" speed="8.333" priority="2" shape="500.00,750.00,122.42 500.00,1000.00,124.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_3_r" from="g2_4" to="g2_3" numLanes="1" speed="8.333" priority="2" shape="500.00,1000.00,124.26 500.00,750.00,122.42">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_4" from="g2_4" to="g2_5" numLanes="1" speed="8.333" priority="2" shape="500.00,1000.00,124.26 500.00,1250.00,126.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_4_r" from="g2_5" to="g2_4" numLanes="1" speed="8.333" priority="2" shape="500.00,1250.00,126.10 500.00,1000.00,124.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_5" from="g2_5" to="g2_6" numLanes="1" speed="8.333" priority="2" shape="500.00,1250.00,126.10 500.00,1500.00,127.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_5_r" from="g2_6" to="g2_5" numLanes="1" speed="8.333" priority="2" shape="500.00,1500.00,127.94 500.00,1250.00,126.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_0" from="g3_0" to="g3_1" numLanes="1" speed="13.889" priority="2" shape="750.00,0.00,117.86 750.00,250.00,119.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_0_r" from="g3_1" to="g3_0" numLanes="1" speed="13.889" priority="2" shape="750.00,250.00,119.70 750.00,0.00,117.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_1" from="g3_1" to="g3_2" numLanes="1" speed="13.889" priority="2" shape="750.00,250.00,119.70 750.00,500.00,121.54">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_1_r" from="g3_2" to="g3_1" numLanes="1" speed="13.889" priority="2" shape="750.00,500.00,121.54 750.00,250.00,119.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_2" from="g3_2" to="g3_3" numLanes="1" speed="13.889" priority="2" shape="750.00,500.00,121.54 750.00,750.00,123.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_2_r" from="g3_3" to="g3_2" numLanes="1" speed="13.889" priority="2" shape="750.00,750.00,123.38 750.00,500.00,121.54">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_3" from="g3_3" to="g3_4" numLanes="1" speed="8.333" priority="2" shape="750.00,750.00,123.38 750.00,1000.00,125.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_3_r" from="g3_4" to="g3_3" numLanes="1" speed="8.333" priority="2" shape="750.00,1000.00,125.22 750.00,750.00,123.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_4" from="g3_4" to="g3_5" numLanes="1" speed="13.889" priority="2" shape="750.00,1000.00,125.22 750.00,1250.00,127.06">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_4_r" from="g3_5" to="g3_4" numLanes="1" speed="13.889" priority="2" shape="750.00,1250.00,127.06 750.00,1000.00,125.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_5" from="g3_5" to="g3_6" numLanes="1" speed="13.889" priority="2" shape="750.00,1250.00,127.06 750.00,1500.00,128.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_5_r" from="g3_6" to="g3_5" numLanes="1" speed="13.889" priority="2" shape="750.00,1500.00,128.90 750.00,1250.00,127.06">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_0" from="g4_0" to="g4_1" numLanes="1" speed="8.333" priority="2" shape="1000.00,0.00,118.81 1000.00,250.00,120.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_0_r" from="g4_1" to="g4_0" numLanes="1" speed="8.333" priority="2" shape="1000.00,250.00,120.65 1000.00,0.00,118.81">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_1" from="g4_1" to="g4_2" numLanes="1" speed="8.333" priority="2" shape="1000.00,250.00,120.65 1000.00,500.00,122.49">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_1_r" from="g4_2" to="g4_1" numLanes="1" speed="8.333" priority="2" shape="1000.00,500.00,122.49 1000.00,250.00,120.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_2" from="g4_2" to="g4_3" numLanes="1" speed="13.889" priority="2" shape="1000.00,500.00,122.49 1000.00,750.00,124.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_2_r" from="g4_3" to="g4_2" numLanes="1" speed="13.889" priority="2" shape="1000.00,750.00,124.33 1000.00,500.00,122.49">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_3" from="g4_3" to="g4_4" numLanes="1" speed="13.889" priority="2" shape="1000.00,750.00,124.33 1000.00,1000.00,126.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_3_r" from="g4_4" to="g4_3" numLanes="1" speed="13.889" priority="2" shape="1000.00,1000.00,126.17 1000.00,750.00,124.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_4" from="g4_4" to="g4_5" numLanes="1" speed="13.889" priority="2" shape="1000.00,1000.00,126.17 1000.00,1250.00,128.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_4_r" from="g4_5" to="g4_4" numLanes="1" speed="13.889" priority="2" shape="1000.00,1250.00,128.01 1000.00,1000.00,126.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_5" from="g4_5" to="g4_6" numLanes="1" speed="8.333" priority="2" shape="1000.00,1250.00,128.01 1000.00,1500.00,129.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_5_r" from="g4_6" to="g4_5" numLanes="1" speed="8.333" priority="2" shape="1000.00,1500.00,129.85 1000.00,1250.00,128.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_0" from="g5_0" to="g5_1" numLanes="1" speed="8.333" priority="2" shape="1250.00,0.00,119.76 1250.00,250.00,121.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_0_r" from="g5_1" to="g5_0" numLanes="1" speed="8.333" priority="2" shape="1250.00,250.00,121.60 1250.00,0.00,119.76">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_1" from="g5_1" to="g5_2" numLanes="1" speed="13.889" priority="2" shape="1250.00,250.00,121.60 1250.00,500.00,123.44">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_1_r" from="g5_2" to="g5_1" numLanes="1" speed="13.889" priority="2" shape="1250.00,500.00,123.44 1250.00,250.00,121.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_2" from="g5_2" to="g5_3" numLanes="1" speed="13.889" priority="2" shape="1250.00,500.00,123.44 1250.00,750.00,125.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_2_r" from="g5_3" to="g5_2" numLanes="1" speed="13.889" priority="2" shape="1250.00,750.00,125.28 1250.00,500.00,123.44">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_3" from="g5_3" to="g5_4" numLanes="1" speed="8.333" priority="2" shape="1250.00,750.00,125.28 1250.00,1000.00,127.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_3_r" from="g5_4" to="g5_3" numLanes="1" speed="8.333" priority="2" shape="1250.00,1000.00,127.12 1250.00,750.00,125.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_4" from="g5_4" to="g5_5" numLanes="1" speed="8.333" priority="2" shape="1250.00,1000.00,127.12 1250.00,1250.00,128.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_4_r" from="g5_5" to="g5_4" numLanes="1" speed="8.333" priority="2" shape="1250.00,1250.00,128.96 1250.00,1000.00,127.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_5" from="g5_5" to="g5_6" numLanes="1" speed="8.333" priority="2" shape="1250.00,1250.00,128.96 1250.00,1500.00,130.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_5_r" from="g5_6" to="g5_5" numLanes="1" speed="8.333" priority="2" shape="1250.00,1500.00,130.80 1250.00,1250.00,128.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_0" from="g6_0" to="g6_1" numLanes="1" speed="13.889" priority="2" shape="1500.00,0.00,120.71 1500.00,250.00,122.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_0_r" from="g6_1" to="g6_0" numLanes="1" speed="13.889" priority="2" shape="1500.00,250.00,122.55 1500.00,0.00,120.71">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_1" from="g6_1" to="g6_2" numLanes="1" speed="13.889" priority="2" shape="1500.00,250.00,122.55 1500.00,500.00,124.39">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_1_r" from="g6_2" to="g6_1" numLanes="1" speed="13.889" priority="2" shape="1500.00,500.00,124.39 1500.00,250.00,122.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_2" from="g6_2" to="g6_3" numLanes="1" speed="8.333" priority="2" shape="1500.00,500.00,124.39 1500.00,750.00,126.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_2_r" from="g6_3" to="g6_2" numLanes="1" speed="8.333" priority="2" shape="1500.00,750.00,126.23 1500.00,500.00,124.39">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_3" from="g6_3" to="g6_4" numLanes="1" speed="8.333" priority="2" shape="1500.00,750.00,126.23 1500.00,1000.00,128.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_3_r" from="g6_4" to="g6_3" numLanes="1" speed="8.333" priority="2" shape="1500.00,1000.00,128.07 1500.00,750.00,126.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_4" from="g6_4" to="g6_5" numLanes="1" speed="8.333" priority="2" shape="1500.00,1000.00,128.07 1500.00,1250.00,129.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_4_r" from="g6_5" to="g6_4" numLanes="1" speed="8.333" priority="2" shape="1500.00,1250.00,129.91 1500.00,1000.00,128.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_5" from="g6_5" to="g6_6" numLanes="1" speed="8.333" priority="2" shape="1500.00,1250.00,129.91 1500.00,1500.00,131.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_5_r" from="g6_6" to="g6_5" numLanes="1" speed="8.333" priority="2" shape="1500.00,1500.00,131.75 1500.00,1250.00,129.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_0" from="g7_0" to="g7_1" numLanes="1" speed="13.889" priority="2" shape="1750.00,0.00,121.67 1750.00,250.00,123.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_0_r" from="g7_1" to="g7_0" numLanes="1" speed="13.889" priority="2" shape="1750.00,250.00,123.51 1750.00,0.00,121.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_1" from="g7_1" to="g7_2" numLanes="1" speed="8.333" priority="2" shape="1750.00,250.00,123.51 1750.00,500.00,125.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_1_r" from="g7_2" to="g7_1" numLanes="1" speed="8.333" priority="2" shape="1750.00,500.00,125.35 1750.00,250.00,123.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_2" from="g7_2" to="g7_3" numLanes="1" speed="13.889" priority="2" shape="1750.00,500.00,125.35 1750.00,750.00,127.19">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_2_r" from="g7_3" to="g7_2" numLanes="1" speed="13.889" priority="2" shape="1750.00,750.00,127.19 1750.00,500.00,125.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_3" from="g7_3" to="g7_4" numLanes="1" speed="13.889" priority="2" shape="1750.00,750.00,127.19 1750.00,1000.00,129.03">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_3_r" from="g7_4" to="g7_3" numLanes="1" speed="13.889" priority="2" shape="1750.00,1000.00,129.03 1750.00,750.00,127.19">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_4" from="g7_4" to="g7_5" numLanes="1" speed="8.333" priority="2" shape="1750.00,1000.00,129.03 1750.00,1250.00,130.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_4_r" from="g7_5" to="g7_4" numLanes="1" speed="8.333" priority="2" shape="1750.00,1250.00,130.86 1750.00,1000.00,129.03">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_5" from="g7_5" to="g7_6" numLanes="1" speed="13.889" priority="2" shape="1750.00,1250.00,130.86 1750.00,1500.00,132.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_5_r" from="g7_6" to="g7_5" numLanes="1" speed="13.889" priority="2" shape="1750.00,1500.00,132.70 1750.00,1250.00,130.86">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_0" from="g8_0" to="g8_1" numLanes="1" speed="8.333" priority="2" shape="2000.00,0.00,122.62 2000.00,250.00,124.46">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_0_r" from="g8_1" to="g8_0" numLanes="1" speed="8.333" priority="2" shape="2000.00,250.00,124.46 2000.00,0.00,122.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_1" from="g8_1" to="g8_2" numLanes="1" speed="13.889" priority="2" shape="2000.00,250.00,124.46 2000.00,500.00,126.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_1_r" from="g8_2" to="g8_1" numLanes="1" speed="13.889" priority="2" shape="2000.00,500.00,126.30 2000.00,250.00,124.46">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_2" from="g8_2" to="g8_3" numLanes="1" speed="8.333" priority="2" shape="2000.00,500.00,126.30 2000.00,750.00,128.14">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_2_r" from="g8_3" to="g8_2" numLanes="1" speed="8.333" priority="2" shape="2000.00,750.00,128.14 2000.00,500.00,126.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_3" from="g8_3" to="g8_4" numLanes="1" speed="13.889" priority="2" shape="2000.00,750.00,128.14 2000.00,1000.00,129.98">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_3_r" from="g8_4" to="g8_3" numLanes="1" speed="13.889" priority="2" shape="2000.00,1000.00,129.98 2000.00,750.00,128.14">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_4" from="g8_4" to="g8_5" numLanes="1" speed="8.333" priority="2" shape="2000.00,1000.00,129.98 2000.00,1250.00,131.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_4_r" from="g8_5" to="g8_4" numLanes="1" speed="8.333" priority="2" shape="2000.00,1250.00,131.82 2000.00,1000.00,129.98">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_5" from="g8_5" to="g8_6" numLanes="1" speed="8.333" priority="2" shape="2000.00,1250.00,131.82 2000.00,1500.00,133.66">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col8_5_r" from="g8_6" to="g8_5" numLanes="1" speed="8.333" priority="2" shape="2000.00,1500.00,133.66 2000.00,1250.00,131.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_0" from="g9_0" to="g9_1" numLanes="1" speed="13.889" priority="2" shape="2250.00,0.00,123.57 2250.00,250.00,125.41">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_0_r" from="g9_1" to="g9_0" numLanes="1" speed="13.889" priority="2" shape="2250.00,250.00,125.41 2250.00,0.00,123.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_1" from="g9_1" to="g9_2" numLanes="1" speed="13.889" priority="2" shape="2250.00,250.00,125.41 2250.00,500.00,127.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_1_r" from="g9_2" to="g9_1" numLanes="1" speed="13.889" priority="2" shape="2250.00,500.00,127.25 2250.00,250.00,125.41">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_2" from="g9_2" to="g9_3" numLanes="1" speed="8.333" priority="2" shape="2250.00,500.00,127.25 2250.00,750.00,129.09">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_2_r" from="g9_3" to="g9_2" numLanes="1" speed="8.333" priority="2" shape="2250.00,750.00,129.09 2250.00,500.00,127.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_3" from="g9_3" to="g9_4" numLanes="1" speed="13.889" priority="2" shape="2250.00,750.00,129.09 2250.00,1000.00,130.93">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_3_r" from="g9_4" to="g9_3" numLanes="1" speed="13.889" priority="2" shape="2250.00,1000.00,130.93 2250.00,750.00,129.09">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_4" from="g9_4" to="g9_5" numLanes="1" speed="8.333" priority="2" shape="2250.00,1000.00,130.93 2250.00,1250.00,132.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_4_r" from="g9_5" to="g9_4" numLanes="1" speed="8.333" priority="2" shape="2250.00,1250.00,132.77 2250.00,1000.00,130.93">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_5" from="g9_5" to="g9_6" numLanes="1" speed="8.333" priority="2" shape="2250.00,1250.00,132.77 2250.00,1500.00,134.61">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col9_5_r" from="g9_6" to="g9_5" numLanes="1" speed="8.333" priority="2" shape="2250.00,1500.00,134.61 2250.00,1250.00,132.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_0" from="g10_0" to="g10_1" numLanes="1" speed="13.889" priority="2" shape="2500.00,0.00,124.52 2500.00,250.00,126.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_0_r" from="g10_1" to="g10_0" numLanes="1" speed="13.889" priority="2" shape="2500.00,250.00,126.36 2500.00,0.00,124.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_1" from="g10_1" to="g10_2" numLanes="1" speed="13.889" priority="2" shape="2500.00,250.00,126.36 2500.00,500.00,128.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_1_r" from="g10_2" to="g10_1" numLanes="1" speed="13.889" priority="2" shape="2500.00,500.00,128.20 2500.00,250.00,126.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_2" from="g10_2" to="g10_3" numLanes="1" speed="8.333" priority="2" shape="2500.00,500.00,128.20 2500.00,750.00,130.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_2_r" from="g10_3" to="g10_2" numLanes="1" speed="8.333" priority="2" shape="2500.00,750.00,130.04 2500.00,500.00,128.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_3" from="g10_3" to="g10_4" numLanes="1" speed="13.889" priority="2" shape="2500.00,750.00,130.04 2500.00,1000.00,131.88">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_3_r" from="g10_4" to="g10_3" numLanes="1" speed="13.889" priority="2" shape="2500.00,1000.00,131.88 2500.00,750.00,130.04">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_4" from="g10_4" to="g10_5" numLanes="1" speed="8.333" priority="2" shape="2500.00,1000.00,131.88 2500.00,1250.00,133.72">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_4_r" from="g10_5" to="g10_4" numLanes="1" speed="8.333" priority="2" shape="2500.00,1250.00,133.72 2500.00,1000.00,131.88">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_5" from="g10_5" to="g10_6" numLanes="1" speed="8.333" priority="2" shape="2500.00,1250.00,133.72 2500.00,1500.00,135.56">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col10_5_r" from="g10_6" to="g10_5" numLanes="1" speed="8.333" priority="2" shape="2500.00,1500.00,135.56 2500.00,1250.00,133.72">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_0" from="g11_0" to="g11_1" numLanes="1" speed="13.889" priority="3" shape="2750.00,0.00,125.48 2750.00,250.00,127.32">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_0_r" from="g11_1" to="g11_0" numLanes="1" speed="13.889" priority="3" shape="2750.00,250.00,127.32 2750.00,0.00,125.48">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_1" from="g11_1" to="g11_2" numLanes="1" speed="13.889" priority="3" shape="2750.00,250.00,127.32 2750.00,500.00,129.16">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_1_r" from="g11_2" to="g11_1" numLanes="1" speed="13.889" priority="3" shape="2750.00,500.00,129.16 2750.00,250.00,127.32">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_2" from="g11_2" to="g11_3" numLanes="1" speed="13.889" priority="3" shape="2750.00,500.00,129.16 2750.00,750.00,131.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_2_r" from="g11_3" to="g11_2" numLanes="1" speed="13.889" priority="3" shape="2750.00,750.00,131.00 2750.00,500.00,129.16">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_3" from="g11_3" to="g11_4" numLanes="1" speed="13.889" priority="3" shape="2750.00,750.00,131.00 2750.00,1000.00,132.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_3_r" from="g11_4" to="g11_3" numLanes="1" speed="13.889" priority="3" shape="2750.00,1000.00,132.83 2750.00,750.00,131.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_4" from="g11_4" to="g11_5" numLanes="1" speed="13.889" priority="3" shape="2750.00,1000.00,132.83 2750.00,1250.00,134.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_4_r" from="g11_5" to="g11_4" numLanes="1" speed="13.889" priority="3" shape="2750.00,1250.00,134.67 2750.00,1000.00,132.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_5" from="g11_5" to="g11_6" numLanes="1" speed="13.889" priority="3" shape="2750.00,1250.00,134.67 2750.00,1500.00,136.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col11_5_r" from="g11_6" to="g11_5" numLanes="1" speed="13.889" priority="3" shape="2750.00,1500.00,136.51 2750.00,1250.00,134.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_link" from="g11_6" to="city_exit" numLanes="1" speed="13.889" priority="3" shape="2750.00,1500.00,136.51 2950.00,1700.00,137.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_link_r" from="city_exit" to="g11_6" numLanes="1" speed="13.889" priority="3" shape="2950.00,1700.00,137.51 2750.00,1500.00,136.51">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_road" from="city_exit" to="r0" numLanes="1" speed="13.889" priority="4" shape="2950.00,1700.00,137.51 2627.95,3075.27,136.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="exit_road_r" from="r0" to="city_exit" numLanes="1" speed="13.889" priority="4" shape="2627.95,3075.27,136.51 2950.00,1700.00,137.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural0" from="r0" to="r1" numLanes="1" speed="13.889" priority="4" shape="2627.95,3075.27,136.51 2677.66,3080.70,136.53 2727.51,3085.07,136.59 2777.52,3088.47,136.70 2827.68,3091.05,136.84 2877.96,3093.02,137.02 2928.36,3094.62,137.23 2978.82,3096.12,137.49 3029.31,3097.83,137.79 3079.79,3100.03,138.12 3130.19,3103.00,138.49 3180.46,3107.00,138.90 3230.55,3112.27,139.35 3280.42,3118.97,139.82 3330.02,3127.23,140.33 3379.30,3137.12,140.88 3428.27,3148.63,141.45 3476.89,3161.70,142.06 3525.19,3176.21,142.69 3573.17,3191.99,143.36 3620.87,3208.81,144.04 3668.33,3226.42,144.76 3715.61,3244.53,145.50 3762.77,3262.85,146.26 3809.87,3281.09,147.04 3857.00,3298.99,147.84 3904.21,3316.29,148.65 3951.57,3332.80,149.49 3999.13,3348.35,150.33 4046.95,3362.86,151.19 4095.04,3376.28,152.06 4143.42,3388.64,152.94 4192.08,3400.02,153.83 4241.01,3410.57,154.72 4290.16,3420.47,155.62 4339.48,3429.97,156.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural0_r" from="r1" to="r0" numLanes="1" speed="13.889" priority="4" shape="4339.48,3429.97,156.51 4290.16,3420.47,155.62 4241.01,3410.57,154.72 4192.08,3400.02,153.83 4143.42,3388.64,152.94 4095.04,3376.28,152.06 4046.95,3362.86,151.19 3999.13,3348.35,150.33 3951.57,3332.80,149.49 3904.21,3316.29,148.65 3857.00,3298.99,147.84 3809.87,3281.09,147.04 3762.77,3262.85,146.26 3715.61,3244.53,145.50 3668.33,3226.42,144.76 3620.87,3208.81,144.04 3573.17,3191.99,143.36 3525.19,3176.21,142.69 3476.89,3161.70,142.06 3428.27,3148.63,141.45 3379.30,3137.12,140.88 3330.02,3127.23,140.33 3280.42,3118.97,139.82 3230.55,3112.27,139.35 3180.46,3107.00,138.90 3130.19,3103.00,138.49 3079.79,3100.03,138.12 3029.31,3097.83,137.79 2978.82,3096.12,137.49 2928.36,3094.62,137.23 2877.96,3093.02,137.02 2827.68,3091.05,136.84 2777.52,3088.47,136.70 2727.51,3085.07,136.59 2677.66,3080.70,136.53 2627.95,3075.27,136.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural1" from="r1" to="r2" numLanes="1" speed="19.444" priority="4" shape="4339.48,3429.97,156.51 4387.56,3443.73,157.41 4435.96,3456.47,158.31 4484.67,3468.29,159.20 4533.66,3479.34,160.09 4582.88,3489.82,160.96 4632.28,3499.97,161.83 4681.75,3510.04,162.69 4731.22,3520.33,163.54 4780.58,3531.11,164.37 4829.75,3542.65,165.19 4878.61,3555.21,165.99 4927.07,3568.98,166.77 4975.05,3584.14,167.53 5022.50,3600.81,168.27 5069.37,3619.03,168.98 5115.63,3638.81,169.67 5161.29,3660.09,170.34 5206.36,3682.73,170.97 5250.89,3706.58,171.58 5294.96,3731.41,172.15 5338.66,3756.99,172.69 5382.08,3783.04,173.21 5425.33,3809.29,173.68 5468.54,3835.46,174.13 5511.82,3861.30,174.53 5555.28,3886.58,174.90 5599.02,3911.12,175.24 5643.13,3934.76,175.54 5687.66,3957.42,175.79 5732.64,3979.07,176.01 5778.10,3999.74,176.19 5824.00,4019.50,176.33 5870.31,4038.50,176.43 5916.95,4056.91,176.49 5963.82,4074.95,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural1_r" from="r2" to="r1" numLanes="1" speed="19.444" priority="4" shape="5963.82,4074.95,176.51 5916.95,4056.91,176.49 5870.31,4038.50,176.43 5824.00,4019.50,176.33 5778.10,3999.74,176.19 5732.64,3979.07,176.01 5687.66,3957.42,175.79 5643.13,3934.76,175.54 5599.02,3911.12,175.24 5555.28,3886.58,174.90 5511.82,3861.30,174.53 5468.54,3835.46,174.13 5425.33,3809.29,173.68 5382.08,3783.04,173.21 5338.66,3756.99,172.69 5294.96,3731.41,172.15 5250.89,3706.58,171.58 5206.36,3682.73,170.97 5161.29,3660.09,170.34 5115.63,3638.81,169.67 5069.37,3619.03,168.98 5022.50,3600.81,168.27 4975.05,3584.14,167.53 4927.07,3568.98,166.77 4878.61,3555.21,165.99 4829.75,3542.65,165.19 4780.58,3531.11,164.37 4731.22,3520.33,163.54 4681.75,3510.04,162.69 4632.28,3499.97,161.83 4582.88,3489.82,160.96 4533.66,3479.34,160.09 4484.67,3468.29,159.20 4435.96,3456.47,158.31 4387.56,3443.73,157.41 4339.48,3429.97,156.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural2" from="r2" to="r3" numLanes="1" speed="22.222" priority="4" shape="5963.82,4074.95,176.51 6009.25,4097.26,176.51 6055.16,4118.66,176.51 6101.53,4139.23,176.51 6148.30,4159.11,176.51 6195.39,4178.50,176.51 6242.69,4197.60,176.51 6290.09,4216.66,176.51 6337.44,4235.93,176.51 6384.59,4255.66,176.51 6431.41,4276.11,176.51 6477.76,4297.49,176.51 6523.50,4319.99,176.51 6568.53,4343.77,176.51 6612.77,4368.91,176.51 6656.17,4395.48,176.51 6698.69,4423.46,176.51 6740.36,4452.79,176.51 6781.21,4483.38,176.51 6821.33,4515.05,176.51 6860.80,4547.63,176.51 6899.77,4580.88,176.51 6938.38,4614.56,176.51 6976.79,4648.43,176.51 7015.16,4682.23,176.51 7053.65,4715.73,176.51 7092.41,4748.73,176.51 7131.57,4781.05,176.51 7171.24,4812.56,176.51 7211.50,4843.18,176.51 7252.39,4872.86,176.51 7293.93,4901.64,176.51 7336.08,4929.57,176.51 7378.77,4956.77,176.51 7421.93,4983.39,176.51 7465.41,5009.63,176.51 7509.07,5035.69,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural2_r" from="r3" to="r2" numLanes="1" speed="22.222" priority="4" shape="7509.07,5035.69,176.51 7465.41,5009.63,176.51 7421.93,4983.39,176.51 7378.77,4956.77,176.51 7336.08,4929.57,176.51 7293.93,4901.64,176.51 7252.39,4872.86,176.51 7211.50,4843.18,176.51 7171.24,4812.56,176.51 7131.57,4781.05,176.51 7092.41,4748.73,176.51 7053.65,4715.73,176.51 7015.16,4682.23,176.51 6976.79,4648.43,176.51 6938.38,4614.56,176.51 6899.77,4580.88,176.51 6860.80,4547.63,176.51 6821.33,4515.05,176.51 6781.21,4483.38,176.51 6740.36,4452.79,176.51 6698.69,4423.46,176.51 6656.17,4395.48,176.51 6612.77,4368.91,176.51 6568.53,4343.77,176.51 6523.50,4319.99,176.51 6477.76,4297.49,176.51 6431.41,4276.11,176.51 6384.59,4255.66,176.51 6337.44,4235.93,176.51 6290.09,4216.66,176.51 6242.69,4197.60,176.51 6195.39,4178.50,176.51 6148.30,4159.11,176.51 6101.53,4139.23,176.51 6055.16,4118.66,176.51 6009.25,4097.26,176.51 5963.82,4074.95,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural3" from="r3" to="r4" numLanes="1" speed="19.444" priority="4" shape="7509.07,5035.69,176.51 7550.00,5065.47,176.51 7591.59,5094.38,176.51 7633.79,5122.51,176.51 7676.53,5149.99,176.51 7719.70,5176.98,176.51 7763.15,5203.68,176.51 7806.72,5230.29,176.51 7850.24,5257.05,176.51 7893.51,5284.18,176.51 7936.37,5311.90,176.51 7978.64,5340.40,176.51 8020.16,5369.86,176.51 8060.82,5400.40,176.51 8100.52,5432.11,176.51 8139.21,5465.04,176.51 8176.87,5499.18,176.51 8213.52,5534.48,176.51 8249.23,5570.83,176.51 8284.11,5608.11,176.51 8318.29,5646.13,176.51 8351.94,5684.70,176.51 8385.23,5723.60,176.51 8418.36,5762.61,176.51 8451.54,5801.51,176.51 8484.94,5840.08,176.51 8518.75,5878.15,176.51 8553.12,5915.55,176.51 8588.16,5952.16,176.51 8623.97,5987.92,176.51 8660.59,6022.78,176.51 8698.03,6056.76,176.51 8736.23,6089.93,176.51 8775.12,6122.37,176.51 8814.58,6154.24,176.51 8854.46,6185.70,176.51 8894.59,6216.94,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural3_r" from="r4" to="r3" numLanes="1" speed="19.444" priority="4" shape="8894.59,6216.94,176.51 8854.46,6185.70,176.51 8814.58,6154.24,176.51 8775.12,6122.37,176.51 8736.23,6089.93,176.51 8698.03,6056.76,176.51 8660.59,6022.78,176.51 8623.97,5987.92,176.51 8588.16,5952.16,176.51 8553.12,5915.55,176.51 8518.75,5878.15,176.51 8484.94,5840.08,176.51 8451.54,5801.51,176.51 8418.36,5762.61,176.51 8385.23,5723.60,176.51 8351.94,5684.70,176.51 8318.29,5646.13,176.51 8284.11,5608.11,176.51 8249.23,5570.83,176.51 8213.52,5534.48,176.51 8176.87,5499.18,176.51 8139.21,5465.04,176.51 8100.52,5432.11,176.51 8060.82,5400.40,176.51 8020.16,5369.86,176.51 7978.64,5340.40,176.51 7936.37,5311.90,176.51 7893.51,5284.18,176.51 7850.24,5257.05,176.51 7806.72,5230.29,176.51 7763.15,5203.68,176.51 7719.70,5176.98,176.51 7676.53,5149.99,176.51 7633.79,5122.51,176.51 7591.59,5094.38,176.51 7550.00,5065.47,176.51 7509.07,5035.69,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural4" from="r4" to="r5" numLanes="1" speed="19.444" priority="4" shape="8894.59,6216.94,176.51 8931.60,6251.47,176.51 8969.41,6285.16,176.51 9007.98,6318.09,176.51 9047.21,6350.38,176.51 9086.95,6382.16,176.51 9127.05,6413.62,176.51 9167.32,6444.96,176.51 9207.56,6476.37,176.51 9247.55,6508.06,176.51 9287.11,6540.23,176.51 9326.02,6573.07,176.51 9364.14,6606.73,176.51 9401.33,6641.33,176.56 9437.47,6676.95,176.80 9472.53,6713.64,177.22 9506.48,6751.40,177.82 9539.35,6790.18,178.62 9571.23,6829.88,179.59 9602.22,6870.40,180.75 9632.48,6911.58,182.08 9662.20,6953.22,183.57 9691.56,6995.15,185.24 9720.79,7037.16,187.06 9750.10,7079.04,189.04 9779.68,7120.61,191.17 9809.75,7161.70,193.43 9840.44,7202.17,195.83 9871.90,7241.91,198.35 9904.21,7280.87,200.99 9937.42,7319.00,203.73 9971.52,7356.33,206.57 10006.46,7392.91,209.50 10042.16,7428.84,212.51 10078.47,7464.26,215.58 10115.22,7499.31,218.71 10152.23,7534.18,221.89">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural4_r" from="r5" to="r4" numLanes="1" speed="19.444" priority="4" shape="10152.23,7534.18,221.89 10115.22,7499.31,218.71 10078.47,7464.26,215.58 10042.16,7428.84,212.51 10006.46,7392.91,209.50 9971.52,7356.33,206.57 9937.42,7319.00,203.73 9904.21,7280.87,200.99 9871.90,7241.91,198.35 9840.44,7202.17,195.83 9809.75,7161.70,193.43 9779.68,7120.61,191.17 9750.10,7079.04,189.04 9720.79,7037.16,187.06 9691.56,6995.15,185.24 9662.20,6953.22,183.57 9632.48,6911.58,182.08 9602.22,6870.40,180.75 9571.23,6829.88,179.59 9539.35,6790.18,178.62 9506.48,6751.40,177.82 9472.53,6713.64,177.22 9437.47,6676.95,176.80 9401.33,6641.33,176.56 9364.14,6606.73,176.51 9326.02,6573.07,176.51 9287.11,6540.23,176.51 9247.55,6508.06,176.51 9207.56,6476.37,176.51 9167.32,6444.96,176.51 9127.05,6413.62,176.51 9086.95,6382.16,176.51 9047.21,6350.38,176.51 9007.98,6318.09,176.51 8969.41,6285.16,176.51 8931.60,6251.47,176.51 8894.59,6216.94,176.51">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural5" from="r5" to="r6" numLanes="1" speed="27.778" priority="4" shape="10152.23,7534.18,221.89 10185.82,7572.04,225.10 10220.28,7609.17,228.34 10255.54,7645.62,231.59 10291.50,7681.52,234.85 10328.00,7717.00,238.09 10364.86,7752.22,241.32 10401.88,7787.36,244.52 10438.83,7822.61,247.68 10475.49,7858.17,250.78 10511.62,7894.20,253.83 10547.02,7930.87,256.80 10581.50,7968.33,259.69 10614.92,8006.67,262.48 10647.15,8045.97,265.18 10678.13,8086.26,267.76 10707.83,8127.53,270.23 10736.30,8169.75,272.57 10763.59,8212.82,274.77 10789.85,8256.65,276.83 10815.22,8301.07,278.74 10839.91,8345.94,280.49 10864.14,8391.07,282.08 10888.12,8436.31,283.50 10912.11,8481.47,284.75 10936.32,8526.39,285.82 10960.96,8570.93,286.71 10986.21,8614.98,287.42 11012.21,8658.46,287.94 11039.06,8701.31,288.28 11066.82,8743.53,288.42 11095.47,8785.13,288.43 11124.98,8826.18,288.43 11155.22,8866.76,288.43 11186.06,8907.00,288.43 11217.30,8947.03,288.43 11248.73,8986.99,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural5_r" from="r6" to="r5" numLanes="1" speed="27.778" priority="4" shape="11248.73,8986.99,288.43 11217.30,8947.03,288.43 11186.06,8907.00,288.43 11155.22,8866.76,288.43 11124.98,8826.18,288.43 11095.47,8785.13,288.43 11066.82,8743.53,288.42 11039.06,8701.31,288.28 11012.21,8658.46,287.94 10986.21,8614.98,287.42 10960.96,8570.93,286.71 10936.32,8526.39,285.82 10912.11,8481.47,284.75 10888.12,8436.31,283.50 10864.14,8391.07,282.08 10839.91,8345.94,280.49 10815.22,8301.07,278.74 10789.85,8256.65,276.83 10763.59,8212.82,274.77 10736.30,8169.75,272.57 10707.83,8127.53,270.23 10678.13,8086.26,267.76 10647.15,8045.97,265.18 10614.92,8006.67,262.48 10581.50,7968.33,259.69 10547.02,7930.87,256.80 10511.62,7894.20,253.83 10475.49,7858.17,250.78 10438.83,7822.61,247.68 10401.88,7787.36,244.52 10364.86,7752.22,241.32 10328.00,7717.00,238.09 10291.50,7681.52,234.85 10255.54,7645.62,231.59 10220.28,7609.17,228.34 10185.82,7572.04,225.10 10152.23,7534.18,221.89">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural6" from="r6" to="r7" numLanes="1" speed="19.444" priority="4" shape="11248.73,8986.99,288.43 11276.23,9029.48,288.43 11304.61,9071.44,288.43 11333.78,9112.95,288.43 11363.62,9154.09,288.43 11393.98,9194.99,288.43 11424.64,9235.78,288.43 11455.36,9276.61,288.43 11485.91,9317.63,288.43 11516.02,9358.99,288.43 11545.44,9400.81,288.43 11573.91,9443.23,288.43 11601.25,9486.33,288.43 11627.26,9530.19,288.43 11651.83,9574.84,288.43 11674.86,9620.30,288.43 11696.35,9666.54,288.43 11716.31,9713.51,288.43 11734.85,9761.15,288.43 11752.10,9809.35,288.43 11768.23,9857.99,288.43 11783.48,9906.95,288.43 11798.09,9956.11,288.43 11812.33,10005.33,288.43 11826.45,10054.49,288.43 11840.72,10103.49,288.43 11855.37,10152.23,288.43 11870.61,10200.64,288.43 11886.60,10248.68,288.43 11903.45,10296.32,288.43 11921.21,10343.58,288.43 11939.88,10390.47,288.43 11959.41,10437.06,288.43 11979.67,10483.41,288.43 12000.50,10529.60,288.43 12021.68,10575.73,288.43 12042.98,10621.90,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural6_r" from="r7" to="r6" numLanes="1" speed="19.444" priority="4" shape="12042.98,10621.90,288.43 12021.68,10575.73,288.43 12000.50,10529.60,288.43 11979.67,10483.41,288.43 11959.41,10437.06,288.43 11939.88,10390.47,288.43 11921.21,10343.58,288.43 11903.45,10296.32,288.43 11886.60,10248.68,288.43 11870.61,10200.64,288.43 11855.37,10152.23,288.43 11840.72,10103.49,288.43 11826.45,10054.49,288.43 11812.33,10005.33,288.43 11798.09,9956.11,288.43 11783.48,9906.95,288.43 11768.23,9857.99,288.43 11752.10,9809.35,288.43 11734.85,9761.15,288.43 11716.31,9713.51,288.43 11696.35,9666.54,288.43 11674.86,9620.30,288.43 11651.83,9574.84,288.43 11627.26,9530.19,288.43 11601.25,9486.33,288.43 11573.91,9443.23,288.43 11545.44,9400.81,288.43 11516.02,9358.99,288.43 11485.91,9317.63,288.43 11455.36,9276.61,288.43 11424.64,9235.78,288.43 11393.98,9194.99,288.43 11363.62,9154.09,288.43 11333.78,9112.95,288.43 11304.61,9071.44,288.43 11276.23,9029.48,288.43 11248.73,8986.99,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural7" from="r7" to="r8" numLanes="1" speed="27.778" priority="4" shape="12042.98,10621.90,288.43 12059.78,10669.64,288.43 12077.47,10717.11,288.43 12095.96,10764.35,288.43 12115.12,10811.45,288.43 12134.75,10858.46,288.43 12154.63,10905.49,288.43 12174.50,10952.61,288.43 12194.08,10999.90,288.43 12213.09,11047.45,288.43 12231.24,11095.31,288.43 12248.29,11143.53,288.43 12264.00,11192.16,288.43 12278.18,11241.20,288.43 12290.70,11290.65,288.43 12301.50,11340.51,288.43 12310.54,11390.74,288.43 12317.89,11441.30,288.43 12323.64,11492.12,288.43 12327.96,11543.16,288.43 12331.06,11594.34,288.43 12333.19,11645.59,288.43 12334.63,11696.86,288.43 12335.66,11748.10,288.43 12336.58,11799.24,288.43 12337.67,11850.26,288.43 12339.18,11901.13,288.43 12341.33,11951.84,288.43 12344.30,12002.38,288.43 12348.20,12052.76,288.43 12353.09,12103.01,288.43 12358.96,12153.15,288.43 12365.74,12203.21,288.43 12373.30,12253.23,288.43 12381.47,12303.24,288.43 12390.02,12353.28,288.43 12398.69,12403.38,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural7_r" from="r8" to="r7" numLanes="1" speed="27.778" priority="4" shape="12398.69,12403.38,288.43 12390.02,12353.28,288.43 12381.47,12303.24,288.43 12373.30,12253.23,288.43 12365.74,12203.21,288.43 12358.96,12153.15,288.43 12353.09,12103.01,288.43 12348.20,12052.76,288.43 12344.30,12002.38,288.43 12341.33,11951.84,288.43 12339.18,11901.13,288.43 12337.67,11850.26,288.43 12336.58,11799.24,288.43 12335.66,11748.10,288.43 12334.63,11696.86,288.43 12333.19,11645.59,288.43 12331.06,11594.34,288.43 12327.96,11543.16,288.43 12323.64,11492.12,288.43 12317.89,11441.30,288.43 12310.54,11390.74,288.43 12301.50,11340.51,288.43 12290.70,11290.65,288.43 12278.18,11241.20,288.43 12264.00,11192.16,288.43 12248.29,11143.53,288.43 12231.24,11095.31,288.43 12213.09,11047.45,288.43 12194.08,10999.90,288.43 12174.50,10952.61,288.43 12154.63,10905.49,288.43 12134.75,10858.46,288.43 12115.12,10811.45,288.43 12095.96,10764.35,288.43 12077.47,10717.11,288.43 12059.78,10669.64,288.43 12042.98,10621.90,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural8" from="r8" to="r9" numLanes="1" speed="27.778" priority="4" shape="12398.69,12403.38,288.43 12402.64,12453.84,288.43 12407.54,12504.26,288.43 12413.31,12554.66,288.43 12419.80,12605.08,288.43 12426.80,12655.54,288.43 12434.09,12706.05,288.43 12441.39,12756.65,288.43 12448.41,12807.32,288.43 12454.86,12858.08,288.43 12460.46,12908.92,288.43 12464.96,12959.81,288.43 12468.11,13010.75,288.43 12469.75,13061.71,288.43 12469.75,13112.66,288.43 12468.04,13163.57,288.30 12464.60,13214.43,287.63 12459.51,13265.19,286.43 12452.89,13315.83,284.76 12444.89,13366.36,282.73 12435.76,13416.75,280.44 12425.73,13467.02,278.03 12415.11,13517.16,275.64 12404.19,13567.20,273.39 12393.25,13617.16,271.41 12382.60,13667.07,269.83 12372.47,13716.95,268.72 12363.09,13766.84,268.15 12354.62,13816.78,268.08 12347.19,13866.80,268.08 12340.83,13916.91,268.08 12335.55,13967.15,268.08 12331.26,14017.52,268.08 12327.83,14068.01,268.08 12325.09,14118.64,268.08 12322.81,14169.36,268.08 12320.73,14220.17,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural8_r" from="r9" to="r8" numLanes="1" speed="27.778" priority="4" shape="12320.73,14220.17,268.08 12322.81,14169.36,268.08 12325.09,14118.64,268.08 12327.83,14068.01,268.08 12331.26,14017.52,268.08 12335.55,13967.15,268.08 12340.83,13916.91,268.08 12347.19,13866.80,268.08 12354.62,13816.78,268.08 12363.09,13766.84,268.15 12372.47,13716.95,268.72 12382.60,13667.07,269.83 12393.25,13617.16,271.41 12404.19,13567.20,273.39 12415.11,13517.16,275.64 12425.73,13467.02,278.03 12435.76,13416.75,280.44 12444.89,13366.36,282.73 12452.89,13315.83,284.76 12459.51,13265.19,286.43 12464.60,13214.43,287.63 12468.04,13163.57,288.30 12469.75,13112.66,288.43 12469.75,13061.71,288.43 12468.11,13010.75,288.43 12464.96,12959.81,288.43 12460.46,12908.92,288.43 12454.86,12858.08,288.43 12448.41,12807.32,288.43 12441.39,12756.65,288.43 12434.09,12706.05,288.43 12426.80,12655.54,288.43 12419.80,12605.08,288.43 12413.31,12554.66,288.43 12407.54,12504.26,288.43 12402.64,12453.84,288.43 12398.69,12403.38,288.43">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural9" from="r9" to="r10" numLanes="1" speed="22.222" priority="4" shape="12320.73,14220.17,268.08 12315.05,14273.22,268.08 12312.84,14326.83,268.08 12313.10,14380.90,268.08 12314.34,14435.22,268.08 12314.83,14489.51,268.08 12312.83,14543.47,268.08 12306.93,14596.79,268.08 12296.21,14649.26,268.08 12280.44,14700.75,268.08 12260.07,14751.28,268.08 12236.21,14801.01,268.08 12210.46,14850.21,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural9_r" from="r10" to="r9" numLanes="1" speed="22.222" priority="4" shape="12210.46,14850.21,268.08 12236.21,14801.01,268.08 12260.07,14751.28,268.08 12280.44,14700.75,268.08 12296.21,14649.26,268.08 12306.93,14596.79,268.08 12312.83,14543.47,268.08 12314.83,14489.51,268.08 12314.34,14435.22,268.08 12313.10,14380.90,268.08 12312.84,14326.83,268.08 12315.05,14273.22,268.08 12320.73,14220.17,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural10" from="r10" to="r11" numLanes="1" speed="13.889" priority="4" shape="12210.46,14850.21,268.08 12200.29,14899.17,268.08 12189.91,14948.08,268.08 12179.31,14996.94,268.08 12168.50,15045.76,268.08 12157.48,15094.53,268.08 12146.25,15143.25,268.08 12134.81,15191.93,268.08 12123.17,15240.55,268.08 12111.31,15289.13,268.08 12099.26,15337.65,268.08 12086.99,15386.12,268.08 12074.53,15434.54,268.08 12061.86,15482.91,268.08 12048.99,15531.23,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural10_r" from="r11" to="r10" numLanes="1" speed="13.889" priority="4" shape="12048.99,15531.23,268.08 12061.86,15482.91,268.08 12074.53,15434.54,268.08 12086.99,15386.12,268.08 12099.26,15337.65,268.08 12111.31,15289.13,268.08 12123.17,15240.55,268.08 12134.81,15191.93,268.08 12146.25,15143.25,268.08 12157.48,15094.53,268.08 12168.50,15045.76,268.08 12179.31,14996.94,268.08 12189.91,14948.08,268.08 12200.29,14899.17,268.08 12210.46,14850.21,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural11" from="r11" to="r12" numLanes="1" speed="13.889" priority="4" shape="12048.99,15531.23,268.08 12035.91,15579.49,268.08 12022.64,15627.70,268.08 12009.17,15675.85,268.08 11995.50,15723.94,268.08 11981.63,15771.98,268.08 11967.56,15819.96,268.08 11953.29,15867.88,268.08 11938.83,15915.74,268.08 11924.16,15963.54,268.08 11909.30,16011.28,268.08 11894.25,16058.96,268.08 11878.99,16106.58,268.08 11863.54,16154.13,268.08 11847.89,16201.62,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural11_r" from="r12" to="r11" numLanes="1" speed="13.889" priority="4" shape="11847.89,16201.62,268.08 11863.54,16154.13,268.08 11878.99,16106.58,268.08 11894.25,16058.96,268.08 11909.30,16011.28,268.08 11924.16,15963.54,268.08 11938.83,15915.74,268.08 11953.29,15867.88,268.08 11967.56,15819.96,268.08 11981.63,15771.98,268.08 11995.50,15723.94,268.08 12009.17,15675.85,268.08 12022.64,15627.70,268.08 12035.91,15579.49,268.08 12048.99,15531.23,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural12" from="r12" to="r13" numLanes="1" speed="22.222" priority="4" shape="11847.89,16201.62,268.08 11832.70,16249.39,268.08 11818.68,16297.58,268.08 11805.71,16346.14,268.08 11793.61,16395.04,268.08 11782.17,16444.22,268.08 11771.10,16493.59,268.08 11760.11,16543.04,268.08 11748.88,16592.46,268.08 11737.09,16641.73,268.08 11724.46,16690.75,268.08 11710.72,16739.39,268.08 11695.65,16787.55,268.08 11679.09,16835.16,268.08 11660.94,16882.15,268.08 11641.18,16928.50,268.08 11619.83,16974.19,268.08 11597.02,17019.26,268.08 11572.91,17063.74,268.08 11547.73,17107.72,268.08 11521.74,17151.29,268.08 11495.24,17194.57,268.08 11468.52,17237.70,268.08 11441.91,17280.80,268.08 11415.68,17324.01,268.08 11390.10,17367.45,268.08 11365.37,17411.23,268.08 11341.65,17455.45,268.08 11319.04,17500.17,268.08 11297.56,17545.41,268.08 11277.18,17591.19,268.08 11257.78,17637.47,268.08 11239.20,17684.20,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural12_r" from="r13" to="r12" numLanes="1" speed="22.222" priority="4" shape="11239.20,17684.20,268.08 11257.78,17637.47,268.08 11277.18,17591.19,268.08 11297.56,17545.41,268.08 11319.04,17500.17,268.08 11341.65,17455.45,268.08 11365.37,17411.23,268.08 11390.10,17367.45,268.08 11415.68,17324.01,268.08 11441.91,17280.80,268.08 11468.52,17237.70,268.08 11495.24,17194.57,268.08 11521.74,17151.29,268.08 11547.73,17107.72,268.08 11572.91,17063.74,268.08 11597.02,17019.26,268.08 11619.83,16974.19,268.08 11641.18,16928.50,268.08 11660.94,16882.15,268.08 11679.09,16835.16,268.08 11695.65,16787.55,268.08 11710.72,16739.39,268.08 11724.46,16690.75,268.08 11737.09,16641.73,268.08 11748.88,16592.46,268.08 11760.11,16543.04,268.08 11771.10,16493.59,268.08 11782.17,16444.22,268.08 11793.61,16395.04,268.08 11805.71,16346.14,268.08 11818.68,16297.58,268.08 11832.70,16249.39,268.08 11847.89,16201.62,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural13" from="r13" to="r14" numLanes="1" speed="27.778" priority="4" shape="11239.20,17684.20,268.08 11217.14,17729.75,268.08 11196.01,17775.78,268.08 11175.72,17822.27,268.08 11156.13,17869.17,268.08 11137.07,17916.38,268.08 11118.30,17963.82,268.08 11099.58,18011.34,268.08 11080.66,18058.83,268.08 11061.29,18106.12,268.08 11041.20,18153.10,268.08 11020.18,18199.60,268.08 10998.04,18245.51,268.08 10974.63,18290.74,268.08 10949.84,18335.17,268.08 10923.62,18378.77,268.08 10895.97,18421.53,268.08 10866.96,18463.42,268.08 10836.69,18504.52,268.08 10805.31,18544.88,268.08 10773.03,18584.60,268.08 10740.07,18623.82,268.08 10706.65,18662.67,268.08 10673.05,18701.31,268.08 10639.50,18739.90,268.08 10606.24,18778.60,268.08 10573.47,18817.55,268.08 10541.37,18856.89,268.08 10510.06,18896.72,268.08 10479.64,18937.11,268.08 10450.14,18978.13,268.08 10421.53,19019.76,268.08 10393.74,19061.99,268.08 10366.66,19104.76,268.08 10340.14,19147.96,268.08 10313.97,19191.48,268.08 10287.95,19235.16,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural13_r" from="r14" to="r13" numLanes="1" speed="27.778" priority="4" shape="10287.95,19235.16,268.08 10313.97,19191.48,268.08 10340.14,19147.96,268.08 10366.66,19104.76,268.08 10393.74,19061.99,268.08 10421.53,19019.76,268.08 10450.14,18978.13,268.08 10479.64,18937.11,268.08 10510.06,18896.72,268.08 10541.37,18856.89,268.08 10573.47,18817.55,268.08 10606.24,18778.60,268.08 10639.50,18739.90,268.08 10673.05,18701.31,268.08 10706.65,18662.67,268.08 10740.07,18623.82,268.08 10773.03,18584.60,268.08 10805.31,18544.88,268.08 10836.69,18504.52,268.08 10866.96,18463.42,268.08 10895.97,18421.53,268.08 10923.62,18378.77,268.08 10949.84,18335.17,268.08 10974.63,18290.74,268.08 10998.04,18245.51,268.08 11020.18,18199.60,268.08 11041.20,18153.10,268.08 11061.29,18106.12,268.08 11080.66,18058.83,268.08 11099.58,18011.34,268.08 11118.30,17963.82,268.08 11137.07,17916.38,268.08 11156.13,17869.17,268.08 11175.72,17822.27,268.08 11196.01,17775.78,268.08 11217.14,17729.75,268.08 11239.20,17684.20,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural14" from="r14" to="r15" numLanes="1" speed="27.778" priority="4" shape="10287.95,19235.16,268.08 10258.18,19276.10,268.11 10229.25,19317.68,268.34 10201.07,19359.86,268.82 10173.51,19402.55,269.55 10146.40,19445.65,270.52 10119.54,19489.02,271.73 10092.73,19532.50,273.18 10065.73,19575.89,274.85 10038.32,19619.03,276.74 10010.29,19661.72,278.85 9981.43,19703.80,281.15 9951.57,19745.10,283.65 9920.60,19785.50,286.34 9888.43,19824.90,289.19 9855.01,19863.24,292.21 9820.35,19900.50,295.37 9784.51,19936.70,298.66 9747.59,19971.91,302.07 9709.73,20006.21,305.59 9671.09,20039.76,309.19 9631.89,20072.72,312.87 9592.32,20105.26,316.61 9552.62,20137.59,320.39 9513.00,20169.91,324.20 9473.66,20202.42,328.01 9434.79,20235.28,331.82 9396.53,20268.67,335.61 9359.00,20302.71,339.36 9322.26,20337.48,343.06 9286.35,20373.04,346.68 9251.25,20409.40,350.22 9216.90,20446.50,353.66 9183.19,20484.27,356.98 9149.98,20522.60,360.17 9117.11,20561.31,363.22 9084.40,20600.24,366.11">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural14_r" from="r15" to="r14" numLanes="1" speed="27.778" priority="4" shape="9084.40,20600.24,366.11 9117.11,20561.31,363.22 9149.98,20522.60,360.17 9183.19,20484.27,356.98 9216.90,20446.50,353.66 9251.25,20409.40,350.22 9286.35,20373.04,346.68 9322.26,20337.48,343.06 9359.00,20302.71,339.36 9396.53,20268.67,335.61 9434.79,20235.28,331.82 9473.66,20202.42,328.01 9513.00,20169.91,324.20 9552.62,20137.59,320.39 9592.32,20105.26,316.61 9631.89,20072.72,312.87 9671.09,20039.76,309.19 9709.73,20006.21,305.59 9747.59,19971.91,302.07 9784.51,19936.70,298.66 9820.35,19900.50,295.37 9855.01,19863.24,292.21 9888.43,19824.90,289.19 9920.60,19785.50,286.34 9951.57,19745.10,283.65 9981.43,19703.80,281.15 10010.29,19661.72,278.85 10038.32,19619.03,276.74 10065.73,19575.89,274.85 10092.73,19532.50,273.18 10119.54,19489.02,271.73 10146.40,19445.65,270.52 10173.51,19402.55,269.55 10201.07,19359.86,268.82 10229.25,19317.68,268.34 10258.18,19276.10,268.11 10287.95,19235.16,268.08">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural15" from="r15" to="r16" numLanes="1" speed="22.222" priority="4" shape="9084.40,20600.24,366.11 9048.47,20635.88,368.83 9013.29,20672.33,371.38 8978.78,20709.51,373.73 8944.85,20747.32,375.88 8911.33,20785.64,377.82 8878.07,20824.29,379.54 8844.86,20863.08,381.04 8811.53,20901.78,382.30 8777.87,20940.20,383.33 8743.69,20978.10,384.11 8708.83,21015.30,384.65 8673.14,21051.62,384.94 8636.51,21086.91,385.00 8598.87,21121.05,385.00 8560.19,21154.00,385.00 8520.47,21185.74,385.00 8479.75,21216.28,385.00 8438.14,21245.72,385.00 8395.73,21274.18,385.00 8352.70,21301.81,385.00 8309.20,21328.80,385.00 8265.42,21355.37,385.00 8221.55,21381.75,385.00 8177.77,21408.16,385.00 8134.27,21434.82,385.00 8091.18,21461.94,385.00 8048.64,21489.68,385.00 8006.75,21518.20,385.00 7965.57,21547.58,385.00 7925.10,21577.87,385.00 7885.35,21609.08,385.00 7846.24,21641.15,385.00 7807.70,21673.99,385.00 7769.59,21707.45,385.00 7731.79,21741.36,385.00 7694.11,21775.51,385.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural15_r" from="r16" to="r15" numLanes="1" speed="22.222" priority="4" shape="7694.11,21775.51,385.00 7731.79,21741.36,385.00 7769.59,21707.45,385.00 7807.70,21673.99,385.00 7846.24,21641.15,385.00 7885.35,21609.08,385.00 7925.10,21577.87,385.00 7965.57,21547.58,385.00 8006.75,21518.20,385.00 8048.64,21489.68,385.00 8091.18,21461.94,385.00 8134.27,21434.82,385.00 8177.77,21408.16,385.00 8221.55,21381.75,385.00 8265.42,21355.37,385.00 8309.20,21328.80,385.00 8352.70,21301.81,385.00 8395.73,21274.18,385.00 8438.14,21245.72,385.00 8479.75,21216.28,385.00 8520.47,21185.74,385.00 8560.19,21154.00,385.00 8598.87,21121.05,385.00 8636.51,21086.91,385.00 8673.14,21051.62,384.94 8708.83,21015.30,384.65 8743.69,20978.10,384.11 8777.87,20940.20,383.33 8811.53,20901.78,382.30 8844.86,20863.08,381.04 8878.07,20824.29,379.54 8911.33,20785.64,377.82 8944.85,20747.32,375.88 8978.78,20709.51,373.73 9013.29,20672.33,371.38 9048.47,20635.88,368.83 9084.40,20600.24,366.11">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural16" from="r16" to="r17" numLanes="1" speed="22.222" priority="4" shape="7694.11,21775.51,385.00 7653.70,21805.99,385.00 7613.94,21837.37,385.00 7574.76,21869.57,385.00 7536.05,21902.50,385.00 7497.70,21935.97,385.00 7459.56,21969.82,385.00 7421.46,22003.81,385.00 7383.24,22037.70,385.00 7344.74,22071.26,385.00 7305.79,22104.25,385.00 7266.25,22136.44,385.00 7226.00,22167.64,385.00 7184.95,22197.68,385.00 7143.05,22226.46,385.00 7100.26,22253.90,385.00 7056.60,22279.98,385.00 7012.11,22304.74,385.00 6966.86,22328.26,385.00 6920.97,22350.68,385.00 6874.54,22372.18,385.00 6827.74,22392.96,385.00 6780.71,22413.26,385.00 6733.61,22433.33,385.00 6686.59,22453.41,385.00 6639.79,22473.75,385.00 6593.34,22494.58,385.00 6547.33,22516.07,385.00 6501.84,22538.38,385.00 6456.92,22561.61,385.00 6412.56,22585.82,385.00 6368.75,22611.00,385.00 6325.45,22637.10,385.00 6282.56,22664.00,385.00 6240.00,22691.56,385.00 6197.64,22719.56,385.00 6155.35,22747.79,384.94">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural16_r" from="r17" to="r16" numLanes="1" speed="22.222" priority="4" shape="6155.35,22747.79,384.94 6197.64,22719.56,385.00 6240.00,22691.56,385.00 6282.56,22664.00,385.00 6325.45,22637.10,385.00 6368.75,22611.00,385.00 6412.56,22585.82,385.00 6456.92,22561.61,385.00 6501.84,22538.38,385.00 6547.33,22516.07,385.00 6593.34,22494.58,385.00 6639.79,22473.75,385.00 6686.59,22453.41,385.00 6733.61,22433.33,385.00 6780.71,22413.26,385.00 6827.74,22392.96,385.00 6874.54,22372.18,385.00 6920.97,22350.68,385.00 6966.86,22328.26,385.00 7012.11,22304.74,385.00 7056.60,22279.98,385.00 7100.26,22253.90,385.00 7143.05,22226.46,385.00 7184.95,22197.68,385.00 7226.00,22167.64,385.00 7266.25,22136.44,385.00 7305.79,22104.25,385.00 7344.74,22071.26,385.00 7383.24,22037.70,385.00 7421.46,22003.81,385.00 7459.56,21969.82,385.00 7497.70,21935.97,385.00 7536.05,21902.50,385.00 7574.76,21869.57,385.00 7613.94,21837.37,385.00 7653.70,21805.99,385.00 7694.11,21775.51,385.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural17" from="r17" to="r18" numLanes="1" speed="19.444" priority="4" shape="6155.35,22747.79,384.94 6110.87,22771.95,384.70 6066.88,22797.05,384.29 6023.31,22823.02,383.71 5980.08,22849.74,382.95 5937.08,22877.02,382.02 5894.21,22904.66,380.92 5851.34,22932.41,379.65 5808.32,22960.02,378.22 5765.04,22987.21,376.63 5721.38,23013.73,374.87 5677.24,23039.33,372.96 5632.53,23063.80,370.90 5587.19,23086.96,368.69 5541.18,23108.70,366.33 5494.49,23128.93,363.84 5447.15,23147.63,361.21 5399.18,23164.85,358.46 5350.66,23180.69,355.58 5301.67,23195.28,352.58 5252.31,23208.84,349.47 5202.69,23221.57,346.26 5152.91,23233.76,342.94 5103.11,23245.66,339.54 5053.37,23257.54,336.05 5003.81,23269.68,332.47 4954.50,23282.30,328.83 4905.50,23295.63,325.12 4856.87,23309.81,321.36 4808.63,23324.96,317.55 4760.77,23341.13,313.69 4713.27,23358.33,309.80 4666.09,23376.49,305.88 4619.18,23395.48,301.94 4572.45,23415.14,297.99 4525.82,23435.26,294.04 4479.22,23455.58,290.09">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural17_r" from="r18" to="r17" numLanes="1" speed="19.444" priority="4" shape="4479.22,23455.58,290.09 4525.82,23435.26,294.04 4572.45,23415.14,297.99 4619.18,23395.48,301.94 4666.09,23376.49,305.88 4713.27,23358.33,309.80 4760.77,23341.13,313.69 4808.63,23324.96,317.55 4856.87,23309.81,321.36 4905.50,23295.63,325.12 4954.50,23282.30,328.83 5003.81,23269.68,332.47 5053.37,23257.54,336.05 5103.11,23245.66,339.54 5152.91,23233.76,342.94 5202.69,23221.57,346.26 5252.31,23208.84,349.47 5301.67,23195.28,352.58 5350.66,23180.69,355.58 5399.18,23164.85,358.46 5447.15,23147.63,361.21 5494.49,23128.93,363.84 5541.18,23108.70,366.33 5587.19,23086.96,368.69 5632.53,23063.80,370.90 5677.24,23039.33,372.96 5721.38,23013.73,374.87 5765.04,22987.21,376.63 5808.32,22960.02,378.22 5851.34,22932.41,379.65 5894.21,22904.66,380.92 5937.08,22877.02,382.02 5980.08,22849.74,382.95 6023.31,22823.02,383.71 6066.88,22797.05,384.29 6110.87,22771.95,384.70 6155.35,22747.79,384.94">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural18" from="r18" to="r19" numLanes="1" speed="22.222" priority="4" shape="4479.22,23455.58,290.09 4431.17,23471.48,286.15 4383.41,23488.38,282.24 4335.91,23506.18,278.35 4288.60,23524.75,274.50 4241.42,23543.91,270.69 4194.28,23563.41,266.93 4147.10,23583.01,263.22 4099.81,23602.42,259.59 4052.33,23621.36,256.02 4004.59,23639.56,252.54 3956.53,23656.75,249.14 3908.11,23672.71,245.83 3859.31,23687.27,242.63 3810.10,23700.29,239.53 3760.51,23711.69,236.54 3710.54,23721.47,233.67 3660.24,23729.67,230.93 3609.64,23736.39,228.31 3558.81,23741.82,225.83 3507.80,23746.14,223.49 3456.68,23749.61,221.29 3405.52,23752.51,219.24 3354.38,23755.12,217.35 3303.31,23757.73,215.61 3252.36,23760.62,214.03 3201.58,23764.05,212.61 3150.97,23768.22,211.35 3100.57,23773.30,210.27 3050.37,23779.42,209.35 3000.37,23786.62,208.61 2950.53,23794.89,208.04 2900.84,23804.18,207.65 2851.25,23814.35,207.43 2801.73,23825.21,207.38 2752.24,23836.55,207.38 2702.72,23848.11,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural18_r" from="r19" to="r18" numLanes="1" speed="22.222" priority="4" shape="2702.72,23848.11,207.38 2752.24,23836.55,207.38 2801.73,23825.21,207.38 2851.25,23814.35,207.43 2900.84,23804.18,207.65 2950.53,23794.89,208.04 3000.37,23786.62,208.61 3050.37,23779.42,209.35 3100.57,23773.30,210.27 3150.97,23768.22,211.35 3201.58,23764.05,212.61 3252.36,23760.62,214.03 3303.31,23757.73,215.61 3354.38,23755.12,217.35 3405.52,23752.51,219.24 3456.68,23749.61,221.29 3507.80,23746.14,223.49 3558.81,23741.82,225.83 3609.64,23736.39,228.31 3660.24,23729.67,230.93 3710.54,23721.47,233.67 3760.51,23711.69,236.54 3810.10,23700.29,239.53 3859.31,23687.27,242.63 3908.11,23672.71,245.83 3956.53,23656.75,249.14 4004.59,23639.56,252.54 4052.33,23621.36,256.02 4099.81,23602.42,259.59 4147.10,23583.01,263.22 4194.28,23563.41,266.93 4241.42,23543.91,270.69 4288.60,23524.75,274.50 4335.91,23506.18,278.35 4383.41,23488.38,282.24 4431.17,23471.48,286.15 4479.22,23455.58,290.09">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural19" from="r19" to="r20" numLanes="1" speed="19.444" priority="4" shape="2702.72,23848.11,207.38 2652.59,23855.07,207.38 2602.57,23863.07,207.38 2552.64,23872.02,207.38 2502.77,23881.78,207.38 2452.91,23892.14,207.38 2403.04,23902.87,207.38 2353.12,23913.69,207.38 2303.13,23924.33,207.38 2253.03,23934.48,207.38 2202.82,23943.86,207.38 2152.48,23952.22,207.38 2102.01,23959.32,207.38 2051.41,23964.97,207.38 2000.69,23969.06,207.38 1949.88,23971.50,207.38 1898.98,23972.28,207.38 1848.04,23971.47,207.38 1797.06,23969.17,207.38 1746.07,23965.55,207.38 1695.11,23960.84,207.38 1644.18,23955.28,207.38 1593.31,23949.16,207.38 1542.51,23942.78,207.38 1491.77,23936.42,207.38 1441.10,23930.36,207.38 1390.49,23924.87,207.38 1339.94,23920.15,207.38 1289.42,23916.38,207.38 1238.92,23913.67,207.38 1188.42,23912.07,207.38 1137.90,23911.57,207.38 1087.35,23912.09,207.38 1036.75,23913.50,207.38 986.09,23915.62,207.38 935.38,23918.22,207.38 884.61,23921.03,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural19_r" from="r20" to="r19" numLanes="1" speed="19.444" priority="4" shape="884.61,23921.03,207.38 935.38,23918.22,207.38 986.09,23915.62,207.38 1036.75,23913.50,207.38 1087.35,23912.09,207.38 1137.90,23911.57,207.38 1188.42,23912.07,207.38 1238.92,23913.67,207.38 1289.42,23916.38,207.38 1339.94,23920.15,207.38 1390.49,23924.87,207.38 1441.10,23930.36,207.38 1491.77,23936.42,207.38 1542.51,23942.78,207.38 1593.31,23949.16,207.38 1644.18,23955.28,207.38 1695.11,23960.84,207.38 1746.07,23965.55,207.38 1797.06,23969.17,207.38 1848.04,23971.47,207.38 1898.98,23972.28,207.38 1949.88,23971.50,207.38 2000.69,23969.06,207.38 2051.41,23964.97,207.38 2102.01,23959.32,207.38 2152.48,23952.22,207.38 2202.82,23943.86,207.38 2253.03,23934.48,207.38 2303.13,23924.33,207.38 2353.12,23913.69,207.38 2403.04,23902.87,207.38 2452.91,23892.14,207.38 2502.77,23881.78,207.38 2552.64,23872.02,207.38 2602.57,23863.07,207.38 2652.59,23855.07,207.38 2702.72,23848.11,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="village_n_out" from="r11" to="village_n_1" numLanes="1" speed="13.889" priority="2" shape="12048.99,15531.23,268.08 11650.97,15274.84,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_n_far" from="village_n_1" to="village_n_2" numLanes="1" speed="13.889" priority="2" shape="11650.97,15274.84,268.08 11576.07,15553.69,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_n_back" from="village_n_2" to="r11" numLanes="1" speed="13.889" priority="2" shape="11576.07,15553.69,268.08 12048.99,15531.23,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_out" from="r11" to="village_s_1" numLanes="1" speed="13.889" priority="2" shape="12048.99,15531.23,268.08 12523.01,15497.41,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_far" from="village_s_1" to="village_s_2" numLanes="1" speed="13.889" priority="2" shape="12523.01,15497.41,268.08 12442.27,15798.01,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_back" from="village_s_2" to="r11" numLanes="1" speed="13.889" priority="2" shape="12442.27,15798.01,268.08 12048.99,15531.23,268.08">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="hwA0" from="a0" to="a1" numLanes="2" speed="33.333" priority="10" shape="484.14,23910.70,207.38 434.26,23906.33,207.38 384.39,23901.73,207.38 334.55,23896.89,207.38 284.73,23891.81,207.38 234.94,23886.48,207.38 185.17,23880.92,207.38 135.43,23875.12,207.38 85.72,23869.08,207.38 36.04,23862.80,207.38 -13.61,23856.28,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB0" from="b1" to="b0" numLanes="2" speed="33.333" priority="10" shape="-9.37,23824.56,207.38 40.13,23831.06,207.38 89.66,23837.32,207.38 139.22,23843.34,207.38 188.80,23849.13,207.38 238.42,23854.67,207.38 288.06,23859.98,207.38 337.72,23865.05,207.38 387.41,23869.87,207.38 437.12,23874.46,207.38 486.86,23878.81,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA1" from="a1" to="a2" numLanes="2" speed="33.333" priority="10" shape="-13.61,23856.28,207.38 -63.86,23849.43,207.39 -114.07,23842.34,207.40 -164.24,23835.00,207.43 -214.38,23827.42,207.47 -264.48,23819.59,207.51 -314.54,23811.52,207.57 -364.56,23803.20,207.64 -414.54,23794.64,207.72 -464.48,23785.83,207.81 -514.37,23776.78,207.91 -564.22,23767.48,208.02 -614.03,23757.94,208.14 -663.78,23748.16,208.27 -713.49,23738.13,208.41 -763.15,23727.86,208.57 -812.75,23717.35,208.73 -862.31,23706.60,208.90 -911.81,23695.61,209.08 -961.26,23684.37,209.27 -1010.65,23672.90,209.47 -1059.99,23661.18,209.68 -1109.26,23649.23,209.90 -1158.48,23637.04,210.12 -1207.65,23624.61,210.36 -1256.75,23611.95,210.60 -1305.78,23599.04,210.86 -1354.76,23585.91,211.12 -1403.67,23572.54,211.39 -1452.52,23558.93,211.66 -1501.30,23545.10,211.95 -1550.02,23531.03,212.24 -1598.66,23516.73,212.54 -1647.24,23502.20,212.85 -1695.75,23487.44,213.17 -1744.19,23472.46,213.49 -1792.56,23457.25,213.82 -1840.86,23441.81,214.15 -1889.09,23426.15,214.49 -1937.24,23410.27,214.84 -1985.31,23394.16,215.19 -2033.32,23377.83,215.55 -2081.25,23361.29,215.91 -2129.10,23344.52,216.28 -2176.87,23327.54,216.65 -2224.57,23310.35,217.03 -2272.19,23292.94,217.41 -2319.73,23275.31,217.80 -2367.19,23257.48,218.19 -2414.57,23239.43,218.58 -2461.87,23221.18,218.97 -2509.09,23202.72,219.37 -2556.23,23184.05,219.77 -2603.28,23165.17,220.18 -2650.26,23146.10,220.58 -2697.15,23126.82,220.99 -2743.95,23107.34,221.40 -2790.68,23087.66,221.81 -2837.32,23067.79,222.23 -2883.87,23047.71,222.64 -2930.34,23027.45,223.05 -2976.72,23006.99,223.47 -3023.02,22986.33,223.88 -3069.23,22965.49,224.29 -3115.36,22944.45,224.70 -3161.40,22923.23,225.12 -3207.35,22901.82,225.53 -3253.22,22880.22,225.94 -3298.99,22858.44,226.34 -3344.68,22836.47,226.75 -3390.28,22814.32,227.15 -3435.79,22791.99,227.55 -3481.21,22769.49,227.95 -3526.55,22746.80,228.35">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB1" from="b2" to="b1" numLanes="2" speed="33.333" priority="10" shape="-3512.17,22718.21,228.35 -3466.95,22740.84,227.95 -3421.64,22763.29,227.55 -3376.24,22785.57,227.15 -3330.76,22807.66,226.75 -3285.19,22829.57,226.34 -3239.53,22851.30,225.94 -3193.78,22872.84,225.53 -3147.94,22894.19,225.12 -3102.02,22915.36,224.70 -3056.02,22936.34,224.29 -3009.93,22957.13,223.88 -2963.75,22977.73,223.47 -2917.49,22998.14,223.05 -2871.14,23018.36,222.64 -2824.71,23038.38,222.23 -2778.19,23058.20,221.81 -2731.60,23077.82,221.40 -2684.92,23097.25,220.99 -2638.15,23116.48,220.58 -2591.31,23135.50,220.18 -2544.38,23154.32,219.77 -2497.37,23172.94,219.37 -2450.28,23191.35,218.97 -2403.11,23209.55,218.58 -2355.87,23227.55,218.19 -2308.54,23245.33,217.80 -2261.13,23262.91,217.41 -2213.65,23280.27,217.03 -2166.09,23297.41,216.65 -2118.45,23314.35,216.28 -2070.73,23331.06,215.91 -2022.95,23347.56,215.55 -1975.08,23363.84,215.19 -1927.14,23379.90,214.84 -1879.13,23395.74,214.49 -1831.05,23411.35,214.15 -1782.89,23426.74,213.82 -1734.66,23441.91,213.49 -1686.37,23456.85,213.17 -1638.00,23471.56,212.85 -1589.57,23486.05,212.54 -1541.06,23500.31,212.24 -1492.49,23514.33,211.95 -1443.86,23528.13,211.66 -1395.16,23541.69,211.39 -1346.39,23555.02,211.12 -1297.57,23568.12,210.86 -1248.68,23580.98,210.60 -1199.73,23593.61,210.36 -1150.72,23606.00,210.12 -1101.65,23618.15,209.90 -1052.52,23630.07,209.68 -1003.33,23641.75,209.47 -954.09,23653.19,209.27 -904.79,23664.39,209.08 -855.45,23675.35,208.90 -806.04,23686.06,208.73 -756.59,23696.54,208.57 -707.08,23706.78,208.41 -657.53,23716.78,208.27 -607.93,23726.53,208.14 -558.28,23736.04,208.02 -508.58,23745.31,207.91 -458.84,23754.33,207.81 -409.06,23763.11,207.72 -359.23,23771.65,207.64 -309.37,23779.94,207.57 -259.46,23787.99,207.51 -209.51,23795.79,207.47 -159.53,23803.35,207.43 -109.51,23810.67,207.40 -59.46,23817.74,207.39 -9.37,23824.56,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA2" from="a2" to="a3" numLanes="2" speed="36.111" priority="10" shape="-3526.55,22746.80,228.35 -3571.41,22724.12,228.73 -3616.19,22701.27,229.12 -3660.88,22678.25,229.50 -3705.48,22655.05,229.88 -3749.99,22631.69,230.25 -3794.41,22608.15,230.62 -3838.74,22584.45,230.98 -3882.98,22560.57,231.34 -3927.12,22536.53,231.69 -3971.18,22512.32,232.04 -4015.14,22487.94,232.38 -4059.01,22463.40,232.72 -4102.79,22438.69,233.05 -4146.48,22413.82,233.38 -4190.07,22388.79,233.69 -4233.57,22363.59,234.00 -4276.97,22338.22,234.31 -4320.27,22312.70,234.60 -4363.48,22287.01,234.89 -4406.60,22261.16,235.18 -4449.61,22235.15,235.45 -4492.53,22208.97,235.72 -4535.35,22182.64,235.97 -4578.07,22156.14,236.22 -4620.69,22129.48,236.46 -4663.20,22102.67,236.70 -4705.62,22075.69,236.92 -4747.93,22048.55,237.14 -4790.14,22021.24,237.34 -4832.25,21993.78,237.54 -4874.25,21966.16,237.73 -4916.14,21938.37,237.91 -4957.93,21910.43,238.08 -4999.61,21882.32,238.23 -5041.17,21854.05,238.38 -5082.63,21825.61,238.52 -5123.98,21797.02,238.65 -5165.22,21768.26,238.77 -5206.34,21739.34,238.88 -5247.34,21710.26,238.98 -5288.23,21681.01,239.07 -5329.00,21651.60,239.15 -5369.66,21622.02,239.22 -5410.19,21592.28,239.28 -5450.60,21562.38,239.33 -5490.89,21532.30,239.36 -5531.06,21502.07,239.39 -5571.09,21471.66,239.41 -5611.01,21441.09,239.41 -5650.79,21410.35,239.41 -5690.45,21379.44,239.41 -5729.97,21348.37,239.40 -5769.36,21317.12,239.40 -5808.61,21285.71,239.38 -5847.73,21254.12,239.37 -5886.72,21222.37,239.36 -5925.56,21190.44,239.34 -5964.26,21158.34,239.32 -6002.82,21126.08,239.30 -6041.23,21093.64,239.27 -6079.50,21061.02,239.25 -6117.63,21028.24,239.22 -6155.60,20995.28,239.19 -6193.42,20962.15,239.16 -6231.09,20928.84,239.12 -6268.61,20895.36,239.08 -6305.97,20861.71,239.05 -6343.17,20827.88,239.00 -6380.22,20793.87,238.96 -6417.10,20759.69,238.91 -6453.82,20725.34,238.87 -6490.38,20690.81,238.82 -6526.77,20656.11,238.77 -6562.99,20621.23,238.71 -6599.05,20586.18,238.66 -6634.93,20550.95,238.60 -6670.64,20515.54,238.54 -6706.18,20479.96,238.48 -6741.54,20444.21,238.42 -6776.72,20408.28,238.36 -6811.73,20372.17,238.29 -6846.56,20335.90,238.22 -6881.20,20299.44,238.15">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB2" from="b3" to="b2" numLanes="2" speed="36.111" priority="10" shape="-6857.95,20277.46,238.15 -6823.42,20313.79,238.22 -6788.70,20349.96,238.29 -6753.81,20385.94,238.36 -6718.73,20421.76,238.42 -6683.48,20457.40,238.48 -6648.05,20492.87,238.54 -6612.46,20528.17,238.60 -6576.68,20563.29,238.66 -6540.74,20598.23,238.71 -6504.63,20633.00,238.77 -6468.35,20667.60,238.82 -6431.90,20702.03,238.87 -6395.29,20736.28,238.91 -6358.52,20770.35,238.96 -6321.59,20804.25,239.00 -6284.50,20837.98,239.05 -6247.25,20871.54,239.08 -6209.84,20904.92,239.12 -6172.28,20938.12,239.16 -6134.57,20971.16,239.19 -6096.71,21004.02,239.22 -6058.69,21036.71,239.25 -6020.53,21069.23,239.27 -5982.23,21101.58,239.30 -5943.78,21133.76,239.32 -5905.19,21165.76,239.34 -5866.45,21197.60,239.36 -5827.58,21229.27,239.37 -5788.57,21260.77,239.38 -5749.42,21292.09,239.40 -5710.14,21323.25,239.40 -5670.72,21354.25,239.41 -5631.17,21385.07,239.41 -5591.50,21415.73,239.41 -5551.69,21446.22,239.41 -5511.76,21476.54,239.39 -5471.70,21506.70,239.36 -5431.51,21536.69,239.33 -5391.21,21566.52,239.28 -5350.78,21596.19,239.22 -5310.23,21625.68,239.15 -5269.56,21655.02,239.07 -5228.78,21684.19,238.98 -5187.88,21713.20,238.88 -5146.86,21742.05,238.77 -5105.73,21770.74,238.65 -5064.48,21799.26,238.52 -5023.13,21827.62,238.38 -4981.66,21855.82,238.23 -4940.09,21883.86,238.08 -4898.40,21911.74,237.91 -4856.61,21939.46,237.73 -4814.71,21967.01,237.54 -4772.71,21994.41,237.34 -4730.60,22021.64,237.14 -4688.39,22048.72,236.92 -4646.08,22075.63,236.70 -4603.66,22102.39,236.46 -4561.15,22128.98,236.22 -4518.53,22155.41,235.97 -4475.82,22181.69,235.72 -4433.00,22207.80,235.45 -4390.09,22233.75,235.18 -4347.08,22259.53,234.89 -4303.97,22285.16,234.60 -4260.77,22310.63,234.31 -4217.47,22335.93,234.00 -4174.08,22361.07,233.69 -4130.59,22386.04,233.38 -4087.01,22410.86,233.05 -4043.34,22435.50,232.72 -3999.57,22459.99,232.38 -3955.72,22484.30,232.04 -3911.77,22508.46,231.69 -3867.72,22532.44,231.34 -3823.59,22556.26,230.98 -3779.37,22579.90,230.62 -3735.06,22603.38,230.25 -3690.66,22626.69,229.88 -3646.17,22649.83,229.50 -3601.59,22672.80,229.12 -3556.92,22695.59,228.73 -3512.17,22718.21,228.35">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA3" from="a3" to="a4" numLanes="2" speed="36.111" priority="10" shape="-6881.20,20299.44,238.15 -6915.52,20262.97,238.08 -6949.65,20226.33,238.01 -6983.61,20189.51,237.94 -7017.37,20152.52,237.87 -7050.95,20115.37,237.79 -7084.34,20078.04,237.71 -7117.54,20040.54,237.64 -7150.54,20002.88,237.56 -7183.36,19965.05,237.48 -7215.98,19927.05,237.40 -7248.41,19888.88,237.31 -7280.64,19850.55,237.23 -7312.68,19812.05,237.15 -7344.51,19773.39,237.06">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB3" from="b4" to="b3" numLanes="2" speed="36.111" priority="10" shape="-7319.76,19753.11,237.06 -7288.02,19791.65,237.15 -7256.10,19830.02,237.23 -7223.97,19868.22,237.31 -7191.65,19906.27,237.40 -7159.13,19944.14,237.48 -7126.42,19981.85,237.56 -7093.52,20019.39,237.64 -7060.43,20056.77,237.71 -7027.15,20093.97,237.79 -6993.68,20131.01,237.87 -6960.03,20167.88,237.94 -6926.19,20204.57,238.01 -6892.16,20241.10,238.08 -6857.95,20277.46,238.15">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA4" from="a4" to="a5" numLanes="2" speed="36.111" priority="10" shape="-7344.51,19773.39,237.06 -7376.46,19734.19,236.97 -7408.20,19694.82,236.89 -7439.74,19655.28,236.80 -7471.07,19615.58,236.71 -7502.19,19575.72,236.62 -7533.11,19535.70,236.53 -7563.82,19495.51,236.44 -7594.32,19455.17,236.35 -7624.61,19414.67,236.26 -7654.69,19374.02,236.17 -7684.55,19333.21,236.08 -7714.21,19292.24,235.99 -7743.65,19251.12,235.90 -7772.88,19209.85,235.80 -7801.90,19168.43,235.71 -7830.70,19126.86,235.62 -7859.29,19085.14,235.53 -7887.66,19043.28,235.44 -7915.81,19001.27,235.35 -7943.76,18959.12,235.26 -7971.48,18916.83,235.17 -7998.99,18874.39,235.08 -8026.29,18831.82,234.99 -8053.36,18789.11,234.90 -8080.22,18746.26,234.81 -8106.87,18703.28,234.73 -8133.29,18660.16,234.64 -8159.50,18616.91,234.55 -8185.49,18573.53,234.47 -8211.27,18530.03,234.39 -8236.83,18486.39,234.30 -8262.17,18442.63,234.22 -8287.29,18398.74,234.14 -8312.20,18354.73,234.06 -8336.89,18310.60,233.98 -8361.36,18266.34,233.91 -8385.61,18221.97,233.83 -8409.65,18177.48,233.76 -8433.47,18132.88,233.68 -8457.07,18088.16,233.61 -8480.46,18043.32,233.54 -8503.63,17998.37,233.47 -8526.58,17953.32,233.41 -8549.32,17908.15,233.34 -8571.83,17862.87,233.28 -8594.13,17817.49,233.21 -8616.22,17772.00,233.15 -8638.08,17726.40,233.10 -8659.73,17680.71,233.04 -8681.16,17634.91,232.98 -8702.38,17589.01,232.93 -8723.37,17543.01,232.88 -8744.15,17496.91,232.83">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB4" from="b5" to="b4" numLanes="2" speed="36.111" priority="10" shape="-8714.95,17483.83,232.83 -8694.23,17529.79,232.88 -8673.30,17575.65,232.93 -8652.15,17621.41,232.98 -8630.78,17667.08,233.04 -8609.20,17712.64,233.10 -8587.40,17758.09,233.15 -8565.38,17803.44,233.21 -8543.15,17848.69,233.28 -8520.70,17893.83,233.34 -8498.03,17938.86,233.41 -8475.15,17983.78,233.47 -8452.05,18028.59,233.54 -8428.74,18073.29,233.61 -8405.21,18117.87,233.68 -8381.46,18162.34,233.76 -8357.50,18206.69,233.83 -8333.32,18250.93,233.91 -8308.92,18295.04,233.98 -8284.31,18339.04,234.06 -8259.48,18382.91,234.14 -8234.44,18426.66,234.22 -8209.17,18470.29,234.30 -8183.70,18513.78,234.39 -8158.00,18557.15,234.47 -8132.09,18600.40,234.55 -8105.97,18643.51,234.64 -8079.62,18686.49,234.73 -8053.07,18729.33,234.81 -8026.29,18772.04,234.90 -7999.30,18814.62,234.99 -7972.10,18857.05,235.08 -7944.68,18899.35,235.17 -7917.04,18941.51,235.26 -7889.19,18983.52,235.35 -7861.12,19025.40,235.44 -7832.84,19067.12,235.53 -7804.35,19108.70,235.62 -7775.64,19150.14,235.71 -7746.72,19191.42,235.80 -7717.58,19232.56,235.90 -7688.24,19273.54,235.99 -7658.68,19314.38,236.08 -7628.91,19355.05,236.17 -7598.93,19395.58,236.26 -7568.74,19435.94,236.35 -7538.34,19476.15,236.44 -7507.74,19516.20,236.53 -7476.92,19556.09,236.62 -7445.90,19595.82,236.71 -7414.67,19635.39,236.80 -7383.24,19674.80,236.89 -7351.60,19714.04,236.97 -7319.76,19753.11,237.06">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA5" from="a5" to="a6" numLanes="2" speed="36.111" priority="10" shape="-8744.15,17496.91,232.83 -8764.71,17450.71,232.78 -8785.05,17404.42,232.74 -8805.18,17358.03,232.70 -8825.08,17311.54,232.66 -8844.77,17264.97,232.62 -8864.23,17218.30,232.58 -8883.48,17171.54,232.55 -8902.50,17124.69,232.51 -8921.30,17077.75,232.49 -8939.88,17030.72,232.46 -8958.24,16983.60,232.43 -8976.38,16936.40,232.41 -8994.29,16889.12,232.39 -9011.98,16841.74,232.37 -9029.44,16794.29,232.35 -9046.67,16746.75,232.34 -9063.68,16699.13,232.33 -9080.46,16651.43,232.32 -9097.01,16603.65,232.31 -9113.33,16555.78,232.31 -9129.42,16507.84,232.31 -9145.27,16459.83,232.30 -9160.89,16411.73,232.29 -9176.28,16363.56,232.26 -9191.42,16315.31,232.21 -9206.33,16266.99,232.15 -9221.01,16218.60,232.07 -9235.43,16170.13,231.98 -9249.62,16121.59,231.88 -9263.56,16072.98,231.76 -9277.26,16024.30,231.63 -9290.70,15975.54,231.48 -9303.90,15926.73,231.32 -9316.85,15877.84,231.14 -9329.54,15828.88,230.95 -9341.97,15779.86,230.75 -9354.15,15730.78,230.53 -9366.07,15681.62,230.30 -9377.73,15632.41,230.06 -9389.12,15583.13,229.80 -9400.25,15533.80,229.53 -9411.10,15484.40,229.24 -9421.69,15434.94,228.95 -9432.01,15385.42,228.64 -9442.04,15335.85,228.32 -9451.81,15286.22,227.98 -9461.29,15236.54,227.64 -9470.49,15186.80,227.28 -9479.40,15137.01,226.91 -9488.03,15087.17,226.53 -9496.37,15037.28,226.14 -9504.41,14987.34,225.74 -9512.17,14937.35,225.33">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB5" from="b6" to="b5" numLanes="2" speed="36.111" priority="10" shape="-9480.53,14932.54,225.33 -9472.81,14982.34,225.74 -9464.79,15032.10,226.14 -9456.48,15081.80,226.53 -9447.89,15131.46,226.91 -9439.00,15181.07,227.28 -9429.84,15230.63,227.64 -9420.39,15280.13,227.98 -9410.66,15329.59,228.32 -9400.66,15378.99,228.64 -9390.38,15428.33,228.95 -9379.83,15477.61,229.24 -9369.01,15526.84,229.53 -9357.92,15576.01,229.80 -9346.57,15625.12,230.06 -9334.95,15674.17,230.30 -9323.07,15723.15,230.53 -9310.93,15772.07,230.75 -9298.54,15820.93,230.95 -9285.89,15869.73,231.14 -9272.99,15918.45,231.32 -9259.83,15967.12,231.48 -9246.43,16015.71,231.63 -9232.78,16064.23,231.76 -9218.88,16112.69,231.88 -9204.74,16161.08,231.98 -9190.36,16209.39,232.07 -9175.73,16257.63,232.15 -9160.87,16305.80,232.21 -9145.77,16353.90,232.26 -9130.43,16401.92,232.29 -9114.86,16449.87,232.30 -9099.05,16497.74,232.31 -9083.02,16545.53,232.31 -9066.75,16593.24,232.31 -9050.25,16640.88,232.32 -9033.52,16688.44,232.33 -9016.56,16735.91,232.34 -8999.38,16783.31,232.35 -8981.97,16830.62,232.37 -8964.34,16877.85,232.39 -8946.48,16925.00,232.41 -8928.40,16972.06,232.43 -8910.09,17019.03,232.46 -8891.57,17065.92,232.49 -8872.82,17112.72,232.51 -8853.86,17159.43,232.55 -8834.67,17206.05,232.58 -8815.26,17252.58,232.62 -8795.63,17299.02,232.66 -8775.79,17345.36,232.70 -8755.73,17391.61,232.74 -8735.45,17437.77,232.78 -8714.95,17483.83,232.83">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA6" from="a6" to="a7" numLanes="2" speed="36.111" priority="10" shape="-9512.17,14937.35,225.33 -9519.59,14887.54,224.91 -9526.71,14837.69,224.48 -9533.54,14787.79,224.04 -9540.06,14737.85,223.59 -9546.28,14687.88,223.13 -9552.20,14637.86,222.67 -9557.80,14587.81,222.19 -9563.09,14537.73,221.71 -9568.07,14487.61,221.22 -9572.74,14437.46,220.72 -9577.08,14387.28,220.22 -9581.11,14337.07,219.70 -9584.81,14286.84,219.19 -9588.19,14236.59,218.66 -9591.24,14186.31,218.13 -9593.96,14136.01,217.60 -9596.35,14085.70,217.06 -9598.41,14035.37,216.52 -9600.13,13985.03,215.97 -9601.51,13934.68,215.41 -9602.56,13884.31,214.86 -9603.26,13833.95,214.30 -9603.62,13783.57,213.74 -9603.64,13733.20,213.17 -9603.31,13682.82,212.61 -9602.64,13632.46,212.04 -9601.61,13582.09,211.47 -9600.24,13531.73,210.90 -9598.52,13481.39,210.33 -9596.44,13431.05,209.75 -9594.01,13380.73,209.18 -9591.23,13330.43,208.61 -9588.09,13280.15,208.04 -9584.60,13229.90,207.48 -9580.75,13179.66,206.91 -9576.55,13129.46,206.34 -9571.98,13079.29,205.78 -9567.07,13029.15,205.22 -9561.79,12979.05,204.67 -9556.15,12928.99,204.11 -9550.16,12878.97,203.56 -9543.81,12828.99,203.02 -9537.11,12779.06,202.48">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB6" from="b7" to="b6" numLanes="2" speed="36.111" priority="10" shape="-9505.41,12783.43,202.48 -9512.08,12833.14,203.02 -9518.40,12882.89,203.56 -9524.37,12932.68,204.11 -9529.98,12982.52,204.67 -9535.23,13032.39,205.22 -9540.13,13082.30,205.78 -9544.67,13132.25,206.34 -9548.85,13182.22,206.91 -9552.69,13232.23,207.48 -9556.16,13282.26,208.04 -9559.29,13332.31,208.61 -9562.06,13382.39,209.18 -9564.47,13432.48,209.75 -9566.54,13482.59,210.33 -9568.26,13532.72,210.90 -9569.62,13582.85,211.47 -9570.64,13632.99,212.04 -9571.31,13683.14,212.61 -9571.64,13733.30,213.17 -9571.62,13783.45,213.74 -9571.26,13833.61,214.30 -9570.56,13883.76,214.86 -9569.52,13933.90,215.41 -9568.14,13984.04,215.97 -9566.43,14034.17,216.52 -9564.38,14084.29,217.06 -9562.00,14134.39,217.60 -9559.29,14184.48,218.13 -9556.25,14234.54,218.66 -9552.89,14284.59,219.19 -9549.20,14334.62,219.70 -9545.19,14384.62,220.22 -9540.87,14434.60,220.72 -9536.22,14484.54,221.22 -9531.26,14534.46,221.71 -9525.99,14584.35,222.19 -9520.41,14634.20,222.67 -9514.52,14684.02,223.13 -9508.32,14733.81,223.59 -9501.82,14783.55,224.04 -9495.02,14833.25,224.48 -9487.92,14882.92,224.91 -9480.53,14932.54,225.33">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA7" from="a7" to="a8" numLanes="2" speed="36.111" priority="10" shape="-9537.11,12779.06,202.48 -9530.08,12729.44,201.95 -9522.71,12679.87,201.42 -9514.98,12630.36,200.90 -9506.90,12580.90,200.38 -9498.47,12531.50,199.87 -9489.69,12482.16,199.37 -9480.57,12432.89,198.88 -9471.10,12383.68,198.39 -9461.28,12334.54,197.91 -9451.12,12285.47,197.43 -9440.61,12236.47,196.97 -9429.77,12187.55,196.51 -9418.59,12138.70,196.06 -9407.07,12089.93,195.63">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB7" from="b8" to="b7" numLanes="2" speed="36.111" priority="10" shape="-9375.95,12097.40,195.63 -9387.42,12145.95,196.06 -9398.55,12194.58,196.51 -9409.35,12243.29,196.97 -9419.80,12292.07,197.43 -9429.92,12340.92,197.91 -9439.69,12389.84,198.39 -9449.12,12438.83,198.88 -9458.21,12487.88,199.37 -9466.95,12537.00,199.87 -9475.34,12586.17,200.38 -9483.38,12635.41,200.90 -9491.07,12684.69,201.42 -9498.42,12734.04,201.95 -9505.41,12783.43,202.48">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA8" from="a8" to="a9" numLanes="2" speed="36.111" priority="10" shape="-9407.07,12089.93,195.63 -9395.16,12041.04,195.19 -9382.92,11992.23,194.77 -9370.34,11943.51,194.36 -9357.44,11894.88,193.96 -9344.21,11846.33,193.57 -9330.65,11797.88,193.19 -9316.76,11749.52,192.82 -9302.56,11701.25,192.47 -9288.04,11653.08,192.12 -9273.20,11605.00,191.79 -9258.05,11557.02,191.46 -9242.59,11509.14,191.15 -9226.83,11461.37,190.86 -9210.76,11413.69,190.57 -9194.40,11366.12,190.30 -9177.74,11318.65,190.04 -9160.79,11271.29,189.79 -9143.55,11224.02,189.56 -9126.02,11176.87,189.34 -9108.22,11129.83,189.13 -9090.13,11082.88,188.94 -9071.78,11036.05,188.76 -9053.15,10989.33,188.60 -9034.26,10942.71,188.45 -9015.10,10896.20,188.31 -8995.69,10849.80,188.19 -8976.02,10803.51,188.08 -8956.11,10757.33,187.99 -8935.94,10711.25,187.91 -8915.54,10665.29,187.84 -8894.90,10619.43,187.79 -8874.02,10573.67,187.76 -8852.91,10528.03,187.74 -8831.58,10482.49,187.73 -8810.03,10437.06,187.74 -8788.26,10391.73,187.75 -8766.28,10346.50,187.76 -8744.09,10301.38,187.79 -8721.70,10256.36,187.82 -8699.11,10211.44,187.85 -8676.32,10166.63,187.89 -8653.34,10121.91,187.94 -8630.17,10077.29,188.00 -8606.82,10032.77,188.06 -8583.29,9988.34,188.12 -8559.58,9944.01,188.20 -8535.70,9899.78,188.28 -8511.66,9855.63,188.36 -8487.45,9811.58,188.46 -8463.08,9767.61,188.55 -8438.56,9723.74,188.66 -8413.88,9679.94,188.77 -8389.06,9636.24,188.88 -8364.09,9592.62,189.00 -8338.98,9549.08,189.13 -8313.74,9505.62,189.26 -8288.36,9462.24,189.40 -8262.85,9418.94,189.54 -8237.21,9375.72,189.69 -8211.46,9332.56,189.84 -8185.58,9289.49,190.00 -8159.58,9246.48,190.16 -8133.47,9203.55,190.33 -8107.25,9160.68,190.50 -8080.93,9117.88,190.68 -8054.49,9075.15,190.86 -8027.96,9032.48,191.05 -8001.32,8989.87,191.24 -7974.59,8947.33,191.44 -7947.76,8904.85,191.63 -7920.84,8862.42,191.84 -7893.83,8820.06,192.04 -7866.73,8777.75,192.25 -7839.55,8735.50,192.47 -7812.28,8693.30,192.68 -7784.93,8651.16,192.90 -7757.49,8609.07,193.13 -7729.98,8567.04,193.35 -7702.39,8525.05,193.58 -7674.72,8483.12,193.81 -7646.97,8441.24,194.05 -7619.15,8399.41,194.28 -7591.26,8357.63,194.52">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB8" from="b9" to="b8" numLanes="2" speed="36.111" priority="10" shape="-7564.66,8375.42,194.52 -7592.52,8417.15,194.28 -7620.31,8458.94,194.05 -7648.03,8500.77,193.81 -7675.66,8542.65,193.58 -7703.22,8584.59,193.35 -7730.70,8626.57,193.13 -7758.10,8668.61,192.90 -7785.42,8710.70,192.68 -7812.65,8752.84,192.47 -7839.80,8795.04,192.25 -7866.87,8837.29,192.04 -7893.84,8879.60,191.84 -7920.72,8921.96,191.63 -7947.51,8964.38,191.44 -7974.21,9006.87,191.24 -8000.80,9049.41,191.05 -8027.30,9092.01,190.86 -8053.69,9134.68,190.68 -8079.98,9177.41,190.50 -8106.15,9220.21,190.33 -8132.22,9263.07,190.16 -8158.17,9306.00,190.00 -8184.00,9349.00,189.84 -8209.71,9392.08,189.69 -8235.30,9435.22,189.54 -8260.76,9478.44,189.40 -8286.09,9521.74,189.26 -8311.29,9565.11,189.13 -8336.34,9608.56,189.00 -8361.26,9652.09,188.88 -8386.03,9695.70,188.77 -8410.65,9739.40,188.66 -8435.12,9783.17,188.55 -8459.43,9827.04,188.46 -8483.58,9870.99,188.36 -8507.57,9915.03,188.28 -8531.39,9959.16,188.20 -8555.04,10003.38,188.12 -8578.51,10047.69,188.06 -8601.80,10092.10,188.00 -8624.91,10136.60,187.94 -8647.83,10181.19,187.89 -8670.55,10225.89,187.85 -8693.08,10270.68,187.82 -8715.41,10315.57,187.79 -8737.54,10360.56,187.76 -8759.45,10405.65,187.75 -8781.15,10450.84,187.74 -8802.64,10496.13,187.73 -8823.90,10541.53,187.74 -8844.94,10587.03,187.76 -8865.75,10632.64,187.79 -8886.32,10678.35,187.84 -8906.66,10724.16,187.91 -8926.75,10770.08,187.99 -8946.60,10816.11,188.08 -8966.20,10862.24,188.19 -8985.55,10908.47,188.31 -9004.63,10954.82,188.45 -9023.46,11001.26,188.60 -9042.02,11047.82,188.76 -9060.31,11094.48,188.94 -9078.32,11141.24,189.13 -9096.06,11188.11,189.34 -9113.52,11235.08,189.56 -9130.69,11282.16,189.79 -9147.58,11329.34,190.04 -9164.17,11376.62,190.30 -9180.47,11424.01,190.57 -9196.47,11471.49,190.86 -9212.17,11519.07,191.15 -9227.57,11566.76,191.46 -9242.65,11614.54,191.79 -9257.43,11662.41,192.12 -9271.89,11710.39,192.47 -9286.03,11758.45,192.82 -9299.86,11806.61,193.19 -9313.36,11854.85,193.57 -9326.54,11903.19,193.96 -9339.39,11951.62,194.36 -9351.91,12000.12,194.77 -9364.09,12048.72,195.19 -9375.95,12097.40,195.63">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA9" from="a9" to="a10" numLanes="2" speed="33.333" priority="10" shape="-7591.26,8357.63,194.52 -7563.06,8315.54,194.76 -7534.78,8273.51,195.01 -7506.43,8231.53,195.25 -7478.01,8189.60,195.50 -7449.52,8147.71,195.75 -7420.95,8105.88,196.00 -7392.31,8064.09,196.25 -7363.60,8022.36,196.50 -7334.81,7980.67,196.75 -7305.95,7939.04,197.01 -7277.01,7897.46,197.26 -7248.01,7855.93,197.51 -7218.92,7814.45,197.77 -7189.76,7773.02,198.02 -7160.52,7731.65,198.27 -7131.21,7690.34,198.53 -7101.81,7649.07,198.78 -7072.33,7607.87,199.03 -7042.78,7566.73,199.28 -7013.13,7525.64,199.53 -6983.40,7484.61,199.78 -6953.59,7443.65,200.02 -6923.68,7402.75,200.27 -6893.69,7361.92,200.51 -6863.60,7321.16,200.75 -6833.42,7280.46,200.99 -6803.14,7239.83,201.23 -6772.77,7199.28,201.46 -6742.29,7158.80,201.69 -6711.71,7118.40,201.92 -6681.02,7078.07,202.15 -6650.23,7037.83,202.37 -6619.32,6997.67,202.59 -6588.31,6957.60,202.81 -6557.17,6917.61,203.02 -6525.93,6877.71,203.23 -6494.56,6837.91,203.43 -6463.07,6798.20,203.63 -6431.46,6758.59,203.83 -6399.71,6719.07,204.02 -6367.85,6679.67,204.21 -6335.84,6640.36,204.40 -6303.71,6601.17,204.58 -6271.44,6562.08,204.75 -6239.03,6523.11,204.92 -6206.47,6484.26,205.09 -6173.78,6445.52,205.25 -6140.94,6406.91,205.40 -6107.95,6368.42,205.55 -6074.81,6330.06,205.70 -6041.52,6291.83,205.84 -6008.07,6253.73,205.97 -5974.47,6215.77,206.10 -5940.71,6177.95,206.22 -5906.79,6140.27,206.34 -5872.71,6102.74,206.45 -5838.46,6065.35,206.55 -5804.05,6028.11,206.65 -5769.47,5991.03,206.74 -5734.72,5954.11,206.83 -5699.81,5917.34,206.91 -5664.72,5880.74,206.99 -5629.45,5844.30,207.05 -5594.02,5808.04,207.12 -5558.40,5771.94,207.17 -5522.61,5736.01,207.22 -5486.65,5700.27,207.26 -5450.50,5664.70,207.30 -5414.18,5629.31,207.33 -5377.67,5594.11,207.35 -5340.99,5559.10,207.37 -5304.12,5524.27,207.38 -5267.07,5489.64,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB9" from="b10" to="b9" numLanes="2" speed="33.333" priority="10" shape="-5245.28,5513.08,207.38 -5282.21,5547.60,207.38 -5318.96,5582.30,207.37 -5355.52,5617.20,207.35 -5391.91,5652.29,207.33 -5428.12,5687.56,207.30 -5464.15,5723.02,207.26 -5500.00,5758.65,207.22 -5535.68,5794.47,207.17 -5571.18,5830.45,207.12 -5606.51,5866.61,207.05 -5641.67,5902.94,206.99 -5676.65,5939.43,206.91 -5711.47,5976.09,206.83 -5746.12,6012.91,206.74 -5780.60,6049.88,206.65 -5814.91,6087.02,206.55 -5849.06,6124.30,206.45 -5883.05,6161.73,206.34 -5916.88,6199.31,206.22 -5950.55,6237.03,206.10 -5984.07,6274.89,205.97 -6017.43,6312.89,205.84 -6050.64,6351.02,205.70 -6083.69,6389.29,205.55 -6116.60,6427.69,205.40 -6149.36,6466.21,205.25 -6181.98,6504.85,205.09 -6214.46,6543.62,204.92 -6246.80,6582.50,204.75 -6279.00,6621.50,204.58 -6311.06,6660.61,204.40 -6343.00,6699.83,204.21 -6374.80,6739.16,204.02 -6406.48,6778.59,203.83 -6438.03,6818.12,203.63 -6469.46,6857.75,203.43 -6500.76,6897.48,203.23 -6531.95,6937.30,203.02 -6563.03,6977.22,202.81 -6593.99,7017.22,202.59 -6624.84,7057.31,202.37 -6655.58,7097.48,202.15 -6686.22,7137.74,201.92 -6716.75,7178.08,201.69 -6747.18,7218.49,201.46 -6777.51,7258.99,201.23 -6807.74,7299.55,200.99 -6837.88,7340.19,200.75 -6867.92,7380.89,200.51 -6897.87,7421.67,200.27 -6927.74,7462.51,200.02 -6957.51,7503.42,199.78 -6987.20,7544.39,199.53 -7016.81,7585.42,199.28 -7046.33,7626.52,199.03 -7075.77,7667.67,198.78 -7105.13,7708.88,198.53 -7134.41,7750.14,198.27 -7163.61,7791.47,198.02 -7192.74,7832.84,197.77 -7221.79,7874.27,197.51 -7250.76,7915.76,197.26 -7279.67,7957.29,197.01 -7308.49,7998.88,196.75 -7337.25,8040.52,196.50 -7365.93,8082.21,196.25 -7394.54,8123.95,196.00 -7423.07,8165.74,195.75 -7451.54,8207.57,195.50 -7479.93,8249.46,195.25 -7508.25,8291.40,195.01 -7536.49,8333.38,194.76 -7564.66,8375.42,194.52">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA10" from="a10" to="a11" numLanes="2" speed="33.333" priority="10" shape="-5267.07,5489.64,207.38 -5230.31,5455.64,207.36 -5193.36,5421.82,207.32 -5156.24,5388.20,207.24 -5118.94,5354.77,207.13 -5081.46,5321.55,206.98 -5043.80,5288.53,206.81 -5005.96,5255.71,206.61 -4967.95,5223.10,206.37 -4929.75,5190.70,206.10 -4891.38,5158.50,205.81">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB10" from="b11" to="b10" numLanes="2" speed="33.333" priority="10" shape="-4870.88,5183.07,205.81 -4909.12,5215.15,206.10 -4947.18,5247.44,206.37 -4985.06,5279.94,206.61 -5022.77,5312.65,206.81 -5060.30,5345.55,206.98 -5097.65,5378.67,207.13 -5134.82,5411.97,207.24 -5171.82,5445.48,207.32 -5208.64,5479.18,207.36 -5245.28,5513.08,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="town_start_out" from="b0" to="town_start_b" numLanes="1" speed="22.222" priority="5" shape="486.86,23878.81,207.38 1383.97,23432.44,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_start_loop" from="town_start_b" to="town_start_a" numLanes="1" speed="13.889" priority="5" shape="1383.97,23432.44,207.38 1384.90,24432.44,207.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="town_start_in" from="town_start_a" to="a0" numLanes="1" speed="22.222" priority="5" shape="1384.90,24432.44,207.38 484.14,23910.70,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_end_in" from="a11" to="town_end_a" numLanes="1" speed="22.222" priority="5" shape="-4891.38,5158.50,205.81 -4441.73,4215.68,205.81">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_end_loop" from="town_end_a" to="town_end_b" numLanes="1" speed="13.889" priority="5" shape="-4441.73,4215.68,205.81 -3882.44,5044.65,205.81">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="town_end_out" from="town_end_b" to="b11" numLanes="1" speed="22.222" priority="5" shape="-3882.44,5044.65,205.81 -4870.88,5183.07,205.81">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="to_entry" from="r20" to="ic_entry" numLanes="1" speed="19.444" priority="4" shape="884.61,23921.03,207.38 834.67,23918.58,207.38 784.74,23915.89,207.38 734.83,23912.96,207.38 684.93,23909.80,207.38 635.05,23906.40,207.38 585.18,23902.76,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="from_entry" from="ic_entry" to="r20" numLanes="1" speed="19.444" priority="4" shape="585.18,23902.76,207.38 635.05,23906.40,207.38 684.93,23909.80,207.38 734.83,23912.96,207.38 784.74,23915.89,207.38 834.67,23918.58,207.38 884.61,23921.03,207.38">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_on_entry" from="ic_entry" to="a1" numLanes="1" speed="22.222" priority="6" shape="585.18,23902.76,207.38 560.25,23900.91,207.38 535.31,23899.15,207.38 510.36,23897.45,207.38 485.41,23895.82,207.38 460.45,23894.25,207.38 435.48,23892.73,207.38 410.51,23891.25,207.38 385.53,23889.78,207.38 360.54,23888.33,207.38 335.55,23886.87,207.38 310.56,23885.38,207.38 285.56,23883.85,207.38 260.57,23882.26,207.38 235.58,23880.59,207.38 210.60,23878.82,207.38 185.63,23876.95,207.38 160.66,23874.94,207.38 135.71,23872.79,207.38 110.77,23870.49,207.38 85.85,23868.02,207.38 60.95,23865.36,207.38 36.07,23862.53,207.38 11.22,23859.50,207.38 -13.61,23856.28,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_off_b_entry" from="b1" to="ic_entry" numLanes="1" speed="22.222" priority="6" shape="-9.37,23824.56,207.38 15.37,23827.91,207.38 40.10,23831.33,207.38 64.81,23834.83,207.38 89.53,23838.39,207.38 114.23,23842.00,207.38 138.94,23845.67,207.38 163.64,23849.37,207.38 188.35,23853.10,207.38 213.06,23856.84,207.38 237.77,23860.57,207.38 262.50,23864.27,207.38 287.23,23867.94,207.38 311.97,23871.54,207.38 336.72,23875.07,207.38 361.49,23878.50,207.38 386.28,23881.82,207.38 411.08,23885.01,207.38 435.90,23888.07,207.38 460.74,23890.96,207.38 485.59,23893.69,207.38 510.46,23896.24,207.38 535.35,23898.60,207.38 560.26,23900.78,207.38 585.18,23902.76,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_off0" from="a3" to="ic0" numLanes="1" speed="22.222" priority="6" shape="-6881.20,20299.44,238.15 -6901.16,20283.84,238.12 -6926.51,20273.26,238.08 -6956.88,20267.27,238.05 -6991.63,20265.23,238.01 -7029.91,20266.28,237.98 -7070.68,20269.40,237.94 -7112.77,20273.52,237.90 -7154.92,20277.47,237.87 -7195.89,20280.10,237.83 -7234.46,20280.34,237.79 -7269.53,20277.29,237.75 -7300.17,20270.15,237.71 -7325.72,20258.30,237.68 -7345.66,20241.49,237.64">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on0" from="ic0" to="a4" numLanes="1" speed="22.222" priority="6" shape="-7345.66,20241.49,237.64 -7359.82,20219.60,237.60 -7368.34,20192.76,237.56 -7371.58,20161.44,237.52 -7370.18,20126.27,237.48 -7365.06,20088.04,237.44 -7357.29,20047.72,237.40 -7348.05,20006.41,237.35 -7338.66,19965.17,237.31 -7330.41,19925.11,237.27 -7324.54,19887.27,237.23 -7322.17,19852.54,237.19 -7324.27,19821.65,237.15 -7331.56,19795.17,237.10 -7344.51,19773.39,237.06">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad0_out" from="ic0" to="icroad0_1" numLanes="1" speed="19.444" priority="2" shape="-7345.66,20241.49,237.64 -8136.71,21568.03,241.49">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad0_far" from="icroad0_1" to="icroad0_2" numLanes="1" speed="19.444" priority="2" shape="-8136.71,21568.03,241.49 -8762.04,20857.94,241.49">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad0_back" from="icroad0_2" to="ic0" numLanes="1" speed="19.444" priority="2" shape="-8762.04,20857.94,241.49 -7345.66,20241.49,237.64">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off1" from="a7" to="ic1" numLanes="1" speed="22.222" priority="6" shape="-9537.11,12779.06,202.48 -9537.41,12753.71,202.21 -9544.98,12727.28,201.95 -9559.24,12699.76,201.68 -9579.28,12671.25,201.42 -9603.91,12641.83,201.16 -9631.68,12611.72,200.90 -9661.00,12581.12,200.64 -9690.18,12550.29,200.38 -9717.58,12519.55,200.13 -9741.58,12489.12,199.87 -9760.78,12459.40,199.62 -9773.99,12430.53,199.37 -9780.35,12402.86,199.12 -9779.29,12376.47,198.88">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on1" from="ic1" to="a8" numLanes="1" speed="22.222" priority="6" shape="-9779.29,12376.47,198.88 -9770.65,12351.53,198.63 -9754.64,12328.08,198.39 -9731.82,12306.03,198.15 -9703.10,12285.37,197.91 -9669.66,12265.78,197.67 -9632.95,12247.16,197.43 -9594.53,12229.10,197.20 -9556.08,12211.30,196.97 -9519.25,12193.38,196.74 -9485.60,12174.96,196.51 -9456.55,12155.72,196.29 -9433.25,12135.29,196.06 -9416.58,12113.43,195.84 -9407.07,12089.93,195.63">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad1_out" from="ic1" to="icroad1_1" numLanes="1" speed="19.444" priority="2" shape="-9779.29,12376.47,198.88 -11312.73,12597.51,190.61">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad1_far" from="icroad1_1" to="icroad1_2" numLanes="1" speed="19.444" priority="2" shape="-11312.73,12597.51,190.61 -11127.13,11613.34,190.61">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad1_back" from="icroad1_2" to="ic1" numLanes="1" speed="19.444" priority="2" shape="-11127.13,11613.34,190.61 -9779.29,12376.47,198.88">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off_exit" from="a10" to="ic_exit" numLanes="1" speed="22.222" priority="6" shape="-5267.07,5489.64,207.38 -5248.67,5472.67,207.38 -5230.12,5455.84,207.36 -5211.45,5439.15,207.34 -5192.64,5422.61,207.32 -5173.71,5406.21,207.28 -5154.67,5389.94,207.24 -5135.52,5373.79,207.19 -5116.28,5357.76,207.13 -5096.94,5341.83,207.06 -5077.54,5326.00,206.98 -5058.06,5310.24,206.90 -5038.54,5294.56,206.81 -5018.98,5278.93,206.71 -4999.38,5263.34,206.61 -4979.77,5247.77,206.49 -4960.16,5232.23,206.37 -4940.55,5216.68,206.24 -4920.95,5201.13,206.10 -4901.37,5185.56,205.96 -4881.82,5169.96,205.81 -4862.30,5154.33,205.65 -4842.82,5138.65,205.48 -4823.39,5122.93,205.30 -4803.99,5107.15,205.12">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on_b_exit" from="ic_exit" to="b10" numLanes="1" speed="22.222" priority="6" shape="-4803.99,5107.15,205.12 -4823.30,5123.03,205.30 -4842.48,5139.07,205.48 -4861.52,5155.27,205.65 -4880.44,5171.61,205.81 -4899.24,5188.10,205.96 -4917.92,5204.71,206.10 -4936.50,5221.46,206.24 -4954.97,5238.31,206.37 -4973.34,5255.27,206.49 -4991.64,5272.32,206.61 -5009.86,5289.44,206.71 -5028.02,5306.62,206.81 -5046.14,5323.85,206.90 -5064.22,5341.11,206.98 -5082.27,5358.39,207.06 -5100.31,5375.68,207.13 -5118.35,5392.96,207.19 -5136.39,5410.23,207.24 -5154.45,5427.48,207.28 -5172.54,5444.69,207.32 -5190.66,5461.86,207.34 -5208.82,5478.98,207.36 -5227.03,5496.06,207.38 -5245.28,5513.08,207.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="home0" from="ic_exit" to="h1" numLanes="1" speed="19.444" priority="4" shape="-4803.99,5107.15,205.12 -4765.43,5075.31,204.73 -4727.23,5043.03,204.31 -4689.33,5010.32,203.86 -4651.66,4977.28,203.39 -4614.14,4943.99,202.88 -4576.67,4910.58,202.35 -4539.13,4877.18,201.78 -4501.41,4843.94,201.19 -4463.39,4811.03,200.57 -4424.97,4778.59,199.93 -4386.06,4746.76,199.26 -4346.58,4715.69,198.56 -4306.45,4685.47,197.83 -4265.66,4656.19,197.09 -4224.18,4627.90,196.31 -4182.02,4600.62,195.52 -4139.21,4574.32,194.69 -4095.81,4548.97,193.85 -4051.89,4524.48,192.98 -4007.53,4500.73,192.10 -3962.83,4477.61,191.19 -3917.90,4454.95,190.26 -3872.84,4432.61,189.31 -3827.76,4410.40,188.34 -3782.74,4388.19,187.35 -3737.88,4365.81,186.35 -3693.23,4343.13,185.32 -3648.86,4320.06,184.28 -3604.79,4296.51,183.23 -3561.03,4272.45,182.16 -3517.57,4247.86,181.08 -3474.38,4222.77,179.98 -3431.41,4197.24,178.87 -3388.61,4171.36,177.74 -3345.88,4145.27,176.61 -3303.16,4119.09,175.46">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home0_r" from="h1" to="ic_exit" numLanes="1" speed="19.444" priority="4" shape="-3303.16,4119.09,175.46 -3345.88,4145.27,176.61 -3388.61,4171.36,177.74 -3431.41,4197.24,178.87 -3474.38,4222.77,179.98 -3517.57,4247.86,181.08 -3561.03,4272.45,182.16 -3604.79,4296.51,183.23 -3648.86,4320.06,184.28 -3693.23,4343.13,185.32 -3737.88,4365.81,186.35 -3782.74,4388.19,187.35 -3827.76,4410.40,188.34 -3872.84,4432.61,189.31 -3917.90,4454.95,190.26 -3962.83,4477.61,191.19 -4007.53,4500.73,192.10 -4051.89,4524.48,192.98 -4095.81,4548.97,193.85 -4139.21,4574.32,194.69 -4182.02,4600.62,195.52 -4224.18,4627.90,196.31 -4265.66,4656.19,197.09 -4306.45,4685.47,197.83 -4346.58,4715.69,198.56 -4386.06,4746.76,199.26 -4424.97,4778.59,199.93 -4463.39,4811.03,200.57 -4501.41,4843.94,201.19 -4539.13,4877.18,201.78 -4576.67,4910.58,202.35 -4614.14,4943.99,202.88 -4651.66,4977.28,203.39 -4689.33,5010.32,203.86 -4727.23,5043.03,204.31 -4765.43,5075.31,204.73 -4803.99,5107.15,205.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home1" from="h1" to="h2" numLanes="1" speed="19.444" priority="4" shape="-3303.16,4119.09,175.46 -3258.97,4095.71,174.31 -3215.03,4071.80,173.14 -3171.31,4047.42,171.97 -3127.75,4022.66,170.79 -3084.29,3997.61,169.61 -3040.86,3972.43,168.42 -2997.38,3947.26,167.22 -2953.76,3922.27,166.02 -2909.93,3897.65,164.81 -2865.80,3873.56,163.61 -2821.33,3850.15,162.40 -2776.45,3827.58,161.19 -2731.13,3805.96,159.98 -2685.36,3785.36,158.77 -2639.11,3765.86,157.57 -2592.40,3747.45,156.36 -2545.27,3730.11,155.16 -2497.74,3713.80,153.96 -2449.89,3698.40,152.77 -2401.75,3683.80,151.59 -2353.42,3669.84,150.41 -2304.94,3656.36,149.24 -2256.41,3643.18,148.07 -2207.89,3630.11,146.92 -2159.43,3616.99,145.77 -2111.10,3603.66,144.64 -2062.94,3589.96,143.51 -2014.97,3575.79,142.40 -1967.21,3561.07,141.30 -1919.67,3545.75,140.22 -1872.34,3529.83,139.15 -1825.18,3513.33,138.09 -1778.18,3496.34,137.06 -1731.27,3478.95,136.03 -1684.42,3461.31,135.03 -1637.57,3443.55,134.04">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home1_r" from="h2" to="h1" numLanes="1" speed="19.444" priority="4" shape="-1637.57,3443.55,134.04 -1684.42,3461.31,135.03 -1731.27,3478.95,136.03 -1778.18,3496.34,137.06 -1825.18,3513.33,138.09 -1872.34,3529.83,139.15 -1919.67,3545.75,140.22 -1967.21,3561.07,141.30 -2014.97,3575.79,142.40 -2062.94,3589.96,143.51 -2111.10,3603.66,144.64 -2159.43,3616.99,145.77 -2207.89,3630.11,146.92 -2256.41,3643.18,148.07 -2304.94,3656.36,149.24 -2353.42,3669.84,150.41 -2401.75,3683.80,151.59 -2449.89,3698.40,152.77 -2497.74,3713.80,153.96 -2545.27,3730.11,155.16 -2592.40,3747.45,156.36 -2639.11,3765.86,157.57 -2685.36,3785.36,158.77 -2731.13,3805.96,159.98 -2776.45,3827.58,161.19 -2821.33,3850.15,162.40 -2865.80,3873.56,163.61 -2909.93,3897.65,164.81 -2953.76,3922.27,166.02 -2997.38,3947.26,167.22 -3040.86,3972.43,168.42 -3084.29,3997.61,169.61 -3127.75,4022.66,170.79 -3171.31,4047.42,171.97 -3215.03,4071.80,173.14 -3258.97,4095.71,174.31 -3303.16,4119.09,175.46">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home2" from="h2" to="ring_end" numLanes="1" speed="13.889" priority="4" shape="-1637.57,3443.55,134.04 -1589.67,3429.21,133.07 -1541.71,3415.09,132.12 -1493.67,3401.22,131.19 -1445.57,3387.58,130.28 -1397.40,3374.17,129.39 -1349.16,3361.00,128.53 -1300.86,3348.07,127.68 -1252.50,3335.37,126.86 -1204.08,3322.90,126.07 -1155.60,3310.67,125.29 -1107.06,3298.68,124.54 -1058.46,3286.92,123.82 -1009.81,3275.39,123.12 -961.10,3264.10,122.45 -912.34,3253.05,121.81 -863.53,3242.23,121.19 -814.66,3231.64,120.60 -765.74,3221.29,120.03 -716.78,3211.17,119.50 -667.76,3201.29,118.99 -618.70,3191.65,118.52 -569.59,3182.24,118.07 -520.44,3173.07,117.65 -471.25,3164.13,117.26 -422.01,3155.42,116.90 -372.73,3146.96,116.57 -323.42,3138.72,116.28 -274.06,3130.73,116.01 -224.67,3122.97,115.77 -175.24,3115.44,115.57 -125.77,3108.16,115.40 -76.27,3101.10,115.25 -26.74,3094.29,115.14 22.83,3087.71,115.06 72.43,3081.37,115.02 122.05,3075.27,115.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home2_r" from="ring_end" to="h2" numLanes="1" speed="13.889" priority="4" shape="122.05,3075.27,115.00 72.43,3081.37,115.02 22.83,3087.71,115.06 -26.74,3094.29,115.14 -76.27,3101.10,115.25 -125.77,3108.16,115.40 -175.24,3115.44,115.57 -224.67,3122.97,115.77 -274.06,3130.73,116.01 -323.42,3138.72,116.28 -372.73,3146.96,116.57 -422.01,3155.42,116.90 -471.25,3164.13,117.26 -520.44,3173.07,117.65 -569.59,3182.24,118.07 -618.70,3191.65,118.52 -667.76,3201.29,118.99 -716.78,3211.17,119.50 -765.74,3221.29,120.03 -814.66,3231.64,120.60 -863.53,3242.23,121.19 -912.34,3253.05,121.81 -961.10,3264.10,122.45 -1009.81,3275.39,123.12 -1058.46,3286.92,123.82 -1107.06,3298.68,124.54 -1155.60,3310.67,125.29 -1204.08,3322.90,126.07 -1252.50,3335.37,126.86 -1300.86,3348.07,127.68 -1349.16,3361.00,128.53 -1397.40,3374.17,129.39 -1445.57,3387.58,130.28 -1493.67,3401.22,131.19 -1541.71,3415.09,132.12 -1589.67,3429.21,133.07 -1637.57,3443.55,134.04">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_road" from="ring_end" to="city_entry" numLanes="1" speed="13.889" priority="4" shape="122.05,3075.27,115.00 -200.00,-200.00,114.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_road_r" from="city_entry" to="ring_end" numLanes="1" speed="13.889" priority="4" shape="-200.00,-200.00,114.00 122.05,3075.27,115.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_link" from="city_entry" to="g0_0" numLanes="1" speed="13.889" priority="3" shape="-200.00,-200.00,114.00 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="entry_link_r" from="g0_0" to="city_entry" numLanes="1" speed="13.889" priority="3" shape="0.00,0.00,115.00 -200.00,-200.00,114.00">
        <param key="road_class" value="urban"/>
    </edge>
</edges>
