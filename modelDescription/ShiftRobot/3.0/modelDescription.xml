<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ShiftRobot" instantiationToken="{dfc7eb9d-4e08-2545-bf89-55d1b71f5cee}" description="Gear-shifter test robot with a passive joint and the gear shifter it tests (passive and active shifting, stick-slip friction, limit block)" version="0.1.0" generationTool="shift_robot 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="ShiftRobot" needsCompletedIntegratorStep="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <CoSimulation modelIdentifier="ShiftRobot" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" providesIntermediateUpdate="false"/>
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
  <TypeDefinitions>
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="rad/s [deg/s]" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="W" unit="W"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Phase changes, impacts, sticking and resting"/>
    <Category name="logStatusWarning" description="Calls that returned a warning"/>
    <Category name="logStatusError" description="Calls that returned an error"/>
    <Category name="logStatusFatal" description="Calls that returned a fatal error"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="l1" valueReference="1" description="Length of Link 1 (shift lever), A to B" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.367"/>
    <Float64 name="rho1" valueReference="2" description="A to centroid of Link 1" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.2784325"/>
    <Float64 name="m1" valueReference="3" description="Mass of Link 1" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" max="1000" start="1.321"/>
    <Float64 name="J1" valueReference="4" description="Inertia of Link 1 about its centroid" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" max="100" start="0"/>
    <Float64 name="l2" valueReference="5" description="Length of Link 2, B to C" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.2105"/>
    <Float64 name="rho2" valueReference="6" description="Centroid of Link 2 measured from C" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.059091"/>
    <Float64 name="m2" valueReference="7" description="Mass of Link 2" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" max="1000" start="0.63"/>
    <Float64 name="J2" valueReference="8" description="Inertia of Link 2 about its centroid" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" max="100" start="0"/>
    <Float64 name="rho3" valueReference="9" description="D to centroid of Link 3" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.067897"/>
    <Float64 name="m3" valueReference="10" description="Mass of Link 3" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" max="1000" start="0.252"/>
    <Float64 name="J3" valueReference="11" description="Inertia of Link 3 about its centroid" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" max="100" start="0"/>
    <Float64 name="H" valueReference="12" description="Height of D (actuator carriage) above the lever pivot A" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.6779"/>
    <Float64 name="g" valueReference="13" description="Gravity" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.81"/>
    <Boolean name="robot_attached" valueReference="30" description="Robot attached (false: the lever alone, Eq. 11)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="phi0" valueReference="14" description="Start lever angle when starting locked (passive process from rest)" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.5707963267948966"/>
    <String name="detent_profile" valueReference="40" description="Plate profile CSV (x_mm,y_mm): a file name under resources/ or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <Start value="detent_profile.csv"/>
    </String>
    <Float64 name="detent_k" valueReference="15" description="Detent spring stiffness k" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="100000000" start="12700"/>
    <Float64 name="detent_x0" valueReference="16" description="Spring deformation with the ball in P, x0" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="-10" max="10" start="0.004"/>
    <Float64 name="detent_R0" valueReference="17" description="Ball-centre radius in P, R0" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.11911"/>
    <Float64 name="detent_ball_radius" valueReference="18" description="Ball radius r" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.0015"/>
    <Float64 name="detent_offset" valueReference="19" description="Spring-lever offset delta (alpha = phi1 - delta)" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="-3.141592653589793" max="3.141592653589793" start="0.40282199136029123"/>
    <Float64 name="mu" valueReference="20" description="Friction coefficient between ball and plate" causality="parameter" variability="fixed" initial="exact" min="0" max="10" start="0.15"/>
    <Float64 name="restitution" valueReference="21" description="Restitution coefficient e of the passive-joint blocks" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.55"/>
    <Float64 name="end_stop_restitution" valueReference="32" description="Restitution coefficient of the housing&apos;s end stops, beyond P and beyond S" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3"/>
    <Float64 name="end_stop_margin" valueReference="33" description="How far inside the plate&apos;s travel the end stops stand (lever angle)" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="0.5" start="0.008726646259971648"/>
    <Float64 name="profile_noise" valueReference="26" description="Standard deviation of the plate profile&apos;s measurement in y: 0 interpolates the points, more fits a smoothing spline whose residual matches it" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0"/>
    <Float64 name="detent_min_depth" valueReference="27" description="Least depth of a plate notch that is a gear (ball-centre travel); shallower notches are reported, not named" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" max="10" start="0.0001"/>
    <Boolean name="limit_block_enabled" valueReference="31" description="Limit block on the passive joint fitted (with the robot only: robot_attached = false and a block fail to initialize)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="limit_block_joint_angle" valueReference="22" description="Passive-joint angle at which the limit block stops Link 2" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="6.283185307179586" start="3.3175218421908217"/>
    <Float64 name="rel_tol" valueReference="23" description="Relative tolerance of the integrator" causality="parameter" variability="fixed" initial="exact" min="1e-14" max="0.1" start="1e-8"/>
    <Float64 name="abs_tol" valueReference="24" description="Absolute tolerance of the integrator" causality="parameter" variability="fixed" initial="exact" min="0" start="1e-10"/>
    <Float64 name="rest_speed" valueReference="25" description="Rebound speed below which the lever comes to rest on a block" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s [deg/s]" min="0" start="0.0001"/>
    <Float64 name="x" valueReference="100" description="X actuator position: D at (x, H)" causality="input" variability="continuous" declaredType="m [mm]" min="-10" max="10" start="0"/>
    <Float64 name="y" valueReference="101" description="Y actuator position (transverse angle gamma = atan2(H, y))" causality="input" variability="continuous" declaredType="m [mm]" start="0"/>
    <Boolean name="locked" valueReference="102" description="Actuators locked: true = passive process, false = active push" causality="input" variability="discrete" start="true"/>
    <Float64 name="base_ax" valueReference="103" description="Acceleration of the base (rig table or vehicle body at the shifter mount) along X; Co-Simulation holds it over a step" causality="input" variability="continuous" declaredType="m/s2" min="-10000" max="10000" start="0"/>
    <Float64 name="base_ay" valueReference="104" description="Acceleration of the base along Y (up); gravity in the base&apos;s frame is (0, -g) minus the base&apos;s acceleration" causality="input" variability="continuous" declaredType="m/s2" min="-10000" max="10000" start="0"/>
    <Float64 name="phi1" valueReference="200" description="Shift-lever angle" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="phi1_dot" valueReference="201" description="Shift-lever angular velocity" causality="output" variability="continuous" initial="calculated" derivative="200" declaredType="rad/s [deg/s]"/>
    <Float64 name="phi1_ddot" valueReference="216" description="Shift-lever angular acceleration" causality="output" variability="continuous" initial="calculated" derivative="201" declaredType="rad/s2"/>
    <Float64 name="phi2" valueReference="202" description="Angle of the robot rod (B to D)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="l3" valueReference="203" description="Length D to C of the cylindrical pair" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="joint_angle" valueReference="204" description="Passive-joint angle ABC = phi2 - phi1 + pi" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="gamma" valueReference="205" description="Transverse angle atan2(H, y)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift_torque" valueReference="206" description="Shift torque of the shifter on the lever, detent + friction" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="detent_torque" valueReference="207" description="Normal-force torque F R&apos;(alpha)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="friction_torque" valueReference="208" description="Friction torque of ball on plate" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="spring_force" valueReference="209" description="Detent spring force F" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="transmission_angle" valueReference="210" description="Transmission angle lambda = atan(R&apos;/R)" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="robot_torque" valueReference="211" description="Torque the robot applies to the lever (shift effort)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="energy" valueReference="212" description="Mechanical energy T + V + U" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="dissipated_energy" valueReference="213" description="Friction work plus impact losses (energy + this is constant)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="settle_time" valueReference="214" description="Time from the start of the passive process to the lever&apos;s last coming to rest (-1 while it moves)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="limit_block_lever_angle" valueReference="215" description="Lever angle at which the limit block is met in this process" causality="output" variability="continuous" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="gear" valueReference="220" description="Gear basin containing the lever (0 = P ... 4 = S)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target_gear" valueReference="221" description="First gear at or below phi0 of the passive process" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="limit_hits" valueReference="222" description="Impacts on the limit block in this passive process" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="lock_hits" valueReference="223" description="Impacts on the self-lock block in this passive process" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="end_stop_hits" valueReference="224" description="Impacts on the housing&apos;s end stops (beyond P and beyond S) in this passive process" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="settled" valueReference="230" description="The lever sticks or rests on a block" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="gear_skip" valueReference="231" description="Settled in a gear past the target (the lever ran on toward S)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="fall_back" valueReference="232" description="Settled in a gear before the target (the lever fell back or stayed)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="friction_work" valueReference="240" description="Work done by friction since the start (a continuous state)" causality="local" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="friction_power" valueReference="241" description="Power dissipated by friction" causality="local" variability="continuous" initial="calculated" derivative="240" declaredType="W"/>
    <Float64 name="event_indicator_1" valueReference="1000000" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_2" valueReference="1000001" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_3" valueReference="1000002" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_4" valueReference="1000003" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_5" valueReference="1000004" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_6" valueReference="1000005" description="Model Exchange event indicator (mode-dependent; a sign change is an event)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="201" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="216" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="202" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="203" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="204" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="205" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="206" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="207" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="208" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="209" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="210" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="211" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="212" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="213" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="214" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="215" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="220" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="221" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="222" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="223" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="224" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="230" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="231" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="232" dependencies="100 101 103 104 200 201 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="201" dependencies="201" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="216" dependencies="103 104 200 201" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="241" dependencies="200 201" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 30 31 32 33 40 100 101 102 103 104" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="1000000"/>
    <EventIndicator valueReference="1000001"/>
    <EventIndicator valueReference="1000002"/>
    <EventIndicator valueReference="1000003"/>
    <EventIndicator valueReference="1000004"/>
    <EventIndicator valueReference="1000005"/>
  </ModelStructure>
</fmiModelDescription>
