<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>dextra</name>
    <message>
        <source>cos φ0: must be in [−1, 1], got %1</source>
        <translation>cos φ0：必须在 [−1, 1] 内，实际为 %1</translation>
    </message>
    <message>
        <source>cos φ0 never reaches %1 for θ_A0 in [%2, %3] rad</source>
        <translation>当 θ_A0 在 [%2, %3] rad 内时，cos φ0 始终达不到 %1</translation>
    </message>
    <message>
        <source>reference: %1</source>
        <translation>参考：%1</translation>
    </message>
    <message>
        <source>candidate: %1</source>
        <translation>候选：%1</translation>
    </message>
    <message>
        <source>must be a finite number, got %1</source>
        <translation>必须是有限数，实际为 %1</translation>
    </message>
    <message>
        <source>must be &gt; 0 m, got %1</source>
        <translation>必须 &gt; 0 m，实际为 %1</translation>
    </message>
    <message>
        <source>must be at most %1 m, got %2</source>
        <translation>最大为 %1 m，实际为 %2</translation>
    </message>
    <message>
        <source>must be within ±%1 m</source>
        <translation>必须在 ±%1 m 以内</translation>
    </message>
    <message>
        <source>theta_min..theta_max: empty start-angle range (%1 &gt; %2)</source>
        <translation>theta_min..theta_max：起始角范围为空（%1 &gt; %2）</translation>
    </message>
    <message>
        <source>theta_min..theta_max: range wider than one turn (%1 rad)</source>
        <translation>theta_min..theta_max：范围超过一整圈（%1 rad）</translation>
    </message>
    <message>
        <source>must be in [0, %1], got %2</source>
        <translation>必须在 [0, %1] 内，实际为 %2</translation>
    </message>
    <message>
        <source>must be in [%1, %2], got %3</source>
        <translation>必须在 [%1, %2] 内，实际为 %3</translation>
    </message>
    <message>
        <source>must be in [%1, %2] rad, got %3</source>
        <translation>必须在 [%1, %2] rad 内，实际为 %3</translation>
    </message>
    <message>
        <source>must be in (0, 2π] rad, got %1</source>
        <translation>必须在 (0, 2π] rad 内，实际为 %1</translation>
    </message>
    <message>
        <source>must be ≥ 0 m, got %1</source>
        <translation>必须 ≥ 0 m，实际为 %1</translation>
    </message>
    <message>
        <source>missing (a number is required)</source>
        <translation>缺失（需要一个数字）</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>必须是数字，实际为 %1</translation>
    </message>
    <message>
        <source>must be finite</source>
        <translation>必须是有限值</translation>
    </message>
    <message>
        <source>must be an integer in [%1, %2], got %3</source>
        <translation>必须是 [%1, %2] 内的整数，实际为 %3</translation>
    </message>
    <message>
        <source>missing (a string is required)</source>
        <translation>缺失（需要一个字符串）</translation>
    </message>
    <message>
        <source>must be a string, got %1</source>
        <translation>必须是字符串，实际为 %1</translation>
    </message>
    <message>
        <source>line %1, column %2</source>
        <translation>第 %1 行，第 %2 列</translation>
    </message>
    <message>
        <source>not valid JSON at %1: %2</source>
        <translation>%1 处不是有效的 JSON：%2</translation>
    </message>
    <message>
        <source>format: expected &quot;%1&quot;, got &quot;%2&quot;</source>
        <translation>format：应为 &quot;%1&quot;，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <source>version: %1 is newer than this program reads (%2); update Dextra Studio</source>
        <translation>version：%1 比本程序可读取的版本（%2）更新；请更新 Dextra Studio</translation>
    </message>
    <message>
        <source>solver: expected &quot;exact&quot; or &quot;paper&quot;, got &quot;%1&quot;</source>
        <translation>solver：应为 &quot;exact&quot; 或 &quot;paper&quot;，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>motors: must be an array, got %1</source>
        <translation>motors：必须是数组，实际为 %1</translation>
    </message>
    <message>
        <source>motors[%1]: must be an object, got %2</source>
        <translation>motors[%1]：必须是对象，实际为 %2</translation>
    </message>
    <message>
        <source>motors[%1].id: %2 is used twice</source>
        <translation>motors[%1].id：%2 被重复使用</translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation>%1：无法打开（%2）</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1：无法写入（%2）</translation>
    </message>
    <message>
        <source>%1: write failed (%2)</source>
        <translation>%1：写入失败（%2）</translation>
    </message>
    <message>
        <source>%1: could not finish writing (%2)</source>
        <translation>%1：未能完成写入（%2）</translation>
    </message>
    <message>
        <source>converged</source>
        <translation>已收敛</translation>
    </message>
    <message>
        <source>target cost reached</source>
        <translation>已达到目标代价</translation>
    </message>
    <message>
        <source>converged (cost tolerance)</source>
        <translation>已收敛（代价容差）</translation>
    </message>
    <message>
        <source>converged (parameter tolerance)</source>
        <translation>已收敛（参数容差）</translation>
    </message>
    <message>
        <source>evaluation limit reached</source>
        <translation>已达到评估次数上限</translation>
    </message>
    <message>
        <source>time limit reached</source>
        <translation>已达到时间上限</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>stopped (NLopt code %1)</source>
        <translation>已停止（NLopt 代码 %1）</translation>
    </message>
    <message>
        <source>algorithm: unknown &apos;%1&apos; (one of %2)</source>
        <translation>algorithm：未知的 &apos;%1&apos;（可选：%2）</translation>
    </message>
    <message>
        <source>%1 bounds: need finite lower &lt; upper, got [%2, %3]</source>
        <translation>%1 边界：需要有限的下界 &lt; 上界，实际为 [%2, %3]</translation>
    </message>
    <message>
        <source>%1 bounds: lower bound must be &gt; 0 m, got %2</source>
        <translation>%1 边界：下界必须 &gt; 0 m，实际为 %2</translation>
    </message>
    <message>
        <source>variables: choose at least one of R_A, R_B, H, L to vary</source>
        <translation>variables：请至少选择 R_A、R_B、H、L 中的一个作为变量</translation>
    </message>
    <message>
        <source>max_evaluations: must be in [1, 1000000], got %1</source>
        <translation>max_evaluations：必须在 [1, 1000000] 内，实际为 %1</translation>
    </message>
    <message>
        <source>inner_candidates: must be in [2, 100000], got %1</source>
        <translation>inner_candidates：必须在 [2, 100000] 内，实际为 %1</translation>
    </message>
    <message>
        <source>constraints: need min cos φ ≤ 1, max stroke &gt; 0 and a finite clearance, got %1, %2, %3</source>
        <translation>constraints：需要最小 cos φ ≤ 1、最大行程 &gt; 0 且间隙为有限值，实际为 %1、%2、%3</translation>
    </message>
    <message>
        <source>NLopt failed: %1</source>
        <translation>NLopt 失败：%1</translation>
    </message>
    <message>
        <source>no design met every constraint</source>
        <translation>没有设计满足全部约束</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 refused: emergency stop is active</source>
        <translation>舵机 %2 的目标 %1 被拒绝：急停处于激活状态</translation>
    </message>
    <message>
        <source>broadcast goal %1 outside the encoder range 0…4095; not sent</source>
        <translation>广播目标 %1 超出编码器范围 0…4095；未发送</translation>
    </message>
    <message>
        <source>broadcast goal %1 outside servo %2&apos;s soft limits %3…%4; not sent</source>
        <translation>广播目标 %1 超出舵机 %2 的软限位 %3…%4；未发送</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 outside its soft limits %3…%4 (%5); not sent</source>
        <translation>舵机 %2 的目标 %1 超出其软限位 %3…%4（%5）；未发送</translation>
    </message>
    <message>
        <source>malformed packet (%1 bytes); not sent</source>
        <translation>数据包格式错误（%1 字节）；未发送</translation>
    </message>
    <message>
        <source>write of half the goal-position register for servo %1; not sent</source>
        <translation>仅写入舵机 %1 目标位置寄存器的一半；未发送</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: emergency stop is active</source>
        <translation>打开舵机 %1 的扭矩被拒绝：急停处于激活状态</translation>
    </message>
    <message>
        <source>write without address; not sent</source>
        <translation>写入缺少地址；未发送</translation>
    </message>
    <message>
        <source>sync write without address; not sent</source>
        <translation>同步写入缺少地址；未发送</translation>
    </message>
    <message>
        <source>sync write with ragged records; not sent</source>
        <translation>同步写入的记录长度不一致；未发送</translation>
    </message>
    <message>
        <source>servo %1 did not answer within %2 ms (%3 attempts)</source>
        <translation>舵机 %1 在 %2 ms 内无应答（尝试 %3 次）</translation>
    </message>
    <message>
        <source>id: %1 outside 0…253</source>
        <translation>id：%1 超出 0…253</translation>
    </message>
    <message>
        <source>read of %1 bytes at %2: outside the control table</source>
        <translation>在 %2 处读取 %1 字节：超出控制表范围</translation>
    </message>
    <message>
        <source>sync write: every record must hold %1 bytes and the frame ≤ 250</source>
        <translation>同步写入：每条记录必须为 %1 字节，且帧长 ≤ 250</translation>
    </message>
    <message>
        <source>sync read of %1 servos: 1…30 allowed</source>
        <translation>同步读取 %1 个舵机：允许 1…30 个</translation>
    </message>
    <message>
        <source>%1: %2 cannot be encoded</source>
        <translation>%1：%2 无法编码</translation>
    </message>
    <message>
        <source>servo %1: %2 written but the EEPROM lock failed: %3</source>
        <translation>舵机 %1：已写入 %2，但 EEPROM 锁定失败：%3</translation>
    </message>
    <message>
        <source>servo %1: %2 reads back %3 after writing %4</source>
        <translation>舵机 %1：写入 %4 后 %2 读回 %3</translation>
    </message>
    <message>
        <source>speed %1 (0…32767) or acceleration %2 (0…254) out of range</source>
        <translation>速度 %1（0…32767）或加速度 %2（0…254）超出范围</translation>
    </message>
    <message>
        <source>speed %1 or acceleration %2 out of range</source>
        <translation>速度 %1 或加速度 %2 超出范围</translation>
    </message>
    <message>
        <source>torque on refused: servo %1 is at step %2, %3</source>
        <translation>打开扭矩被拒绝：舵机 %1 位于 %2 步，%3</translation>
    </message>
    <message>
        <source>servo %1: short feedback block</source>
        <translation>舵机 %1：反馈数据块过短</translation>
    </message>
    <message>
        <source>id %1 is already used by another servo on the bus; refused</source>
        <translation>ID %1 已被总线上的另一个舵机使用；已拒绝</translation>
    </message>
    <message>
        <source>servo now at id %1 did not confirm the EEPROM lock: %2</source>
        <translation>现为 ID %1 的舵机未确认 EEPROM 锁定：%2</translation>
    </message>
    <message>
        <source>servo %1 kept moving; hold it still for the calibration</source>
        <translation>舵机 %1 仍在运动；校准时请保持静止</translation>
    </message>
    <message>
        <source>servo %1 reads %2 after midpoint calibration, expected 2048 ± 3</source>
        <translation>中点校准后舵机 %1 读数为 %2，应为 2048 ± 3</translation>
    </message>
    <message>
        <source>emergency stop could not be sent: %1</source>
        <translation>无法发送急停：%1</translation>
    </message>
    <message numerus="yes">
        <source>emergency stop sent; servo(s) %1 did not confirm torque off</source>
        <translation>
            <numerusform>急停已发送；舵机 %1 未确认扭矩已关闭</numerusform>
        </translation>
    </message>
    <message>
        <source>reference angle: must be finite</source>
        <translation>参考角：必须是有限值</translation>
    </message>
    <message>
        <source>flexion step %1 and extension step %2 are only %3 steps apart (at least 10 needed)</source>
        <translation>屈曲位置 %1 步与伸展位置 %2 步仅相差 %3 步（至少需要 10 步）</translation>
    </message>
    <message>
        <source>margin: %1 outside 0…1000 steps</source>
        <translation>余量：%1 超出 0…1000 步</translation>
    </message>
    <message>
        <source>the travel %1…%2 (with the %3-step margin) crosses the encoder&apos;s 0/4095 wrap; re-centre the servo with the midpoint calibration first</source>
        <translation>运动范围 %1…%2（含 %3 步余量）跨越了编码器的 0/4095 回绕点；请先用中点校准使舵机重新居中</translation>
    </message>
    <message>
        <source>the design&apos;s stroke is infeasible: %1</source>
        <translation>该设计的行程不可行：%1</translation>
    </message>
    <message>
        <source>over-flex: must be in [0, 1] rad, got %1</source>
        <translation>过屈曲量：必须在 [0, 1] rad 内，实际为 %1</translation>
    </message>
    <message>
        <source>%1 goal %2 for servo %3 outside its soft limits %4…%5</source>
        <translation>舵机 %3 的 %1 目标 %2 超出其软限位 %4…%5</translation>
    </message>
    <message>
        <source>%1 (%2): read-only</source>
        <translation>%1（%2）：只读</translation>
    </message>
    <message>
        <source>%1 (%2): %3 outside %4…%5</source>
        <translation>%1（%2）：%3 超出 %4…%5</translation>
    </message>
    <message>
        <source>rate: must be in (0, 10000] Hz, got %1</source>
        <translation>频率：必须在 (0, 10000] Hz 内，实际为 %1</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1：无法写入：%2</translation>
    </message>
    <message>
        <source>%1: write failed: %2</source>
        <translation>%1：写入失败：%2</translation>
    </message>
    <message>
        <source>trials: must be 1…1000, got %1</source>
        <translation>试验次数：必须为 1…1000，实际为 %1</translation>
    </message>
    <message>
        <source>poll rate: must be in (0, 5000] Hz, got %1</source>
        <translation>轮询频率：必须在 (0, 5000] Hz 内，实际为 %1</translation>
    </message>
    <message>
        <source>window must be in (0.05, 5] s and settle in [0.05, 10] s</source>
        <translation>窗口必须在 (0.05, 5] s 内，稳定时间必须在 [0.05, 10] s 内</translation>
    </message>
    <message>
        <source>extension and flexion positions are both %1</source>
        <translation>伸展位置和屈曲位置均为 %1</translation>
    </message>
    <message>
        <source>speed test cancelled</source>
        <translation>速度测试已取消</translation>
    </message>
    <message>
        <source>servo %1 did not move during trial %2 (torque, limits or wiring?)</source>
        <translation>舵机 %1 在第 %2 次试验中未运动（扭矩、限位或接线？）</translation>
    </message>
    <message>
        <source>no device</source>
        <translation>无设备</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1：无法打开：%2</translation>
    </message>
    <message>
        <source>%1: not open</source>
        <translation>%1：未打开</translation>
    </message>
    <message>
        <source>%1: write timed out: %2</source>
        <translation>%1：写入超时：%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>baud: must be &gt; 0, got %1</source>
        <translation>baud：必须 &gt; 0，实际为 %1</translation>
    </message>
    <message>
        <source>%1: cannot set %2 baud 8N1: %3</source>
        <translation>%1：无法设置为 %2 波特 8N1：%3</translation>
    </message>
    <message>
        <source>simulated hand: not open</source>
        <translation>模拟机械手：未打开</translation>
    </message>
    <message>
        <source>simulated hand: device disconnected</source>
        <translation>模拟机械手：设备已断开</translation>
    </message>
    <message>
        <source>paper solver: cos φ fell to %1 after %2 steps before the target pull</source>
        <translation>论文求解器：在达到目标拉动长度之前，cos φ 在 %2 步后降至 %1</translation>
    </message>
    <message>
        <source>paper solver: NLopt failed at step %1 (%2)</source>
        <translation>论文求解器：NLopt 在第 %1 步失败（%2）</translation>
    </message>
    <message>
        <source>paper solver: non-finite exit angle at step %1</source>
        <translation>论文求解器：第 %1 步的出射角不是有限值</translation>
    </message>
    <message>
        <source>paper solver: target pull %1 m not reached within max_stroke = %2 rad</source>
        <translation>论文求解器：在 max_stroke = %2 rad 内未达到目标拉动长度 %1 m</translation>
    </message>
    <message>
        <source>key &apos;%1&apos; is not R, P or S</source>
        <translation>按键 &apos;%1&apos; 不是 R、P 或 S</translation>
    </message>
    <message>
        <source>malformed: %1</source>
        <translation>格式错误：%1</translation>
    </message>
    <message>
        <source>%1: cannot write the prediction log (%2)</source>
        <translation>%1：无法写入预测日志（%2）</translation>
    </message>
    <message>
        <source>prediction log: not open</source>
        <translation>预测日志：未打开</translation>
    </message>
    <message>
        <source>replay %1: the log has no valid prediction (%2 malformed lines)</source>
        <translation>回放 %1：日志中没有有效的预测（%2 行格式错误）</translation>
    </message>
    <message>
        <source>UDP %1:%2: cannot bind (%3)</source>
        <translation>UDP %1:%2：无法绑定（%3）</translation>
    </message>
    <message>
        <source>datagram: %1 bytes, the limit is %2</source>
        <translation>数据报：%1 字节，上限为 %2</translation>
    </message>
    <message>
        <source>datagram could not be read (%1)</source>
        <translation>无法读取数据报（%1）</translation>
    </message>
    <message>
        <source>motor %1: %2</source>
        <translation>电机 %1：%2</translation>
    </message>
    <message>
        <source>id must be in [0, 253], got %1</source>
        <translation>id 必须在 [0, 253] 内，实际为 %1</translation>
    </message>
    <message>
        <source>direction must be 1 or -1, got %1</source>
        <translation>direction 必须为 1 或 -1，实际为 %1</translation>
    </message>
    <message>
        <source>step_ref must be in [0, 4095], got %1</source>
        <translation>step_ref 必须在 [0, 4095] 内，实际为 %1</translation>
    </message>
    <message>
        <source>theta_ref must be finite</source>
        <translation>theta_ref 必须是有限值</translation>
    </message>
    <message>
        <source>soft limits need 0 ≤ min_step ≤ max_step ≤ 4095, got [%1, %2]</source>
        <translation>软限位需满足 0 ≤ min_step ≤ max_step ≤ 4095，实际为 [%1, %2]</translation>
    </message>
    <message>
        <source>θ_A0: must be a finite angle</source>
        <translation>θ_A0：必须是有限角度</translation>
    </message>
    <message>
        <source>lever tip %1 m from the pulley rim at θ_A0 = %2 rad (required &gt; %3 m)</source>
        <translation>在 θ_A0 = %2 rad 时杠杆末端距滑轮边缘 %1 m（要求 &gt; %3 m）</translation>
    </message>
    <message>
        <source>cos φ0 = %1 ≤ 0 at θ_A0 = %2 rad: the lever does not pull the tendon from here</source>
        <translation>在 θ_A0 = %2 rad 时 cos φ0 = %1 ≤ 0：杠杆从此处无法拉动肌腱</translation>
    </message>
    <message>
        <source>target pull %1 m unreachable from θ_A0 = %2 rad: at most %3 m before cos φ reaches 0, the tip meets the pulley or the stroke exceeds max_stroke = %4 rad</source>
        <translation>从 θ_A0 = %2 rad 无法达到目标拉动长度 %1 m：在 cos φ 降至 0、末端碰到滑轮或行程超过 max_stroke = %4 rad 之前，最多只能拉动 %3 m</translation>
    </message>
    <message>
        <source>lever tip comes within %1 m of the pulley rim during the stroke (required &gt; %2 m)</source>
        <translation>行程中杠杆末端距滑轮边缘最近为 %1 m（要求 &gt; %2 m）</translation>
    </message>
    <message>
        <source>cos φ falls to %1 during the stroke: the pull is not monotone</source>
        <translation>行程中 cos φ 降至 %1：拉动不单调</translation>
    </message>
    <message>
        <source>exit point leaves θ_B ∈ [−π/2, 0] during the stroke (θ_B from %1 to %2 rad)</source>
        <translation>行程中出射点离开 θ_B ∈ [−π/2, 0]（θ_B 从 %1 到 %2 rad）</translation>
    </message>
    <message>
        <source>step: must be a positive finite angle, got %1</source>
        <translation>step：必须是正的有限角度，实际为 %1</translation>
    </message>
    <message>
        <source>stroke: θ_A0 = %1, Δθ_A = %2 is not a stroke</source>
        <translation>stroke：θ_A0 = %1、Δθ_A = %2 不构成行程</translation>
    </message>
    <message>
        <source>step: %1 rad gives %2 samples, more than the limit %3</source>
        <translation>step：%1 rad 产生 %2 个采样点，超过上限 %3</translation>
    </message>
    <message>
        <source>catch-up: must be in [0, 10] s, got %1</source>
        <translation>追赶时间：必须在 [0, 10] s 内，实际为 %1</translation>
    </message>
    <message>
        <source>real-time priority: must be in 1…99, got %1</source>
        <translation>实时优先级：必须在 1…99 内，实际为 %1</translation>
    </message>
    <message>
        <source>real-time scheduling (SCHED_FIFO %1) refused: %2</source>
        <translation>实时调度（SCHED_FIFO %1）被拒绝：%2</translation>
    </message>
    <message>
        <source>real-time scheduling is only supported on Linux</source>
        <translation>仅 Linux 支持实时调度</translation>
    </message>
    <message>
        <source>flex channel: must be 0, 1 or −1, got %1</source>
        <translation>屈曲传感器通道：必须为 0、1 或 −1，实际为 %1</translation>
    </message>
    <message>
        <source>no flex samples during trial %1 (did the flex sensor stop streaming?)</source>
        <translation>第 %1 次试验期间没有屈曲传感器采样（屈曲传感器是否停止发送数据？）</translation>
    </message>
    <message>
        <source>trial %1: the flex signal did not go %2 % → %3 % → %2 % (is the sensor on motor %4&apos;s finger, and the right column?)</source>
        <translation>第 %1 次试验：屈曲信号未按 %2 % → %3 % → %2 % 变化（传感器是否装在电机 %4 的手指上，所用的列是否正确？）</translation>
    </message>
    <message>
        <source>%1: the baud rate cannot be changed (asked for %2)</source>
        <translation>%1：无法更改波特率（请求值 %2）</translation>
    </message>
    <message>
        <source>%1: cannot set %2 baud: %3</source>
        <translation>%1：无法设置为 %2 波特：%3</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>伸展</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>屈曲</translation>
    </message>
    <message>
        <source>motors: both use servo ID %1</source>
        <translation>motors：两者都使用舵机 ID %1</translation>
    </message>
    <message>
        <source>%1: not connected</source>
        <translation>%1：未连接</translation>
    </message>
    <message>
        <source>baud index: %1 outside 0…7</source>
        <translation>波特率索引：%1 超出 0…7</translation>
    </message>
    <message>
        <source>servo %1 switched to %2 baud, but the link cannot follow: %3</source>
        <translation>舵机 %1 已切换到 %2 波特，但连接无法跟随：%3</translation>
    </message>
    <message>
        <source>servo %1 answers neither at the old rate nor at %2 baud after the baud change: scan with every baud rate</source>
        <translation>更改波特率后，舵机 %1 在旧波特率和 %2 波特下都没有应答：请用所有波特率扫描</translation>
    </message>
    <message>
        <source>a trial whose motor travel was not timed, or with a timing more than %1 × max(1.4826 · MAD, %2 ms) from the median of the timed trials, is excluded from the summary</source>
        <translation>电机行程未能计时的试验，或某项时间与已计时试验的中位数相差超过 %1 × max(1.4826 · MAD, %2 ms) 的试验，不计入汇总</translation>
    </message>
    <message>
        <source>motor flexion not timed</source>
        <translation>电机屈曲未计时</translation>
    </message>
    <message>
        <source>motor extension not timed</source>
        <translation>电机伸展未计时</translation>
    </message>
    <message>
        <source>%1 (the servo did not settle at its goal within the window)</source>
        <translation>%1（舵机未在时间窗口内稳定在目标位置）</translation>
    </message>
    <message>
        <source>latency</source>
        <translation>延迟</translation>
    </message>
    <message>
        <source>extension latency</source>
        <translation>伸展延迟</translation>
    </message>
    <message>
        <source>motor flexion</source>
        <translation>电机屈曲</translation>
    </message>
    <message>
        <source>motor extension</source>
        <translation>电机伸展</translation>
    </message>
    <message>
        <source>backlash</source>
        <translation>回差</translation>
    </message>
    <message>
        <source>%1 %2 ms is %3 ms from the median %4 ms (limit %5 ms)</source>
        <translation>%1 %2 ms 与中位数 %4 ms 相差 %3 ms（上限 %5 ms）</translation>
    </message>
    <message>
        <source>Beyond Δθ_A so the finger presses on the palm (the firmware header uses %1°)</source>
        <translation>超出 Δθ_A 的部分，使手指压在手掌上（固件头文件使用 %1°）</translation>
    </message>
    <message>
        <source>the design has no feasible stroke: %1</source>
        <translation>该设计没有可行的行程：%1</translation>
    </message>
    <message>
        <source>no servo of the recording has an intact sample</source>
        <translation>记录中没有任何舵机有完整的采样</translation>
    </message>
    <message>
        <source>%1: line %2: %3</source>
        <translation>%1：第 %2 行：%3</translation>
    </message>
    <message>
        <source>expected %1 fields, got %2</source>
        <translation>应有 %1 个字段，实际 %2 个</translation>
    </message>
    <message>
        <source>column %1: expected 0 or 1, got &apos;%2&apos;</source>
        <translation>第 %1 列：应为 0 或 1，实际为“%2”</translation>
    </message>
    <message>
        <source>column %1 is empty</source>
        <translation>第 %1 列为空</translation>
    </message>
    <message>
        <source>column %1 holds a value for a sample marked lost</source>
        <translation>第 %1 列对标记为丢失的采样仍有数值</translation>
    </message>
    <message>
        <source>column %1: &apos;%2&apos; is not a number</source>
        <translation>第 %1 列：“%2”不是数字</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1：文件为空</translation>
    </message>
    <message>
        <source>%1: not a Dextra log: it holds binary data</source>
        <translation>%1：不是 Dextra 日志：文件含有二进制数据</translation>
    </message>
    <message>
        <source>not a Dextra log (expected &apos;# dextra-log 1&apos;, got &apos;%1&apos;)</source>
        <translation>不是 Dextra 日志（应为“# dextra-log 1”，实际为“%1”）</translation>
    </message>
    <message>
        <source>the version &apos;%1&apos; is not a number</source>
        <translation>版本“%1”不是数字</translation>
    </message>
    <message>
        <source>dextra-log version %1; this build reads version %2</source>
        <translation>dextra-log 版本 %1；本程序读取版本 %2</translation>
    </message>
    <message>
        <source>%1: the file ends in its header (no column line)</source>
        <translation>%1：文件在表头中结束（没有列名行）</translation>
    </message>
    <message>
        <source>a calibration line that cannot be read: &apos;%1&apos;</source>
        <translation>无法读取的校准行：“%1”</translation>
    </message>
    <message>
        <source>the design cannot be read: %1</source>
        <translation>无法读取设计：%1</translation>
    </message>
    <message>
        <source>expected the column line &apos;time_s,…,event&apos;, got &apos;%1&apos;</source>
        <translation>应为列名行“time_s,…,event”，实际为“%1”</translation>
    </message>
    <message>
        <source>column %1 has no name</source>
        <translation>第 %1 列没有名称</translation>
    </message>
    <message>
        <source>the column &apos;%1&apos; stands twice</source>
        <translation>列“%1”出现了两次</translation>
    </message>
    <message>
        <source>servo %1 has no ok or position column</source>
        <translation>舵机 %1 没有 ok 或 position 列</translation>
    </message>
    <message>
        <source>%1: reading was cancelled</source>
        <translation>%1：读取已取消</translation>
    </message>
    <message>
        <source>a row after the summary</source>
        <translation>摘要之后还有数据行</translation>
    </message>
    <message>
        <source>time %1 s does not come after %2 s</source>
        <translation>时间 %1 s 不在 %2 s 之后</translation>
    </message>
    <message>
        <source>jog of servo %1 not sent: its goal could not be read (%2)</source>
        <translation>未发送舵机 %1 的点动：无法读取其目标（%2）</translation>
    </message>
    <message>
        <source>jog of servo %1 not sent: torque is off, nothing would move; switch torque on first</source>
        <translation>未发送舵机 %1 的点动：扭矩已关闭，不会有任何运动；请先打开扭矩</translation>
    </message>
    <message>
        <source>cannot create a temporary folder (%1)</source>
        <translation>无法创建临时文件夹（%1）</translation>
    </message>
    <message>
        <source>%1: dxflib cannot write</source>
        <translation>%1：dxflib 无法写入</translation>
    </message>
    <message>
        <source>%1: cannot read back (%2)</source>
        <translation>%1：无法读回（%2）</translation>
    </message>
    <message>
        <source>cannot be made: %1 (%2 mm, needs at least %3 mm)</source>
        <translation>无法制造：%1（%2 mm，至少需要 %3 mm）</translation>
    </message>
    <message>
        <source>cannot be made: every part dimension must be a positive number of mm</source>
        <translation>无法制造：每个零件尺寸都必须是正的毫米数</translation>
    </message>
    <message>
        <source>segments: must be in [8, 1024], got %1</source>
        <translation>segments：必须在 [8, 1024] 内，实际为 %1</translation>
    </message>
    <message>
        <source>the lever (R_A %1 mm) is shorter than its hub (radius %2 mm) plus the anchor hole</source>
        <translation>杠杆（R_A %1 mm）短于其轮毂（半径 %2 mm）加锚孔</translation>
    </message>
    <message>
        <source>the anchor hole (Ø%1 mm) breaks out of the arm (width %2 mm): wall</source>
        <translation>锚孔（Ø%1 mm）破出臂外（宽 %2 mm）：壁厚</translation>
    </message>
    <message>
        <source>the horn screw holes (Ø%1 mm on Ø%2 mm) break out of the hub: wall</source>
        <translation>舵盘螺钉孔（Ø%1 mm，位于 Ø%2 mm 圆上）破出轮毂：壁厚</translation>
    </message>
    <message>
        <source>cannot be made: the arm (width %1 mm) is not narrower than the hub (Ø%2 mm)</source>
        <translation>无法制造：臂（宽 %1 mm）不比轮毂（Ø%2 mm）窄</translation>
    </message>
    <message>
        <source>the pulley guide (R_B %1 mm) is too small around its axle (Ø%2 mm): wall</source>
        <translation>滑轮导向（R_B %1 mm）在其轴（Ø%2 mm）周围太小：壁厚</translation>
    </message>
    <message>
        <source>cannot be made: the groove (%1 mm high at %2 mm) does not fit the pulley guide (%3 mm high)</source>
        <translation>无法制造：凹槽（高 %1 mm，位于 %2 mm）放不进滑轮导向（高 %3 mm）</translation>
    </message>
    <message>
        <source>cannot be made: the pulley guide (radius %1 mm at L %2, H %3 mm) overlaps the servo body (x ±%4, y %5…%6 mm) by %7 mm</source>
        <translation>无法制造：滑轮导向（半径 %1 mm，位于 L %2、H %3 mm）与舵机机身（x ±%4，y %5…%6 mm）重叠 %7 mm</translation>
    </message>
    <message>
        <source>cannot be made: the lever (R_A %1 mm) is shorter than its hub and fillet (%2 mm)</source>
        <translation>无法制造：杠杆（R_A %1 mm）短于轮毂加圆角（%2 mm）</translation>
    </message>
    <message>
        <source>%1 not found: install the Debian package openscad (apt-get install openscad) to export STL</source>
        <translation>未找到 %1：请安装 Debian 软件包 openscad（apt-get install openscad）以导出 STL</translation>
    </message>
    <message>
        <source>cannot create a temporary folder for openscad (%1)</source>
        <translation>无法为 openscad 创建临时文件夹（%1）</translation>
    </message>
    <message>
        <source>%1 could not be started: %2</source>
        <translation>无法启动 %1：%2</translation>
    </message>
    <message>
        <source>openscad: cancelled</source>
        <translation>openscad：已取消</translation>
    </message>
    <message>
        <source>openscad: no result after %1 s</source>
        <translation>openscad：%1 秒后仍无结果</translation>
    </message>
    <message>
        <source>openscad failed (exit %1): %2</source>
        <translation>openscad 失败（退出码 %1）：%2</translation>
    </message>
    <message>
        <source>openscad wrote no STL: %1</source>
        <translation>openscad 未写出 STL：%1</translation>
    </message>
    <message>
        <source>openscad wrote no ASCII STL</source>
        <translation>openscad 未写出 ASCII STL</translation>
    </message>
    <message>
        <source>STL line %1: not a vertex: %2</source>
        <translation>STL 第 %1 行：不是顶点：%2</translation>
    </message>
    <message>
        <source>STL: %1 vertices is not a whole number of facets</source>
        <translation>STL：%1 个顶点不构成整数个面片</translation>
    </message>
    <message>
        <source>%1.%2: missing (an integer in [%3, %4] is required)</source>
        <translation>%1.%2：缺失（需要 [%3, %4] 内的整数）</translation>
    </message>
    <message>
        <source>%1.%2: must be an integer, got %3</source>
        <translation>%1.%2：必须是整数，实际为 %3</translation>
    </message>
    <message>
        <source>%1.%2: %3 is outside [%4, %5]</source>
        <translation>%1.%2：%3 超出 [%4, %5]</translation>
    </message>
    <message>
        <source>lerobot: motor name &quot;%1&quot; is used twice</source>
        <translation>lerobot：电机名称“%1”被使用了两次</translation>
    </message>
    <message>
        <source>lerobot.%1.homing_offset: %2 is outside [-%3, %3]</source>
        <translation>lerobot.%1.homing_offset：%2 超出 [-%3, %3]</translation>
    </message>
    <message>
        <source>not valid JSON at byte %1: %2</source>
        <translation>第 %1 字节处不是有效的 JSON：%2</translation>
    </message>
    <message>
        <source>a LeRobot calibration must be one JSON object keyed by motor name</source>
        <translation>LeRobot 标定必须是一个以电机名称为键的 JSON 对象</translation>
    </message>
    <message>
        <source>the LeRobot calibration names no motor</source>
        <translation>该 LeRobot 标定未列出任何电机</translation>
    </message>
    <message>
        <source>%1: must be an object {id, drive_mode, homing_offset, range_min, range_max}</source>
        <translation>%1：必须是对象 {id, drive_mode, homing_offset, range_min, range_max}</translation>
    </message>
    <message>
        <source>%1.range_min: %2 is above range_max %3: the travel crosses the encoder&apos;s 0/4095 wrap (re-home the servo so the travel lies inside 0…4095)</source>
        <translation>%1.range_min：%2 大于 range_max %3：行程跨越了编码器的 0/4095 回绕（请重新归零舵机，使行程位于 0…4095 内）</translation>
    </message>
    <message>
        <source>%1.id: %2 is used by two motors</source>
        <translation>%1.id：%2 被两个电机使用</translation>
    </message>
    <message>
        <source>%1.id: %2 matches no motor of the design (ids %3)</source>
        <translation>%1.id：%2 与设计中的任何电机都不匹配（ID %3）</translation>
    </message>
    <message>
        <source>%1.homing_offset: %2 moves the reference step %3 to %4, outside [0, %5] (across the encoder wrap)</source>
        <translation>%1.homing_offset：%2 将参考步 %3 移到 %4，超出 [0, %5]（跨越编码器回绕）</translation>
    </message>
    <message>
        <source>motor %1: the stroke %2…%3 rad leaves the soft limits %4…%5 rad</source>
        <translation>电机 %1：行程 %2…%3 rad 超出软限位 %4…%5 rad</translation>
    </message>
    <message>
        <source>the lever tip is inside the pulley at θ_A0</source>
        <translation>在 θ_A0 处杠杆尖端位于滑轮内部</translation>
    </message>
    <message>
        <source>cos φ0 stays above %1 for θ_A0 in [%2, %3] rad</source>
        <translation>θ_A0 在 [%2, %3] rad 内 cos φ0 始终高于 %1</translation>
    </message>
    <message>
        <source>lever tip inside the pulley over the whole start-angle range θ_A0 ∈ [%1, %2] rad (tip at least %3 m inside the pulley rim, R_B = %4 m): move the pulley or change R_A</source>
        <translation>在整个起始角范围 θ_A0 ∈ [%1, %2] rad 内杠杆尖端都在滑轮内（至少深入滑轮边缘 %3 m，R_B = %4 m）：请移动滑轮或更改 R_A</translation>
    </message>
    <message>
        <source>The lever tip comes within %1 of the pulley rim during the stroke (needs more than %2).</source>
        <translation>行程中杠杆尖端距滑轮边缘仅 %1（需要大于 %2）。</translation>
    </message>
    <message>
        <source>The lever tip is %1 inside the pulley at θ_A0 = %2: move the pulley or change R_A.</source>
        <translation>在 θ_A0 = %2 时杠杆尖端深入滑轮 %1：请移动滑轮或更改 R_A。</translation>
    </message>
    <message>
        <source>The lever tip is %1 from the pulley rim at θ_A0 = %2 (needs more than %3).</source>
        <translation>在 θ_A0 = %2 时杠杆尖端距滑轮边缘 %1（需要大于 %3）。</translation>
    </message>
    <message>
        <source>cos φ falls to %1 during the stroke: the pull is not monotone.</source>
        <translation>行程中 cos φ 降至 %1：拉动不单调。</translation>
    </message>
    <message>
        <source>cos φ0 is %1 at θ_A0 = %2: the lever does not pull the tendon from here.</source>
        <translation>在 θ_A0 = %2 时 cos φ0 为 %1：杠杆从这里无法拉动肌腱。</translation>
    </message>
    <message>
        <source>The target pull %1 is out of reach from θ_A0 = %2: at most %3 before cos φ reaches 0, the tip meets the pulley or the stroke exceeds the max stroke %4.</source>
        <translation>从 θ_A0 = %2 无法达到目标拉动量 %1：在 cos φ 降到 0、尖端碰到滑轮或行程超过最大行程 %4 之前最多 %3。</translation>
    </message>
    <message>
        <source>The exit point leaves θ_B ∈ [%1, %2] during the stroke (θ_B from %3 to %4).</source>
        <translation>行程中出线点离开 θ_B ∈ [%1, %2]（θ_B 从 %3 到 %4）。</translation>
    </message>
    <message>
        <source>The stroke is infeasible.</source>
        <translation>该行程不可行。</translation>
    </message>
    <message>
        <source>servo %1 reported %2</source>
        <translation>舵机 %1 报告了%2</translation>
    </message>
    <message>
        <source>servo %1: on a noisy bus its reply disagreed with the previous one; not taken</source>
        <translation>舵机 %1：总线有干扰，其回复与上一次不一致；未采用</translation>
    </message>
    <message>
        <source>impossible %1 %2</source>
        <translation>不可能的 %1 %2</translation>
    </message>
    <message>
        <source>%1: the device went away (unplugged, or the simulator stopped): %2</source>
        <translation>%1：设备已断开（被拔出，或模拟器已停止）：%2</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 refused: its position offset changed and its calibration no longer fits the encoder range; calibrate it again</source>
        <translation>舵机 %2 的目标 %1 被拒绝：其位置偏移已改变，其校准已不在编码器范围内；请重新校准</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: what its goal register holds is not known; switch torque on with the safe start (goal := present position)</source>
        <translation>舵机 %1 的扭矩开启被拒绝：其目标寄存器的内容未知；请用安全启动开启扭矩（目标 := 当前位置）</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: its goal register holds %2</source>
        <translation>舵机 %1 的扭矩开启被拒绝：其目标寄存器中为 %2</translation>
    </message>
    <message>
        <source>ACTION refused: the waiting REG_WRITE: %1</source>
        <translation>ACTION 被拒绝：等待中的 REG_WRITE：%1</translation>
    </message>
    <message>
        <source>every servo</source>
        <translation>所有舵机</translation>
    </message>
    <message>
        <source>servo %1</source>
        <translation>舵机 %1</translation>
    </message>
    <message>
        <source>operating_mode (33) = %1 for %2 refused: outside position mode (0) goals are no positions and the soft limits of the active calibration would mean nothing</source>
        <translation>%2 的 operating_mode (33) = %1 被拒绝：在位置模式 (0) 之外，目标不再是位置，当前校准的软限位将失去意义</translation>
    </message>
    <message>
        <source>%1 (%2) for %3 refused: half the register written while a calibration is active</source>
        <translation>%3 的 %1 (%2) 被拒绝：校准生效期间只写入了寄存器的一半</translation>
    </message>
    <message>
        <source>%1 (%2) for %3 refused: it changes how encoder steps map to the shaft while a calibration is active</source>
        <translation>%3 的 %1 (%2) 被拒绝：校准生效期间它会改变编码器步数与轴的对应关系</translation>
    </message>
    <message>
        <source>id (5) for %1 refused as a raw write: the calibration would stay behind; change the ID with Change ID, which carries the calibration along</source>
        <translation>%1 的 id (5) 作为原始写入被拒绝：校准会被留下；请用“更改 ID”更改，它会带上校准</translation>
    </message>
    <message>
        <source>position_offset (31) for %1 refused as a raw write: it moves where goals land; write the register by name (the control table), which shifts the calibration with it</source>
        <translation>%1 的 position_offset (31) 作为原始写入被拒绝：它会改变目标的落点；请按名称写入该寄存器（控制表），校准会随之平移</translation>
    </message>
    <message>
        <source>torque_enable (40) = 128 for %1 refused as a raw write: the midpoint calibration moves the offset; use the mid-point calibration, which shifts the calibration with it</source>
        <translation>%1 的 torque_enable (40) = 128 作为原始写入被拒绝：中点校准会移动偏移；请使用中点校准功能，校准会随之平移</translation>
    </message>
    <message>
        <source>%1 (%2) = %3 for servo %4 refused: the servo would clamp goals inside its soft limits %5…%6 to it</source>
        <translation>舵机 %4 的 %1 (%2) = %3 被拒绝：舵机会把其软限位 %5…%6 内的目标钳位到该值</translation>
    </message>
    <message>
        <source>servo %1: after the offset change its %2 (%3) would clamp goals inside its soft limits %4…%5 to it; refused</source>
        <translation>舵机 %1：偏移改变后，其 %2 (%3) 会把软限位 %4…%5 内的目标钳位到该值；已拒绝</translation>
    </message>
    <message>
        <source>servo %1: moving the offset by %2 steps would move its soft limits to %3…%4, outside the encoder range 0…4095; refused (re-centre the travel, then calibrate again)</source>
        <translation>舵机 %1：将偏移移动 %2 步会使其软限位变为 %3…%4，超出编码器范围 0…4095；已拒绝（请重新居中行程，然后重新校准）</translation>
    </message>
    <message>
        <source>position_offset (31) of servo %1 changed from %2 to %3</source>
        <translation>舵机 %1 的 position_offset (31) 已从 %2 改为 %3</translation>
    </message>
    <message>
        <source>%1; its calibration no longer holds (%2): goals for it are refused until it is calibrated again</source>
        <translation>%1；其校准已失效（%2）：在重新校准之前，其目标都会被拒绝</translation>
    </message>
    <message>
        <source>%1; its calibration moved with it: soft limits %2…%3, reference step %4</source>
        <translation>%1；其校准已随之平移：软限位 %2…%3，参考步 %4</translation>
    </message>
    <message>
        <source>id %1 answered on this bus before and may only be silent now; refused (scan again once it is gone)</source>
        <translation>ID %1 之前在此总线上应答过，现在可能只是没有响应；已拒绝（移除后请重新扫描）</translation>
    </message>
    <message>
        <source>servo %1 is now ID %2; its calibration (soft limits %3…%4) moved with it</source>
        <translation>舵机 %1 现在的 ID 为 %2；其校准（软限位 %3…%4）已随之转移</translation>
    </message>
    <message>
        <source>servo %1: midpoint calibration</source>
        <translation>舵机 %1：中点校准</translation>
    </message>
    <message>
        <source>the hand&apos;s connection</source>
        <translation>与机械手的连接</translation>
    </message>
    <message>
        <source>The hand is not connected.</source>
        <translation>机械手未连接。</translation>
    </message>
    <message>
        <source>rejected (%1)</source>
        <translation>已丢弃（%1）</translation>
    </message>
    <message>
        <source>%1: cannot write the capture (%2)</source>
        <translation>%1：无法写入抓包文件（%2）</translation>
    </message>
    <message>
        <source>%1: cannot read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <source>%1: not a bus capture (the first line must be &quot;%2&quot;)</source>
        <translation>%1：不是总线抓包文件（第一行必须是 &quot;%2&quot;）</translation>
    </message>
    <message>
        <source>%1 line %2: %3 fields, expected time_us dir id code verdict rtt_us source and the bytes</source>
        <translation>%1 第 %2 行：%3 个字段，应为 time_us dir id code verdict rtt_us source 和字节</translation>
    </message>
    <message>
        <source>%1 line %2: dir &apos;%3&apos; is neither tx nor rx</source>
        <translation>%1 第 %2 行：dir &apos;%3&apos; 既不是 tx 也不是 rx</translation>
    </message>
    <message>
        <source>%1 line %2: byte &apos;%3&apos; is not two hex digits</source>
        <translation>%1 第 %2 行：字节 &apos;%3&apos; 不是两位十六进制数</translation>
    </message>
    <message>
        <source>line %1 (%2): captured [%3], simulator [%4]</source>
        <translation>第 %1 行（%2）：抓包 [%3]，模拟器 [%4]</translation>
    </message>
    <message>
        <source>trial %1: no intact position sample</source>
        <translation>第 %1 次试验：没有完整的位置采样</translation>
    </message>
    <message>
        <source>no trial: no flexion command followed by an extension command</source>
        <translation>没有试验：没有紧跟伸展命令的屈曲命令</translation>
    </message>
    <message>
        <source>id: servo %1 is not in the log (it has %2)</source>
        <translation>id：日志中没有舵机 %1（日志中有 %2）</translation>
    </message>
    <message>
        <source>the log&apos;s goals for servo %1 go to %2 different steps (%3), not 2: give the flexion and extension steps</source>
        <translation>日志中舵机 %1 的目标指向 %2 个不同的步数（%3），而不是 2 个：请给出屈曲和伸展步数</translation>
    </message>
    <message>
        <source>no trial: the log has no goal of servo %1 to step %2 followed by one to step %3</source>
        <translation>没有试验：日志中没有舵机 %1 到步数 %2、随后到步数 %3 的目标</translation>
    </message>
    <message>
        <source>rate_hz: the header gives no sample rate (&apos;%1&apos;)</source>
        <translation>rate_hz：文件头没有给出采样率（“%1”）</translation>
    </message>
    <message>
        <source>window: need 0 ≤ before, 0 &lt; after and before + after ≤ 3600 s, got %1 and %2</source>
        <translation>window：需要 0 ≤ 之前、0 &lt; 之后且之前 + 之后 ≤ 3600 秒，实际为 %1 和 %2</translation>
    </message>
    <message>
        <source>grid: must be &gt; 0 s with at most 100000 points, got %1</source>
        <translation>grid：必须 &gt; 0 秒且最多 100000 个点，实际为 %1</translation>
    </message>
    <message>
        <source>%1: no column &apos;%2&apos;</source>
        <translation>%1：没有列“%2”</translation>
    </message>
    <message>
        <source>no event &apos;%1&apos; in the recordings</source>
        <translation>记录中没有事件“%1”</translation>
    </message>
    <message>
        <source>%1: not valid JSON at offset %2: %3</source>
        <translation>%1：偏移 %2 处不是有效的 JSON：%3</translation>
    </message>
    <message>
        <source>%1: the file must hold one JSON object</source>
        <translation>%1：文件必须只包含一个 JSON 对象</translation>
    </message>
    <message>
        <source>%1: format: expected &quot;%2&quot;, got &quot;%3&quot;</source>
        <translation>%1：format：应为“%2”，实际为“%3”</translation>
    </message>
    <message>
        <source>%1: version: this build reads version %2, got %3</source>
        <translation>%1：version：此版本读取版本 %2，实际为 %3</translation>
    </message>
    <message>
        <source>%1: annotations: must be an array</source>
        <translation>%1：annotations：必须是数组</translation>
    </message>
    <message>
        <source>%1: annotations[%2].time_s: must be a finite number</source>
        <translation>%1：annotations[%2].time_s：必须是有限数值</translation>
    </message>
    <message>
        <source>%1: annotations[%2].text: must be a non-empty string</source>
        <translation>%1：annotations[%2].text：必须是非空字符串</translation>
    </message>
    <message>
        <source>%1: annotations[%2].text: %3 characters, at most %4</source>
        <translation>%1：annotations[%2].text：%3 个字符，最多 %4 个</translation>
    </message>
    <message>
        <source>%1: no &apos;%2&apos; table</source>
        <translation>%1：没有“%2”表</translation>
    </message>
    <message>
        <source>missing column &apos;%1&apos;</source>
        <translation>缺少列“%1”</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is neither a trial number nor mean/std</source>
        <translation>“%1”既不是试验编号，也不是 mean/std</translation>
    </message>
    <message>
        <source>time does not increase</source>
        <translation>时间没有递增</translation>
    </message>
    <message>
        <source>%1: the speed test has no band rows</source>
        <translation>%1：速度测试没有带状区数据行</translation>
    </message>
    <message>
        <source>an empty line inside the latency log</source>
        <translation>延迟日志中有空行</translation>
    </message>
    <message>
        <source>column received_s: &apos;%1&apos; is not a number</source>
        <translation>列 received_s：“%1”不是数字</translation>
    </message>
    <message>
        <source>%1: the latency log has no throws</source>
        <translation>%1：延迟日志中没有出拳记录</translation>
    </message>
    <message>
        <source>%1.id: %2 takes the name of motor %3, which the file does not name (LeRobot names each motor once)</source>
        <translation>%1.id：%2 使用了电机 %3 的名称，而文件未为该电机命名（LeRobot 中每个电机名称只能使用一次）</translation>
    </message>
    <message>
        <source>%1 line %2: time_us %3 is before the previous request&apos;s</source>
        <translation>%1 第 %2 行：time_us %3 早于上一个请求的时间</translation>
    </message>
    <message>
        <source>%1 line %2: time_us %3 is %4 s after the first request, more than the %5 s a replay covers</source>
        <translation>%1 第 %2 行：time_us %3 在第一个请求之后 %4 s，超过回放所覆盖的 %5 s</translation>
    </message>
    <message>
        <source>%1 line %2: field %3 is empty (the fields are separated by one space)</source>
        <translation>%1 第 %2 行：第 %3 个字段为空（字段之间只能用一个空格分隔）</translation>
    </message>
    <message>
        <source>%1 line %2: time_us &apos;%3&apos; is not a time in µs from 0 to %4</source>
        <translation>%1 第 %2 行：time_us &apos;%3&apos; 不是 0 到 %4 µs 之间的时间</translation>
    </message>
    <message>
        <source>%1 line %2: id &apos;%3&apos; is neither &apos;-&apos; nor 0…255</source>
        <translation>%1 第 %2 行：id &apos;%3&apos; 既不是 &apos;-&apos; 也不在 0…255 之内</translation>
    </message>
    <message>
        <source>%1 line %2: code &apos;%3&apos; is neither &apos;-&apos; nor 0…255</source>
        <translation>%1 第 %2 行：code &apos;%3&apos; 既不是 &apos;-&apos; 也不在 0…255 之内</translation>
    </message>
    <message>
        <source>%1 line %2: rtt_us &apos;%3&apos; is neither &apos;-&apos; nor a time in µs from 0 to %4</source>
        <translation>%1 第 %2 行：rtt_us &apos;%3&apos; 既不是 &apos;-&apos; 也不是 0 到 %4 µs 之间的时间</translation>
    </message>
    <message>
        <source>%1: missing</source>
        <translation>%1：缺失</translation>
    </message>
    <message>
        <source>%1: %2 outside %3…%4</source>
        <translation>%1：%2 超出 %3…%4</translation>
    </message>
    <message>
        <source>%1: expected %2, got %3</source>
        <translation>%1：应为 %2，实际为 %3</translation>
    </message>
    <message>
        <source>an integer</source>
        <translation>整数</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>对象</translation>
    </message>
    <message>
        <source>&quot;MAJOR.MINOR&quot; with each 0…255</source>
        <translation>“主版本.次版本”，各为 0…255</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>数组</translation>
    </message>
    <message>
        <source>%1.address: %2 is no register of the control table</source>
        <translation>%1.address：%2 不是控制表中的寄存器</translation>
    </message>
    <message>
        <source>%1: %2 (%3) appears twice</source>
        <translation>%1：%2 (%3) 出现了两次</translation>
    </message>
    <message>
        <source>%1 (register id)</source>
        <translation>%1（寄存器 id）</translation>
    </message>
    <message>
        <source>%1 (registers model_low, model_high)</source>
        <translation>%1（寄存器 model_low、model_high）</translation>
    </message>
    <message>
        <source>%1 (registers firmware_major, firmware_minor)</source>
        <translation>%1（寄存器 firmware_major、firmware_minor）</translation>
    </message>
    <message>
        <source>%1 (%2): missing</source>
        <translation>%1 (%2)：缺失</translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation>不是 JSON：%1，位于第 %2 字节</translation>
    </message>
    <message>
        <source>version: %1, this program reads version %2</source>
        <translation>version：%1，本程序读取版本 %2</translation>
    </message>
    <message>
        <source>a UTC date &quot;YYYY-MM-DDThh:mm:ssZ&quot;</source>
        <translation>UTC 日期 “YYYY-MM-DDThh:mm:ssZ”</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>字符串</translation>
    </message>
    <message>
        <source>servos: empty, a backup holds at least one servo</source>
        <translation>servos：为空，备份至少包含一个舵机</translation>
    </message>
    <message>
        <source>%1.id: %2 appears twice</source>
        <translation>%1.id：%2 出现了两次</translation>
    </message>
    <message>
        <source>servo %1: reading registers %2…%3 failed: %4</source>
        <translation>舵机 %1：读取寄存器 %2…%3 失败：%4</translation>
    </message>
    <message>
        <source>servo %1: answers at ID %1 but its id register holds %2</source>
        <translation>舵机 %1：以 ID %1 应答，但其 id 寄存器为 %2</translation>
    </message>
    <message>
        <source>no servo to back up: none answered</source>
        <translation>没有可备份的舵机：无舵机应答</translation>
    </message>
    <message>
        <source>servo %1 does not answer: %2</source>
        <translation>舵机 %1 无应答：%2</translation>
    </message>
    <message>
        <source>servo %1: not in the backup</source>
        <translation>舵机 %1：不在备份中</translation>
    </message>
    <message>
        <source>register &quot;%1&quot;: not in the control table</source>
        <translation>寄存器 “%1”：不在控制表中</translation>
    </message>
    <message>
        <source>%1 (%2): read-only, it cannot be restored</source>
        <translation>%1 (%2)：只读，无法恢复</translation>
    </message>
    <message>
        <source>%1 (%2): not restored; torque, goals and the EEPROM lock are the servo&apos;s state, not its configuration</source>
        <translation>%1 (%2)：不恢复；扭矩、目标和 EEPROM 锁是舵机的状态，而非其配置</translation>
    </message>
    <message>
        <source>servo %1: live ID %2 outside 0…%3</source>
        <translation>舵机 %1：当前 ID %2 超出 0…%3</translation>
    </message>
    <message>
        <source>servo %1: live ID %2 is given to two servos of the backup</source>
        <translation>舵机 %1：当前 ID %2 被分配给了备份中的两个舵机</translation>
    </message>
    <message>
        <source>link baud rate %1: not a Feetech rate</source>
        <translation>链路波特率 %1：不是 Feetech 速率</translation>
    </message>
    <message>
        <source>EEPROM locked</source>
        <translation>EEPROM 已锁定</translation>
    </message>
    <message>
        <source>EEPROM lock NOT confirmed on servo %1</source>
        <translation>舵机 %1 的 EEPROM 锁定未得到确认</translation>
    </message>
    <message>
        <source>nothing written</source>
        <translation>未写入任何内容</translation>
    </message>
    <message>
        <source>written: %1</source>
        <translation>已写入：%1</translation>
    </message>
    <message>
        <source>Registers restored: %1 (%2 already held their value); %3; link at %4 baud</source>
        <translation>已恢复寄存器：%1（%2 个已是该值）；%3；链路为 %4 波特</translation>
    </message>
    <message>
        <source>Restore stopped: %1; %2; link at %3 baud</source>
        <translation>恢复已停止：%1；%2；链路为 %3 波特</translation>
    </message>
    <message>
        <source>servo %1 (the backup&apos;s servo %2) at %3 baud: %4</source>
        <translation>舵机 %1（备份中的舵机 %2），%3 波特：%4</translation>
    </message>
    <message>
        <source>servo %1 is model %2, the backup&apos;s servo %3 is model %4; not restored</source>
        <translation>舵机 %1 为型号 %2，备份中的舵机 %3 为型号 %4；未恢复</translation>
    </message>
    <message>
        <source>servo %1: torque off before the restore failed: %2</source>
        <translation>舵机 %1：恢复前关闭扭矩失败：%2</translation>
    </message>
    <message>
        <source>servo %1: %2 (%3) = %4 not restored: %5</source>
        <translation>舵机 %1：%2 (%3) = %4 未恢复：%5</translation>
    </message>
    <message>
        <source>servo %1: id (5) = %2 not restored: %3</source>
        <translation>舵机 %1：id (5) = %2 未恢复：%3</translation>
    </message>
    <message>
        <source>servo %1: baud_rate (6) = %2 not restored: %3</source>
        <translation>舵机 %1：baud_rate (6) = %2 未恢复：%3</translation>
    </message>
    <message>
        <source>%1: not in the log</source>
        <translation>%1：不在日志中</translation>
    </message>
    <message>
        <source>id: servo %1 is not in the log</source>
        <translation>id：舵机 %1 不在日志中</translation>
    </message>
    <message>
        <source>the measured extension θ_A %1 rad puts the lever tip inside the design&apos;s pulley</source>
        <translation>测得的伸展 θ_A %1 rad 使杠杆尖端位于设计的滑轮之内</translation>
    </message>
    <message>
        <source>%1: %2 samples with an intact lever angle, at least %3 needed</source>
        <translation>%1：有完整杠杆角的样本 %2 个，至少需要 %3 个</translation>
    </message>
    <message>
        <source>id %1: the lever never moved while %2 was logged</source>
        <translation>id %1：记录 %2 期间杠杆从未移动</translation>
    </message>
    <message>
        <source>%1: the fitted reading stays at %2 mV over the whole pull</source>
        <translation>%1：拟合读数在整个拉动过程中保持在 %2 mV</translation>
    </message>
    <message>
        <source>%1: %2 %3 is outside %4…%5 %3</source>
        <translation>%1：%2 %3 超出 %4…%5 %3</translation>
    </message>
    <message>
        <source>min-voltage: %1 V must be below max-voltage %2 V</source>
        <translation>min-voltage：%1 V 必须低于 max-voltage %2 V</translation>
    </message>
    <message>
        <source>servo %1: %2; protection switched its torque off (acknowledge the alarm, then switch torque on)</source>
        <translation>舵机 %1：%2；保护已关闭其扭矩（请确认报警，然后再打开扭矩）</translation>
    </message>
    <message>
        <source>servo %1: %2; protection limited its torque to %3 % (acknowledge the alarm to restore it)</source>
        <translation>舵机 %1：%2；保护已将其扭矩限制为 %3 %（确认报警即可恢复）</translation>
    </message>
    <message>
        <source>servo %1: no intact reply for %2 s (gone from the bus? check its cable and power)</source>
        <translation>舵机 %1：已有 %2 s 没有完整的应答（已从总线上消失？请检查其电缆和电源）</translation>
    </message>
    <message>
        <source>no intact reply for %1 s</source>
        <translation>已有 %1 s 没有完整的应答</translation>
    </message>
    <message>
        <source>servo %1 reports status 0x%2: %3</source>
        <translation>舵机 %1 报告状态 0x%2：%3</translation>
    </message>
    <message>
        <source>servo %1: temperature %2 °C, at or above the alarm threshold %3 °C</source>
        <translation>舵机 %1：温度 %2 °C，达到或超过报警阈值 %3 °C</translation>
    </message>
    <message>
        <source>servo %1: supply %2 V, outside %3…%4 V</source>
        <translation>舵机 %1：供电 %2 V，超出 %3…%4 V</translation>
    </message>
    <message>
        <source>temperature %1 °C reached the protection limit %2 °C</source>
        <translation>温度 %1 °C 已达到保护上限 %2 °C</translation>
    </message>
    <message>
        <source>servo %1: pushing at stall (load %2 %) for %3 s</source>
        <translation>舵机 %1：堵转发力（负载 %2 %）已持续 %3 s</translation>
    </message>
    <message>
        <source>stalled for %1 s (limit %2 s)</source>
        <translation>堵转已持续 %1 s（上限 %2 s）</translation>
    </message>
    <message>
        <source>Servo %1 pushed at stall without moving: it now holds step %2, a little back from where it lies, with the torque that takes instead of pressing on and heating up.</source>
        <translation>舵机 %1 在堵转中持续发力却不动：它现在保持在步数 %2（比当前位置略微后退），只用所需的扭矩，而不是继续压紧并发热。</translation>
    </message>
    <message>
        <source>servo %1: protection acknowledged; torque limit back to %2 %</source>
        <translation>舵机 %1：保护已确认；扭矩上限恢复为 %2 %</translation>
    </message>
    <message>
        <source>%1 — but it could not be sent: %2</source>
        <translation>%1 —— 但无法发送：%2</translation>
    </message>
    <message>
        <source>%1: must be an object, got %2</source>
        <translation>%1：必须是对象，实际为 %2</translation>
    </message>
    <message>
        <source>load.fingers: must be an array, got %1</source>
        <translation>load.fingers：必须是数组，实际为 %1</translation>
    </message>
    <message>
        <source>load.fingers: at most %1 fingers, got %2</source>
        <translation>load.fingers：最多 %1 根手指，实际为 %2</translation>
    </message>
    <message>
        <source>load.fingers[%1]: must be an object, got %2</source>
        <translation>load.fingers[%1]：必须是对象，实际为 %2</translation>
    </message>
    <message>
        <source>%1 must be in [0, %2], got %3</source>
        <translation>%1 必须在 [0, %2] 内，实际为 %3</translation>
    </message>
    <message>
        <source>the stroke itself is infeasible: %1</source>
        <translation>行程本身不可行：%1</translation>
    </message>
    <message>
        <source>the servo stalls at Δθ_A = %1 rad of %2 (%3 of %4 mm pulled): the fingers need more torque than it has</source>
        <translation>舵机在 Δθ_A = %1 rad（共 %2）处堵转（已拉 %3 / %4 mm）：手指所需扭矩超过其能力</translation>
    </message>
    <message>
        <source>the servo cannot hold the fingers at Δθ_A = %1 rad: force margin %2 &lt; 1</source>
        <translation>舵机在 Δθ_A = %1 rad 处无法保持手指：力裕度 %2 &lt; 1</translation>
    </message>
    <message>
        <source>servo %1: voltage must be in [%2, %3] V, got %4</source>
        <translation>舵机 %1：电压必须在 [%2, %3] V 内，实际为 %4</translation>
    </message>
    <message>
        <source>servo model must be one of %1, got &quot;%2&quot;</source>
        <translation>舵机型号必须是 %1 之一，实际为“%2”</translation>
    </message>
    <message>
        <source>ΔL = %1 m is not below 2·R_A = %2 m: no lever stroke pulls that far</source>
        <translation>ΔL = %1 m 不小于 2·R_A = %2 m：杠杆行程拉不了这么远</translation>
    </message>
    <message>
        <source>R_A = %1 m reaches past the pulley (|O_B| − R_B = %2 m): the closed form does not cover it</source>
        <translation>R_A = %1 m 越过了滑轮（|O_B| − R_B = %2 m）：闭式解不适用</translation>
    </message>
    <message>
        <source>Δθ_A* = %1 rad exceeds max_stroke = %2 rad</source>
        <translation>Δθ_A* = %1 rad 超过 max_stroke = %2 rad</translation>
    </message>
    <message>
        <source>θ_A0* = %1 rad lies outside [θ_min, θ_max] = [%2, %3] rad: the optimum is on %4</source>
        <translation>θ_A0* = %1 rad 在 [θ_min, θ_max] = [%2, %3] rad 之外：最优点位于 %4</translation>
    </message>
    <message>
        <source>the exit point of the tangent configuration, θ_B* = %1 rad, lies outside [−π/2, 0]</source>
        <translation>切线构型的出线点 θ_B* = %1 rad 在 [−π/2, 0] 之外</translation>
    </message>
    <message>
        <source>at the tangent configuration the tip comes within %1 m of the pulley rim (min_clearance %2 m)</source>
        <translation>切线构型下杠杆末端距滑轮边缘仅 %1 m（min_clearance %2 m）</translation>
    </message>
    <message>
        <source>the stroke from θ_A0* = %1 rad is infeasible: %2</source>
        <translation>从 θ_A0* = %1 rad 起的行程不可行：%2</translation>
    </message>
    <message>
        <source>the exact stroke from θ_A0* = %1 rad differs from the closed form by %2</source>
        <translation>从 θ_A0* = %1 rad 起的精确行程与闭式解相差 %2</translation>
    </message>
    <message>
        <source>%1 range: need finite lower &lt; upper, got %2:%3 m</source>
        <translation>%1 范围：需要有限的下限 &lt; 上限，实际为 %2:%3 m</translation>
    </message>
    <message>
        <source>%1 range: %2 must stay &gt; 0 m, got lower %3 m</source>
        <translation>%1 范围：%2 必须保持 &gt; 0 m，下限为 %3 m</translation>
    </message>
    <message>
        <source>%1 range: must stay within ±%2 m, got %3:%4 m</source>
        <translation>%1 范围：必须在 ±%2 m 以内，实际为 %3:%4 m</translation>
    </message>
    <message>
        <source>%1 size: must be in [2, %2] cells, got %3</source>
        <translation>%1 尺寸：必须在 [2, %2] 个单元之间，实际为 %3</translation>
    </message>
    <message>
        <source>y: must be another variable than x, both are %1</source>
        <translation>y：必须是与 x 不同的变量，两者都是 %1</translation>
    </message>
    <message>
        <source>candidates: must be in [%1, %2], got %3</source>
        <translation>candidates：必须在 [%1, %2] 之间，实际为 %3</translation>
    </message>
    <message>
        <source>threads: must be in [0, %1] (0: all cores), got %2</source>
        <translation>threads：必须在 [0, %1] 之间（0：所有核心），实际为 %2</translation>
    </message>
    <message>
        <source>objective: unknown value %1 (one of %2)</source>
        <translation>objective：未知值 %1（可选：%2）</translation>
    </message>
    <message>
        <source>min_force_margin: must be a number or −∞ (none), got %1</source>
        <translation>min_force_margin：必须是数字或 −∞（无），实际为 %1</translation>
    </message>
    <message>
        <source>points: must be in [2, 200], got %1</source>
        <translation>points：必须在 [2, 200] 内，实际为 %1</translation>
    </message>
    <message>
        <source>cancelled after %1 runs, %2 points</source>
        <translation>%1 次运行后已取消，%2 个点</translation>
    </message>
    <message>
        <source>no design within the bounds closes the finger under the constraints</source>
        <translation>在边界和约束内没有能使手指闭合的设计</translation>
    </message>
    <message>
        <source>the force-margin optimum does not close the finger</source>
        <translation>力裕度最优设计无法使手指闭合</translation>
    </message>
    <message>
        <source>%1 points from %2 runs (%3 evaluations)</source>
        <translation>%1 个点，来自 %2 次运行（%3 次评估）</translation>
    </message>
    <message>
        <source>tolerance: must be in (0, %1] mm, got %2 mm</source>
        <translation>tolerance：必须在 (0, %1] mm 之间，实际为 %2 mm</translation>
    </message>
    <message>
        <source>samples: must be in [1, %1], got %2</source>
        <translation>samples：必须在 [1, %1] 之间，实际为 %2</translation>
    </message>
    <message>
        <source>band_points: must be 0 or in [2, %1], got %2</source>
        <translation>band_points：必须为 0 或在 [2, %1] 之间，实际为 %2</translation>
    </message>
    <message>
        <source>theta_a0: must be a finite angle, got %1</source>
        <translation>theta_a0：必须是有限角度，实际为 %1</translation>
    </message>
    <message>
        <source>design: no feasible stroke to hold the tolerances against (%1)</source>
        <translation>design：没有可行行程可用于计算公差（%1）</translation>
    </message>
    <message>
        <source>theta_a0: the nominal stroke from %1 rad is infeasible (%2)</source>
        <translation>theta_a0：从 %1 rad 开始的名义行程不可行（%2）</translation>
    </message>
    <message>
        <source>Optimum: Δθ_A* = 2·asin(ΔL/2R_A) = %1</source>
        <translation>最优：Δθ_A* = 2·asin(ΔL/2R_A) = %1</translation>
    </message>
    <message>
        <source>cos φ* %1 at both ends: depends on R_A only</source>
        <translation>两端 cos φ* %1：只取决于 R_A</translation>
    </message>
    <message>
        <source>Optimum on a bound: start-angle range</source>
        <translation>最优点在边界上：起始角范围</translation>
    </message>
    <message>
        <source>θ_A0* %1 is below θ_min %2</source>
        <translation>θ_A0* %1 低于 θ_min %2</translation>
    </message>
    <message>
        <source>θ_A0* %1 is above θ_max %2</source>
        <translation>θ_A0* %1 高于 θ_max %2</translation>
    </message>
    <message>
        <source>Optimum on a bound: exit point θ_B</source>
        <translation>最优点在边界上：出线点 θ_B</translation>
    </message>
    <message>
        <source>θ_B* %1 is outside %2 … %3</source>
        <translation>θ_B* %1 在 %2 … %3 之外</translation>
    </message>
    <message>
        <source>θ_B leaves %1 … %2 during the stroke</source>
        <translation>行程中 θ_B 离开 %1 … %2</translation>
    </message>
    <message>
        <source>Optimum on a bound: clearance</source>
        <translation>最优点在边界上：间隙</translation>
    </message>
    <message>
        <source>tip %1 from the rim, needs more than %2</source>
        <translation>末端距边缘 %1，需要大于 %2</translation>
    </message>
    <message>
        <source>Optimum on a bound: max stroke</source>
        <translation>最优点在边界上：最大行程</translation>
    </message>
    <message>
        <source>Δθ_A* %1 exceeds %2</source>
        <translation>Δθ_A* %1 超过 %2</translation>
    </message>
    <message>
        <source>No optimum: ΔL is not below 2·R_A</source>
        <translation>无最优：ΔL 不小于 2·R_A</translation>
    </message>
    <message>
        <source>ΔL %1, 2·R_A %2</source>
        <translation>ΔL %1，2·R_A %2</translation>
    </message>
    <message>
        <source>No closed form: the lever reaches</source>
        <translation>无闭式解：杠杆越过了</translation>
    </message>
    <message>
        <source>past the pulley; the sweep&apos;s optimum stands</source>
        <translation>滑轮；以扫描的最优点为准</translation>
    </message>
    <message>
        <source>No closed-form optimum</source>
        <translation>无闭式最优解</translation>
    </message>
    <message>
        <source>for this design (see the stroke)</source>
        <translation>适用于此设计（见行程）</translation>
    </message>
    <message>
        <source>a dextra-design parameter set</source>
        <translation>一组 dextra-design 参数</translation>
    </message>
    <message>
        <source>a design file</source>
        <translation>设计文件</translation>
    </message>
    <message>
        <source>%1: %2 bytes is too large for %3 (limit %4)</source>
        <translation>%1：%2 字节，对%3而言过大（上限 %4）</translation>
    </message>
    <message>
        <source>the file must hold one JSON object (%1)</source>
        <translation>文件必须包含一个 JSON 对象（%1）</translation>
    </message>
    <message>
        <source>theta_a0: must be finite</source>
        <translation>theta_a0：必须为有限值</translation>
    </message>
    <message>
        <source>no feasible start angle: %1</source>
        <translation>没有可行的起始角：%1</translation>
    </message>
    <message>
        <source>an annotations file</source>
        <translation>注释文件</translation>
    </message>
    <message>
        <source>the capture is not open</source>
        <translation>抓包文件未打开</translation>
    </message>
    <message>
        <source>%1: not a Play latency log</source>
        <translation>%1：不是 Play 延迟日志</translation>
    </message>
    <message>
        <source>%1: not a speed test table</source>
        <translation>%1：不是速度测试结果表</translation>
    </message>
    <message>
        <source>%1: cannot write the latency log (%2)</source>
        <translation>%1：无法写入延迟日志（%2）</translation>
    </message>
    <message>
        <source>latency log: not open</source>
        <translation>延迟日志：未打开</translation>
    </message>
    <message>
        <source>a servo backup</source>
        <translation>舵机备份</translation>
    </message>
</context>
<context>
    <name>dextra::AboutDialog</name>
    <message>
        <source>About Dextra Studio</source>
        <translation>关于 Dextra Studio</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Dextra Studio %1&lt;/h2&gt;&lt;p&gt;Design, control and play with the Dextra tendon-driven robotic hand. The kinematics and the simulation-optimisation framework follow the Dextra paper (IEEE RO-MAN 2024, Sec. III-B).&lt;/p&gt;&lt;p&gt;Dextra Studio is free software under the GNU General Public License, version 3 or later.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Dextra Studio %1&lt;/h2&gt;&lt;p&gt;设计、控制肌腱驱动的 Dextra 机械手并与之游戏。运动学和仿真优化框架依据 Dextra 论文（IEEE RO-MAN 2024，第 III-B 节）。&lt;/p&gt;&lt;p&gt;Dextra Studio 是自由软件，依据 GNU 通用公共许可证第 3 版或更高版本发布。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Libraries</source>
        <translation>程序库</translation>
    </message>
    <message>
        <source>built with</source>
        <translation>编译时版本</translation>
    </message>
    <message>
        <source>GNU LGPL 3.0</source>
        <translation>GNU LGPL 3.0</translation>
    </message>
    <message>
        <source>Mozilla Public License 2.0</source>
        <translation>Mozilla Public License 2.0</translation>
    </message>
    <message>
        <source>GNU LGPL 2.1 or later (parts MIT)</source>
        <translation>GNU LGPL 2.1 或更高版本（部分为 MIT）</translation>
    </message>
    <message>
        <source>GNU GPL 2.0 or later</source>
        <translation>GNU GPL 2.0 或更高版本</translation>
    </message>
</context>
<context>
    <name>dextra::AnalysisPlots</name>
    <message>
        <source>cos φ threshold line of the Fig. 5 plot</source>
        <translation>图 5 曲线中的 cos φ 阈值线</translation>
    </message>
    <message>
        <source>Pulling efficiency along the stroke (Fig. 5)</source>
        <translation>沿行程的拉动效率（图 5）</translation>
    </message>
    <message>
        <source>candidates (θ_A0 ↑ blue → orange)</source>
        <translation>候选（θ_A0 ↑ 蓝 → 橙）</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>current</source>
        <translation>当前</translation>
    </message>
    <message>
        <source>optimum</source>
        <translation>最优</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>阈值</translation>
    </message>
    <message>
        <source>Cost J over the start angle</source>
        <translation>代价 J 随起始角的变化</translation>
    </message>
    <message>
        <source>J</source>
        <translation>J</translation>
    </message>
    <message>
        <source>Stroke Δθ_A over the start angle</source>
        <translation>行程 Δθ_A 随起始角的变化</translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation>Δθ_A</translation>
    </message>
    <message>
        <source>Threshold cos φ</source>
        <translation>阈值 cos φ</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>Δθ_A from the start (%1)</source>
        <translation>自起点的 Δθ_A（%1）</translation>
    </message>
    <message>
        <source>cos φ</source>
        <translation>cos φ</translation>
    </message>
    <message>
        <source>θ_A0 (%1)</source>
        <translation>θ_A0（%1）</translation>
    </message>
    <message>
        <source>Δθ_A (%1)</source>
        <translation>Δθ_A（%1）</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <source>No feasible start angle: %1</source>
        <translation>没有可行的起始角：%1</translation>
    </message>
    <message>
        <source>Nothing to plot. %1</source>
        <translation>没有可绘制的内容。%1</translation>
    </message>
    <message>
        <source>printing tolerance, min – max</source>
        <translation>打印公差，最小 – 最大</translation>
    </message>
    <message>
        <source>printing tolerance, 5–95 %</source>
        <translation>打印公差，5–95 %</translation>
    </message>
</context>
<context>
    <name>dextra::BackgroundJobBase</name>
    <message>
        <source>an unexpected error ended the background task</source>
        <translation>后台任务因意外错误而终止</translation>
    </message>
</context>
<context>
    <name>dextra::BackupPanel</name>
    <message>
        <source>Back up…</source>
        <translation>备份…</translation>
    </message>
    <message>
        <source>Save every register of every servo found (IDs 0…%1) to a file</source>
        <translation>将找到的每个舵机（ID 0…%1）的所有寄存器保存到文件</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <source>Compare with the servos</source>
        <translation>与舵机比较</translation>
    </message>
    <message>
        <source>Compare with a file…</source>
        <translation>与文件比较…</translation>
    </message>
    <message>
        <source>Restore selected…</source>
        <translation>恢复所选…</translation>
    </message>
    <message>
        <source>Write the ticked registers of the backup to the servos: torque off, then per register unlock, write, lock and read back; ID and baud changes last</source>
        <translation>将备份中勾选的寄存器写入舵机：先关闭扭矩，然后逐个寄存器解锁、写入、锁定并回读；ID 和波特率的更改放在最后</translation>
    </message>
    <message>
        <source>No backup loaded.</source>
        <translation>未加载备份。</translation>
    </message>
    <message>
        <source>servo</source>
        <translation>舵机</translation>
    </message>
    <message>
        <source>register</source>
        <translation>寄存器</translation>
    </message>
    <message>
        <source>address</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>area</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>backup</source>
        <translation>备份</translation>
    </message>
    <message>
        <source>compared</source>
        <translation>对比</translation>
    </message>
    <message>
        <source>Backup %1: %2, servos %3</source>
        <translation>备份 %1：%2，舵机 %3</translation>
    </message>
    <message>
        <source>Back up the servos</source>
        <translation>备份舵机</translation>
    </message>
    <message>
        <source>Servo backups (*.json)</source>
        <translation>舵机备份 (*.json)</translation>
    </message>
    <message>
        <source>Reading every register…</source>
        <translation>正在读取所有寄存器…</translation>
    </message>
    <message>
        <source>Backup failed: %1</source>
        <translation>备份失败：%1</translation>
    </message>
    <message>
        <source>Backed up servos %1 to %2.</source>
        <translation>已将舵机 %1 备份到 %2。</translation>
    </message>
    <message>
        <source>Open a servo backup</source>
        <translation>打开舵机备份</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>已打开 %1。</translation>
    </message>
    <message>
        <source>Compare with a servo backup</source>
        <translation>与舵机备份比较</translation>
    </message>
    <message>
        <source>Comparing with the servos failed: %1</source>
        <translation>与舵机比较失败：%1</translation>
    </message>
    <message>
        <source>the servos</source>
        <translation>舵机</translation>
    </message>
    <message>
        <source>Not restored: read-only, the servo&apos;s state (torque, goal, lock) or absent on one side</source>
        <translation>不恢复：只读、舵机状态（扭矩、目标、锁）或在一侧不存在</translation>
    </message>
    <message>
        <source>EEPROM</source>
        <translation>EEPROM</translation>
    </message>
    <message>
        <source>RAM</source>
        <translation>RAM</translation>
    </message>
    <message>
        <source>The backup and %1 hold the same configuration.</source>
        <translation>备份与%1的配置相同。</translation>
    </message>
    <message>
        <source>Registers that differ between the backup and %1: %2.</source>
        <translation>备份与%1之间不同的寄存器：%2。</translation>
    </message>
    <message>
        <source>Tick the registers to restore first.</source>
        <translation>请先勾选要恢复的寄存器。</translation>
    </message>
    <message>
        <source>Restore registers</source>
        <translation>恢复寄存器</translation>
    </message>
    <message numerus="yes">
        <source>Write %n register(s) of the backup to the servos (IDs %1)?

Each servo&apos;s torque is switched off first; EEPROM registers are unlocked, written, locked and read back; ID and baud changes come last.</source>
        <translation>
            <numerusform>将备份中的 %n 个寄存器写入舵机（ID %1）？

每个舵机先关闭扭矩；EEPROM 寄存器依次解锁、写入、锁定并回读；ID 和波特率的更改放在最后。</numerusform>
        </translation>
    </message>
    <message>
        <source>Restoring…</source>
        <translation>正在恢复…</translation>
    </message>
</context>
<context>
    <name>dextra::BusMonitorPanel</name>
    <message>
        <source>Monitor the bus</source>
        <translation>监视总线</translation>
    </message>
    <message>
        <source>Show every frame on the hand&apos;s connection (off: nothing is recorded)</source>
        <translation>显示与机械手连接上的每一帧（关闭：不记录任何内容）</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>every ID</source>
        <translation>所有 ID</translation>
    </message>
    <message>
        <source>every instruction</source>
        <translation>所有指令</translation>
    </message>
    <message>
        <source>errors only</source>
        <translation>仅错误</translation>
    </message>
    <message>
        <source>Rejected bytes and replies with a status bit set</source>
        <translation>被丢弃的字节和置有状态位的应答</translation>
    </message>
    <message>
        <source>Capture…</source>
        <translation>抓包…</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>time (µs)</source>
        <translation>时间（µs）</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>方向</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>指令</translation>
    </message>
    <message>
        <source>decoded</source>
        <translation>解码</translation>
    </message>
    <message>
        <source>bytes</source>
        <translation>字节</translation>
    </message>
    <message>
        <source>checksum</source>
        <translation>校验和</translation>
    </message>
    <message>
        <source>round trip (µs)</source>
        <translation>往返时间（µs）</translation>
    </message>
    <message>
        <source>sent by</source>
        <translation>发送方</translation>
    </message>
    <message>
        <source>hex bytes, e.g. FC 08 (READ: the length)</source>
        <translation>十六进制字节，例如 FC 08（READ：长度）</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>发送</translation>
    </message>
    <message>
        <source>One request through the bus&apos;s own path: the soft limits apply</source>
        <translation>经由总线自身路径发送一个请求：软限位有效</translation>
    </message>
    <message>
        <source>Packet</source>
        <translation>数据包</translation>
    </message>
    <message>
        <source>address</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>reply</source>
        <translation>应答</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>已丢弃：%1</translation>
    </message>
    <message>
        <source>%1 frames seen, %2 dropped from the ring</source>
        <translation>已见 %1 帧，环形缓冲区丢弃 %2 帧</translation>
    </message>
    <message>
        <source>Capture stopped.</source>
        <translation>抓包已停止。</translation>
    </message>
    <message>
        <source>Capture the bus to</source>
        <translation>总线抓包保存到</translation>
    </message>
    <message>
        <source>Bus captures (*.capture)</source>
        <translation>总线抓包（*.capture）</translation>
    </message>
    <message>
        <source>Stop capture</source>
        <translation>停止抓包</translation>
    </message>
    <message>
        <source>Capturing every frame to %1.</source>
        <translation>正在将每一帧抓包到 %1。</translation>
    </message>
    <message>
        <source>Packet data: &apos;%1&apos; is not hex bytes</source>
        <translation>数据包数据：&apos;%1&apos; 不是十六进制字节</translation>
    </message>
    <message>
        <source>Packet data: a write needs at least one byte</source>
        <translation>数据包数据：写入至少需要一个字节</translation>
    </message>
    <message>
        <source>Packet data: READ takes one byte, the length (1–%1)</source>
        <translation>数据包数据：READ 需要一个字节，即长度（1–%1）</translation>
    </message>
    <message>
        <source>%1 to servo %2 sent.</source>
        <translation>%1 已发送到舵机 %2。</translation>
    </message>
</context>
<context>
    <name>dextra::BusSession</name>
    <message>
        <source>Not connected to the hand.</source>
        <translation>未连接到机械手。</translation>
    </message>
    <message>
        <source>Disconnected; torque switched off.</source>
        <translation>已断开连接；扭矩已关闭。</translation>
    </message>
    <message>
        <source>The link failed during the scan.</source>
        <translation>扫描期间连接失败。</translation>
    </message>
    <message>
        <source>Not connected: nothing to stop.</source>
        <translation>未连接：没有可停止的对象。</translation>
    </message>
    <message>
        <source>Emergency stop: torque off on every servo.</source>
        <translation>急停：所有舵机的扭矩已关闭。</translation>
    </message>
    <message>
        <source>The link failed while logging: %1</source>
        <translation>记录期间连接失败：%1</translation>
    </message>
    <message>
        <source>Servo %1 is now ID %2.</source>
        <translation>舵机 %1 的 ID 现为 %2。</translation>
    </message>
    <message>
        <source>Servo %1: the present position is now 2048.</source>
        <translation>舵机 %1：当前位置现为 2048。</translation>
    </message>
    <message>
        <source>Speed test: %1</source>
        <translation>速度测试：%1</translation>
    </message>
    <message>
        <source>Scanning IDs %1–%2 at %3 baud…</source>
        <translation>正在以 %3 波特扫描 ID %1–%2…</translation>
    </message>
    <message>
        <source>Scan across baud rates cancelled.</source>
        <translation>跨波特率扫描已取消。</translation>
    </message>
    <message>
        <source>ID %1 at %2</source>
        <translation>ID %1 @ %2</translation>
    </message>
    <message>
        <source>Servos answer at different baud rates (%1); staying at %2 baud. Set them to one rate in the control table (register 6) to use them together.</source>
        <translation>舵机以不同的波特率应答（%1）；保持 %2 波特。如需同时使用，请在控制表（寄存器 6）中将它们设为同一波特率。</translation>
    </message>
    <message>
        <source>Servo %1 now talks at %2 baud and the link followed. Servos still at the old rate no longer answer until they are changed too (or scan with every baud rate).</source>
        <translation>舵机 %1 现在以 %2 波特通信，连接已随之切换。仍使用旧波特率的舵机将不再应答，直到它们也被更改（或用所有波特率扫描）。</translation>
    </message>
    <message>
        <source>Torque is off on servo %1: goal %2 was written but nothing moves, and switching torque on holds the present position. Switch torque on, then send the goal again.</source>
        <translation>舵机 %1 的扭矩已关闭：目标 %2 已写入，但不会运动；打开扭矩时会保持当前位置。请先打开扭矩，再重新发送目标。</translation>
    </message>
    <message>
        <source>Servo %1: no intact position in the reply.</source>
        <translation>舵机 %1：应答中没有完整的位置。</translation>
    </message>
    <message>
        <source>The link failed while reading the servos&apos; health: %1</source>
        <translation>读取舵机健康状态时连接失败：%1</translation>
    </message>
    <message>
        <source>The link failed while the guard acted.</source>
        <translation>保护机制动作时连接中断。</translation>
    </message>
</context>
<context>
    <name>dextra::CalibrationPanel</name>
    <message>
        <source>Motor %1</source>
        <translation>电机 %1</translation>
    </message>
    <message>
        <source>Record extension</source>
        <translation>记录伸展位置</translation>
    </message>
    <message>
        <source>Record flexion</source>
        <translation>记录屈曲位置</translation>
    </message>
    <message>
        <source>Build calibration</source>
        <translation>生成校准</translation>
    </message>
    <message>
        <source>Jog the finger to full extension first</source>
        <translation>请先将手指点动到完全伸展</translation>
    </message>
    <message>
        <source>Jog the finger onto the palm first</source>
        <translation>请先将手指点动到贴住手掌</translation>
    </message>
    <message>
        <source>Lever angle θ_A at the recorded extension (the reference pose)</source>
        <translation>所记录伸展位置处的杠杆角 θ_A（参考姿态）</translation>
    </message>
    <message>
        <source>θ_A at extension</source>
        <translation>伸展时的 θ_A</translation>
    </message>
    <message>
        <source>Apply design</source>
        <translation>应用设计</translation>
    </message>
    <message>
        <source>Drive both motors to θ_A0 (extension), then use Flexion for θ_A0 + Δθ_A + over-flex</source>
        <translation>将两个电机驱动到 θ_A0（伸展），之后用“屈曲”运动到 θ_A0 + Δθ_A + 过屈曲量</translation>
    </message>
    <message>
        <source>Over-flex</source>
        <translation>过屈曲量</translation>
    </message>
    <message>
        <source>1. Give each servo its ID and run the midpoint calibration (Control table tab), one servo on the bus at a time. 2. Jog to extension and record, jog to flexion and record. 3. Build: the direction and soft limits follow. 4. Apply the design.</source>
        <translation>1. 为每个舵机设置 ID 并执行中点校准（“控制表”选项卡），总线上每次只连接一个舵机。2. 点动到伸展位置并记录，点动到屈曲位置并记录。3. 生成：方向和软限位随之确定。4. 应用设计。</translation>
    </message>
    <message>
        <source>No position from motor %1 yet.</source>
        <translation>尚未收到电机 %1 的位置。</translation>
    </message>
    <message>
        <source>Motor %1: record extension and flexion first.</source>
        <translation>电机 %1：请先记录伸展和屈曲位置。</translation>
    </message>
    <message>
        <source>Motor %1: %2</source>
        <translation>电机 %1：%2</translation>
    </message>
    <message>
        <source>Motor %1 calibrated: direction %2, soft limits %3…%4.</source>
        <translation>电机 %1 已校准：方向 %2，软限位 %3…%4。</translation>
    </message>
    <message>
        <source>No feasible design stroke to apply.</source>
        <translation>没有可应用的可行设计行程。</translation>
    </message>
    <message>
        <source>Apply design refused: %1</source>
        <translation>应用设计被拒绝：%1</translation>
    </message>
    <message>
        <source>Driving to the design&apos;s extension θ_A0 = %1°.</source>
        <translation>正在运动到设计的伸展位置 θ_A0 = %1°。</translation>
    </message>
    <message>
        <source>extension %1, flexion %2</source>
        <translation>伸展 %1，屈曲 %2</translation>
    </message>
    <message>
        <source>ID %1: step %2 ↔ θ_A %3°, direction %4, limits %5…%6</source>
        <translation>ID %1：%2 步 ↔ θ_A %3°，方向 %4，限位 %5…%6</translation>
    </message>
</context>
<context>
    <name>dextra::CalibrationWizard</name>
    <message>
        <source>1. Servo IDs, one servo at a time</source>
        <translation>1. 舵机 ID，每次一个舵机</translation>
    </message>
    <message>
        <source>Connect only one servo to the bus (unplug the other), then Scan. Give the servo found the ID of the motor it drives. Then connect the other servo alone and repeat. Two servos with the same ID answer on top of each other, so an ID that already answers is refused.</source>
        <translation>总线上只连接一个舵机（拔下另一个），然后点击“扫描”。为找到的舵机设置其所驱动电机的 ID。然后单独连接另一个舵机并重复此步骤。两个 ID 相同的舵机会同时应答、相互干扰，因此已有应答的 ID 会被拒绝。</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <source>The IDs are right already: skip this step</source>
        <translation>ID 已正确：跳过此步骤</translation>
    </message>
    <message>
        <source>Servo found</source>
        <translation>找到的舵机</translation>
    </message>
    <message>
        <source>Make it motor %1 (ID %2)</source>
        <translation>设为电机 %1（ID %2）</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4)</source>
        <translation>ID %1（型号 %2，固件 %3.%4）</translation>
    </message>
    <message>
        <source>Scanning IDs 0–253…</source>
        <translation>正在扫描 ID 0–253…</translation>
    </message>
    <message>
        <source>Not scanned yet.</source>
        <translation>尚未扫描。</translation>
    </message>
    <message>
        <source>No servo answered. Check power, wiring and baud rate.</source>
        <translation>没有舵机应答。请检查电源、接线和波特率。</translation>
    </message>
    <message>
        <source>Found: %1</source>
        <translation>找到：%1</translation>
    </message>
    <message>
        <source>More than one servo answers: for an ID change, leave only one on the bus.</source>
        <translation>有多个舵机应答：修改 ID 时，总线上只能保留一个舵机。</translation>
    </message>
    <message>
        <source>✓ ID %1 answers</source>
        <translation>✓ ID %1 有应答</translation>
    </message>
    <message>
        <source>ID %1 not seen yet</source>
        <translation>尚未检测到 ID %1</translation>
    </message>
    <message>
        <source>2. Mid-point calibration</source>
        <translation>2. 中点校准</translation>
    </message>
    <message>
        <source>Per servo: switch its torque off, move the lever by hand to the middle of its travel (finger half flexed) and hold it still, then Set mid-point: that position becomes step 2048, so the travel stays clear of the encoder&apos;s 0/4095 wrap.</source>
        <translation>逐个舵机操作：关闭其扭矩，用手将杠杆移动到行程中间（手指半屈曲）并保持静止，然后点击“设置中点”：该位置即成为 2048 步，从而使运动范围避开编码器的 0/4095 回绕点。</translation>
    </message>
    <message>
        <source>Torque off</source>
        <translation>关闭扭矩</translation>
    </message>
    <message>
        <source>Lever at mid: set mid-point</source>
        <translation>杠杆居中：设置中点</translation>
    </message>
    <message>
        <source>Motor %1 (ID %2)</source>
        <translation>电机 %1（ID %2）</translation>
    </message>
    <message>
        <source>The servos are centred already: skip this step</source>
        <translation>舵机已居中：跳过此步骤</translation>
    </message>
    <message>
        <source>position %1</source>
        <translation>位置 %1</translation>
    </message>
    <message>
        <source>✓ centred</source>
        <translation>✓ 已居中</translation>
    </message>
    <message>
        <source>3. Motor %1 (ID %2): extension and flexion</source>
        <translation>3. 电机 %1（ID %2）：伸展与屈曲</translation>
    </message>
    <message>
        <source>Switch torque on and jog until the finger is fully extended, Record extension; jog until it lies on the palm, Record flexion. With torque off you can move the lever by hand instead. Goals outside the present soft limits are refused; Next switches this motor&apos;s torque off.</source>
        <translation>打开扭矩并点动，直到手指完全伸展，点击“记录伸展位置”；点动到手指贴住手掌，点击“记录屈曲位置”。也可以关闭扭矩，改为用手移动杠杆。超出当前软限位的目标会被拒绝；点击“下一步”会关闭此电机的扭矩。</translation>
    </message>
    <message>
        <source>Torque on</source>
        <translation>打开扭矩</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <source>Record extension</source>
        <translation>记录伸展位置</translation>
    </message>
    <message>
        <source>Record flexion</source>
        <translation>记录屈曲位置</translation>
    </message>
    <message>
        <source>Position %1</source>
        <translation>位置 %1</translation>
    </message>
    <message>
        <source>Switch torque on to jog</source>
        <translation>打开扭矩后才能点动</translation>
    </message>
    <message>
        <source>extension %1 · flexion %2</source>
        <translation>伸展 %1 · 屈曲 %2</translation>
    </message>
    <message>
        <source>Position %1 is outside the present soft limits %2…%3 (the old calibration): jogs there are refused. Move the lever by hand with torque off and record.</source>
        <translation>位置 %1 超出当前软限位 %2…%3（旧校准）：向该处的点动会被拒绝。请关闭扭矩，用手移动杠杆后再记录。</translation>
    </message>
    <message>
        <source>Present soft limits (until the new calibration is saved): %1…%2</source>
        <translation>当前软限位（保存新校准之前有效）：%1…%2</translation>
    </message>
    <message>
        <source>4. Direction and reference pose</source>
        <translation>4. 方向与参考姿态</translation>
    </message>
    <message>
        <source>θ_A grows during flexion, so the direction is the sign of flexion − extension. Give the lever angle θ_A at the recorded extension (default: the design&apos;s θ_A0). The soft limits are the recorded travel plus a 20-step margin.</source>
        <translation>θ_A 在屈曲过程中增大，因此方向取“屈曲 − 伸展”的符号。请输入所记录伸展位置处的杠杆角 θ_A（默认：设计的 θ_A0）。软限位为所记录的运动范围加上 20 步余量。</translation>
    </message>
    <message>
        <source>θ_A at extension</source>
        <translation>伸展时的 θ_A</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝：%1</translation>
    </message>
    <message>
        <source>Recorded: extension %1, flexion %2
Direction: %3 (steps %4 during flexion)
Soft limits: %5…%6
θ_A = %7° %8 (step − %9) · 360°/4096
θ_A at flexion: %10°, travel %11°</source>
        <translation>已记录：伸展 %1，屈曲 %2
方向：%3（屈曲时步数%4）
软限位：%5…%6
θ_A = %7° %8 (步数 − %9) · 360°/4096
屈曲时的 θ_A：%10°，运动范围 %11°</translation>
    </message>
    <message>
        <source>grow</source>
        <translation>增大</translation>
    </message>
    <message>
        <source>fall</source>
        <translation>减小</translation>
    </message>
    <message>
        <source>5. Save and apply the design</source>
        <translation>5. 保存并应用设计</translation>
    </message>
    <message>
        <source>Save writes both calibrations into the design file&apos;s motors section (one step Edit ▸ Undo reverts) and makes their soft limits active. Then, optionally, drive to the design&apos;s θ_A0 and flex to θ_A0 + Δθ_A + over-flex. Finish saves too.</source>
        <translation>点击“保存到设计”会将两份校准写入设计文件的 motors 部分（执行一次“编辑 ▸ 撤销”即可还原），并启用其软限位。之后可选择运动到设计的 θ_A0，并屈曲到 θ_A0 + Δθ_A + 过屈曲量。点击“完成”同样会保存。</translation>
    </message>
    <message>
        <source>Save into the design</source>
        <translation>保存到设计</translation>
    </message>
    <message>
        <source>Drive to θ_A0</source>
        <translation>运动到 θ_A0</translation>
    </message>
    <message>
        <source>Flex to θ_A0 + Δθ_A + over-flex</source>
        <translation>屈曲到 θ_A0 + Δθ_A + 过屈曲量</translation>
    </message>
    <message>
        <source>Over-flex</source>
        <translation>过屈曲量</translation>
    </message>
    <message>
        <source>Apply design (optional)</source>
        <translation>应用设计（可选）</translation>
    </message>
    <message>
        <source>✓ Saved into the design; the new soft limits are active.</source>
        <translation>✓ 已保存到设计；新的软限位已生效。</translation>
    </message>
    <message>
        <source>Not saved yet.</source>
        <translation>尚未保存。</translation>
    </message>
    <message>
        <source>The design: θ_A0 = %1°, Δθ_A = %2°.</source>
        <translation>设计：θ_A0 = %1°，Δθ_A = %2°。</translation>
    </message>
    <message>
        <source>The design has no feasible stroke to apply.</source>
        <translation>该设计没有可应用的可行行程。</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>急停 (Esc)</translation>
    </message>
    <message>
        <source>Calibration wizard</source>
        <translation>校准向导</translation>
    </message>
    <message>
        <source>Torque off on every servo; Resume in the Control workspace</source>
        <translation>关闭所有舵机的扭矩；在控制工作区中点击“恢复”</translation>
    </message>
    <message>
        <source>Emergency stop: switching torque off. Resume in the Control workspace to move again.</source>
        <translation>急停：正在关闭扭矩。如需再次运动，请在控制工作区中点击“恢复”。</translation>
    </message>
    <message>
        <source>record extension and flexion first</source>
        <translation>请先记录伸展和屈曲位置</translation>
    </message>
    <message>
        <source>Servo %1 has that ID already.</source>
        <translation>舵机 %1 已经是该 ID。</translation>
    </message>
    <message>
        <source>Changing servo %1 to ID %2…</source>
        <translation>正在将舵机 %1 的 ID 改为 %2…</translation>
    </message>
    <message>
        <source>Motor %1: torque off. Move the lever to the middle of its travel and hold it still.</source>
        <translation>电机 %1：扭矩已关闭。请将杠杆移动到行程中间并保持静止。</translation>
    </message>
    <message>
        <source>Motor %1: mid-point calibration…</source>
        <translation>电机 %1：正在进行中点校准…</translation>
    </message>
    <message>
        <source>No position from motor %1 yet.</source>
        <translation>尚未收到电机 %1 的位置。</translation>
    </message>
    <message>
        <source>Motor %1: flexion recorded at step %2.</source>
        <translation>电机 %1：已在 %2 步处记录屈曲位置。</translation>
    </message>
    <message>
        <source>Motor %1: extension recorded at step %2.</source>
        <translation>电机 %1：已在 %2 步处记录伸展位置。</translation>
    </message>
    <message>
        <source>Nothing to save: %1</source>
        <translation>没有可保存的内容：%1</translation>
    </message>
    <message>
        <source>Calibration saved into the design: motor 1 limits %1…%2, motor 2 limits %3…%4.</source>
        <translation>校准已保存到设计：电机 1 限位 %1…%2，电机 2 限位 %3…%4。</translation>
    </message>
    <message>
        <source>Apply design refused: %1</source>
        <translation>应用设计被拒绝：%1</translation>
    </message>
    <message>
        <source>Driving to θ_A0 = %1°: goals %2, %3.</source>
        <translation>正在运动到 θ_A0 = %1°：目标 %2、%3。</translation>
    </message>
    <message>
        <source>Not connected%1. The bus steps are disabled; reconnect in the Control workspace (what was recorded is kept).</source>
        <translation>未连接%1。需要总线的步骤已禁用；请在控制工作区中重新连接（已记录的内容会保留）。</translation>
    </message>
    <message>
        <source>Connected to the hand.</source>
        <translation>已连接到机械手。</translation>
    </message>
    <message>
        <source>Switches this servo&apos;s torque off (or on again); the label says what a click does</source>
        <translation>关闭（或重新打开）此舵机的扭矩；按钮文字表示单击后的操作</translation>
    </message>
    <message>
        <source> · torque on</source>
        <translation> · 扭矩开</translation>
    </message>
    <message>
        <source> · torque off</source>
        <translation> · 扭矩关</translation>
    </message>
    <message>
        <source>Flexing to θ_A0 + Δθ_A + %1°: goals %2, %3.</source>
        <translation>屈曲到 θ_A0 + Δθ_A + %1°：目标 %2、%3。</translation>
    </message>
    <message>
        <source>The recorded travel %1° is shorter than the design&apos;s stroke plus over-flex (%2° + %3° = %4°): Apply design will be refused (%5). Jog further onto the palm and record flexion again, or lower the over-flex on the last page.</source>
        <translation>记录的行程 %1° 小于设计行程加过屈曲（%2° + %3° = %4°）：“应用设计”将被拒绝（%5）。请继续点动到手掌上并重新记录屈曲，或在最后一页减小过屈曲。</translation>
    </message>
    <message>
        <source>Apply design will be refused: %1</source>
        <translation>“应用设计”将被拒绝：%1</translation>
    </message>
</context>
<context>
    <name>dextra::ComparePanel</name>
    <message>
        <source>Pin current as reference</source>
        <translation>将当前设计固定为参考</translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation>清除参考</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>Current</source>
        <translation>当前</translation>
    </message>
    <message>
        <source>Current / reference</source>
        <translation>当前 / 参考</translation>
    </message>
    <message>
        <source>R_A</source>
        <translation>R_A</translation>
    </message>
    <message>
        <source>cos φ0</source>
        <translation>cos φ0</translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation>Δθ_A</translation>
    </message>
    <message>
        <source>J</source>
        <translation>J</translation>
    </message>
    <message>
        <source>Pin a design, then edit it: canvas ghost, dashed curves and this table compare.</source>
        <translation>先固定一个设计，再进行编辑：画布上的虚影、虚线曲线和此表格会进行对比。</translation>
    </message>
    <message>
        <source>%1 (difference)</source>
        <translation>%1（差值）</translation>
    </message>
    <message>
        <source>Ratios: current over reference, each at its optimal start angle.</source>
        <translation>比值：当前 / 参考，各自取其最优起始角。</translation>
    </message>
    <message>
        <source>at equal cos φ0 =</source>
        <translation>在相同 cos φ0 =</translation>
    </message>
    <message>
        <source>Compare both designs at the start angle where cos φ0 has this value (Table IV), instead of each at its optimal start angle</source>
        <translation>在 cos φ0 取此值的起始角处比较两个设计（表 IV），而不是各自在其最优起始角处比较</translation>
    </message>
    <message>
        <source>Ratios: current over reference, both where cos φ0 = %1 (θ_A0 %2 and %3).</source>
        <translation>比值：当前除以参考，两者均在 cos φ0 = %1 处（θ_A0 为 %2 和 %3）。</translation>
    </message>
    <message>
        <source>unreachable</source>
        <translation>无法达到</translation>
    </message>
    <message>
        <source>The current design never starts at cos φ0 = %1: %2</source>
        <translation>当前设计永远无法从 cos φ0 = %1 开始：%2</translation>
    </message>
    <message>
        <source>The reference never starts at cos φ0 = %1: %2</source>
        <translation>参考设计永远无法从 cos φ0 = %1 开始：%2</translation>
    </message>
</context>
<context>
    <name>dextra::ControlTablePanel</name>
    <message>
        <source>Read all</source>
        <translation>全部读取</translation>
    </message>
    <message>
        <source>Change ID</source>
        <translation>修改 ID</translation>
    </message>
    <message>
        <source>Midpoint calibration</source>
        <translation>中点校准</translation>
    </message>
    <message>
        <source>ID </source>
        <translation>ID </translation>
    </message>
    <message>
        <source>new ID </source>
        <translation>新 ID </translation>
    </message>
    <message>
        <source>Unlock, write the ID, lock at the new ID. Refused if the new ID already answers: have only this servo on the bus.</source>
        <translation>解锁、写入 ID，并在新 ID 下重新锁定。如果新 ID 已有应答则拒绝执行：请确保总线上只连接此舵机。</translation>
    </message>
    <message>
        <source>Torque off, wait until still, then the present position becomes 2048 (register 40 = 128).</source>
        <translation>关闭扭矩，等待静止，然后将当前位置设为 2048（寄存器 40 = 128）。</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>Register</source>
        <translation>寄存器</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>区域</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>范围</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>EEPROM</source>
        <translation>EEPROM</translation>
    </message>
    <message>
        <source>RAM</source>
        <translation>RAM</translation>
    </message>
    <message>
        <source>, read-only</source>
        <translation>，只读</translation>
    </message>
    <message>
        <source>EEPROM writes are done unlocked and locked again, only when the value differs, and are read back. Switch torque off before changing limits or the offset.</source>
        <translation>EEPROM 仅在数值不同时写入：先解锁、写入后重新锁定并回读校验。修改限位或偏移前请先关闭扭矩。</translation>
    </message>
</context>
<context>
    <name>dextra::ControlWorkspace</name>
    <message>
        <source>Stop recording</source>
        <translation>停止记录</translation>
    </message>
    <message>
        <source>Record CSV…</source>
        <translation>记录 CSV…</translation>
    </message>
    <message>
        <source>A serial port (the bus adapter), a dextra-sim pseudo-terminal, or the simulated hand</source>
        <translation>串口（总线适配器）、dextra-sim 伪终端或模拟机械手</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>急停 (Esc)</translation>
    </message>
    <message>
        <source>Torque off on every servo</source>
        <translation>关闭所有舵机的扭矩</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>恢复</translation>
    </message>
    <message>
        <source>Allow goals and torque again after an emergency stop</source>
        <translation>急停后重新允许目标位置和扭矩</translation>
    </message>
    <message>
        <source>Emergency stop cleared: switch torque on to move again.</source>
        <translation>急停已解除：打开扭矩即可再次运动。</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source> steps/s</source>
        <translation> 步/s</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>Register 41: 100 steps/s² per count; 0 = the servo&apos;s maximum</source>
        <translation>寄存器 41：每个计数值 100 步/s²；0 = 舵机的最大值</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n 步</numerusform>
        </translation>
    </message>
    <message>
        <source>Arrow keys: ←/→ jog the selected motor, ↑/↓ select motor 1/2</source>
        <translation>方向键：←/→ 点动所选电机，↑/↓ 选择电机 1/2</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>加速度</translation>
    </message>
    <message>
        <source>Arrow-key step</source>
        <translation>方向键步长</translation>
    </message>
    <message>
        <source>Rock</source>
        <translation>石头</translation>
    </message>
    <message>
        <source>Paper</source>
        <translation>布</translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation>剪刀</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Sync-read rate of both servos (applies when polling restarts)</source>
        <translation>两个舵机的同步读取频率（轮询重新开始时生效）</translation>
    </message>
    <message>
        <source>Pause plot</source>
        <translation>暂停曲线</translation>
    </message>
    <message>
        <source>Not connected. The simulated hand is the default port.</source>
        <translation>未连接。默认端口为模拟机械手。</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>频率</translation>
    </message>
    <message numerus="yes">
        <source>Speed test running on servo %1 (%n trial(s)); Esc stops it.</source>
        <translation>
            <numerusform>舵机 %1 正在进行速度测试（%n 次试验）；按 Esc 停止。</numerusform>
        </translation>
    </message>
    <message>
        <source>Live</source>
        <translation>实时</translation>
    </message>
    <message>
        <source>Speed test</source>
        <translation>速度测试</translation>
    </message>
    <message>
        <source>Control table</source>
        <translation>控制表</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>模拟机械手</translation>
    </message>
    <message>
        <source>Connecting to the simulated hand…</source>
        <translation>正在连接模拟机械手…</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>正在连接 %1…</translation>
    </message>
    <message>
        <source>Emergency stop: switching torque off…</source>
        <translation>急停：正在关闭扭矩…</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>Connected: %1. Scanning…</source>
        <translation>已连接：%1。正在扫描…</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4)</source>
        <translation>ID %1（型号 %2，固件 %3.%4）</translation>
    </message>
    <message>
        <source>Found %1.</source>
        <translation>找到：%1。</translation>
    </message>
    <message numerus="yes">
        <source> Calibrated ID(s) %1 did not answer.</source>
        <translation>
            <numerusform>已校准的 ID %1 未应答。</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording stopped.</source>
        <translation>记录已停止。</translation>
    </message>
    <message>
        <source>Record to CSV</source>
        <translation>记录到 CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Recording to %1 (flushed every 50 ms).</source>
        <translation>正在记录到 %1（每 50 ms 写入一次）。</translation>
    </message>
    <message>
        <source>timeouts %1 · checksum errors %2 · refused %3</source>
        <translation>超时 %1 · 校验和错误 %2 · 被拒绝 %3</translation>
    </message>
    <message>
        <source>every baud rate</source>
        <translation>所有波特率</translation>
    </message>
    <message>
        <source>Try all eight Feetech rates (1 M … 38400 baud), about 6 s, and stay at the one where the servos answer</source>
        <translation>依次尝试全部八种 Feetech 波特率（1 M … 38400 波特），约 6 s，并停留在舵机有应答的波特率上</translation>
    </message>
    <message>
        <source>IDs 0–253</source>
        <translation>ID 0–253</translation>
    </message>
    <message>
        <source>IDs 0–253 at any baud rate</source>
        <translation>ID 0–253（所有波特率）</translation>
    </message>
    <message>
        <source>Calibration wizard…</source>
        <translation>校准向导…</translation>
    </message>
    <message>
        <source>IDs, mid-point, extension and flexion, direction and limits, step by step</source>
        <translation>逐步设置 ID、中点、伸展与屈曲、方向和限位</translation>
    </message>
    <message>
        <source>IDs 0–20</source>
        <translation>ID 0–20</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4, %5 baud)</source>
        <translation>ID %1（型号 %2，固件 %3.%4，%5 波特）</translation>
    </message>
    <message>
        <source>No servo answered on %1. Check power and wiring, or scan with every baud rate.</source>
        <translation>扫描 %1：没有舵机应答。请检查电源和接线，或勾选“所有波特率”后再扫描。</translation>
    </message>
    <message>
        <source>EMERGENCY STOP — torque is off on every servo. Nothing moves until you press Resume.</source>
        <translation>紧急停止 — 所有舵机的扭矩均已关闭。按下“恢复”之前不会有任何运动。</translation>
    </message>
    <message>
        <source>Bus monitor</source>
        <translation>总线监视器</translation>
    </message>
    <message>
        <source>Backup</source>
        <translation>备份</translation>
    </message>
    <message>
        <source>time (seconds)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>Encoder position (steps)</source>
        <translation>编码器位置（步）</translation>
    </message>
    <message>
        <source>Wheel: zoom · drag: pan · Shift+drag: zoom to a box · double-click: follow the newest %1 s again · right-click: cursors</source>
        <translation>滚轮：缩放 · 拖动：平移 · Shift+拖动：框选缩放 · 双击：重新跟随最新的 %1 秒 · 右键：光标</translation>
    </message>
    <message>
        <source>Motor %1</source>
        <translation>电机 %1</translation>
    </message>
    <message>
        <source>Alarm: %1</source>
        <translation>报警：%1</translation>
    </message>
    <message>
        <source>Health</source>
        <translation>健康</translation>
    </message>
</context>
<context>
    <name>dextra::DesignCanvas</name>
    <message>
        <source>O_A motor</source>
        <translation>O_A 电机</translation>
    </message>
    <message>
        <source>O_B</source>
        <translation>O_B</translation>
    </message>
    <message>
        <source>P_A</source>
        <translation>P_A</translation>
    </message>
    <message>
        <source>P_B</source>
        <translation>P_B</translation>
    </message>
    <message>
        <source>to finger</source>
        <translation>至手指</translation>
    </message>
    <message>
        <source>Pulley centre: drag to move L and H</source>
        <translation>滑轮中心：拖动以改变 L 和 H</translation>
    </message>
    <message>
        <source>Lever tip: drag for R_A and θ_A0 (Shift: R_A only, Ctrl: θ_A0 only)</source>
        <translation>杠杆末端：拖动以调整 R_A 和 θ_A0（Shift：仅 R_A，Ctrl：仅 θ_A0）</translation>
    </message>
    <message>
        <source>Pulley rim: drag to change R_B</source>
        <translation>滑轮边缘：拖动以修改 R_B</translation>
    </message>
    <message>
        <source>φ = %1  (cos φ = %2)</source>
        <translation>φ = %1  （cos φ = %2）</translation>
    </message>
    <message>
        <source>no tangent: tip inside the pulley</source>
        <translation>无切线：末端位于滑轮内部</translation>
    </message>
    <message>
        <source>Move pulley</source>
        <translation>移动滑轮</translation>
    </message>
    <message>
        <source>Change R_A</source>
        <translation>修改 R_A</translation>
    </message>
    <message>
        <source>Change start angle</source>
        <translation>修改起始角</translation>
    </message>
    <message>
        <source>Move lever tip</source>
        <translation>移动杠杆末端</translation>
    </message>
    <message>
        <source>Change R_B</source>
        <translation>修改 R_B</translation>
    </message>
    <message>
        <source>grid: mm</source>
        <translation>网格：mm</translation>
    </message>
    <message>
        <source>L = %1
H = %2</source>
        <translation>L = %1
H = %2</translation>
    </message>
    <message>
        <source>R_A = %1
θ_A0 = %2</source>
        <translation>R_A = %1
θ_A0 = %2</translation>
    </message>
    <message>
        <source>R_B = %1</source>
        <translation>R_B = %1</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>Dextra design</source>
        <translation>Dextra 设计</translation>
    </message>
    <message>
        <source>Measured on the hand</source>
        <translation>在机械手上实测</translation>
    </message>
    <message>
        <source>L = %1
H = %2
optimal θ_A0 = %3
(at the optimum cos φ0, Δθ_A and J depend on R_A only)</source>
        <translation>L = %1
H = %2
最优 θ_A0 = %3
（在最优点 cos φ0、Δθ_A 和 J 只取决于 R_A）</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Millimetres, true scale; y up is drawn up.</source>
        <translation>毫米，按真实比例；y 轴向上。</translation>
    </message>
    <message>
        <source>Measured stroke: %1</source>
        <translation>测得行程：%1</translation>
    </message>
    <message>
        <source>At the optimum both tip positions lie on one pulley tangent: the pull is this chord, Δθ_A* = 2·asin(ΔL/2R_A)</source>
        <translation>最优时两个末端位置位于滑轮的同一条切线上：拉动量就是这条弦，Δθ_A* = 2·asin(ΔL/2R_A)</translation>
    </message>
    <message>
        <source>chord = ΔL (optimum)</source>
        <translation>弦 = ΔL（最优）</translation>
    </message>
</context>
<context>
    <name>dextra::DesignMapView</name>
    <message>
        <source>cost J</source>
        <translation>代价 J</translation>
    </message>
    <message>
        <source>Δθ_A (°)</source>
        <translation>Δθ_A（°）</translation>
    </message>
    <message>
        <source>stroke time (ms)</source>
        <translation>行程时间（ms）</translation>
    </message>
    <message>
        <source>force margin (×)</source>
        <translation>力裕度（×）</translation>
    </message>
    <message>
        <source>feasible (1: closes)</source>
        <translation>可行（1：能闭合）</translation>
    </message>
    <message>
        <source>Computing the map…</source>
        <translation>正在计算设计图…</translation>
    </message>
    <message>
        <source>%1 (mm)</source>
        <translation>%1（mm）</translation>
    </message>
    <message>
        <source>Centre on design</source>
        <translation>以当前设计为中心</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source> cells</source>
        <translation> 个单元</translation>
    </message>
    <message>
        <source>Cells per axis (each one the optimal stroke of its design)</source>
        <translation>每轴单元数（每个单元是其设计的最优行程）</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Move on the design map</source>
        <translation>在设计图上移动</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>正在计算…</translation>
    </message>
    <message>
        <source>%1 × %2 designs, %3 with a value; click one to move there.</source>
        <translation>%1 × %2 个设计，%3 个有值；点击一个即移动到该处。</translation>
    </message>
    <message>
        <source>Refining (every %1th cell so far)…</source>
        <translation>细化中（目前每 %1 个单元一个）…</translation>
    </message>
    <message>
        <source>The current design lies outside the map: Centre on design.</source>
        <translation>当前设计位于图外：请以当前设计为中心。</translation>
    </message>
    <message>
        <source>Cancelled: the map is unfinished.</source>
        <translation>已取消：设计图未完成。</translation>
    </message>
    <message>
        <source>Cancelled: the map shown is the one before.</source>
        <translation>已取消：显示的是之前的设计图。</translation>
    </message>
</context>
<context>
    <name>dextra::DesignWorkspace</name>
    <message>
        <source>Dextra designs (*.json);;All files (*)</source>
        <translation>Dextra 设计 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>x %1  y %2</source>
        <translation>x %1  y %2</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>曲线图</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>行程</translation>
    </message>
    <message>
        <source>Apply selected result</source>
        <translation>应用所选结果</translation>
    </message>
    <message>
        <source>Optimisation results</source>
        <translation>优化结果</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>对比</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>新建(&amp;N)</translation>
    </message>
    <message>
        <source>New design (the built hand, Table III)</source>
        <translation>新建设计（已制作的机械手，表 III）</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <source>Trajectory CSV…</source>
        <translation>轨迹 CSV…</translation>
    </message>
    <message>
        <source>Export trajectory</source>
        <translation>导出轨迹</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Sweep CSV…</source>
        <translation>扫描 CSV…</translation>
    </message>
    <message>
        <source>Export sweep</source>
        <translation>导出扫描</translation>
    </message>
    <message>
        <source>Firmware header…</source>
        <translation>固件头文件…</translation>
    </message>
    <message>
        <source>Export firmware header</source>
        <translation>导出固件头文件</translation>
    </message>
    <message>
        <source>C header (*.h)</source>
        <translation>C 头文件 (*.h)</translation>
    </message>
    <message>
        <source>Canvas as PNG…</source>
        <translation>画布导出为 PNG…</translation>
    </message>
    <message>
        <source>Export canvas</source>
        <translation>导出画布</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Canvas as SVG…</source>
        <translation>画布导出为 SVG…</translation>
    </message>
    <message>
        <source>SVG image (*.svg)</source>
        <translation>SVG 图像 (*.svg)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Pin as reference</source>
        <translation>固定为参考(&amp;P)</translation>
    </message>
    <message>
        <source>Pin the current design as the reference to compare against</source>
        <translation>将当前设计固定为用于对比的参考</translation>
    </message>
    <message>
        <source>&amp;Clear reference</source>
        <translation>清除参考(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>设计(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Optimise…</source>
        <translation>优化(&amp;O)…</translation>
    </message>
    <message>
        <source>Optimise R_A, R_B, H, L on a worker thread</source>
        <translation>在工作线程中优化 R_A、R_B、H、L</translation>
    </message>
    <message>
        <source>Use the optimal &amp;start angle</source>
        <translation>使用最优起始角(&amp;S)</translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation>使用最优起始角</translation>
    </message>
    <message>
        <source>&amp;Play stroke</source>
        <translation>播放行程(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Fit to view</source>
        <translation>适应视图(&amp;F)</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>缩小(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Angles in</source>
        <translation>角度单位(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Degrees</source>
        <translation>度(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Radians</source>
        <translation>弧度(&amp;R)</translation>
    </message>
    <message>
        <source>%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
    <message>
        <source> · cancelled</source>
        <translation> · 已取消</translation>
    </message>
    <message>
        <source> · no feasible design</source>
        <translation> · 无可行设计</translation>
    </message>
    <message>
        <source>Optimise design (%1)</source>
        <translation>优化设计（%1）</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>无法打开设计</translation>
    </message>
    <message>
        <source>%1

%2</source>
        <translation>%1

%2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>Open design</source>
        <translation>打开设计</translation>
    </message>
    <message>
        <source>Cannot save design</source>
        <translation>无法保存设计</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Save design</source>
        <translation>保存设计</translation>
    </message>
    <message>
        <source>The design has unsaved changes. Save them?</source>
        <translation>设计有未保存的更改。是否保存？</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>cos φ0 %1</source>
        <translation>cos φ0 %1</translation>
    </message>
    <message>
        <source>Δθ_A %1</source>
        <translation>Δθ_A %1</translation>
    </message>
    <message>
        <source>J %1</source>
        <translation>J %1</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>No feasible stroke to export: %1</source>
        <translation>没有可导出的可行行程：%1</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>cos φ plot (Fig. 5)</source>
        <translation>cos φ 图（图 5）</translation>
    </message>
    <message>
        <source>J plot</source>
        <translation>J 图</translation>
    </message>
    <message>
        <source>Δθ_A plot</source>
        <translation>Δθ_A 图</translation>
    </message>
    <message>
        <source>%1 as PNG…</source>
        <translation>%1 导出为 PNG…</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <source>%1 as SVG…</source>
        <translation>%1 导出为 SVG…</translation>
    </message>
    <message>
        <source>Table III (built-in)</source>
        <translation>表 III（内置）</translation>
    </message>
    <message>
        <source>PNG size</source>
        <translation>PNG 尺寸</translation>
    </message>
    <message>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>Tension</source>
        <translation>张力</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>公差</translation>
    </message>
    <message>
        <source>Design map</source>
        <translation>设计图</translation>
    </message>
    <message>
        <source>%1 · %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>%1 · %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
</context>
<context>
    <name>dextra::HandConnection</name>
    <message>
        <source>%1: no answer from the bus thread</source>
        <translation>%1：总线线程没有应答</translation>
    </message>
</context>
<context>
    <name>dextra::HealthPanel</name>
    <message>
        <source>temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>voltage</source>
        <translation>电压</translation>
    </message>
    <message>
        <source>stall</source>
        <translation>堵转</translation>
    </message>
    <message>
        <source>status bits</source>
        <translation>状态位</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>无应答</translation>
    </message>
    <message>
        <source>protection acted</source>
        <translation>保护已动作</translation>
    </message>
    <message>
        <source>%1 (acknowledged)</source>
        <translation>%1（已确认）</translation>
    </message>
    <message>
        <source>%1 (over, not acknowledged)</source>
        <translation>%1（已结束，未确认）</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>°C</source>
        <translation>°C</translation>
    </message>
    <message>
        <source>Supply voltage</source>
        <translation>供电电压</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>负载</translation>
    </message>
    <message>
        <source>% of stall</source>
        <translation>堵转扭矩的 %</translation>
    </message>
    <message>
        <source>Current</source>
        <translation>电流</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>min (0 = now)</source>
        <translation>分钟（0 = 现在）</translation>
    </message>
    <message>
        <source>servo</source>
        <translation>舵机</translation>
    </message>
    <message>
        <source>No samples yet: connect to the hand.</source>
        <translation>尚无采样：请连接机械手。</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>报警</translation>
    </message>
    <message>
        <source>protection</source>
        <translation>保护</translation>
    </message>
    <message>
        <source>Servo</source>
        <translation>舵机</translation>
    </message>
    <message>
        <source>Alarm</source>
        <translation>报警</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>What</source>
        <translation>内容</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>确认</translation>
    </message>
    <message>
        <source>Acknowledge all</source>
        <translation>全部确认</translation>
    </message>
    <message>
        <source>No alarms.</source>
        <translation>无报警。</translation>
    </message>
    <message>
        <source>Protection on</source>
        <translation>保护开启</translation>
    </message>
    <message>
        <source>After a sustained stall or over the temperature limit, drop the servo to the holding torque or switch its torque off, and say why. Also holds a finger pushing on the palm.</source>
        <translation>持续堵转或超过温度上限后，将舵机降到保持扭矩或关闭其扭矩，并说明原因。也会保持压在手掌上的手指。</translation>
    </message>
    <message>
        <source>hold at the holding torque</source>
        <translation>以保持扭矩保持</translation>
    </message>
    <message>
        <source>switch torque off</source>
        <translation>关闭扭矩</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Protection and alarms</source>
        <translation>保护与报警</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>动作</translation>
    </message>
    <message>
        <source>Stall longer than</source>
        <translation>堵转超过</translation>
    </message>
    <message>
        <source>Temperature limit</source>
        <translation>温度上限</translation>
    </message>
    <message>
        <source>Holding torque</source>
        <translation>保持扭矩</translation>
    </message>
    <message>
        <source>Alarm from</source>
        <translation>报警起始</translation>
    </message>
    <message>
        <source>Voltage alarm below</source>
        <translation>电压报警低于</translation>
    </message>
    <message>
        <source>Voltage alarm above</source>
        <translation>电压报警高于</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>未应用：%1</translation>
    </message>
    <message>
        <source>ID %1</source>
        <translation>ID %1</translation>
    </message>
    <message>
        <source>acknowledged</source>
        <translation>已确认</translation>
    </message>
    <message>
        <source>active</source>
        <translation>活动</translation>
    </message>
    <message>
        <source>over</source>
        <translation>已结束</translation>
    </message>
    <message numerus="yes">
        <source>%n alarm(s), %1 not acknowledged.</source>
        <translation>
            <numerusform>%n 个报警，%1 个未确认。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dextra::Language</name>
    <message>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
</context>
<context>
    <name>dextra::LatencyHistogram</name>
    <message>
        <source>throws</source>
        <translation>出拳次数</translation>
    </message>
    <message>
        <source>Latency: prediction → hand at target (ms)</source>
        <translation>延迟：预测 → 机械手到位（ms）</translation>
    </message>
    <message>
        <source>≥%1</source>
        <translation>≥%1</translation>
    </message>
</context>
<context>
    <name>dextra::MainWindow</name>
    <message>
        <source>Design</source>
        <translation>设计</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>The language changes when Dextra Studio starts again.</source>
        <translation>语言将在 Dextra Studio 下次启动时切换。</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About Dextra Studio</source>
        <translation>关于 Dextra Studio(&amp;A)</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>%1[*] — Dextra Studio</source>
        <translation>%1[*] — Dextra Studio</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>控制</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>游戏</translation>
    </message>
    <message>
        <source>Calibrate motors</source>
        <translation>校准电机</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Open r&amp;ecording…</source>
        <translation>打开记录(&amp;E)…</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Connect to the port chosen in the Control workspace, or disconnect</source>
        <translation>连接到控制工作区中选择的端口，或断开连接</translation>
    </message>
    <message>
        <source>Hand: %1 (%2)</source>
        <translation>机械手：%1（%2）</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>Hand: not connected</source>
        <translation>机械手：未连接</translation>
    </message>
    <message>
        <source>ID %1, %2</source>
        <translation>ID %1，%2</translation>
    </message>
    <message>
        <source>Apply suggested calibration</source>
        <translation>应用建议的校准</translation>
    </message>
</context>
<context>
    <name>dextra::OptimizeDialog</name>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Cancel run</source>
        <translation>取消运行</translation>
    </message>
    <message>
        <source>Optimise design</source>
        <translation>优化设计</translation>
    </message>
    <message>
        <source>Parameters that vary</source>
        <translation>可变参数</translation>
    </message>
    <message>
        <source>lower bound</source>
        <translation>下界</translation>
    </message>
    <message>
        <source>upper bound</source>
        <translation>上界</translation>
    </message>
    <message>
        <source>Bounds around the current design</source>
        <translation>以当前设计为中心设定边界</translation>
    </message>
    <message>
        <source>Constraints along the optimal stroke</source>
        <translation>沿最优行程的约束</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>cos φ at least</source>
        <translation>cos φ 至少为</translation>
    </message>
    <message>
        <source>Δθ_A at most</source>
        <translation>Δθ_A 至多为</translation>
    </message>
    <message>
        <source>Tip–pulley clearance at least</source>
        <translation>末端–滑轮间隙至少为</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>NLopt algorithm</source>
        <translation>NLopt 算法</translation>
    </message>
    <message>
        <source>Max evaluations</source>
        <translation>最大评估次数</translation>
    </message>
    <message>
        <source>Start-angle grid per evaluation</source>
        <translation>每次评估的起始角网格</translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, no feasible design yet</source>
        <translation>评估 %1 / %2，尚无可行设计</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在启动…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation>未运行：%1</translation>
    </message>
    <message>
        <source>Cancelled after %1 evaluations. %2</source>
        <translation>在 %1 次评估后取消。%2</translation>
    </message>
    <message>
        <source>No design met every constraint (%1 evaluations). %2</source>
        <translation>没有设计满足全部约束（%1 次评估）。%2</translation>
    </message>
    <message>
        <source>J %1</source>
        <translation>J %1</translation>
    </message>
    <message>
        <source>stroke time %1</source>
        <translation>行程时间 %1</translation>
    </message>
    <message>
        <source>force margin %1</source>
        <translation>力裕度 %1</translation>
    </message>
    <message>
        <source>footprint %1 cm²</source>
        <translation>占地面积 %1 cm²</translation>
    </message>
    <message>
        <source>Trade-off…</source>
        <translation>权衡…</translation>
    </message>
    <message>
        <source>Cost J (the paper)</source>
        <translation>代价 J（论文）</translation>
    </message>
    <message>
        <source>Stroke time (shortest)</source>
        <translation>行程时间（最短）</translation>
    </message>
    <message>
        <source>Force margin (largest)</source>
        <translation>力裕度（最大）</translation>
    </message>
    <message>
        <source>Footprint (smallest)</source>
        <translation>占地面积（最小）</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>The Pareto front of stroke time against force margin over these parameters</source>
        <translation>这些参数上行程时间与力裕度的帕累托前沿</translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, best %3</source>
        <translation>第 %1 / %2 次评估，最佳 %3</translation>
    </message>
    <message>
        <source>Done: %1 → %2 in %3 evaluations. %4</source>
        <translation>完成：%1 → %2，共 %3 次评估。%4</translation>
    </message>
    <message>
        <source>worst-print stroke time %1</source>
        <translation>最差打印件的行程时间 %1</translation>
    </message>
    <message>
        <source>Stroke time of the worst print, ±0.2 mm (shortest)</source>
        <translation>最差打印件的行程时间，±0.2 mm（最短）</translation>
    </message>
</context>
<context>
    <name>dextra::ParameterPanel</name>
    <message>
        <source>R_A</source>
        <translation>R_A</translation>
    </message>
    <message>
        <source>R_B</source>
        <translation>R_B</translation>
    </message>
    <message>
        <source>H</source>
        <translation>H</translation>
    </message>
    <message>
        <source>L</source>
        <translation>L</translation>
    </message>
    <message>
        <source>θ_A0</source>
        <translation>θ_A0</translation>
    </message>
    <message>
        <source>target pull ΔL</source>
        <translation>目标拉动长度 ΔL</translation>
    </message>
    <message>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <source>θ_min</source>
        <translation>θ_min</translation>
    </message>
    <message>
        <source>θ_max</source>
        <translation>θ_max</translation>
    </message>
    <message>
        <source>max stroke</source>
        <translation>最大行程</translation>
    </message>
    <message>
        <source>min clearance</source>
        <translation>最小间隙</translation>
    </message>
    <message>
        <source>step δθ_A</source>
        <translation>步长 δθ_A</translation>
    </message>
    <message>
        <source>optimum</source>
        <translation>最优</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>exact (closed form)</source>
        <translation>精确（闭式解）</translation>
    </message>
    <message>
        <source>paper (stepwise, Eq. 9)</source>
        <translation>论文（逐步，式 9）</translation>
    </message>
    <message>
        <source>Follow the sweep&apos;s optimal start angle; untick (or drag the lever) to choose it</source>
        <translation>跟随扫描得到的最优起始角；取消勾选（或拖动杠杆）即可自行选择</translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation>机构</translation>
    </message>
    <message>
        <source>Lever R_A</source>
        <translation>杠杆 R_A</translation>
    </message>
    <message>
        <source>Pulley R_B</source>
        <translation>滑轮 R_B</translation>
    </message>
    <message>
        <source>Pulley height H</source>
        <translation>滑轮高度 H</translation>
    </message>
    <message>
        <source>Pulley offset L</source>
        <translation>滑轮偏移 L</translation>
    </message>
    <message>
        <source>Start angle θ_A0</source>
        <translation>起始角 θ_A0</translation>
    </message>
    <message>
        <source>Optimisation</source>
        <translation>优化</translation>
    </message>
    <message>
        <source>Target pull ΔL</source>
        <translation>目标拉动长度 ΔL</translation>
    </message>
    <message>
        <source>Weight γ</source>
        <translation>权重 γ</translation>
    </message>
    <message>
        <source>Candidates k</source>
        <translation>候选数 k</translation>
    </message>
    <message>
        <source>Range θ_min</source>
        <translation>范围 θ_min</translation>
    </message>
    <message>
        <source>Range θ_max</source>
        <translation>范围 θ_max</translation>
    </message>
    <message>
        <source>Max stroke</source>
        <translation>最大行程</translation>
    </message>
    <message>
        <source>Min clearance</source>
        <translation>最小间隙</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation>求解器</translation>
    </message>
    <message>
        <source>Paper step δθ_A</source>
        <translation>论文步长 δθ_A</translation>
    </message>
    <message>
        <source>Stroke (from the core)</source>
        <translation>行程（来自核心计算）</translation>
    </message>
    <message>
        <source>Change candidates</source>
        <translation>修改候选数</translation>
    </message>
    <message>
        <source>Change solver</source>
        <translation>修改求解器</translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation>使用最优起始角</translation>
    </message>
    <message>
        <source>Choose the start angle</source>
        <translation>自行选择起始角</translation>
    </message>
    <message>
        <source>paper method − exact: Δθ_A %1</source>
        <translation>论文方法 − 精确：Δθ_A %1</translation>
    </message>
    <message>
        <source>full sweep running… (showing a quick exact preview)</source>
        <translation>完整扫描运行中…（显示快速的精确预览）</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>修改%1</translation>
    </message>
    <message>
        <source>θ_A0 %1 · Δθ_A %2
cos φ0 %3 · cos φ end %4 · min %5
J %6 · pulled %7
min clearance %8 · stroke time %9</source>
        <translation>θ_A0 %1 · Δθ_A %2
cos φ0 %3 · 终点 cos φ %4 · 最小 %5
J %6 · 拉动 %7
最小间隙 %8 · 行程时间 %9</translation>
    </message>
    <message>
        <source>%1: %2 refused, the value must be within %3 … %4; it stays %5.</source>
        <translation>%1：拒绝 %2，数值必须在 %3 … %4 之间；保持为 %5。</translation>
    </message>
    <message>
        <source>Servo and finger load</source>
        <translation>舵机与手指负载</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>one finger (the paper&apos;s measurement)</source>
        <translation>一根手指（论文中的测量）</translation>
    </message>
    <message>
        <source>motor 1: index + middle</source>
        <translation>电机 1：食指 + 中指</translation>
    </message>
    <message>
        <source>motor 2: ring + little + thumb</source>
        <translation>电机 2：无名指 + 小指 + 拇指</translation>
    </message>
    <message>
        <source>The fingers this motor pulls against: their return-tendon preload, stiffness and mass</source>
        <translation>该电机所拉动的手指：回位腱的预紧力、刚度和质量</translation>
    </message>
    <message>
        <source>Capstan friction μ of the tendon over the pulley: the motor pulls e^(μ·wrap) times the fingers&apos; tension</source>
        <translation>肌腱绕过滑轮的绞盘摩擦 μ：电机需拉动手指张力的 e^(μ·包角) 倍</translation>
    </message>
    <message>
        <source>Servo</source>
        <translation>舵机</translation>
    </message>
    <message>
        <source>Supply</source>
        <translation>供电</translation>
    </message>
    <message>
        <source>Fingers</source>
        <translation>手指</translation>
    </message>
    <message>
        <source>Friction μ</source>
        <translation>摩擦 μ</translation>
    </message>
    <message>
        <source>Change servo</source>
        <translation>更改舵机</translation>
    </message>
    <message>
        <source>Change supply voltage</source>
        <translation>更改供电电压</translation>
    </message>
    <message>
        <source>Change finger load</source>
        <translation>更改手指负载</translation>
    </message>
    <message>
        <source>Change friction</source>
        <translation>更改摩擦</translation>
    </message>
    <message numerus="yes">
        <source>from the design file (%n finger(s))</source>
        <translation>
            <numerusform>来自设计文件（%n 根手指）</numerusform>
        </translation>
    </message>
    <message>
        <source>load: stroke %1 · flexion %2
force margin %3 · %4</source>
        <translation>负载：行程 %1 · 屈曲 %2
力裕度 %3 · %4</translation>
    </message>
    <message>
        <source>closes</source>
        <translation>可闭合</translation>
    </message>
    <message>
        <source>does not close: stalls at Δθ_A %1</source>
        <translation>无法闭合：在 Δθ_A %1 处堵转</translation>
    </message>
    <message>
        <source>does not close: margin below 1</source>
        <translation>无法闭合：裕度低于 1</translation>
    </message>
</context>
<context>
    <name>dextra::ParetoView</name>
    <message>
        <source>Trace front</source>
        <translation>计算前沿</translation>
    </message>
    <message>
        <source>Cancel run</source>
        <translation>取消运行</translation>
    </message>
    <message>
        <source>Apply previewed design</source>
        <translation>应用预览的设计</translation>
    </message>
    <message>
        <source>Trade-off: stroke time against force margin</source>
        <translation>权衡：行程时间与力裕度</translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation>帕累托前沿</translation>
    </message>
    <message>
        <source>Stroke time (ms)</source>
        <translation>行程时间 (ms)</translation>
    </message>
    <message>
        <source>Force margin min (available / required tension)</source>
        <translation>最小力裕度（可用 / 所需拉力）</translation>
    </message>
    <message>
        <source>Designs on the front</source>
        <translation>前沿上的设计</translation>
    </message>
    <message>
        <source>Previewed</source>
        <translation>预览</translation>
    </message>
    <message>
        <source>Current design</source>
        <translation>当前设计</translation>
    </message>
    <message>
        <source>Trace the front to see how much faster a stroke gets for each bit of force margin given up.</source>
        <translation>计算前沿，查看每放弃一点力裕度，行程能快多少。</translation>
    </message>
    <message>
        <source>Optimisations along the front, its two ends included</source>
        <translation>沿前沿的优化次数，包括两个端点</translation>
    </message>
    <message>
        <source>Click a point of the front to preview its design on the canvas.</source>
        <translation>点击前沿上的点，在画布上预览其设计。</translation>
    </message>
    <message>
        <source>Points on the front</source>
        <translation>前沿上的点数</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在启动…</translation>
    </message>
    <message>
        <source>Optimisation %1 of %2, %3 designs so far</source>
        <translation>第 %1 / %2 次优化，目前 %3 个设计</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation>未运行：%1</translation>
    </message>
    <message>
        <source>No front: %1</source>
        <translation>没有前沿：%1</translation>
    </message>
    <message>
        <source>No front.</source>
        <translation>没有前沿。</translation>
    </message>
    <message>
        <source>Previewed: stroke time %1, force margin %2, J %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>预览：行程时间 %1，力裕度 %2，J %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
    <message>
        <source>Apply Pareto design (%1, margin %2)</source>
        <translation>应用帕累托设计（%1，裕度 %2）</translation>
    </message>
</context>
<context>
    <name>dextra::PartsExport</name>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <source>Parts as OpenSCAD…</source>
        <translation>零件导出为 OpenSCAD…</translation>
    </message>
    <message>
        <source>Export parts</source>
        <translation>导出零件</translation>
    </message>
    <message>
        <source>OpenSCAD (*.scad)</source>
        <translation>OpenSCAD (*.scad)</translation>
    </message>
    <message>
        <source>Parts as STL…</source>
        <translation>零件导出为 STL…</translation>
    </message>
    <message>
        <source>STL (*.stl)</source>
        <translation>STL (*.stl)</translation>
    </message>
    <message>
        <source>Parts as DXF…</source>
        <translation>零件导出为 DXF…</translation>
    </message>
    <message>
        <source>DXF (*.dxf)</source>
        <translation>DXF (*.dxf)</translation>
    </message>
    <message>
        <source>Parts as SVG (true scale)…</source>
        <translation>零件导出为 SVG（真实比例）…</translation>
    </message>
    <message>
        <source>SVG image (*.svg)</source>
        <translation>SVG 图像 (*.svg)</translation>
    </message>
    <message>
        <source>Parts preview…</source>
        <translation>零件预览…</translation>
    </message>
    <message>
        <source>MuJoCo model (MJCF)…</source>
        <translation>MuJoCo 模型（MJCF）…</translation>
    </message>
    <message>
        <source>Export MuJoCo model</source>
        <translation>导出 MuJoCo 模型</translation>
    </message>
    <message>
        <source>MJCF (*.xml)</source>
        <translation>MJCF (*.xml)</translation>
    </message>
    <message>
        <source>URDF robot model…</source>
        <translation>URDF 机器人模型…</translation>
    </message>
    <message>
        <source>Export URDF</source>
        <translation>导出 URDF</translation>
    </message>
    <message>
        <source>URDF (*.urdf)</source>
        <translation>URDF (*.urdf)</translation>
    </message>
    <message>
        <source>ros2_control fragment…</source>
        <translation>ros2_control 片段…</translation>
    </message>
    <message>
        <source>Export ros2_control</source>
        <translation>导出 ros2_control</translation>
    </message>
    <message>
        <source>xacro (*.xacro)</source>
        <translation>xacro (*.xacro)</translation>
    </message>
    <message>
        <source>LeRobot calibration…</source>
        <translation>LeRobot 标定…</translation>
    </message>
    <message>
        <source>Export LeRobot calibration</source>
        <translation>导出 LeRobot 标定</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>unknown format %1</source>
        <translation>未知格式 %1</translation>
    </message>
    <message>
        <source>No feasible stroke to export: %1</source>
        <translation>没有可导出的可行行程：%1</translation>
    </message>
    <message>
        <source>Rendering the parts with OpenSCAD…</source>
        <translation>正在用 OpenSCAD 渲染零件…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Parts preview</source>
        <translation>零件预览</translation>
    </message>
</context>
<context>
    <name>dextra::PartsPreview</name>
    <message>
        <source>Plate with pulley guide and lever, %1 mm wide</source>
        <translation>带滑轮导向的底板和杠杆，宽 %1 mm</translation>
    </message>
</context>
<context>
    <name>dextra::PlayWorkspace</name>
    <message>
        <source>R</source>
        <comment>rock, one letter</comment>
        <translation>石</translation>
    </message>
    <message>
        <source>P</source>
        <comment>paper, one letter</comment>
        <translation>布</translation>
    </message>
    <message>
        <source>S</source>
        <comment>scissors, one letter</comment>
        <translation>剪</translation>
    </message>
    <message>
        <source>rock</source>
        <translation>石头</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>布</translation>
    </message>
    <message>
        <source>scissors</source>
        <translation>剪刀</translation>
    </message>
    <message>
        <source>hand wins</source>
        <translation>机械手获胜</translation>
    </message>
    <message>
        <source>tie</source>
        <translation>平局</translation>
    </message>
    <message>
        <source>you win</source>
        <translation>你赢了</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>You (detected)</source>
        <translation>你（识别结果）</translation>
    </message>
    <message>
        <source>Vote</source>
        <translation>投票</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>机械手</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>游戏</translation>
    </message>
    <message>
        <source>Tie or beat (paper)</source>
        <translation>平局或获胜（论文设置）</translation>
    </message>
    <message>
        <source>Always beat</source>
        <translation>总是获胜</translation>
    </message>
    <message>
        <source>Always tie</source>
        <translation>总是平局</translation>
    </message>
    <message>
        <source>Random (fair)</source>
        <translation>随机（公平）</translation>
    </message>
    <message>
        <source>Policy</source>
        <translation>策略</translation>
    </message>
    <message>
        <source>Tie or beat: probability that the hand beats rather than ties</source>
        <translation>平局或获胜：机械手获胜（而非平局）的概率</translation>
    </message>
    <message>
        <source>P(beat)</source>
        <translation>P(获胜)</translation>
    </message>
    <message>
        <source>Vote window</source>
        <translation>投票窗口</translation>
    </message>
    <message>
        <source>Plurality (ties: newest)</source>
        <translation>相对多数（平票取最新）</translation>
    </message>
    <message>
        <source>Absolute (more than half)</source>
        <translation>绝对多数（超过一半）</translation>
    </message>
    <message>
        <source>Majority</source>
        <translation>多数规则</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Hold-off</source>
        <translation>冷却时间</translation>
    </message>
    <message>
        <source>Min. confidence</source>
        <translation>最低置信度</translation>
    </message>
    <message>
        <source>New game</source>
        <translation>新游戏</translation>
    </message>
    <message>
        <source>Predictions</source>
        <translation>预测</translation>
    </message>
    <message>
        <source>Keys R / P / S play by hand.</source>
        <translation>按 R / P / S 键手动出拳。</translation>
    </message>
    <message>
        <source>Listen</source>
        <translation>监听</translation>
    </message>
    <message>
        <source>UDP port</source>
        <translation>UDP 端口</translation>
    </message>
    <message>
        <source>Replay log…</source>
        <translation>回放日志…</translation>
    </message>
    <message>
        <source>Replay a prediction log</source>
        <translation>回放预测日志</translation>
    </message>
    <message>
        <source>Prediction logs (*.log *.txt);;All files (*)</source>
        <translation>预测日志 (*.log *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>模拟机械手</translation>
    </message>
    <message>
        <source>Servo bus</source>
        <translation>舵机总线</translation>
    </message>
    <message>
        <source>Gesture firmware (ESP32)</source>
        <translation>手势固件（ESP32）</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>输出</translation>
    </message>
    <message>
        <source>/dev/ttyACM0</source>
        <translation>/dev/ttyACM0</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Log latency to CSV…</source>
        <translation>将延迟记录到 CSV…</translation>
    </message>
    <message>
        <source>One line per throw, written as it happens</source>
        <translation>每次出拳一行，实时写入</translation>
    </message>
    <message>
        <source>Latency log</source>
        <translation>延迟日志</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>no file chosen</source>
        <translation>未选择文件</translation>
    </message>
    <message>
        <source>Exhibition mode</source>
        <translation>展览模式</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Idle after</source>
        <translation>空闲超时</translation>
    </message>
    <message>
        <source>Enter the serial port of the hand first.</source>
        <translation>请先输入机械手的串口。</translation>
    </message>
    <message>
        <source>Show me your hand!</source>
        <translation>把你的手伸出来吧！</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>置信度 %1</translation>
    </message>
    <message>
        <source>#%1  %2 → %3  (%4)</source>
        <translation>#%1  %2 → %3  （%4）</translation>
    </message>
    <message>
        <source>Command → at target: mean %1, p95 %2.  Total: mean %3, p95 %4</source>
        <translation>指令 → 到位：均值 %1，p95 %2。  总计：均值 %3，p95 %4</translation>
    </message>
    <message>
        <source>Hand: not connected (keys still vote).</source>
        <translation>机械手：未连接（按键仍可投票）。</translation>
    </message>
    <message>
        <source>Hand: not connected — %1</source>
        <translation>机械手：未连接 — %1</translation>
    </message>
    <message>
        <source>Hand: connected — %1</source>
        <translation>机械手：已连接 — %1</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>Hand: connection lost, reconnecting (torque off until it is back) — %1</source>
        <translation>机械手：连接丢失，正在重连（恢复前扭矩保持关闭）— %1</translation>
    </message>
    <message>
        <source>%1 of %2 votes</source>
        <translation>%1 / %2 票</translation>
    </message>
    <message>
        <source>·</source>
        <translation>·</translation>
    </message>
    <message>
        <source>Hand %1 · Ties %2 · You %3</source>
        <translation>机械手 %1 · 平局 %2 · 你 %3</translation>
    </message>
    <message>
        <source>Messages %1: valid %2, malformed %3, unknown symbol %4, no hand %5; low confidence %6</source>
        <translation>消息 %1：有效 %2，格式错误 %3，未知符号 %4，无手 %5；低置信度 %6</translation>
    </message>
    <message>
        <source>Listening on UDP port %1</source>
        <translation>正在监听 UDP 端口 %1</translation>
    </message>
    <message>
        <source>Last rejected: %1</source>
        <translation>最近拒绝：%1</translation>
    </message>
    <message numerus="yes">
        <source>new round: %n more prediction(s) to vote</source>
        <translation>
            <numerusform>新一轮：还需 %n 个预测才能投票</numerusform>
        </translation>
    </message>
    <message>
        <source>new round</source>
        <translation>新一轮</translation>
    </message>
    <message numerus="yes">
        <source>Prediction → command: mean %1, max %2 (%n throw(s))</source>
        <translation>
            <numerusform>预测 → 指令：均值 %1，最大 %2（%n 次出拳）</numerusform>
        </translation>
    </message>
    <message>
        <source>Connecting to the hand…</source>
        <translation>正在连接机械手…</translation>
    </message>
    <message>
        <source>Play has no link to the hand: it shares the window&apos;s one connection.</source>
        <translation>游戏没有连接到机械手：它共用窗口唯一的连接。</translation>
    </message>
</context>
<context>
    <name>dextra::PlotWidget</name>
    <message>
        <source>measured %1</source>
        <translation>实测 %1</translation>
    </message>
</context>
<context>
    <name>dextra::RecordingPlot</name>
    <message>
        <source>t %1 s</source>
        <translation>t %1 s</translation>
    </message>
    <message>
        <source>%1 lost</source>
        <translation>%1 丢失</translation>
    </message>
    <message>
        <source>Δt %1 s</source>
        <translation>Δt %1 秒</translation>
    </message>
    <message>
        <source>%1 Δ %2</source>
        <translation>%1 Δ %2</translation>
    </message>
    <message>
        <source>%1 Δ lost</source>
        <translation>%1 Δ 丢失</translation>
    </message>
</context>
<context>
    <name>dextra::RecordingsWorkspace</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Export visible range…</source>
        <translation>导出可见范围…</translation>
    </message>
    <message>
        <source>Close recording</source>
        <translation>关闭记录</translation>
    </message>
    <message>
        <source>Open recording…</source>
        <translation>打开记录…</translation>
    </message>
    <message>
        <source>Position (steps)</source>
        <translation>位置（步）</translation>
    </message>
    <message>
        <source>Lever angle θ_A (rad)</source>
        <translation>杠杆角 θ_A（rad）</translation>
    </message>
    <message>
        <source>Load (0.1 % duty)</source>
        <translation>负载（0.1 % 占空比）</translation>
    </message>
    <message>
        <source>Flex sensor (mV)</source>
        <translation>弯曲传感器（mV）</translation>
    </message>
    <message>
        <source>%1 is still loading.</source>
        <translation>%1 仍在加载。</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <source> (cut)</source>
        <translation>（已截断）</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %n row(s)</source>
        <translation>
            <numerusform>已打开 %1：%n 行</numerusform>
        </translation>
    </message>
    <message>
        <source>Open a log (Control ▸ Record or dextra-cli log) to look at it again.</source>
        <translation>打开日志（控制 ▸ 记录 或 dextra-cli log）以再次查看。</translation>
    </message>
    <message>
        <source>ID %1</source>
        <translation>ID %1</translation>
    </message>
    <message>
        <source>flex 1</source>
        <translation>弯曲 1</translation>
    </message>
    <message>
        <source>flex 2</source>
        <translation>弯曲 2</translation>
    </message>
    <message numerus="yes">
        <source>%n row(s)</source>
        <translation>
            <numerusform>%n 行</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 s at %2 Hz</source>
        <translation>%1 s，%2 Hz</translation>
    </message>
    <message>
        <source>design: in the header</source>
        <translation>设计：在表头中</translation>
    </message>
    <message>
        <source>design: none</source>
        <translation>设计：无</translation>
    </message>
    <message>
        <source>ID %1: step_ref %2, θ_ref %3 rad, direction %4, limits %5…%6%7</source>
        <translation>ID %1：step_ref %2，θ_ref %3 rad，方向 %4，限位 %5…%6%7</translation>
    </message>
    <message>
        <source> (default)</source>
        <translation>（默认）</translation>
    </message>
    <message>
        <source>The file ends inside a row (an unplug or a crash): loaded up to the last complete row.</source>
        <translation>文件在一行中间结束（拔出或崩溃）：已加载到最后一个完整的行。</translation>
    </message>
    <message>
        <source>The file has no summary: the recording did not finish.</source>
        <translation>文件没有摘要：记录未完成。</translation>
    </message>
    <message>
        <source>No recording is open.</source>
        <translation>没有打开的记录。</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n row(s) to %1</source>
        <translation>
            <numerusform>已将 %n 行导出到 %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>打开记录</translation>
    </message>
    <message>
        <source>Export visible range</source>
        <translation>导出可见范围</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>time (seconds)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>Export between cursors…</source>
        <translation>导出两光标之间的数据…</translation>
    </message>
    <message>
        <source>Export plots as image…</source>
        <translation>将图表导出为图片…</translation>
    </message>
    <message>
        <source>Overlay at event</source>
        <translation>在事件处叠加</translation>
    </message>
    <message>
        <source>Right-click a plot to place cursor A, again for cursor B; Escape removes them.</source>
        <translation>在图表上右键单击放置光标 A，再次右键单击放置光标 B；按 Esc 移除光标。</translation>
    </message>
    <message>
        <source>Every open recording&apos;s column around each occurrence of the event, aligned at it, with the mean ± std over them (Fig. 9)</source>
        <translation>每个已打开记录在该事件每次出现前后的该列数据，以事件对齐，并给出均值 ± 标准差（图 9）</translation>
    </message>
    <message>
        <source>Overlay of all open recordings:</source>
        <translation>叠加所有已打开的记录：</translation>
    </message>
    <message>
        <source>no design in the header</source>
        <translation>文件头中没有设计</translation>
    </message>
    <message>
        <source>%1 (the recording opens without them; the file is left as it is)</source>
        <translation>%1（记录将在没有注释的情况下打开；文件保持不变）</translation>
    </message>
    <message>
        <source>As built vs as designed (θ_A0 %1 … %2 rad):</source>
        <translation>实际制造与设计对比（θ_A0 %1 … %2 rad）：</translation>
    </message>
    <message>
        <source>ID %1: measured %2 … %3 rad (steps %4 … %5); start offset %6 rad, stroke shortfall %7 rad, over-flex used %8 rad%9</source>
        <translation>ID %1：实测 %2 … %3 rad（步数 %4 … %5）；起始偏移 %6 rad，行程不足 %7 rad，已用过屈 %8 rad%9</translation>
    </message>
    <message>
        <source>, stalled on the palm %1 s</source>
        <translation>，在掌心处停滞 %1 秒</translation>
    </message>
    <message>
        <source>  suggested calibration: step_ref %1, θ_ref %2 rad, limits %3…%4</source>
        <translation>  建议校准：step_ref %1，θ_ref %2 rad，限位 %3…%4</translation>
    </message>
    <message>
        <source>  no suggested calibration: %1</source>
        <translation>  无建议校准：%1</translation>
    </message>
    <message>
        <source>As built vs as designed: %1</source>
        <translation>实际制造与设计对比：%1</translation>
    </message>
    <message>
        <source>time since the command (seconds)</source>
        <translation>自命令起的时间（秒）</translation>
    </message>
    <message>
        <source>Flex signal, mean over the trials (0 = extended, 1 = flexed)</source>
        <translation>弯曲信号，各次试验的平均值（0 = 伸展，1 = 屈曲）</translation>
    </message>
    <message>
        <source>Flex signal, standard deviation over the trials</source>
        <translation>弯曲信号，各次试验的标准差</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>屈曲</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>伸展</translation>
    </message>
    <message numerus="yes">
        <source>Speed test: %n trial(s)</source>
        <translation>
            <numerusform>速度测试：%n 次试验</numerusform>
        </translation>
    </message>
    <message>
        <source>outliers: %1</source>
        <translation>离群值：%1</translation>
    </message>
    <message>
        <source>received (seconds)</source>
        <translation>接收时间（秒）</translation>
    </message>
    <message>
        <source>Latency (ms)</source>
        <translation>延迟（毫秒）</translation>
    </message>
    <message>
        <source>Confidence (0…1)</source>
        <translation>置信度（0…1）</translation>
    </message>
    <message>
        <source>to command</source>
        <translation>到命令</translation>
    </message>
    <message>
        <source>to arrival</source>
        <translation>到达目标</translation>
    </message>
    <message>
        <source>total</source>
        <translation>总计</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>置信度</translation>
    </message>
    <message numerus="yes">
        <source>Play latency log: %n throw(s)</source>
        <translation>
            <numerusform>Play 延迟日志：%n 次出拳</numerusform>
        </translation>
    </message>
    <message>
        <source>Place two cursors first: right-click a plot for cursor A, again for cursor B.</source>
        <translation>请先放置两个光标：在图表上右键单击放置光标 A，再次右键单击放置光标 B。</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1：无法写入：%2</translation>
    </message>
    <message>
        <source>no plot is shown</source>
        <translation>没有显示任何图表</translation>
    </message>
    <message>
        <source>Exported the plots to %1</source>
        <translation>已将图表导出到 %1</translation>
    </message>
    <message>
        <source>Dextra logs, speed tests, latency logs (*.csv);;All files (*)</source>
        <translation>Dextra 日志、速度测试、延迟日志 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>mean − std</source>
        <translation>均值 − 标准差</translation>
    </message>
    <message>
        <source>mean + std</source>
        <translation>均值 + 标准差</translation>
    </message>
    <message>
        <source>time since the event (seconds)</source>
        <translation>自事件起的时间（秒）</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n trace(s), mean ± std</source>
        <translation>
            <numerusform>%1：%n 条曲线，均值 ± 标准差</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Overlaid %n occurrence(s) of %1</source>
        <translation>
            <numerusform>已叠加 %1 的 %n 次出现</numerusform>
        </translation>
    </message>
    <message>
        <source>The annotations file could not be read, so it is not overwritten: %1</source>
        <translation>无法读取注释文件，因此不会覆盖它：%1</translation>
    </message>
    <message>
        <source>annotation: %1 characters, at most %2</source>
        <translation>注释：%1 个字符，最多 %2 个</translation>
    </message>
    <message>
        <source>Annotations saved to %1</source>
        <translation>注释已保存到 %1</translation>
    </message>
    <message>
        <source>Edit annotation</source>
        <translation>编辑注释</translation>
    </message>
    <message>
        <source>Add annotation</source>
        <translation>添加注释</translation>
    </message>
    <message>
        <source>Note at %1 s (empty removes it):</source>
        <translation>%1 秒处的注释（留空则删除）：</translation>
    </message>
    <message>
        <source>Note at %1 s:</source>
        <translation>%1 秒处的注释：</translation>
    </message>
    <message>
        <source>Export between cursors</source>
        <translation>导出两光标之间的数据</translation>
    </message>
    <message>
        <source>Export plots as image</source>
        <translation>将图表导出为图片</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG 图片 (*.png);;SVG 图形 (*.svg)</translation>
    </message>
    <message>
        <source>Show on design</source>
        <translation>在设计中显示</translation>
    </message>
    <message>
        <source>Clear from design</source>
        <translation>从设计中清除</translation>
    </message>
    <message>
        <source>Apply suggested calibration…</source>
        <translation>应用建议的校准…</translation>
    </message>
    <message>
        <source>Draw each motor&apos;s measured lever range on the Design workspace&apos;s cos φ plot and canvas, beside the designed stroke</source>
        <translation>在设计工作区的 cos φ 图和画布上，于设计行程旁绘制每个电机实测的杠杆范围</translation>
    </message>
    <message>
        <source>The step_ref/θ_ref and soft limits that make this recording&apos;s measured motion match the open design, applied to the design as one undoable edit</source>
        <translation>使本记录的实测运动与打开的设计一致的 step_ref/θ_ref 和软限位，作为一次可撤销的编辑应用到设计</translation>
    </message>
    <message>
        <source>still being computed</source>
        <translation>仍在计算中</translation>
    </message>
    <message>
        <source>not a log</source>
        <translation>不是日志</translation>
    </message>
    <message>
        <source>  flex sensor (%1, monotone fit of %2 samples): %3 … %4 mV; finger moves from %5 mm of pull, fully flexed at %6 mm (designed ΔL %7 mm): slack %8 mm, stretch %9 mm</source>
        <translation>  弯曲传感器（%1，%2 个样本的单调拟合）：%3 … %4 mV；手指在拉动 %5 mm 时开始移动，在 %6 mm 时完全弯曲（设计 ΔL %7 mm）：松弛 %8 mm，拉伸 %9 mm</translation>
    </message>
    <message>
        <source>  no flex fit: %1</source>
        <translation>  无弯曲拟合：%1</translation>
    </message>
    <message>
        <source>Against the open design (θ_A0 %1 … %2 rad):</source>
        <translation>与打开的设计相比（θ_A0 %1 … %2 rad）：</translation>
    </message>
    <message>
        <source>ID %1: start offset %2 rad, stroke shortfall %3 rad, over-flex used %4 rad</source>
        <translation>ID %1：起始偏差 %2 rad，行程不足 %3 rad，已用过弯 %4 rad</translation>
    </message>
    <message>
        <source>The open design has no feasible stroke to compare with.</source>
        <translation>打开的设计没有可用于比较的可行行程。</translation>
    </message>
    <message>
        <source>%1: no servo has an intact sample (or it is not a log)</source>
        <translation>%1：没有舵机有完整样本（或不是日志）</translation>
    </message>
    <message>
        <source>%1 is drawn on the design</source>
        <translation>%1 已绘制在设计上</translation>
    </message>
    <message>
        <source>Calibration that maps %1&apos;s measured extension onto the design&apos;s θ_A0 = %2 rad:</source>
        <translation>将 %1 的实测伸展映射到设计的 θ_A0 = %2 rad 的校准：</translation>
    </message>
    <message>
        <source>ID %1: left as it is: %2</source>
        <translation>ID %1：保持不变：%2</translation>
    </message>
    <message>
        <source>ID %1: step_ref %2, θ_ref %3 rad, direction %4, soft limits %5…%6 (measured steps %7 … %8)</source>
        <translation>ID %1：step_ref %2，θ_ref %3 rad，方向 %4，软限位 %5…%6（实测步数 %7 … %8）</translation>
    </message>
    <message>
        <source>Apply it to the design&apos;s motors (one step of Edit ▸ Undo)?</source>
        <translation>应用到设计的电机吗（编辑 ▸ 撤销中的一步）？</translation>
    </message>
    <message>
        <source>Apply suggested calibration</source>
        <translation>应用建议的校准</translation>
    </message>
</context>
<context>
    <name>dextra::ServoPanel</name>
    <message>
        <source>Torque</source>
        <translation>扭矩</translation>
    </message>
    <message>
        <source>Extension</source>
        <translation>伸展</translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation>屈曲</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Lever angle θ_A</source>
        <translation>杠杆角 θ_A</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>负载</translation>
    </message>
    <message>
        <source>Voltage</source>
        <translation>电压</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Soft limits</source>
        <translation>软限位</translation>
    </message>
    <message numerus="yes">
        <source>Jog by %n step(s)</source>
        <translation>
            <numerusform>点动 %n 步</numerusform>
        </translation>
    </message>
    <message>
        <source>Drag to set the goal; released positions are sent</source>
        <translation>拖动以设定目标；松开时发送该位置</translation>
    </message>
    <message>
        <source>Motor %1 (ID %2)</source>
        <translation>电机 %1（ID %2）</translation>
    </message>
    <message>
        <source>%1 … %2 steps</source>
        <translation>%1 … %2 步</translation>
    </message>
    <message>
        <source>Go to step %1</source>
        <translation>运动到位置 %1 步</translation>
    </message>
    <message>
        <source>%1 steps</source>
        <translation>%1 步</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 steps/s</source>
        <translation>%1 步/s</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>%1 °C</source>
        <translation>%1 °C</translation>
    </message>
    <message>
        <source>Servo status</source>
        <translation>舵机状态</translation>
    </message>
    <message>
        <source>overload: at least %1 % for %2 s trips the protection</source>
        <translation>过载：至少 %1 % 持续 %2 秒会触发保护</translation>
    </message>
    <message>
        <source>outside %1…%2 V</source>
        <translation>超出 %1…%2 V</translation>
    </message>
    <message>
        <source>over %1 °C: the servo switches its torque off</source>
        <translation>超过 %1 °C：舵机会关闭扭矩</translation>
    </message>
    <message>
        <source>hot: the limit is %1 °C</source>
        <translation>过热预警：上限为 %1 °C</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>确认</translation>
    </message>
    <message>
        <source>Acknowledge this servo&apos;s alarms (a protection that acted is re-armed)</source>
        <translation>确认此舵机的报警（已动作的保护将重新启用）</translation>
    </message>
</context>
<context>
    <name>dextra::SpeedTestPanel</name>
    <message>
        <source>Run speed test</source>
        <translation>运行速度测试</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>导出 PNG…</translation>
    </message>
    <message>
        <source>Motor 1 (ID 1)</source>
        <translation>电机 1（ID 1）</translation>
    </message>
    <message>
        <source>Motor 2 (ID 2)</source>
        <translation>电机 2（ID 2）</translation>
    </message>
    <message>
        <source> trials</source>
        <translation> 次试验</translation>
    </message>
    <message>
        <source>Flexion then extension, N times, between the motor&apos;s extension and flexion goals. Esc stops it.</source>
        <translation>在电机的伸展目标与屈曲目标之间先屈曲后伸展，重复 N 次。按 Esc 停止。</translation>
    </message>
    <message>
        <source>Normalised flex signal, mean ± std over the trials (Fig. 9)</source>
        <translation>归一化屈曲信号，各次试验的均值 ± 标准差（图 9）</translation>
    </message>
    <message>
        <source>time since the command (ms)</source>
        <translation>自指令发出起的时间（ms）</translation>
    </message>
    <message>
        <source>flexion (0–1)</source>
        <translation>屈曲（0–1）</translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation>屈曲</translation>
    </message>
    <message>
        <source>Extension</source>
        <translation>伸展</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>Mean (ms)</source>
        <translation>均值（ms）</translation>
    </message>
    <message>
        <source>Std (ms)</source>
        <translation>标准差（ms）</translation>
    </message>
    <message>
        <source>Thresholds: flexion from 5 % to 95 % of the flex signal, extension from 95 % to 5 %; latency from the encoder (√d extrapolation of the first motion).</source>
        <translation>阈值：屈曲为屈曲信号的 5 % 至 95 %，伸展为 95 % 至 5 %；延迟取自编码器（对首次运动作 √d 外推）。</translation>
    </message>
    <message>
        <source>Response latency</source>
        <translation>响应延迟</translation>
    </message>
    <message>
        <source>Extension latency</source>
        <translation>伸展延迟</translation>
    </message>
    <message>
        <source>Flexion (limit to limit)</source>
        <translation>屈曲（限位到限位）</translation>
    </message>
    <message>
        <source>Extension (limit to limit)</source>
        <translation>伸展（限位到限位）</translation>
    </message>
    <message>
        <source>Backlash latency</source>
        <translation>回差延迟</translation>
    </message>
    <message>
        <source>Motor travel, flexion</source>
        <translation>电机行程，屈曲</translation>
    </message>
    <message>
        <source>Motor travel, extension</source>
        <translation>电机行程，伸展</translation>
    </message>
    <message>
        <source>Speed test done: latency %1 ms, flexion %2 ms, extension %3 ms.</source>
        <translation>速度测试完成：延迟 %1 ms，屈曲 %2 ms，伸展 %3 ms。</translation>
    </message>
    <message>
        <source>Speed test done (no flex sensor): latency %1 ms.</source>
        <translation>速度测试完成（无屈曲传感器）：延迟 %1 ms。</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Export speed test</source>
        <translation>导出速度测试</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Export speed-test plot</source>
        <translation>导出速度测试曲线图</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>Flexion ± std</source>
        <translation>屈曲 ± 标准差</translation>
    </message>
    <message>
        <source>Extension ± std</source>
        <translation>伸展 ± 标准差</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>试验</translation>
    </message>
    <message>
        <source>Latency (ms)</source>
        <translation>延迟 (ms)</translation>
    </message>
    <message>
        <source>Motor flexion (ms)</source>
        <translation>电机屈曲 (ms)</translation>
    </message>
    <message>
        <source>Flexion (ms)</source>
        <translation>屈曲 (ms)</translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation>离群值</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n trial(s) excluded from the summary and the band as outliers (reason below).</source>
        <translation>
            <numerusform>%n 次试验中有 %1 次作为离群值未计入汇总和带（原因见下）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>All %n trial(s) in the summary: no outliers.</source>
        <translation>
            <numerusform>全部 %n 次试验计入汇总：无离群值。</numerusform>
        </translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Excluded from the summary: %1</source>
        <translation>未计入汇总：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n outlier trial(s) excluded.</source>
        <translation>
            <numerusform>已排除 %n 次离群试验。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dextra::StrokePreview</name>
    <message>
        <source>Lever position along the stroke</source>
        <translation>杠杆沿行程的位置</translation>
    </message>
    <message>
        <source>Play the stroke at the servo&apos;s predicted speed (slowed down)</source>
        <translation>以舵机的预测速度播放行程（慢放）</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source> slower</source>
        <translation> 慢放</translation>
    </message>
    <message>
        <source>No stroke to preview: %1</source>
        <translation>没有可预览的行程：%1</translation>
    </message>
    <message>
        <source>θ_A %1 (+%2) · pulled %3 of %4 · cos φ %5
Predicted stroke time %6 (flexion %7, force margin %8, %9 at %10 V)</source>
        <translation>θ_A %1 (+%2) · 已拉 %3 / %4 · cos φ %5
预测行程时间 %6（屈曲 %7，力裕度 %8，%9，%10 V）</translation>
    </message>
</context>
<context>
    <name>dextra::SymbolDisplay</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Rock</source>
        <translation>石头</translation>
    </message>
    <message>
        <source>Paper</source>
        <translation>布</translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation>剪刀</translation>
    </message>
</context>
<context>
    <name>dextra::TensionPlot</name>
    <message>
        <source>Tendon tension along the stroke: required vs available</source>
        <translation>沿行程的肌腱张力：所需与可用</translation>
    </message>
    <message>
        <source>required (fingers, capstan)</source>
        <translation>所需（手指、绞盘摩擦）</translation>
    </message>
    <message>
        <source>available (servo at stall)</source>
        <translation>可用（舵机堵转）</translation>
    </message>
    <message>
        <source>Δθ_A from the start (%1)</source>
        <translation>自起点的 Δθ_A（%1）</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>弧度</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Nothing to plot. %1</source>
        <translation>无可绘制内容。%1</translation>
    </message>
</context>
<context>
    <name>dextra::TolerancePanel</name>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>± band of every printed dimension: R_A, R_B, H, L and the lever&apos;s anchor hole</source>
        <translation>每个打印尺寸的 ± 范围：R_A、R_B、H、L 以及杠杆的锚孔</translation>
    </message>
    <message>
        <source>The same seed gives the same band</source>
        <translation>相同的种子给出相同的公差带</translation>
    </message>
    <message>
        <source>uniform</source>
        <translation>均匀分布</translation>
    </message>
    <message>
        <source>normal (σ = tolerance/3)</source>
        <translation>正态分布（σ = 公差/3）</translation>
    </message>
    <message>
        <source>Printing tolerance</source>
        <translation>打印公差</translation>
    </message>
    <message>
        <source>Distribution</source>
        <translation>分布</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <source>The design changed: Run again for its band.</source>
        <translation>设计已更改：请重新运行以得到其公差带。</translation>
    </message>
    <message>
        <source>Run draws the printed hands and shows how much their strokes spread.</source>
        <translation>运行会抽取打印出的手，并显示其行程的分散程度。</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 samples.</source>
        <translation>已在 %2 个样本中的 %1 个后取消。</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>std</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>5–95 %</source>
        <translation>5–95 %</translation>
    </message>
    <message>
        <source>min – max</source>
        <translation>最小 – 最大</translation>
    </message>
    <message>
        <source>Δθ_A (°)</source>
        <translation>Δθ_A（°）</translation>
    </message>
    <message>
        <source>cos φ0</source>
        <translation>cos φ0</translation>
    </message>
    <message>
        <source>stroke time (ms)</source>
        <translation>行程时间（ms）</translation>
    </message>
    <message>
        <source>force margin (×)</source>
        <translation>力裕度（×）</translation>
    </message>
    <message>
        <source>Still feasible: &lt;b&gt;%1 %&lt;/b&gt; of %2 prints; the finger closes in &lt;b&gt;%3 %&lt;/b&gt;.</source>
        <translation>仍可行：%2 个打印件中的 &lt;b&gt;%1 %&lt;/b&gt;；手指闭合的比例为 &lt;b&gt;%3 %&lt;/b&gt;。</translation>
    </message>
</context>
<context>
    <name>dextra::play</name>
    <message>
        <source>window: must be in [%1, %2], got %3</source>
        <translation>投票窗口：必须在 [%1, %2] 内，实际为 %3</translation>
    </message>
    <message>
        <source>beat probability: must be in [0, 1], got %1</source>
        <translation>获胜概率：必须在 [0, 1] 内，实际为 %1</translation>
    </message>
    <message>
        <source>hold-off: must be in [0, 10] s, got %1</source>
        <translation>冷却时间：必须在 [0, 10] s 内，实际为 %1</translation>
    </message>
    <message>
        <source>minimum confidence: must be in [0, 1], got %1</source>
        <translation>最低置信度：必须在 [0, 1] 内，实际为 %1</translation>
    </message>
    <message>
        <source>idle reset: must be in [0, 3600] s, got %1</source>
        <translation>空闲复位：必须在 [0, 3600] s 内，实际为 %1</translation>
    </message>
    <message>
        <source>no hand (&quot;%1&quot;)</source>
        <translation>未检测到手（&quot;%1&quot;）</translation>
    </message>
    <message>
        <source>symbol: unknown &quot;%1&quot; (expected rock, paper or scissors)</source>
        <translation>symbol：未知的 &quot;%1&quot;（应为 rock、paper 或 scissors）</translation>
    </message>
    <message>
        <source>confidence: must be in [0, 1], got %1</source>
        <translation>confidence：必须在 [0, 1] 内，实际为 %1</translation>
    </message>
    <message>
        <source>t: must be a finite number ≥ 0 (ms), got %1</source>
        <translation>t：必须是 ≥ 0 的有限数（ms），实际为 %1</translation>
    </message>
    <message>
        <source>not a JSON object (%1)</source>
        <translation>不是 JSON 对象（%1）</translation>
    </message>
    <message>
        <source>symbol: a string is required</source>
        <translation>symbol：需要一个字符串</translation>
    </message>
    <message>
        <source>confidence: must be a number</source>
        <translation>confidence：必须是数字</translation>
    </message>
    <message>
        <source>t: must be a number (ms)</source>
        <translation>t：必须是数字（ms）</translation>
    </message>
    <message>
        <source>empty message</source>
        <translation>空消息</translation>
    </message>
    <message>
        <source>text form: expected &quot;symbol [confidence [t]]&quot;, got %1 fields</source>
        <translation>文本格式：应为 &quot;symbol [confidence [t]]&quot;，实际有 %1 个字段</translation>
    </message>
    <message>
        <source>symbol: &quot;%1&quot; is not a word</source>
        <translation>symbol：&quot;%1&quot; 不是一个单词</translation>
    </message>
    <message>
        <source>confidence: &quot;%1&quot; is not a number</source>
        <translation>confidence：&quot;%1&quot; 不是数字</translation>
    </message>
    <message>
        <source>t: &quot;%1&quot; is not a number</source>
        <translation>t：&quot;%1&quot; 不是数字</translation>
    </message>
    <message>
        <source>message: %1 bytes, the limit is %2</source>
        <translation>消息：%1 字节，上限为 %2</translation>
    </message>
    <message>
        <source>message contains a NUL byte</source>
        <translation>消息包含 NUL 字节</translation>
    </message>
    <message>
        <source>line %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message>
        <source>time: expected milliseconds ≥ 0, got &quot;%1&quot;</source>
        <translation>时间：应为 ≥ 0 的毫秒数，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>time: %1 ms is before the previous line&apos;s %2 ms</source>
        <translation>时间：%1 ms 早于上一行的 %2 ms</translation>
    </message>
    <message>
        <source>%1: cannot open the prediction log (%2)</source>
        <translation>%1：无法打开预测日志（%2）</translation>
    </message>
    <message>
        <source>%1: %2 bytes, the limit for a prediction log is %3</source>
        <translation>%1：%2 字节，预测日志的上限为 %3</translation>
    </message>
</context>
<context>
    <name>dextra::play::PlaySession</name>
    <message>
        <source>no output</source>
        <translation>无输出</translation>
    </message>
    <message>
        <source>stopped before arrival</source>
        <translation>到位前已停止</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Design and control the Dextra hand</source>
        <translation>设计并控制 Dextra 机械手</translation>
    </message>
    <message>
        <source>Connect the Control workspace to this serial port at start (&quot;sim&quot;: the simulated hand).</source>
        <translation>启动时将控制工作区连接到此串口（“sim”：模拟机械手）。</translation>
    </message>
    <message>
        <source>Start the Play workspace in exhibition mode (a kiosk).</source>
        <translation>以展览模式启动游戏工作区（自助终端）。</translation>
    </message>
    <message>
        <source>Design file (.json) or recording (.csv) to open</source>
        <translation>要打开的设计文件（.json）或记录（.csv）</translation>
    </message>
    <message>
        <source>Start on this workspace: design, control, play or recordings.</source>
        <translation>启动时进入此工作区：design、control、play 或 recordings。</translation>
    </message>
    <message>
        <source>With a recording: draw its measured lever range on the Design workspace, as the Recordings workspace&apos;s &quot;Show on design&quot; does, and start there.</source>
        <translation>打开记录时：像“记录”工作区的“在设计中显示”一样，在设计工作区中绘制其测得的杠杆范围，并从该工作区开始。</translation>
    </message>
    <message>
        <source>Quit as soon as the window has painted its first frame (a start-up check).</source>
        <translation>窗口绘制出第一帧后立即退出（启动检查）。</translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation>%1 rad</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
</context>
</TS>
