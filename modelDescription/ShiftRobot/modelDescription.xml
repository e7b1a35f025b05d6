<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ShiftRobot" guid="{4eee1f96-5672-8b0d-ff6f-40ad475a3a8b}" description="Gear-shifter test robot with a passive joint and the gear shifter it tests (passive and active shifting, stick-slip friction, limit block)" version="0.1.0" generationTool="shift_robot 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="ShiftRobot" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="ShiftRobot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Phase changes, impacts, sticking and resting"/>
    <Category name="logStatusWarning" description="Calls that returned a warning"/>
    <Category name="logStatusError" description="Calls that returned an error"/>
    <Category name="logStatusFatal" description="Calls that returned a fatal error"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="l1" valueReference="1" description="Length of Link 1 (shift lever), A to B" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.367" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="rho1" valueReference="2" description="A to centroid of Link 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2784325" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="m1" valueReference="3" description="Mass of Link 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.321" min="0" max="1000" unit="kg"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="J1" valueReference="4" description="Inertia of Link 1 about its centroid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="100" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="l2" valueReference="5" description="Length of Link 2, B to C" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2105" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="rho2" valueReference="6" description="Centroid of Link 2 measured from C" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.059091" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="m2" valueReference="7" description="Mass of Link 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.63" min="0" max="1000" unit="kg"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="J2" valueReference="8" description="Inertia of Link 2 about its centroid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="100" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="rho3" valueReference="9" description="D to centroid of Link 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.067897" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="m3" valueReference="10" description="Mass of Link 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.252" min="0" max="1000" unit="kg"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="J3" valueReference="11" description="Inertia of Link 3 about its centroid" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="100" unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="H" valueReference="12" description="Height of D (actuator carriage) above the lever pivot A" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6779" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="g" valueReference="13" description="Gravity" causality="parameter" variability="fixed" initial="exact">
      <Real start="9.81" min="0" max="100" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="robot_attached" valueReference="30" description="Robot attached (false: the lever alone, Eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="phi0" valueReference="14" description="Start lever angle when starting locked (passive process from rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5707963267948966" min="0" max="3.141592653589793" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="detent_profile" valueReference="40" description="Plate profile CSV (x_mm,y_mm): a file name under resources/ or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <String start="detent_profile.csv"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="detent_k" valueReference="15" description="Detent spring stiffness k" causality="parameter" variability="fixed" initial="exact">
      <Real start="12700" min="0" max="100000000" unit="N/m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="detent_x0" valueReference="16" description="Spring deformation with the ball in P, x0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.004" min="-10" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="detent_R0" valueReference="17" description="Ball-centre radius in P, R0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.11911" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="detent_ball_radius" valueReference="18" description="Ball radius r" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0015" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="detent_offset" valueReference="19" description="Spring-lever offset delta (alpha = phi1 - delta)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.40282199136029123" min="-3.141592653589793" max="3.141592653589793" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="mu" valueReference="20" description="Friction coefficient between ball and plate" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.15" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="restitution" valueReference="21" description="Restitution coefficient e of the passive-joint blocks" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.55" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="end_stop_restitution" valueReference="32" description="Restitution coefficient of the housing&apos;s end stops, beyond P and beyond S" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="end_stop_margin" valueReference="33" description="How far inside the plate&apos;s travel the end stops stand (lever angle)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.008726646259971648" min="0" max="0.5" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="profile_noise" valueReference="26" description="Standard deviation of the plate profile&apos;s measurement in y: 0 interpolates the points, more fits a smoothing spline whose residual matches it" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="detent_min_depth" valueReference="27" description="Least depth of a plate notch that is a gear (ball-centre travel); shallower notches are reported, not named" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0001" min="0" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="limit_block_enabled" valueReference="31" description="Limit block on the passive joint fitted (with the robot only: robot_attached = false and a block fail to initialize)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="limit_block_joint_angle" valueReference="22" description="Passive-joint angle at which the limit block stops Link 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.3175218421908217" min="0" max="6.283185307179586" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rel_tol" valueReference="23" description="Relative tolerance of the integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-8" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="abs_tol" valueReference="24" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="rest_speed" valueReference="25" description="Rebound speed below which the lever comes to rest on a block" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0001" min="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="x" valueReference="100" description="X actuator position: D at (x, H)" causality="input" variability="continuous">
      <Real start="0" min="-10" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="y" valueReference="101" description="Y actuator position (transverse angle gamma = atan2(H, y))" causality="input" variability="continuous">
      <Real start="0" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="locked" valueReference="102" description="Actuators locked: true = passive process, false = active push" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="base_ax" valueReference="103" description="Acceleration of the base (rig table or vehicle body at the shifter mount) along X; Co-Simulation holds it over a step" causality="input" variability="continuous">
      <Real start="0" min="-10000" max="10000" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="base_ay" valueReference="104" description="Acceleration of the base along Y (up); gravity in the base&apos;s frame is (0, -g) minus the base&apos;s acceleration" causality="input" variability="continuous">
      <Real start="0" min="-10000" max="10000" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="phi1" valueReference="200" description="Shift-lever angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="phi1_dot" valueReference="201" description="Shift-lever angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real derivative="38" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="phi1_ddot" valueReference="216" description="Shift-lever angular acceleration" causality="output" variability="continuous" initial="calculated">
      <Real derivative="39" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="phi2" valueReference="202" description="Angle of the robot rod (B to D)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="l3" valueReference="203" description="Length D to C of the cylindrical pair" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="joint_angle" valueReference="204" description="Passive-joint angle ABC = phi2 - phi1 + pi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="gamma" valueReference="205" description="Transverse angle atan2(H, y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="shift_torque" valueReference="206" description="Shift torque of the shifter on the lever, detent + friction" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="detent_torque" valueReference="207" description="Normal-force torque F R&apos;(alpha)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="friction_torque" valueReference="208" description="Friction torque of ball on plate" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="spring_force" valueReference="209" description="Detent spring force F" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="transmission_angle" valueReference="210" description="Transmission angle lambda = atan(R&apos;/R)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="robot_torque" valueReference="211" description="Torque the robot applies to the lever (shift effort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="energy" valueReference="212" description="Mechanical energy T + V + U" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="dissipated_energy" valueReference="213" description="Friction work plus impact losses (energy + this is constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="settle_time" valueReference="214" description="Time from the start of the passive process to the lever&apos;s last coming to rest (-1 while it moves)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="limit_block_lever_angle" valueReference="215" description="Lever angle at which the limit block is met in this process" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="gear" valueReference="220" description="Gear basin containing the lever (0 = P ... 4 = S)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="target_gear" valueReference="221" description="First gear at or below phi0 of the passive process" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="limit_hits" valueReference="222" description="Impacts on the limit block in this passive process" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="lock_hits" valueReference="223" description="Impacts on the self-lock block in this passive process" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="end_stop_hits" valueReference="224" description="Impacts on the housing&apos;s end stops (beyond P and beyond S) in this passive process" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="settled" valueReference="230" description="The lever sticks or rests on a block" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="gear_skip" valueReference="231" description="Settled in a gear past the target (the lever ran on toward S)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="fall_back" valueReference="232" description="Settled in a gear before the target (the lever fell back or stayed)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="friction_work" valueReference="240" description="Work done by friction since the start (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="friction_power" valueReference="241" description="Power dissipated by friction" causality="local" variability="continuous" initial="calculated">
      <Real derivative="63" unit="W"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="33 34 36 37 38 39 63" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="39" dependencies="39" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="36 37 38 39" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="38 39" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
