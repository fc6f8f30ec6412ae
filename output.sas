begin_version
3
end_version
begin_metric
1
end_metric
77
begin_variable
var0
-1
425
Atom at(p0)
Atom at(p1)
Atom at(p10)
Atom at(p100)
Atom at(p101)
Atom at(p102)
Atom at(p103)
Atom at(p104)
Atom at(p105)
Atom at(p106)
Atom at(p107)
Atom at(p108)
Atom at(p109)
Atom at(p11)
Atom at(p110)
Atom at(p111)
Atom at(p112)
Atom at(p113)
Atom at(p114)
Atom at(p115)
Atom at(p116)
Atom at(p117)
Atom at(p118)
Atom at(p119)
Atom at(p12)
Atom at(p120)
Atom at(p121)
Atom at(p122)
Atom at(p123)
Atom at(p124)
Atom at(p125)
Atom at(p126)
Atom at(p127)
Atom at(p128)
Atom at(p129)
Atom at(p13)
Atom at(p130)
Atom at(p131)
Atom at(p132)
Atom at(p133)
Atom at(p134)
Atom at(p135)
Atom at(p136)
Atom at(p137)
Atom at(p138)
Atom at(p139)
Atom at(p14)
Atom at(p140)
Atom at(p141)
Atom at(p142)
Atom at(p143)
Atom at(p144)
Atom at(p145)
Atom at(p146)
Atom at(p147)
Atom at(p148)
Atom at(p149)
Atom at(p15)
Atom at(p150)
Atom at(p151)
Atom at(p152)
Atom at(p153)
Atom at(p154)
Atom at(p155)
Atom at(p156)
Atom at(p157)
Atom at(p158)
Atom at(p159)
Atom at(p16)
Atom at(p160)
Atom at(p161)
Atom at(p162)
Atom at(p163)
Atom at(p164)
Atom at(p165)
Atom at(p166)
Atom at(p167)
Atom at(p168)
Atom at(p169)
Atom at(p17)
Atom at(p170)
Atom at(p171)
Atom at(p172)
Atom at(p173)
Atom at(p174)
Atom at(p175)
Atom at(p176)
Atom at(p177)
Atom at(p178)
Atom at(p179)
Atom at(p18)
Atom at(p180)
Atom at(p181)
Atom at(p182)
Atom at(p183)
Atom at(p184)
Atom at(p185)
Atom at(p186)
Atom at(p187)
Atom at(p188)
Atom at(p189)
Atom at(p19)
Atom at(p190)
Atom at(p191)
Atom at(p192)
Atom at(p193)
Atom at(p194)
Atom at(p195)
Atom at(p196)
Atom at(p197)
Atom at(p198)
Atom at(p199)
Atom at(p2)
Atom at(p20)
Atom at(p200)
Atom at(p201)
Atom at(p202)
Atom at(p203)
Atom at(p204)
Atom at(p205)
Atom at(p206)
Atom at(p207)
Atom at(p208)
Atom at(p209)
Atom at(p21)
Atom at(p210)
Atom at(p211)
Atom at(p212)
Atom at(p213)
Atom at(p214)
Atom at(p215)
Atom at(p216)
Atom at(p217)
Atom at(p218)
Atom at(p219)
Atom at(p22)
Atom at(p220)
Atom at(p221)
Atom at(p222)
Atom at(p223)
Atom at(p224)
Atom at(p225)
Atom at(p226)
Atom at(p227)
Atom at(p228)
Atom at(p229)
Atom at(p23)
Atom at(p230)
Atom at(p231)
Atom at(p232)
Atom at(p233)
Atom at(p234)
Atom at(p235)
Atom at(p236)
Atom at(p237)
Atom at(p238)
Atom at(p239)
Atom at(p24)
Atom at(p240)
Atom at(p241)
Atom at(p242)
Atom at(p243)
Atom at(p244)
Atom at(p245)
Atom at(p246)
Atom at(p247)
Atom at(p248)
Atom at(p249)
Atom at(p25)
Atom at(p250)
Atom at(p251)
Atom at(p252)
Atom at(p253)
Atom at(p254)
Atom at(p255)
Atom at(p256)
Atom at(p257)
Atom at(p258)
Atom at(p259)
Atom at(p26)
Atom at(p260)
Atom at(p261)
Atom at(p262)
Atom at(p263)
Atom at(p264)
Atom at(p265)
Atom at(p266)
Atom at(p267)
Atom at(p268)
Atom at(p269)
Atom at(p27)
Atom at(p270)
Atom at(p271)
Atom at(p272)
Atom at(p273)
Atom at(p274)
Atom at(p275)
Atom at(p276)
Atom at(p277)
Atom at(p278)
Atom at(p279)
Atom at(p28)
Atom at(p280)
Atom at(p281)
Atom at(p282)
Atom at(p283)
Atom at(p284)
Atom at(p285)
Atom at(p286)
Atom at(p287)
Atom at(p288)
Atom at(p289)
Atom at(p29)
Atom at(p290)
Atom at(p291)
Atom at(p292)
Atom at(p293)
Atom at(p294)
Atom at(p295)
Atom at(p296)
Atom at(p297)
Atom at(p298)
Atom at(p299)
Atom at(p3)
Atom at(p30)
Atom at(p300)
Atom at(p301)
Atom at(p302)
Atom at(p303)
Atom at(p304)
Atom at(p305)
Atom at(p306)
Atom at(p307)
Atom at(p308)
Atom at(p309)
Atom at(p31)
Atom at(p310)
Atom at(p311)
Atom at(p312)
Atom at(p313)
Atom at(p314)
Atom at(p315)
Atom at(p316)
Atom at(p317)
Atom at(p318)
Atom at(p319)
Atom at(p32)
Atom at(p320)
Atom at(p321)
Atom at(p322)
Atom at(p323)
Atom at(p324)
Atom at(p325)
Atom at(p326)
Atom at(p327)
Atom at(p328)
Atom at(p329)
Atom at(p33)
Atom at(p330)
Atom at(p331)
Atom at(p332)
Atom at(p333)
Atom at(p334)
Atom at(p335)
Atom at(p336)
Atom at(p337)
Atom at(p338)
Atom at(p339)
Atom at(p34)
Atom at(p340)
Atom at(p341)
Atom at(p342)
Atom at(p343)
Atom at(p344)
Atom at(p345)
Atom at(p346)
Atom at(p347)
Atom at(p348)
Atom at(p349)
Atom at(p35)
Atom at(p350)
Atom at(p351)
Atom at(p352)
Atom at(p353)
Atom at(p354)
Atom at(p355)
Atom at(p356)
Atom at(p357)
Atom at(p358)
Atom at(p359)
Atom at(p36)
Atom at(p360)
Atom at(p361)
Atom at(p362)
Atom at(p363)
Atom at(p364)
Atom at(p365)
Atom at(p366)
Atom at(p367)
Atom at(p368)
Atom at(p369)
Atom at(p37)
Atom at(p370)
Atom at(p371)
Atom at(p372)
Atom at(p373)
Atom at(p374)
Atom at(p375)
Atom at(p376)
Atom at(p377)
Atom at(p378)
Atom at(p379)
Atom at(p38)
Atom at(p380)
Atom at(p381)
Atom at(p382)
Atom at(p383)
Atom at(p384)
Atom at(p385)
Atom at(p386)
Atom at(p387)
Atom at(p388)
Atom at(p389)
Atom at(p39)
Atom at(p390)
Atom at(p391)
Atom at(p392)
Atom at(p393)
Atom at(p394)
Atom at(p395)
Atom at(p396)
Atom at(p397)
Atom at(p398)
Atom at(p399)
Atom at(p4)
Atom at(p40)
Atom at(p400)
Atom at(p401)
Atom at(p402)
Atom at(p403)
Atom at(p404)
Atom at(p405)
Atom at(p406)
Atom at(p407)
Atom at(p408)
Atom at(p409)
Atom at(p41)
Atom at(p410)
Atom at(p411)
Atom at(p412)
Atom at(p413)
Atom at(p414)
Atom at(p415)
Atom at(p416)
Atom at(p417)
Atom at(p418)
Atom at(p419)
Atom at(p42)
Atom at(p420)
Atom at(p421)
Atom at(p422)
Atom at(p423)
Atom at(p424)
Atom at(p43)
Atom at(p44)
Atom at(p45)
Atom at(p46)
Atom at(p47)
Atom at(p48)
Atom at(p49)
Atom at(p5)
Atom at(p50)
Atom at(p51)
Atom at(p52)
Atom at(p53)
Atom at(p54)
Atom at(p55)
Atom at(p56)
Atom at(p57)
Atom at(p58)
Atom at(p59)
Atom at(p6)
Atom at(p60)
Atom at(p61)
Atom at(p62)
Atom at(p63)
Atom at(p64)
Atom at(p65)
Atom at(p66)
Atom at(p67)
Atom at(p68)
Atom at(p69)
Atom at(p7)
Atom at(p70)
Atom at(p71)
Atom at(p72)
Atom at(p73)
Atom at(p74)
Atom at(p75)
Atom at(p76)
Atom at(p77)
Atom at(p78)
Atom at(p79)
Atom at(p8)
Atom at(p80)
Atom at(p81)
Atom at(p82)
Atom at(p83)
Atom at(p84)
Atom at(p85)
Atom at(p86)
Atom at(p87)
Atom at(p88)
Atom at(p89)
Atom at(p9)
Atom at(p90)
Atom at(p91)
Atom at(p92)
Atom at(p93)
Atom at(p94)
Atom at(p95)
Atom at(p96)
Atom at(p97)
Atom at(p98)
Atom at(p99)
end_variable
begin_variable
var55
-1
2
Atom observed(p104)
NegatedAtom observed(p104)
end_variable
begin_variable
var54
-1
2
Atom observed(p105)
NegatedAtom observed(p105)
end_variable
begin_variable
var53
-1
2
Atom observed(p106)
NegatedAtom observed(p106)
end_variable
begin_variable
var52
-1
2
Atom observed(p118)
NegatedAtom observed(p118)
end_variable
begin_variable
var51
-1
2
Atom observed(p119)
NegatedAtom observed(p119)
end_variable
begin_variable
var50
-1
2
Atom observed(p120)
NegatedAtom observed(p120)
end_variable
begin_variable
var49
-1
2
Atom observed(p128)
NegatedAtom observed(p128)
end_variable
begin_variable
var48
-1
2
Atom observed(p129)
NegatedAtom observed(p129)
end_variable
begin_variable
var47
-1
2
Atom observed(p130)
NegatedAtom observed(p130)
end_variable
begin_variable
var46
-1
2
Atom observed(p131)
NegatedAtom observed(p131)
end_variable
begin_variable
var45
-1
2
Atom observed(p132)
NegatedAtom observed(p132)
end_variable
begin_variable
var44
-1
2
Atom observed(p142)
NegatedAtom observed(p142)
end_variable
begin_variable
var43
-1
2
Atom observed(p143)
NegatedAtom observed(p143)
end_variable
begin_variable
var42
-1
2
Atom observed(p144)
NegatedAtom observed(p144)
end_variable
begin_variable
var41
-1
2
Atom observed(p145)
NegatedAtom observed(p145)
end_variable
begin_variable
var40
-1
2
Atom observed(p146)
NegatedAtom observed(p146)
end_variable
begin_variable
var39
-1
2
Atom observed(p154)
NegatedAtom observed(p154)
end_variable
begin_variable
var74
-1
2
Atom covered(p129)
NegatedAtom covered(p129)
end_variable
begin_variable
var38
-1
2
Atom observed(p155)
NegatedAtom observed(p155)
end_variable
begin_variable
var73
-1
2
Atom covered(p130)
NegatedAtom covered(p130)
end_variable
begin_variable
var37
-1
2
Atom observed(p156)
NegatedAtom observed(p156)
end_variable
begin_variable
var72
-1
2
Atom covered(p131)
NegatedAtom covered(p131)
end_variable
begin_variable
var36
-1
2
Atom observed(p168)
NegatedAtom observed(p168)
end_variable
begin_variable
var71
-1
2
Atom covered(p143)
NegatedAtom covered(p143)
end_variable
begin_variable
var35
-1
2
Atom observed(p169)
NegatedAtom observed(p169)
end_variable
begin_variable
var70
-1
2
Atom covered(p144)
NegatedAtom covered(p144)
end_variable
begin_variable
var34
-1
2
Atom observed(p170)
NegatedAtom observed(p170)
end_variable
begin_variable
var69
-1
2
Atom covered(p145)
NegatedAtom covered(p145)
end_variable
begin_variable
var33
-1
2
Atom observed(p180)
NegatedAtom observed(p180)
end_variable
begin_variable
var68
-1
2
Atom covered(p155)
NegatedAtom covered(p155)
end_variable
begin_variable
var32
-1
2
Atom observed(p194)
NegatedAtom observed(p194)
end_variable
begin_variable
var67
-1
2
Atom covered(p169)
NegatedAtom covered(p169)
end_variable
begin_variable
var31
-1
2
Atom observed(p219)
NegatedAtom observed(p219)
end_variable
begin_variable
var30
-1
2
Atom observed(p230)
NegatedAtom observed(p230)
end_variable
begin_variable
var29
-1
2
Atom observed(p243)
NegatedAtom observed(p243)
end_variable
begin_variable
var28
-1
2
Atom observed(p244)
NegatedAtom observed(p244)
end_variable
begin_variable
var27
-1
2
Atom observed(p245)
NegatedAtom observed(p245)
end_variable
begin_variable
var26
-1
2
Atom observed(p254)
NegatedAtom observed(p254)
end_variable
begin_variable
var25
-1
2
Atom observed(p255)
NegatedAtom observed(p255)
end_variable
begin_variable
var24
-1
2
Atom observed(p256)
NegatedAtom observed(p256)
end_variable
begin_variable
var23
-1
2
Atom observed(p268)
NegatedAtom observed(p268)
end_variable
begin_variable
var22
-1
2
Atom observed(p269)
NegatedAtom observed(p269)
end_variable
begin_variable
var66
-1
2
Atom covered(p244)
NegatedAtom covered(p244)
end_variable
begin_variable
var21
-1
2
Atom observed(p270)
NegatedAtom observed(p270)
end_variable
begin_variable
var20
-1
2
Atom observed(p278)
NegatedAtom observed(p278)
end_variable
begin_variable
var19
-1
2
Atom observed(p279)
NegatedAtom observed(p279)
end_variable
begin_variable
var18
-1
2
Atom observed(p280)
NegatedAtom observed(p280)
end_variable
begin_variable
var65
-1
2
Atom covered(p255)
NegatedAtom covered(p255)
end_variable
begin_variable
var17
-1
2
Atom observed(p281)
NegatedAtom observed(p281)
end_variable
begin_variable
var16
-1
2
Atom observed(p282)
NegatedAtom observed(p282)
end_variable
begin_variable
var15
-1
2
Atom observed(p292)
NegatedAtom observed(p292)
end_variable
begin_variable
var14
-1
2
Atom observed(p293)
NegatedAtom observed(p293)
end_variable
begin_variable
var13
-1
2
Atom observed(p294)
NegatedAtom observed(p294)
end_variable
begin_variable
var64
-1
2
Atom covered(p269)
NegatedAtom covered(p269)
end_variable
begin_variable
var12
-1
2
Atom observed(p295)
NegatedAtom observed(p295)
end_variable
begin_variable
var11
-1
2
Atom observed(p296)
NegatedAtom observed(p296)
end_variable
begin_variable
var10
-1
2
Atom observed(p304)
NegatedAtom observed(p304)
end_variable
begin_variable
var63
-1
2
Atom covered(p279)
NegatedAtom covered(p279)
end_variable
begin_variable
var9
-1
2
Atom observed(p305)
NegatedAtom observed(p305)
end_variable
begin_variable
var62
-1
2
Atom covered(p280)
NegatedAtom covered(p280)
end_variable
begin_variable
var8
-1
2
Atom observed(p306)
NegatedAtom observed(p306)
end_variable
begin_variable
var61
-1
2
Atom covered(p281)
NegatedAtom covered(p281)
end_variable
begin_variable
var7
-1
2
Atom observed(p318)
NegatedAtom observed(p318)
end_variable
begin_variable
var60
-1
2
Atom covered(p293)
NegatedAtom covered(p293)
end_variable
begin_variable
var6
-1
2
Atom observed(p319)
NegatedAtom observed(p319)
end_variable
begin_variable
var59
-1
2
Atom covered(p294)
NegatedAtom covered(p294)
end_variable
begin_variable
var5
-1
2
Atom observed(p320)
NegatedAtom observed(p320)
end_variable
begin_variable
var58
-1
2
Atom covered(p295)
NegatedAtom covered(p295)
end_variable
begin_variable
var4
-1
2
Atom observed(p330)
NegatedAtom observed(p330)
end_variable
begin_variable
var57
-1
2
Atom covered(p305)
NegatedAtom covered(p305)
end_variable
begin_variable
var3
-1
2
Atom observed(p344)
NegatedAtom observed(p344)
end_variable
begin_variable
var56
-1
2
Atom covered(p319)
NegatedAtom covered(p319)
end_variable
begin_variable
var2
-1
2
Atom observed(p80)
NegatedAtom observed(p80)
end_variable
begin_variable
var76
-1
2
Atom covered(p105)
NegatedAtom covered(p105)
end_variable
begin_variable
var1
-1
2
Atom observed(p94)
NegatedAtom observed(p94)
end_variable
begin_variable
var75
-1
2
Atom covered(p119)
NegatedAtom covered(p119)
end_variable
105
begin_mutex_group
fw
2
1 0
18 1
end_mutex_group
begin_mutex_group
fw
2
1 0
74 1
end_mutex_group
begin_mutex_group
fw
2
2 0
20 1
end_mutex_group
begin_mutex_group
fw
2
2 0
74 1
end_mutex_group
begin_mutex_group
fw
2
3 0
22 1
end_mutex_group
begin_mutex_group
fw
2
3 0
74 1
end_mutex_group
begin_mutex_group
fw
2
4 0
24 1
end_mutex_group
begin_mutex_group
fw
2
4 0
76 1
end_mutex_group
begin_mutex_group
fw
2
5 0
26 1
end_mutex_group
begin_mutex_group
fw
2
5 0
76 1
end_mutex_group
begin_mutex_group
fw
2
6 0
28 1
end_mutex_group
begin_mutex_group
fw
2
6 0
76 1
end_mutex_group
begin_mutex_group
fw
2
7 0
18 1
end_mutex_group
begin_mutex_group
fw
2
8 0
18 1
end_mutex_group
begin_mutex_group
fw
2
8 0
20 1
end_mutex_group
begin_mutex_group
fw
2
9 0
18 1
end_mutex_group
begin_mutex_group
fw
2
9 0
20 1
end_mutex_group
begin_mutex_group
fw
2
9 0
22 1
end_mutex_group
begin_mutex_group
fw
2
9 0
30 1
end_mutex_group
begin_mutex_group
fw
2
9 0
74 1
end_mutex_group
begin_mutex_group
fw
2
10 0
20 1
end_mutex_group
begin_mutex_group
fw
2
10 0
22 1
end_mutex_group
begin_mutex_group
fw
2
11 0
22 1
end_mutex_group
begin_mutex_group
fw
2
12 0
24 1
end_mutex_group
begin_mutex_group
fw
2
13 0
24 1
end_mutex_group
begin_mutex_group
fw
2
13 0
26 1
end_mutex_group
begin_mutex_group
fw
2
14 0
24 1
end_mutex_group
begin_mutex_group
fw
2
14 0
26 1
end_mutex_group
begin_mutex_group
fw
2
14 0
28 1
end_mutex_group
begin_mutex_group
fw
2
14 0
32 1
end_mutex_group
begin_mutex_group
fw
2
14 0
76 1
end_mutex_group
begin_mutex_group
fw
2
15 0
26 1
end_mutex_group
begin_mutex_group
fw
2
15 0
28 1
end_mutex_group
begin_mutex_group
fw
2
16 0
28 1
end_mutex_group
begin_mutex_group
fw
2
17 0
18 1
end_mutex_group
begin_mutex_group
fw
2
17 0
30 1
end_mutex_group
begin_mutex_group
fw
2
19 0
20 1
end_mutex_group
begin_mutex_group
fw
2
19 0
30 1
end_mutex_group
begin_mutex_group
fw
2
21 0
22 1
end_mutex_group
begin_mutex_group
fw
2
21 0
30 1
end_mutex_group
begin_mutex_group
fw
2
23 0
24 1
end_mutex_group
begin_mutex_group
fw
2
23 0
32 1
end_mutex_group
begin_mutex_group
fw
2
25 0
26 1
end_mutex_group
begin_mutex_group
fw
2
25 0
32 1
end_mutex_group
begin_mutex_group
fw
2
27 0
28 1
end_mutex_group
begin_mutex_group
fw
2
27 0
32 1
end_mutex_group
begin_mutex_group
fw
2
29 0
30 1
end_mutex_group
begin_mutex_group
fw
2
31 0
32 1
end_mutex_group
begin_mutex_group
fw
2
33 0
43 1
end_mutex_group
begin_mutex_group
fw
2
34 0
48 1
end_mutex_group
begin_mutex_group
fw
2
35 0
43 1
end_mutex_group
begin_mutex_group
fw
2
36 0
43 1
end_mutex_group
begin_mutex_group
fw
2
36 0
54 1
end_mutex_group
begin_mutex_group
fw
2
37 0
43 1
end_mutex_group
begin_mutex_group
fw
2
38 0
48 1
end_mutex_group
begin_mutex_group
fw
2
38 0
58 1
end_mutex_group
begin_mutex_group
fw
2
39 0
48 1
end_mutex_group
begin_mutex_group
fw
2
39 0
60 1
end_mutex_group
begin_mutex_group
fw
2
40 0
48 1
end_mutex_group
begin_mutex_group
fw
2
40 0
62 1
end_mutex_group
begin_mutex_group
fw
2
41 0
54 1
end_mutex_group
begin_mutex_group
fw
2
41 0
64 1
end_mutex_group
begin_mutex_group
fw
2
42 0
43 1
end_mutex_group
begin_mutex_group
fw
2
42 0
54 1
end_mutex_group
begin_mutex_group
fw
2
42 0
66 1
end_mutex_group
begin_mutex_group
fw
2
44 0
54 1
end_mutex_group
begin_mutex_group
fw
2
44 0
68 1
end_mutex_group
begin_mutex_group
fw
2
45 0
58 1
end_mutex_group
begin_mutex_group
fw
2
46 0
58 1
end_mutex_group
begin_mutex_group
fw
2
46 0
60 1
end_mutex_group
begin_mutex_group
fw
2
47 0
48 1
end_mutex_group
begin_mutex_group
fw
2
47 0
58 1
end_mutex_group
begin_mutex_group
fw
2
47 0
60 1
end_mutex_group
begin_mutex_group
fw
2
47 0
62 1
end_mutex_group
begin_mutex_group
fw
2
47 0
70 1
end_mutex_group
begin_mutex_group
fw
2
49 0
60 1
end_mutex_group
begin_mutex_group
fw
2
49 0
62 1
end_mutex_group
begin_mutex_group
fw
2
50 0
62 1
end_mutex_group
begin_mutex_group
fw
2
51 0
64 1
end_mutex_group
begin_mutex_group
fw
2
52 0
64 1
end_mutex_group
begin_mutex_group
fw
2
52 0
66 1
end_mutex_group
begin_mutex_group
fw
2
53 0
54 1
end_mutex_group
begin_mutex_group
fw
2
53 0
64 1
end_mutex_group
begin_mutex_group
fw
2
53 0
66 1
end_mutex_group
begin_mutex_group
fw
2
53 0
68 1
end_mutex_group
begin_mutex_group
fw
2
53 0
72 1
end_mutex_group
begin_mutex_group
fw
2
55 0
66 1
end_mutex_group
begin_mutex_group
fw
2
55 0
68 1
end_mutex_group
begin_mutex_group
fw
2
56 0
68 1
end_mutex_group
begin_mutex_group
fw
2
57 0
58 1
end_mutex_group
begin_mutex_group
fw
2
57 0
70 1
end_mutex_group
begin_mutex_group
fw
2
59 0
60 1
end_mutex_group
begin_mutex_group
fw
2
59 0
70 1
end_mutex_group
begin_mutex_group
fw
2
61 0
62 1
end_mutex_group
begin_mutex_group
fw
2
61 0
70 1
end_mutex_group
begin_mutex_group
fw
2
63 0
64 1
end_mutex_group
begin_mutex_group
fw
2
63 0
72 1
end_mutex_group
begin_mutex_group
fw
2
65 0
66 1
end_mutex_group
begin_mutex_group
fw
2
65 0
72 1
end_mutex_group
begin_mutex_group
fw
2
67 0
68 1
end_mutex_group
begin_mutex_group
fw
2
67 0
72 1
end_mutex_group
begin_mutex_group
fw
2
69 0
70 1
end_mutex_group
begin_mutex_group
fw
2
71 0
72 1
end_mutex_group
begin_mutex_group
fw
2
73 0
74 1
end_mutex_group
begin_mutex_group
fw
2
75 0
76 1
end_mutex_group
begin_state
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
21
18 0
20 0
22 0
24 0
26 0
28 0
30 0
32 0
43 0
48 0
54 0
58 0
60 0
62 0
64 0
66 0
68 0
70 0
72 0
74 0
76 0
end_goal
1671
begin_operator
goto p0 p1
0
1
0 0 0 1
30
end_operator
begin_operator
goto p0 p25
0
1
0 0 0 168
30
end_operator
begin_operator
goto p1 p0
0
1
0 0 1 0
30
end_operator
begin_operator
goto p1 p2
0
1
0 0 1 112
30
end_operator
begin_operator
goto p1 p26
0
1
0 0 1 179
30
end_operator
begin_operator
goto p10 p11
0
1
0 0 2 13
30
end_operator
begin_operator
goto p10 p35
0
1
0 0 2 279
30
end_operator
begin_operator
goto p10 p9
0
1
0 0 2 414
30
end_operator
begin_operator
goto p100 p101
0
1
0 0 3 4
30
end_operator
begin_operator
goto p100 p125
0
1
0 0 3 30
30
end_operator
begin_operator
goto p100 p75
0
1
0 0 3 398
30
end_operator
begin_operator
goto p101 p100
0
1
0 0 4 3
30
end_operator
begin_operator
goto p101 p102
0
1
0 0 4 5
30
end_operator
begin_operator
goto p101 p126
0
1
0 0 4 31
30
end_operator
begin_operator
goto p101 p76
0
1
0 0 4 399
30
end_operator
begin_operator
goto p102 p101
0
1
0 0 5 4
30
end_operator
begin_operator
goto p102 p103
0
1
0 0 5 6
30
end_operator
begin_operator
goto p102 p127
0
1
0 0 5 32
30
end_operator
begin_operator
goto p102 p77
0
1
0 0 5 400
30
end_operator
begin_operator
goto p103 p102
0
1
0 0 6 5
30
end_operator
begin_operator
goto p103 p104
0
1
0 0 6 7
30
end_operator
begin_operator
goto p103 p128
0
1
0 0 6 33
30
end_operator
begin_operator
goto p103 p78
0
1
0 0 6 401
30
end_operator
begin_operator
goto p104 p103
0
1
0 0 7 6
30
end_operator
begin_operator
goto p104 p105
0
1
0 0 7 8
30
end_operator
begin_operator
goto p104 p129
0
1
0 0 7 34
30
end_operator
begin_operator
goto p104 p79
0
1
0 0 7 402
30
end_operator
begin_operator
goto p105 p104
0
1
0 0 8 7
30
end_operator
begin_operator
goto p105 p106
0
1
0 0 8 9
30
end_operator
begin_operator
goto p105 p130
0
1
0 0 8 36
30
end_operator
begin_operator
goto p105 p80
0
1
0 0 8 404
30
end_operator
begin_operator
goto p106 p105
0
1
0 0 9 8
30
end_operator
begin_operator
goto p106 p107
0
1
0 0 9 10
30
end_operator
begin_operator
goto p106 p131
0
1
0 0 9 37
30
end_operator
begin_operator
goto p106 p81
0
1
0 0 9 405
30
end_operator
begin_operator
goto p107 p106
0
1
0 0 10 9
30
end_operator
begin_operator
goto p107 p108
0
1
0 0 10 11
30
end_operator
begin_operator
goto p107 p132
0
1
0 0 10 38
30
end_operator
begin_operator
goto p107 p82
0
1
0 0 10 406
30
end_operator
begin_operator
goto p108 p107
0
1
0 0 11 10
30
end_operator
begin_operator
goto p108 p109
0
1
0 0 11 12
30
end_operator
begin_operator
goto p108 p133
0
1
0 0 11 39
30
end_operator
begin_operator
goto p108 p83
0
1
0 0 11 407
30
end_operator
begin_operator
goto p109 p108
0
1
0 0 12 11
30
end_operator
begin_operator
goto p109 p110
0
1
0 0 12 14
30
end_operator
begin_operator
goto p109 p134
0
1
0 0 12 40
30
end_operator
begin_operator
goto p109 p84
0
1
0 0 12 408
30
end_operator
begin_operator
goto p11 p10
0
1
0 0 13 2
30
end_operator
begin_operator
goto p11 p12
0
1
0 0 13 24
30
end_operator
begin_operator
goto p11 p36
0
1
0 0 13 290
30
end_operator
begin_operator
goto p110 p109
0
1
0 0 14 12
30
end_operator
begin_operator
goto p110 p111
0
1
0 0 14 15
30
end_operator
begin_operator
goto p110 p135
0
1
0 0 14 41
30
end_operator
begin_operator
goto p110 p85
0
1
0 0 14 409
30
end_operator
begin_operator
goto p111 p110
0
1
0 0 15 14
30
end_operator
begin_operator
goto p111 p112
0
1
0 0 15 16
30
end_operator
begin_operator
goto p111 p136
0
1
0 0 15 42
30
end_operator
begin_operator
goto p111 p86
0
1
0 0 15 410
30
end_operator
begin_operator
goto p112 p111
0
1
0 0 16 15
30
end_operator
begin_operator
goto p112 p113
0
1
0 0 16 17
30
end_operator
begin_operator
goto p112 p137
0
1
0 0 16 43
30
end_operator
begin_operator
goto p112 p87
0
1
0 0 16 411
30
end_operator
begin_operator
goto p113 p112
0
1
0 0 17 16
30
end_operator
begin_operator
goto p113 p114
0
1
0 0 17 18
30
end_operator
begin_operator
goto p113 p138
0
1
0 0 17 44
30
end_operator
begin_operator
goto p113 p88
0
1
0 0 17 412
30
end_operator
begin_operator
goto p114 p113
0
1
0 0 18 17
30
end_operator
begin_operator
goto p114 p115
0
1
0 0 18 19
30
end_operator
begin_operator
goto p114 p139
0
1
0 0 18 45
30
end_operator
begin_operator
goto p114 p89
0
1
0 0 18 413
30
end_operator
begin_operator
goto p115 p114
0
1
0 0 19 18
30
end_operator
begin_operator
goto p115 p116
0
1
0 0 19 20
30
end_operator
begin_operator
goto p115 p140
0
1
0 0 19 47
30
end_operator
begin_operator
goto p115 p90
0
1
0 0 19 415
30
end_operator
begin_operator
goto p116 p115
0
1
0 0 20 19
30
end_operator
begin_operator
goto p116 p117
0
1
0 0 20 21
30
end_operator
begin_operator
goto p116 p141
0
1
0 0 20 48
30
end_operator
begin_operator
goto p116 p91
0
1
0 0 20 416
30
end_operator
begin_operator
goto p117 p116
0
1
0 0 21 20
30
end_operator
begin_operator
goto p117 p118
0
1
0 0 21 22
30
end_operator
begin_operator
goto p117 p142
0
1
0 0 21 49
30
end_operator
begin_operator
goto p117 p92
0
1
0 0 21 417
30
end_operator
begin_operator
goto p118 p117
0
1
0 0 22 21
30
end_operator
begin_operator
goto p118 p119
0
1
0 0 22 23
30
end_operator
begin_operator
goto p118 p143
0
1
0 0 22 50
30
end_operator
begin_operator
goto p118 p93
0
1
0 0 22 418
30
end_operator
begin_operator
goto p119 p118
0
1
0 0 23 22
30
end_operator
begin_operator
goto p119 p120
0
1
0 0 23 25
30
end_operator
begin_operator
goto p119 p144
0
1
0 0 23 51
30
end_operator
begin_operator
goto p119 p94
0
1
0 0 23 419
30
end_operator
begin_operator
goto p12 p11
0
1
0 0 24 13
30
end_operator
begin_operator
goto p12 p13
0
1
0 0 24 35
30
end_operator
begin_operator
goto p12 p37
0
1
0 0 24 301
30
end_operator
begin_operator
goto p120 p119
0
1
0 0 25 23
30
end_operator
begin_operator
goto p120 p121
0
1
0 0 25 26
30
end_operator
begin_operator
goto p120 p145
0
1
0 0 25 52
30
end_operator
begin_operator
goto p120 p95
0
1
0 0 25 420
30
end_operator
begin_operator
goto p121 p120
0
1
0 0 26 25
30
end_operator
begin_operator
goto p121 p122
0
1
0 0 26 27
30
end_operator
begin_operator
goto p121 p146
0
1
0 0 26 53
30
end_operator
begin_operator
goto p121 p96
0
1
0 0 26 421
30
end_operator
begin_operator
goto p122 p121
0
1
0 0 27 26
30
end_operator
begin_operator
goto p122 p123
0
1
0 0 27 28
30
end_operator
begin_operator
goto p122 p147
0
1
0 0 27 54
30
end_operator
begin_operator
goto p122 p97
0
1
0 0 27 422
30
end_operator
begin_operator
goto p123 p122
0
1
0 0 28 27
30
end_operator
begin_operator
goto p123 p124
0
1
0 0 28 29
30
end_operator
begin_operator
goto p123 p148
0
1
0 0 28 55
30
end_operator
begin_operator
goto p123 p98
0
1
0 0 28 423
30
end_operator
begin_operator
goto p124 p123
0
1
0 0 29 28
30
end_operator
begin_operator
goto p124 p149
0
1
0 0 29 56
30
end_operator
begin_operator
goto p124 p99
0
1
0 0 29 424
30
end_operator
begin_operator
goto p125 p100
0
1
0 0 30 3
30
end_operator
begin_operator
goto p125 p126
0
1
0 0 30 31
30
end_operator
begin_operator
goto p125 p150
0
1
0 0 30 58
30
end_operator
begin_operator
goto p126 p101
0
1
0 0 31 4
30
end_operator
begin_operator
goto p126 p125
0
1
0 0 31 30
30
end_operator
begin_operator
goto p126 p127
0
1
0 0 31 32
30
end_operator
begin_operator
goto p126 p151
0
1
0 0 31 59
30
end_operator
begin_operator
goto p127 p102
0
1
0 0 32 5
30
end_operator
begin_operator
goto p127 p126
0
1
0 0 32 31
30
end_operator
begin_operator
goto p127 p128
0
1
0 0 32 33
30
end_operator
begin_operator
goto p127 p152
0
1
0 0 32 60
30
end_operator
begin_operator
goto p128 p103
0
1
0 0 33 6
30
end_operator
begin_operator
goto p128 p127
0
1
0 0 33 32
30
end_operator
begin_operator
goto p128 p129
0
1
0 0 33 34
30
end_operator
begin_operator
goto p128 p153
0
1
0 0 33 61
30
end_operator
begin_operator
goto p129 p104
0
1
0 0 34 7
30
end_operator
begin_operator
goto p129 p128
0
1
0 0 34 33
30
end_operator
begin_operator
goto p129 p130
0
1
0 0 34 36
30
end_operator
begin_operator
goto p129 p154
0
1
0 0 34 62
30
end_operator
begin_operator
goto p13 p12
0
1
0 0 35 24
30
end_operator
begin_operator
goto p13 p14
0
1
0 0 35 46
30
end_operator
begin_operator
goto p13 p38
0
1
0 0 35 312
30
end_operator
begin_operator
goto p130 p105
0
1
0 0 36 8
30
end_operator
begin_operator
goto p130 p129
0
1
0 0 36 34
30
end_operator
begin_operator
goto p130 p131
0
1
0 0 36 37
30
end_operator
begin_operator
goto p130 p155
0
1
0 0 36 63
30
end_operator
begin_operator
goto p131 p106
0
1
0 0 37 9
30
end_operator
begin_operator
goto p131 p130
0
1
0 0 37 36
30
end_operator
begin_operator
goto p131 p132
0
1
0 0 37 38
30
end_operator
begin_operator
goto p131 p156
0
1
0 0 37 64
30
end_operator
begin_operator
goto p132 p107
0
1
0 0 38 10
30
end_operator
begin_operator
goto p132 p131
0
1
0 0 38 37
30
end_operator
begin_operator
goto p132 p133
0
1
0 0 38 39
30
end_operator
begin_operator
goto p132 p157
0
1
0 0 38 65
30
end_operator
begin_operator
goto p133 p108
0
1
0 0 39 11
30
end_operator
begin_operator
goto p133 p132
0
1
0 0 39 38
30
end_operator
begin_operator
goto p133 p134
0
1
0 0 39 40
30
end_operator
begin_operator
goto p133 p158
0
1
0 0 39 66
30
end_operator
begin_operator
goto p134 p109
0
1
0 0 40 12
30
end_operator
begin_operator
goto p134 p133
0
1
0 0 40 39
30
end_operator
begin_operator
goto p134 p135
0
1
0 0 40 41
30
end_operator
begin_operator
goto p134 p159
0
1
0 0 40 67
30
end_operator
begin_operator
goto p135 p110
0
1
0 0 41 14
30
end_operator
begin_operator
goto p135 p134
0
1
0 0 41 40
30
end_operator
begin_operator
goto p135 p136
0
1
0 0 41 42
30
end_operator
begin_operator
goto p135 p160
0
1
0 0 41 69
30
end_operator
begin_operator
goto p136 p111
0
1
0 0 42 15
30
end_operator
begin_operator
goto p136 p135
0
1
0 0 42 41
30
end_operator
begin_operator
goto p136 p137
0
1
0 0 42 43
30
end_operator
begin_operator
goto p136 p161
0
1
0 0 42 70
30
end_operator
begin_operator
goto p137 p112
0
1
0 0 43 16
30
end_operator
begin_operator
goto p137 p136
0
1
0 0 43 42
30
end_operator
begin_operator
goto p137 p138
0
1
0 0 43 44
30
end_operator
begin_operator
goto p137 p162
0
1
0 0 43 71
30
end_operator
begin_operator
goto p138 p113
0
1
0 0 44 17
30
end_operator
begin_operator
goto p138 p137
0
1
0 0 44 43
30
end_operator
begin_operator
goto p138 p139
0
1
0 0 44 45
30
end_operator
begin_operator
goto p138 p163
0
1
0 0 44 72
30
end_operator
begin_operator
goto p139 p114
0
1
0 0 45 18
30
end_operator
begin_operator
goto p139 p138
0
1
0 0 45 44
30
end_operator
begin_operator
goto p139 p140
0
1
0 0 45 47
30
end_operator
begin_operator
goto p139 p164
0
1
0 0 45 73
30
end_operator
begin_operator
goto p14 p13
0
1
0 0 46 35
30
end_operator
begin_operator
goto p14 p15
0
1
0 0 46 57
30
end_operator
begin_operator
goto p14 p39
0
1
0 0 46 323
30
end_operator
begin_operator
goto p140 p115
0
1
0 0 47 19
30
end_operator
begin_operator
goto p140 p139
0
1
0 0 47 45
30
end_operator
begin_operator
goto p140 p141
0
1
0 0 47 48
30
end_operator
begin_operator
goto p140 p165
0
1
0 0 47 74
30
end_operator
begin_operator
goto p141 p116
0
1
0 0 48 20
30
end_operator
begin_operator
goto p141 p140
0
1
0 0 48 47
30
end_operator
begin_operator
goto p141 p142
0
1
0 0 48 49
30
end_operator
begin_operator
goto p141 p166
0
1
0 0 48 75
30
end_operator
begin_operator
goto p142 p117
0
1
0 0 49 21
30
end_operator
begin_operator
goto p142 p141
0
1
0 0 49 48
30
end_operator
begin_operator
goto p142 p143
0
1
0 0 49 50
30
end_operator
begin_operator
goto p142 p167
0
1
0 0 49 76
30
end_operator
begin_operator
goto p143 p118
0
1
0 0 50 22
30
end_operator
begin_operator
goto p143 p142
0
1
0 0 50 49
30
end_operator
begin_operator
goto p143 p144
0
1
0 0 50 51
30
end_operator
begin_operator
goto p143 p168
0
1
0 0 50 77
30
end_operator
begin_operator
goto p144 p119
0
1
0 0 51 23
30
end_operator
begin_operator
goto p144 p143
0
1
0 0 51 50
30
end_operator
begin_operator
goto p144 p145
0
1
0 0 51 52
30
end_operator
begin_operator
goto p144 p169
0
1
0 0 51 78
30
end_operator
begin_operator
goto p145 p120
0
1
0 0 52 25
30
end_operator
begin_operator
goto p145 p144
0
1
0 0 52 51
30
end_operator
begin_operator
goto p145 p146
0
1
0 0 52 53
30
end_operator
begin_operator
goto p145 p170
0
1
0 0 52 80
30
end_operator
begin_operator
goto p146 p121
0
1
0 0 53 26
30
end_operator
begin_operator
goto p146 p145
0
1
0 0 53 52
30
end_operator
begin_operator
goto p146 p147
0
1
0 0 53 54
30
end_operator
begin_operator
goto p146 p171
0
1
0 0 53 81
30
end_operator
begin_operator
goto p147 p122
0
1
0 0 54 27
30
end_operator
begin_operator
goto p147 p146
0
1
0 0 54 53
30
end_operator
begin_operator
goto p147 p148
0
1
0 0 54 55
30
end_operator
begin_operator
goto p147 p172
0
1
0 0 54 82
30
end_operator
begin_operator
goto p148 p123
0
1
0 0 55 28
30
end_operator
begin_operator
goto p148 p147
0
1
0 0 55 54
30
end_operator
begin_operator
goto p148 p149
0
1
0 0 55 56
30
end_operator
begin_operator
goto p148 p173
0
1
0 0 55 83
30
end_operator
begin_operator
goto p149 p124
0
1
0 0 56 29
30
end_operator
begin_operator
goto p149 p148
0
1
0 0 56 55
30
end_operator
begin_operator
goto p149 p174
0
1
0 0 56 84
30
end_operator
begin_operator
goto p15 p14
0
1
0 0 57 46
30
end_operator
begin_operator
goto p15 p16
0
1
0 0 57 68
30
end_operator
begin_operator
goto p15 p40
0
1
0 0 57 335
30
end_operator
begin_operator
goto p150 p125
0
1
0 0 58 30
30
end_operator
begin_operator
goto p150 p151
0
1
0 0 58 59
30
end_operator
begin_operator
goto p150 p175
0
1
0 0 58 85
30
end_operator
begin_operator
goto p151 p126
0
1
0 0 59 31
30
end_operator
begin_operator
goto p151 p150
0
1
0 0 59 58
30
end_operator
begin_operator
goto p151 p152
0
1
0 0 59 60
30
end_operator
begin_operator
goto p151 p176
0
1
0 0 59 86
30
end_operator
begin_operator
goto p152 p127
0
1
0 0 60 32
30
end_operator
begin_operator
goto p152 p151
0
1
0 0 60 59
30
end_operator
begin_operator
goto p152 p153
0
1
0 0 60 61
30
end_operator
begin_operator
goto p152 p177
0
1
0 0 60 87
30
end_operator
begin_operator
goto p153 p128
0
1
0 0 61 33
30
end_operator
begin_operator
goto p153 p152
0
1
0 0 61 60
30
end_operator
begin_operator
goto p153 p154
0
1
0 0 61 62
30
end_operator
begin_operator
goto p153 p178
0
1
0 0 61 88
30
end_operator
begin_operator
goto p154 p129
0
1
0 0 62 34
30
end_operator
begin_operator
goto p154 p153
0
1
0 0 62 61
30
end_operator
begin_operator
goto p154 p155
0
1
0 0 62 63
30
end_operator
begin_operator
goto p154 p179
0
1
0 0 62 89
30
end_operator
begin_operator
goto p155 p130
0
1
0 0 63 36
30
end_operator
begin_operator
goto p155 p154
0
1
0 0 63 62
30
end_operator
begin_operator
goto p155 p156
0
1
0 0 63 64
30
end_operator
begin_operator
goto p155 p180
0
1
0 0 63 91
30
end_operator
begin_operator
goto p156 p131
0
1
0 0 64 37
30
end_operator
begin_operator
goto p156 p155
0
1
0 0 64 63
30
end_operator
begin_operator
goto p156 p157
0
1
0 0 64 65
30
end_operator
begin_operator
goto p156 p181
0
1
0 0 64 92
30
end_operator
begin_operator
goto p157 p132
0
1
0 0 65 38
30
end_operator
begin_operator
goto p157 p156
0
1
0 0 65 64
30
end_operator
begin_operator
goto p157 p158
0
1
0 0 65 66
30
end_operator
begin_operator
goto p157 p182
0
1
0 0 65 93
30
end_operator
begin_operator
goto p158 p133
0
1
0 0 66 39
30
end_operator
begin_operator
goto p158 p157
0
1
0 0 66 65
30
end_operator
begin_operator
goto p158 p159
0
1
0 0 66 67
30
end_operator
begin_operator
goto p158 p183
0
1
0 0 66 94
30
end_operator
begin_operator
goto p159 p134
0
1
0 0 67 40
30
end_operator
begin_operator
goto p159 p158
0
1
0 0 67 66
30
end_operator
begin_operator
goto p159 p160
0
1
0 0 67 69
30
end_operator
begin_operator
goto p159 p184
0
1
0 0 67 95
30
end_operator
begin_operator
goto p16 p15
0
1
0 0 68 57
30
end_operator
begin_operator
goto p16 p17
0
1
0 0 68 79
30
end_operator
begin_operator
goto p16 p41
0
1
0 0 68 346
30
end_operator
begin_operator
goto p160 p135
0
1
0 0 69 41
30
end_operator
begin_operator
goto p160 p159
0
1
0 0 69 67
30
end_operator
begin_operator
goto p160 p161
0
1
0 0 69 70
30
end_operator
begin_operator
goto p160 p185
0
1
0 0 69 96
30
end_operator
begin_operator
goto p161 p136
0
1
0 0 70 42
30
end_operator
begin_operator
goto p161 p160
0
1
0 0 70 69
30
end_operator
begin_operator
goto p161 p162
0
1
0 0 70 71
30
end_operator
begin_operator
goto p161 p186
0
1
0 0 70 97
30
end_operator
begin_operator
goto p162 p137
0
1
0 0 71 43
30
end_operator
begin_operator
goto p162 p161
0
1
0 0 71 70
30
end_operator
begin_operator
goto p162 p163
0
1
0 0 71 72
30
end_operator
begin_operator
goto p162 p187
0
1
0 0 71 98
30
end_operator
begin_operator
goto p163 p138
0
1
0 0 72 44
30
end_operator
begin_operator
goto p163 p162
0
1
0 0 72 71
30
end_operator
begin_operator
goto p163 p164
0
1
0 0 72 73
30
end_operator
begin_operator
goto p163 p188
0
1
0 0 72 99
30
end_operator
begin_operator
goto p164 p139
0
1
0 0 73 45
30
end_operator
begin_operator
goto p164 p163
0
1
0 0 73 72
30
end_operator
begin_operator
goto p164 p165
0
1
0 0 73 74
30
end_operator
begin_operator
goto p164 p189
0
1
0 0 73 100
30
end_operator
begin_operator
goto p165 p140
0
1
0 0 74 47
30
end_operator
begin_operator
goto p165 p164
0
1
0 0 74 73
30
end_operator
begin_operator
goto p165 p166
0
1
0 0 74 75
30
end_operator
begin_operator
goto p165 p190
0
1
0 0 74 102
30
end_operator
begin_operator
goto p166 p141
0
1
0 0 75 48
30
end_operator
begin_operator
goto p166 p165
0
1
0 0 75 74
30
end_operator
begin_operator
goto p166 p167
0
1
0 0 75 76
30
end_operator
begin_operator
goto p166 p191
0
1
0 0 75 103
30
end_operator
begin_operator
goto p167 p142
0
1
0 0 76 49
30
end_operator
begin_operator
goto p167 p166
0
1
0 0 76 75
30
end_operator
begin_operator
goto p167 p168
0
1
0 0 76 77
30
end_operator
begin_operator
goto p167 p192
0
1
0 0 76 104
30
end_operator
begin_operator
goto p168 p143
0
1
0 0 77 50
30
end_operator
begin_operator
goto p168 p167
0
1
0 0 77 76
30
end_operator
begin_operator
goto p168 p169
0
1
0 0 77 78
30
end_operator
begin_operator
goto p168 p193
0
1
0 0 77 105
30
end_operator
begin_operator
goto p169 p144
0
1
0 0 78 51
30
end_operator
begin_operator
goto p169 p168
0
1
0 0 78 77
30
end_operator
begin_operator
goto p169 p170
0
1
0 0 78 80
30
end_operator
begin_operator
goto p169 p194
0
1
0 0 78 106
30
end_operator
begin_operator
goto p17 p16
0
1
0 0 79 68
30
end_operator
begin_operator
goto p17 p18
0
1
0 0 79 90
30
end_operator
begin_operator
goto p17 p42
0
1
0 0 79 357
30
end_operator
begin_operator
goto p170 p145
0
1
0 0 80 52
30
end_operator
begin_operator
goto p170 p169
0
1
0 0 80 78
30
end_operator
begin_operator
goto p170 p171
0
1
0 0 80 81
30
end_operator
begin_operator
goto p170 p195
0
1
0 0 80 107
30
end_operator
begin_operator
goto p171 p146
0
1
0 0 81 53
30
end_operator
begin_operator
goto p171 p170
0
1
0 0 81 80
30
end_operator
begin_operator
goto p171 p172
0
1
0 0 81 82
30
end_operator
begin_operator
goto p171 p196
0
1
0 0 81 108
30
end_operator
begin_operator
goto p172 p147
0
1
0 0 82 54
30
end_operator
begin_operator
goto p172 p171
0
1
0 0 82 81
30
end_operator
begin_operator
goto p172 p173
0
1
0 0 82 83
30
end_operator
begin_operator
goto p172 p197
0
1
0 0 82 109
30
end_operator
begin_operator
goto p173 p148
0
1
0 0 83 55
30
end_operator
begin_operator
goto p173 p172
0
1
0 0 83 82
30
end_operator
begin_operator
goto p173 p174
0
1
0 0 83 84
30
end_operator
begin_operator
goto p173 p198
0
1
0 0 83 110
30
end_operator
begin_operator
goto p174 p149
0
1
0 0 84 56
30
end_operator
begin_operator
goto p174 p173
0
1
0 0 84 83
30
end_operator
begin_operator
goto p174 p199
0
1
0 0 84 111
30
end_operator
begin_operator
goto p175 p150
0
1
0 0 85 58
30
end_operator
begin_operator
goto p175 p176
0
1
0 0 85 86
30
end_operator
begin_operator
goto p175 p200
0
1
0 0 85 114
30
end_operator
begin_operator
goto p176 p151
0
1
0 0 86 59
30
end_operator
begin_operator
goto p176 p175
0
1
0 0 86 85
30
end_operator
begin_operator
goto p176 p177
0
1
0 0 86 87
30
end_operator
begin_operator
goto p176 p201
0
1
0 0 86 115
30
end_operator
begin_operator
goto p177 p152
0
1
0 0 87 60
30
end_operator
begin_operator
goto p177 p176
0
1
0 0 87 86
30
end_operator
begin_operator
goto p177 p178
0
1
0 0 87 88
30
end_operator
begin_operator
goto p177 p202
0
1
0 0 87 116
30
end_operator
begin_operator
goto p178 p153
0
1
0 0 88 61
30
end_operator
begin_operator
goto p178 p177
0
1
0 0 88 87
30
end_operator
begin_operator
goto p178 p179
0
1
0 0 88 89
30
end_operator
begin_operator
goto p178 p203
0
1
0 0 88 117
30
end_operator
begin_operator
goto p179 p154
0
1
0 0 89 62
30
end_operator
begin_operator
goto p179 p178
0
1
0 0 89 88
30
end_operator
begin_operator
goto p179 p180
0
1
0 0 89 91
30
end_operator
begin_operator
goto p179 p204
0
1
0 0 89 118
30
end_operator
begin_operator
goto p18 p17
0
1
0 0 90 79
30
end_operator
begin_operator
goto p18 p19
0
1
0 0 90 101
30
end_operator
begin_operator
goto p18 p43
0
1
0 0 90 363
30
end_operator
begin_operator
goto p180 p155
0
1
0 0 91 63
30
end_operator
begin_operator
goto p180 p179
0
1
0 0 91 89
30
end_operator
begin_operator
goto p180 p181
0
1
0 0 91 92
30
end_operator
begin_operator
goto p180 p205
0
1
0 0 91 119
30
end_operator
begin_operator
goto p181 p156
0
1
0 0 92 64
30
end_operator
begin_operator
goto p181 p180
0
1
0 0 92 91
30
end_operator
begin_operator
goto p181 p182
0
1
0 0 92 93
30
end_operator
begin_operator
goto p181 p206
0
1
0 0 92 120
30
end_operator
begin_operator
goto p182 p157
0
1
0 0 93 65
30
end_operator
begin_operator
goto p182 p181
0
1
0 0 93 92
30
end_operator
begin_operator
goto p182 p183
0
1
0 0 93 94
30
end_operator
begin_operator
goto p182 p207
0
1
0 0 93 121
30
end_operator
begin_operator
goto p183 p158
0
1
0 0 94 66
30
end_operator
begin_operator
goto p183 p182
0
1
0 0 94 93
30
end_operator
begin_operator
goto p183 p184
0
1
0 0 94 95
30
end_operator
begin_operator
goto p183 p208
0
1
0 0 94 122
30
end_operator
begin_operator
goto p184 p159
0
1
0 0 95 67
30
end_operator
begin_operator
goto p184 p183
0
1
0 0 95 94
30
end_operator
begin_operator
goto p184 p185
0
1
0 0 95 96
30
end_operator
begin_operator
goto p184 p209
0
1
0 0 95 123
30
end_operator
begin_operator
goto p185 p160
0
1
0 0 96 69
30
end_operator
begin_operator
goto p185 p184
0
1
0 0 96 95
30
end_operator
begin_operator
goto p185 p186
0
1
0 0 96 97
30
end_operator
begin_operator
goto p185 p210
0
1
0 0 96 125
30
end_operator
begin_operator
goto p186 p161
0
1
0 0 97 70
30
end_operator
begin_operator
goto p186 p185
0
1
0 0 97 96
30
end_operator
begin_operator
goto p186 p187
0
1
0 0 97 98
30
end_operator
begin_operator
goto p186 p211
0
1
0 0 97 126
30
end_operator
begin_operator
goto p187 p162
0
1
0 0 98 71
30
end_operator
begin_operator
goto p187 p186
0
1
0 0 98 97
30
end_operator
begin_operator
goto p187 p188
0
1
0 0 98 99
30
end_operator
begin_operator
goto p187 p212
0
1
0 0 98 127
30
end_operator
begin_operator
goto p188 p163
0
1
0 0 99 72
30
end_operator
begin_operator
goto p188 p187
0
1
0 0 99 98
30
end_operator
begin_operator
goto p188 p189
0
1
0 0 99 100
30
end_operator
begin_operator
goto p188 p213
0
1
0 0 99 128
30
end_operator
begin_operator
goto p189 p164
0
1
0 0 100 73
30
end_operator
begin_operator
goto p189 p188
0
1
0 0 100 99
30
end_operator
begin_operator
goto p189 p190
0
1
0 0 100 102
30
end_operator
begin_operator
goto p189 p214
0
1
0 0 100 129
30
end_operator
begin_operator
goto p19 p18
0
1
0 0 101 90
30
end_operator
begin_operator
goto p19 p20
0
1
0 0 101 113
30
end_operator
begin_operator
goto p19 p44
0
1
0 0 101 364
30
end_operator
begin_operator
goto p190 p165
0
1
0 0 102 74
30
end_operator
begin_operator
goto p190 p189
0
1
0 0 102 100
30
end_operator
begin_operator
goto p190 p191
0
1
0 0 102 103
30
end_operator
begin_operator
goto p190 p215
0
1
0 0 102 130
30
end_operator
begin_operator
goto p191 p166
0
1
0 0 103 75
30
end_operator
begin_operator
goto p191 p190
0
1
0 0 103 102
30
end_operator
begin_operator
goto p191 p192
0
1
0 0 103 104
30
end_operator
begin_operator
goto p191 p216
0
1
0 0 103 131
30
end_operator
begin_operator
goto p192 p167
0
1
0 0 104 76
30
end_operator
begin_operator
goto p192 p191
0
1
0 0 104 103
30
end_operator
begin_operator
goto p192 p193
0
1
0 0 104 105
30
end_operator
begin_operator
goto p192 p217
0
1
0 0 104 132
30
end_operator
begin_operator
goto p193 p168
0
1
0 0 105 77
30
end_operator
begin_operator
goto p193 p192
0
1
0 0 105 104
30
end_operator
begin_operator
goto p193 p194
0
1
0 0 105 106
30
end_operator
begin_operator
goto p193 p218
0
1
0 0 105 133
30
end_operator
begin_operator
goto p194 p169
0
1
0 0 106 78
30
end_operator
begin_operator
goto p194 p193
0
1
0 0 106 105
30
end_operator
begin_operator
goto p194 p195
0
1
0 0 106 107
30
end_operator
begin_operator
goto p194 p219
0
1
0 0 106 134
30
end_operator
begin_operator
goto p195 p170
0
1
0 0 107 80
30
end_operator
begin_operator
goto p195 p194
0
1
0 0 107 106
30
end_operator
begin_operator
goto p195 p196
0
1
0 0 107 108
30
end_operator
begin_operator
goto p195 p220
0
1
0 0 107 136
30
end_operator
begin_operator
goto p196 p171
0
1
0 0 108 81
30
end_operator
begin_operator
goto p196 p195
0
1
0 0 108 107
30
end_operator
begin_operator
goto p196 p197
0
1
0 0 108 109
30
end_operator
begin_operator
goto p196 p221
0
1
0 0 108 137
30
end_operator
begin_operator
goto p197 p172
0
1
0 0 109 82
30
end_operator
begin_operator
goto p197 p196
0
1
0 0 109 108
30
end_operator
begin_operator
goto p197 p198
0
1
0 0 109 110
30
end_operator
begin_operator
goto p197 p222
0
1
0 0 109 138
30
end_operator
begin_operator
goto p198 p173
0
1
0 0 110 83
30
end_operator
begin_operator
goto p198 p197
0
1
0 0 110 109
30
end_operator
begin_operator
goto p198 p199
0
1
0 0 110 111
30
end_operator
begin_operator
goto p198 p223
0
1
0 0 110 139
30
end_operator
begin_operator
goto p199 p174
0
1
0 0 111 84
30
end_operator
begin_operator
goto p199 p198
0
1
0 0 111 110
30
end_operator
begin_operator
goto p199 p224
0
1
0 0 111 140
30
end_operator
begin_operator
goto p2 p1
0
1
0 0 112 1
30
end_operator
begin_operator
goto p2 p27
0
1
0 0 112 190
30
end_operator
begin_operator
goto p2 p3
0
1
0 0 112 223
30
end_operator
begin_operator
goto p20 p19
0
1
0 0 113 101
30
end_operator
begin_operator
goto p20 p21
0
1
0 0 113 124
30
end_operator
begin_operator
goto p20 p45
0
1
0 0 113 365
30
end_operator
begin_operator
goto p200 p175
0
1
0 0 114 85
30
end_operator
begin_operator
goto p200 p201
0
1
0 0 114 115
30
end_operator
begin_operator
goto p200 p225
0
1
0 0 114 141
30
end_operator
begin_operator
goto p201 p176
0
1
0 0 115 86
30
end_operator
begin_operator
goto p201 p200
0
1
0 0 115 114
30
end_operator
begin_operator
goto p201 p202
0
1
0 0 115 116
30
end_operator
begin_operator
goto p201 p226
0
1
0 0 115 142
30
end_operator
begin_operator
goto p202 p177
0
1
0 0 116 87
30
end_operator
begin_operator
goto p202 p201
0
1
0 0 116 115
30
end_operator
begin_operator
goto p202 p203
0
1
0 0 116 117
30
end_operator
begin_operator
goto p202 p227
0
1
0 0 116 143
30
end_operator
begin_operator
goto p203 p178
0
1
0 0 117 88
30
end_operator
begin_operator
goto p203 p202
0
1
0 0 117 116
30
end_operator
begin_operator
goto p203 p204
0
1
0 0 117 118
30
end_operator
begin_operator
goto p203 p228
0
1
0 0 117 144
30
end_operator
begin_operator
goto p204 p179
0
1
0 0 118 89
30
end_operator
begin_operator
goto p204 p203
0
1
0 0 118 117
30
end_operator
begin_operator
goto p204 p205
0
1
0 0 118 119
30
end_operator
begin_operator
goto p204 p229
0
1
0 0 118 145
30
end_operator
begin_operator
goto p205 p180
0
1
0 0 119 91
30
end_operator
begin_operator
goto p205 p204
0
1
0 0 119 118
30
end_operator
begin_operator
goto p205 p206
0
1
0 0 119 120
30
end_operator
begin_operator
goto p205 p230
0
1
0 0 119 147
30
end_operator
begin_operator
goto p206 p181
0
1
0 0 120 92
30
end_operator
begin_operator
goto p206 p205
0
1
0 0 120 119
30
end_operator
begin_operator
goto p206 p207
0
1
0 0 120 121
30
end_operator
begin_operator
goto p206 p231
0
1
0 0 120 148
30
end_operator
begin_operator
goto p207 p182
0
1
0 0 121 93
30
end_operator
begin_operator
goto p207 p206
0
1
0 0 121 120
30
end_operator
begin_operator
goto p207 p208
0
1
0 0 121 122
30
end_operator
begin_operator
goto p207 p232
0
1
0 0 121 149
30
end_operator
begin_operator
goto p208 p183
0
1
0 0 122 94
30
end_operator
begin_operator
goto p208 p207
0
1
0 0 122 121
30
end_operator
begin_operator
goto p208 p209
0
1
0 0 122 123
30
end_operator
begin_operator
goto p208 p233
0
1
0 0 122 150
30
end_operator
begin_operator
goto p209 p184
0
1
0 0 123 95
30
end_operator
begin_operator
goto p209 p208
0
1
0 0 123 122
30
end_operator
begin_operator
goto p209 p210
0
1
0 0 123 125
30
end_operator
begin_operator
goto p209 p234
0
1
0 0 123 151
30
end_operator
begin_operator
goto p21 p20
0
1
0 0 124 113
30
end_operator
begin_operator
goto p21 p22
0
1
0 0 124 135
30
end_operator
begin_operator
goto p21 p46
0
1
0 0 124 366
30
end_operator
begin_operator
goto p210 p185
0
1
0 0 125 96
30
end_operator
begin_operator
goto p210 p209
0
1
0 0 125 123
30
end_operator
begin_operator
goto p210 p211
0
1
0 0 125 126
30
end_operator
begin_operator
goto p210 p235
0
1
0 0 125 152
30
end_operator
begin_operator
goto p211 p186
0
1
0 0 126 97
30
end_operator
begin_operator
goto p211 p210
0
1
0 0 126 125
30
end_operator
begin_operator
goto p211 p212
0
1
0 0 126 127
30
end_operator
begin_operator
goto p211 p236
0
1
0 0 126 153
30
end_operator
begin_operator
goto p212 p187
0
1
0 0 127 98
30
end_operator
begin_operator
goto p212 p211
0
1
0 0 127 126
30
end_operator
begin_operator
goto p212 p213
0
1
0 0 127 128
30
end_operator
begin_operator
goto p212 p237
0
1
0 0 127 154
30
end_operator
begin_operator
goto p213 p188
0
1
0 0 128 99
30
end_operator
begin_operator
goto p213 p212
0
1
0 0 128 127
30
end_operator
begin_operator
goto p213 p214
0
1
0 0 128 129
30
end_operator
begin_operator
goto p213 p238
0
1
0 0 128 155
30
end_operator
begin_operator
goto p214 p189
0
1
0 0 129 100
30
end_operator
begin_operator
goto p214 p213
0
1
0 0 129 128
30
end_operator
begin_operator
goto p214 p215
0
1
0 0 129 130
30
end_operator
begin_operator
goto p214 p239
0
1
0 0 129 156
30
end_operator
begin_operator
goto p215 p190
0
1
0 0 130 102
30
end_operator
begin_operator
goto p215 p214
0
1
0 0 130 129
30
end_operator
begin_operator
goto p215 p216
0
1
0 0 130 131
30
end_operator
begin_operator
goto p215 p240
0
1
0 0 130 158
30
end_operator
begin_operator
goto p216 p191
0
1
0 0 131 103
30
end_operator
begin_operator
goto p216 p215
0
1
0 0 131 130
30
end_operator
begin_operator
goto p216 p217
0
1
0 0 131 132
30
end_operator
begin_operator
goto p216 p241
0
1
0 0 131 159
30
end_operator
begin_operator
goto p217 p192
0
1
0 0 132 104
30
end_operator
begin_operator
goto p217 p216
0
1
0 0 132 131
30
end_operator
begin_operator
goto p217 p218
0
1
0 0 132 133
30
end_operator
begin_operator
goto p217 p242
0
1
0 0 132 160
30
end_operator
begin_operator
goto p218 p193
0
1
0 0 133 105
30
end_operator
begin_operator
goto p218 p217
0
1
0 0 133 132
30
end_operator
begin_operator
goto p218 p219
0
1
0 0 133 134
30
end_operator
begin_operator
goto p218 p243
0
1
0 0 133 161
30
end_operator
begin_operator
goto p219 p194
0
1
0 0 134 106
30
end_operator
begin_operator
goto p219 p218
0
1
0 0 134 133
30
end_operator
begin_operator
goto p219 p220
0
1
0 0 134 136
30
end_operator
begin_operator
goto p219 p244
0
1
0 0 134 162
30
end_operator
begin_operator
goto p22 p21
0
1
0 0 135 124
30
end_operator
begin_operator
goto p22 p23
0
1
0 0 135 146
30
end_operator
begin_operator
goto p22 p47
0
1
0 0 135 367
30
end_operator
begin_operator
goto p220 p195
0
1
0 0 136 107
30
end_operator
begin_operator
goto p220 p219
0
1
0 0 136 134
30
end_operator
begin_operator
goto p220 p221
0
1
0 0 136 137
30
end_operator
begin_operator
goto p220 p245
0
1
0 0 136 163
30
end_operator
begin_operator
goto p221 p196
0
1
0 0 137 108
30
end_operator
begin_operator
goto p221 p220
0
1
0 0 137 136
30
end_operator
begin_operator
goto p221 p222
0
1
0 0 137 138
30
end_operator
begin_operator
goto p221 p246
0
1
0 0 137 164
30
end_operator
begin_operator
goto p222 p197
0
1
0 0 138 109
30
end_operator
begin_operator
goto p222 p221
0
1
0 0 138 137
30
end_operator
begin_operator
goto p222 p223
0
1
0 0 138 139
30
end_operator
begin_operator
goto p222 p247
0
1
0 0 138 165
30
end_operator
begin_operator
goto p223 p198
0
1
0 0 139 110
30
end_operator
begin_operator
goto p223 p222
0
1
0 0 139 138
30
end_operator
begin_operator
goto p223 p224
0
1
0 0 139 140
30
end_operator
begin_operator
goto p223 p248
0
1
0 0 139 166
30
end_operator
begin_operator
goto p224 p199
0
1
0 0 140 111
30
end_operator
begin_operator
goto p224 p223
0
1
0 0 140 139
30
end_operator
begin_operator
goto p224 p249
0
1
0 0 140 167
30
end_operator
begin_operator
goto p225 p200
0
1
0 0 141 114
30
end_operator
begin_operator
goto p225 p226
0
1
0 0 141 142
30
end_operator
begin_operator
goto p225 p250
0
1
0 0 141 169
30
end_operator
begin_operator
goto p226 p201
0
1
0 0 142 115
30
end_operator
begin_operator
goto p226 p225
0
1
0 0 142 141
30
end_operator
begin_operator
goto p226 p227
0
1
0 0 142 143
30
end_operator
begin_operator
goto p226 p251
0
1
0 0 142 170
30
end_operator
begin_operator
goto p227 p202
0
1
0 0 143 116
30
end_operator
begin_operator
goto p227 p226
0
1
0 0 143 142
30
end_operator
begin_operator
goto p227 p228
0
1
0 0 143 144
30
end_operator
begin_operator
goto p227 p252
0
1
0 0 143 171
30
end_operator
begin_operator
goto p228 p203
0
1
0 0 144 117
30
end_operator
begin_operator
goto p228 p227
0
1
0 0 144 143
30
end_operator
begin_operator
goto p228 p229
0
1
0 0 144 145
30
end_operator
begin_operator
goto p228 p253
0
1
0 0 144 172
30
end_operator
begin_operator
goto p229 p204
0
1
0 0 145 118
30
end_operator
begin_operator
goto p229 p228
0
1
0 0 145 144
30
end_operator
begin_operator
goto p229 p230
0
1
0 0 145 147
30
end_operator
begin_operator
goto p229 p254
0
1
0 0 145 173
30
end_operator
begin_operator
goto p23 p22
0
1
0 0 146 135
30
end_operator
begin_operator
goto p23 p24
0
1
0 0 146 157
30
end_operator
begin_operator
goto p23 p48
0
1
0 0 146 368
30
end_operator
begin_operator
goto p230 p205
0
1
0 0 147 119
30
end_operator
begin_operator
goto p230 p229
0
1
0 0 147 145
30
end_operator
begin_operator
goto p230 p231
0
1
0 0 147 148
30
end_operator
begin_operator
goto p230 p255
0
1
0 0 147 174
30
end_operator
begin_operator
goto p231 p206
0
1
0 0 148 120
30
end_operator
begin_operator
goto p231 p230
0
1
0 0 148 147
30
end_operator
begin_operator
goto p231 p232
0
1
0 0 148 149
30
end_operator
begin_operator
goto p231 p256
0
1
0 0 148 175
30
end_operator
begin_operator
goto p232 p207
0
1
0 0 149 121
30
end_operator
begin_operator
goto p232 p231
0
1
0 0 149 148
30
end_operator
begin_operator
goto p232 p233
0
1
0 0 149 150
30
end_operator
begin_operator
goto p232 p257
0
1
0 0 149 176
30
end_operator
begin_operator
goto p233 p208
0
1
0 0 150 122
30
end_operator
begin_operator
goto p233 p232
0
1
0 0 150 149
30
end_operator
begin_operator
goto p233 p234
0
1
0 0 150 151
30
end_operator
begin_operator
goto p233 p258
0
1
0 0 150 177
30
end_operator
begin_operator
goto p234 p209
0
1
0 0 151 123
30
end_operator
begin_operator
goto p234 p233
0
1
0 0 151 150
30
end_operator
begin_operator
goto p234 p235
0
1
0 0 151 152
30
end_operator
begin_operator
goto p234 p259
0
1
0 0 151 178
30
end_operator
begin_operator
goto p235 p210
0
1
0 0 152 125
30
end_operator
begin_operator
goto p235 p234
0
1
0 0 152 151
30
end_operator
begin_operator
goto p235 p236
0
1
0 0 152 153
30
end_operator
begin_operator
goto p235 p260
0
1
0 0 152 180
30
end_operator
begin_operator
goto p236 p211
0
1
0 0 153 126
30
end_operator
begin_operator
goto p236 p235
0
1
0 0 153 152
30
end_operator
begin_operator
goto p236 p237
0
1
0 0 153 154
30
end_operator
begin_operator
goto p236 p261
0
1
0 0 153 181
30
end_operator
begin_operator
goto p237 p212
0
1
0 0 154 127
30
end_operator
begin_operator
goto p237 p236
0
1
0 0 154 153
30
end_operator
begin_operator
goto p237 p238
0
1
0 0 154 155
30
end_operator
begin_operator
goto p237 p262
0
1
0 0 154 182
30
end_operator
begin_operator
goto p238 p213
0
1
0 0 155 128
30
end_operator
begin_operator
goto p238 p237
0
1
0 0 155 154
30
end_operator
begin_operator
goto p238 p239
0
1
0 0 155 156
30
end_operator
begin_operator
goto p238 p263
0
1
0 0 155 183
30
end_operator
begin_operator
goto p239 p214
0
1
0 0 156 129
30
end_operator
begin_operator
goto p239 p238
0
1
0 0 156 155
30
end_operator
begin_operator
goto p239 p240
0
1
0 0 156 158
30
end_operator
begin_operator
goto p239 p264
0
1
0 0 156 184
30
end_operator
begin_operator
goto p24 p23
0
1
0 0 157 146
30
end_operator
begin_operator
goto p24 p49
0
1
0 0 157 369
30
end_operator
begin_operator
goto p240 p215
0
1
0 0 158 130
30
end_operator
begin_operator
goto p240 p239
0
1
0 0 158 156
30
end_operator
begin_operator
goto p240 p241
0
1
0 0 158 159
30
end_operator
begin_operator
goto p240 p265
0
1
0 0 158 185
30
end_operator
begin_operator
goto p241 p216
0
1
0 0 159 131
30
end_operator
begin_operator
goto p241 p240
0
1
0 0 159 158
30
end_operator
begin_operator
goto p241 p242
0
1
0 0 159 160
30
end_operator
begin_operator
goto p241 p266
0
1
0 0 159 186
30
end_operator
begin_operator
goto p242 p217
0
1
0 0 160 132
30
end_operator
begin_operator
goto p242 p241
0
1
0 0 160 159
30
end_operator
begin_operator
goto p242 p243
0
1
0 0 160 161
30
end_operator
begin_operator
goto p242 p267
0
1
0 0 160 187
30
end_operator
begin_operator
goto p243 p218
0
1
0 0 161 133
30
end_operator
begin_operator
goto p243 p242
0
1
0 0 161 160
30
end_operator
begin_operator
goto p243 p244
0
1
0 0 161 162
30
end_operator
begin_operator
goto p243 p268
0
1
0 0 161 188
30
end_operator
begin_operator
goto p244 p219
0
1
0 0 162 134
30
end_operator
begin_operator
goto p244 p243
0
1
0 0 162 161
30
end_operator
begin_operator
goto p244 p245
0
1
0 0 162 163
30
end_operator
begin_operator
goto p244 p269
0
1
0 0 162 189
30
end_operator
begin_operator
goto p245 p220
0
1
0 0 163 136
30
end_operator
begin_operator
goto p245 p244
0
1
0 0 163 162
30
end_operator
begin_operator
goto p245 p246
0
1
0 0 163 164
30
end_operator
begin_operator
goto p245 p270
0
1
0 0 163 191
30
end_operator
begin_operator
goto p246 p221
0
1
0 0 164 137
30
end_operator
begin_operator
goto p246 p245
0
1
0 0 164 163
30
end_operator
begin_operator
goto p246 p247
0
1
0 0 164 165
30
end_operator
begin_operator
goto p246 p271
0
1
0 0 164 192
30
end_operator
begin_operator
goto p247 p222
0
1
0 0 165 138
30
end_operator
begin_operator
goto p247 p246
0
1
0 0 165 164
30
end_operator
begin_operator
goto p247 p248
0
1
0 0 165 166
30
end_operator
begin_operator
goto p247 p272
0
1
0 0 165 193
30
end_operator
begin_operator
goto p248 p223
0
1
0 0 166 139
30
end_operator
begin_operator
goto p248 p247
0
1
0 0 166 165
30
end_operator
begin_operator
goto p248 p249
0
1
0 0 166 167
30
end_operator
begin_operator
goto p248 p273
0
1
0 0 166 194
30
end_operator
begin_operator
goto p249 p224
0
1
0 0 167 140
30
end_operator
begin_operator
goto p249 p248
0
1
0 0 167 166
30
end_operator
begin_operator
goto p249 p274
0
1
0 0 167 195
30
end_operator
begin_operator
goto p25 p0
0
1
0 0 168 0
30
end_operator
begin_operator
goto p25 p26
0
1
0 0 168 179
30
end_operator
begin_operator
goto p25 p50
0
1
0 0 168 371
30
end_operator
begin_operator
goto p250 p225
0
1
0 0 169 141
30
end_operator
begin_operator
goto p250 p251
0
1
0 0 169 170
30
end_operator
begin_operator
goto p250 p275
0
1
0 0 169 196
30
end_operator
begin_operator
goto p251 p226
0
1
0 0 170 142
30
end_operator
begin_operator
goto p251 p250
0
1
0 0 170 169
30
end_operator
begin_operator
goto p251 p252
0
1
0 0 170 171
30
end_operator
begin_operator
goto p251 p276
0
1
0 0 170 197
30
end_operator
begin_operator
goto p252 p227
0
1
0 0 171 143
30
end_operator
begin_operator
goto p252 p251
0
1
0 0 171 170
30
end_operator
begin_operator
goto p252 p253
0
1
0 0 171 172
30
end_operator
begin_operator
goto p252 p277
0
1
0 0 171 198
30
end_operator
begin_operator
goto p253 p228
0
1
0 0 172 144
30
end_operator
begin_operator
goto p253 p252
0
1
0 0 172 171
30
end_operator
begin_operator
goto p253 p254
0
1
0 0 172 173
30
end_operator
begin_operator
goto p253 p278
0
1
0 0 172 199
30
end_operator
begin_operator
goto p254 p229
0
1
0 0 173 145
30
end_operator
begin_operator
goto p254 p253
0
1
0 0 173 172
30
end_operator
begin_operator
goto p254 p255
0
1
0 0 173 174
30
end_operator
begin_operator
goto p254 p279
0
1
0 0 173 200
30
end_operator
begin_operator
goto p255 p230
0
1
0 0 174 147
30
end_operator
begin_operator
goto p255 p254
0
1
0 0 174 173
30
end_operator
begin_operator
goto p255 p256
0
1
0 0 174 175
30
end_operator
begin_operator
goto p255 p280
0
1
0 0 174 202
30
end_operator
begin_operator
goto p256 p231
0
1
0 0 175 148
30
end_operator
begin_operator
goto p256 p255
0
1
0 0 175 174
30
end_operator
begin_operator
goto p256 p257
0
1
0 0 175 176
30
end_operator
begin_operator
goto p256 p281
0
1
0 0 175 203
30
end_operator
begin_operator
goto p257 p232
0
1
0 0 176 149
30
end_operator
begin_operator
goto p257 p256
0
1
0 0 176 175
30
end_operator
begin_operator
goto p257 p258
0
1
0 0 176 177
30
end_operator
begin_operator
goto p257 p282
0
1
0 0 176 204
30
end_operator
begin_operator
goto p258 p233
0
1
0 0 177 150
30
end_operator
begin_operator
goto p258 p257
0
1
0 0 177 176
30
end_operator
begin_operator
goto p258 p259
0
1
0 0 177 178
30
end_operator
begin_operator
goto p258 p283
0
1
0 0 177 205
30
end_operator
begin_operator
goto p259 p234
0
1
0 0 178 151
30
end_operator
begin_operator
goto p259 p258
0
1
0 0 178 177
30
end_operator
begin_operator
goto p259 p260
0
1
0 0 178 180
30
end_operator
begin_operator
goto p259 p284
0
1
0 0 178 206
30
end_operator
begin_operator
goto p26 p1
0
1
0 0 179 1
30
end_operator
begin_operator
goto p26 p25
0
1
0 0 179 168
30
end_operator
begin_operator
goto p26 p27
0
1
0 0 179 190
30
end_operator
begin_operator
goto p26 p51
0
1
0 0 179 372
30
end_operator
begin_operator
goto p260 p235
0
1
0 0 180 152
30
end_operator
begin_operator
goto p260 p259
0
1
0 0 180 178
30
end_operator
begin_operator
goto p260 p261
0
1
0 0 180 181
30
end_operator
begin_operator
goto p260 p285
0
1
0 0 180 207
30
end_operator
begin_operator
goto p261 p236
0
1
0 0 181 153
30
end_operator
begin_operator
goto p261 p260
0
1
0 0 181 180
30
end_operator
begin_operator
goto p261 p262
0
1
0 0 181 182
30
end_operator
begin_operator
goto p261 p286
0
1
0 0 181 208
30
end_operator
begin_operator
goto p262 p237
0
1
0 0 182 154
30
end_operator
begin_operator
goto p262 p261
0
1
0 0 182 181
30
end_operator
begin_operator
goto p262 p263
0
1
0 0 182 183
30
end_operator
begin_operator
goto p262 p287
0
1
0 0 182 209
30
end_operator
begin_operator
goto p263 p238
0
1
0 0 183 155
30
end_operator
begin_operator
goto p263 p262
0
1
0 0 183 182
30
end_operator
begin_operator
goto p263 p264
0
1
0 0 183 184
30
end_operator
begin_operator
goto p263 p288
0
1
0 0 183 210
30
end_operator
begin_operator
goto p264 p239
0
1
0 0 184 156
30
end_operator
begin_operator
goto p264 p263
0
1
0 0 184 183
30
end_operator
begin_operator
goto p264 p265
0
1
0 0 184 185
30
end_operator
begin_operator
goto p264 p289
0
1
0 0 184 211
30
end_operator
begin_operator
goto p265 p240
0
1
0 0 185 158
30
end_operator
begin_operator
goto p265 p264
0
1
0 0 185 184
30
end_operator
begin_operator
goto p265 p266
0
1
0 0 185 186
30
end_operator
begin_operator
goto p265 p290
0
1
0 0 185 213
30
end_operator
begin_operator
goto p266 p241
0
1
0 0 186 159
30
end_operator
begin_operator
goto p266 p265
0
1
0 0 186 185
30
end_operator
begin_operator
goto p266 p267
0
1
0 0 186 187
30
end_operator
begin_operator
goto p266 p291
0
1
0 0 186 214
30
end_operator
begin_operator
goto p267 p242
0
1
0 0 187 160
30
end_operator
begin_operator
goto p267 p266
0
1
0 0 187 186
30
end_operator
begin_operator
goto p267 p268
0
1
0 0 187 188
30
end_operator
begin_operator
goto p267 p292
0
1
0 0 187 215
30
end_operator
begin_operator
goto p268 p243
0
1
0 0 188 161
30
end_operator
begin_operator
goto p268 p267
0
1
0 0 188 187
30
end_operator
begin_operator
goto p268 p269
0
1
0 0 188 189
30
end_operator
begin_operator
goto p268 p293
0
1
0 0 188 216
30
end_operator
begin_operator
goto p269 p244
0
1
0 0 189 162
30
end_operator
begin_operator
goto p269 p268
0
1
0 0 189 188
30
end_operator
begin_operator
goto p269 p270
0
1
0 0 189 191
30
end_operator
begin_operator
goto p269 p294
0
1
0 0 189 217
30
end_operator
begin_operator
goto p27 p2
0
1
0 0 190 112
30
end_operator
begin_operator
goto p27 p26
0
1
0 0 190 179
30
end_operator
begin_operator
goto p27 p28
0
1
0 0 190 201
30
end_operator
begin_operator
goto p27 p52
0
1
0 0 190 373
30
end_operator
begin_operator
goto p270 p245
0
1
0 0 191 163
30
end_operator
begin_operator
goto p270 p269
0
1
0 0 191 189
30
end_operator
begin_operator
goto p270 p271
0
1
0 0 191 192
30
end_operator
begin_operator
goto p270 p295
0
1
0 0 191 218
30
end_operator
begin_operator
goto p271 p246
0
1
0 0 192 164
30
end_operator
begin_operator
goto p271 p270
0
1
0 0 192 191
30
end_operator
begin_operator
goto p271 p272
0
1
0 0 192 193
30
end_operator
begin_operator
goto p271 p296
0
1
0 0 192 219
30
end_operator
begin_operator
goto p272 p247
0
1
0 0 193 165
30
end_operator
begin_operator
goto p272 p271
0
1
0 0 193 192
30
end_operator
begin_operator
goto p272 p273
0
1
0 0 193 194
30
end_operator
begin_operator
goto p272 p297
0
1
0 0 193 220
30
end_operator
begin_operator
goto p273 p248
0
1
0 0 194 166
30
end_operator
begin_operator
goto p273 p272
0
1
0 0 194 193
30
end_operator
begin_operator
goto p273 p274
0
1
0 0 194 195
30
end_operator
begin_operator
goto p273 p298
0
1
0 0 194 221
30
end_operator
begin_operator
goto p274 p249
0
1
0 0 195 167
30
end_operator
begin_operator
goto p274 p273
0
1
0 0 195 194
30
end_operator
begin_operator
goto p274 p299
0
1
0 0 195 222
30
end_operator
begin_operator
goto p275 p250
0
1
0 0 196 169
30
end_operator
begin_operator
goto p275 p276
0
1
0 0 196 197
30
end_operator
begin_operator
goto p275 p300
0
1
0 0 196 225
30
end_operator
begin_operator
goto p276 p251
0
1
0 0 197 170
30
end_operator
begin_operator
goto p276 p275
0
1
0 0 197 196
30
end_operator
begin_operator
goto p276 p277
0
1
0 0 197 198
30
end_operator
begin_operator
goto p276 p301
0
1
0 0 197 226
30
end_operator
begin_operator
goto p277 p252
0
1
0 0 198 171
30
end_operator
begin_operator
goto p277 p276
0
1
0 0 198 197
30
end_operator
begin_operator
goto p277 p278
0
1
0 0 198 199
30
end_operator
begin_operator
goto p277 p302
0
1
0 0 198 227
30
end_operator
begin_operator
goto p278 p253
0
1
0 0 199 172
30
end_operator
begin_operator
goto p278 p277
0
1
0 0 199 198
30
end_operator
begin_operator
goto p278 p279
0
1
0 0 199 200
30
end_operator
begin_operator
goto p278 p303
0
1
0 0 199 228
30
end_operator
begin_operator
goto p279 p254
0
1
0 0 200 173
30
end_operator
begin_operator
goto p279 p278
0
1
0 0 200 199
30
end_operator
begin_operator
goto p279 p280
0
1
0 0 200 202
30
end_operator
begin_operator
goto p279 p304
0
1
0 0 200 229
30
end_operator
begin_operator
goto p28 p27
0
1
0 0 201 190
30
end_operator
begin_operator
goto p28 p29
0
1
0 0 201 212
30
end_operator
begin_operator
goto p28 p3
0
1
0 0 201 223
30
end_operator
begin_operator
goto p28 p53
0
1
0 0 201 374
30
end_operator
begin_operator
goto p280 p255
0
1
0 0 202 174
30
end_operator
begin_operator
goto p280 p279
0
1
0 0 202 200
30
end_operator
begin_operator
goto p280 p281
0
1
0 0 202 203
30
end_operator
begin_operator
goto p280 p305
0
1
0 0 202 230
30
end_operator
begin_operator
goto p281 p256
0
1
0 0 203 175
30
end_operator
begin_operator
goto p281 p280
0
1
0 0 203 202
30
end_operator
begin_operator
goto p281 p282
0
1
0 0 203 204
30
end_operator
begin_operator
goto p281 p306
0
1
0 0 203 231
30
end_operator
begin_operator
goto p282 p257
0
1
0 0 204 176
30
end_operator
begin_operator
goto p282 p281
0
1
0 0 204 203
30
end_operator
begin_operator
goto p282 p283
0
1
0 0 204 205
30
end_operator
begin_operator
goto p282 p307
0
1
0 0 204 232
30
end_operator
begin_operator
goto p283 p258
0
1
0 0 205 177
30
end_operator
begin_operator
goto p283 p282
0
1
0 0 205 204
30
end_operator
begin_operator
goto p283 p284
0
1
0 0 205 206
30
end_operator
begin_operator
goto p283 p308
0
1
0 0 205 233
30
end_operator
begin_operator
goto p284 p259
0
1
0 0 206 178
30
end_operator
begin_operator
goto p284 p283
0
1
0 0 206 205
30
end_operator
begin_operator
goto p284 p285
0
1
0 0 206 207
30
end_operator
begin_operator
goto p284 p309
0
1
0 0 206 234
30
end_operator
begin_operator
goto p285 p260
0
1
0 0 207 180
30
end_operator
begin_operator
goto p285 p284
0
1
0 0 207 206
30
end_operator
begin_operator
goto p285 p286
0
1
0 0 207 208
30
end_operator
begin_operator
goto p285 p310
0
1
0 0 207 236
30
end_operator
begin_operator
goto p286 p261
0
1
0 0 208 181
30
end_operator
begin_operator
goto p286 p285
0
1
0 0 208 207
30
end_operator
begin_operator
goto p286 p287
0
1
0 0 208 209
30
end_operator
begin_operator
goto p286 p311
0
1
0 0 208 237
30
end_operator
begin_operator
goto p287 p262
0
1
0 0 209 182
30
end_operator
begin_operator
goto p287 p286
0
1
0 0 209 208
30
end_operator
begin_operator
goto p287 p288
0
1
0 0 209 210
30
end_operator
begin_operator
goto p287 p312
0
1
0 0 209 238
30
end_operator
begin_operator
goto p288 p263
0
1
0 0 210 183
30
end_operator
begin_operator
goto p288 p287
0
1
0 0 210 209
30
end_operator
begin_operator
goto p288 p289
0
1
0 0 210 211
30
end_operator
begin_operator
goto p288 p313
0
1
0 0 210 239
30
end_operator
begin_operator
goto p289 p264
0
1
0 0 211 184
30
end_operator
begin_operator
goto p289 p288
0
1
0 0 211 210
30
end_operator
begin_operator
goto p289 p290
0
1
0 0 211 213
30
end_operator
begin_operator
goto p289 p314
0
1
0 0 211 240
30
end_operator
begin_operator
goto p29 p28
0
1
0 0 212 201
30
end_operator
begin_operator
goto p29 p30
0
1
0 0 212 224
30
end_operator
begin_operator
goto p29 p4
0
1
0 0 212 334
30
end_operator
begin_operator
goto p29 p54
0
1
0 0 212 375
30
end_operator
begin_operator
goto p290 p265
0
1
0 0 213 185
30
end_operator
begin_operator
goto p290 p289
0
1
0 0 213 211
30
end_operator
begin_operator
goto p290 p291
0
1
0 0 213 214
30
end_operator
begin_operator
goto p290 p315
0
1
0 0 213 241
30
end_operator
begin_operator
goto p291 p266
0
1
0 0 214 186
30
end_operator
begin_operator
goto p291 p290
0
1
0 0 214 213
30
end_operator
begin_operator
goto p291 p292
0
1
0 0 214 215
30
end_operator
begin_operator
goto p291 p316
0
1
0 0 214 242
30
end_operator
begin_operator
goto p292 p267
0
1
0 0 215 187
30
end_operator
begin_operator
goto p292 p291
0
1
0 0 215 214
30
end_operator
begin_operator
goto p292 p293
0
1
0 0 215 216
30
end_operator
begin_operator
goto p292 p317
0
1
0 0 215 243
30
end_operator
begin_operator
goto p293 p268
0
1
0 0 216 188
30
end_operator
begin_operator
goto p293 p292
0
1
0 0 216 215
30
end_operator
begin_operator
goto p293 p294
0
1
0 0 216 217
30
end_operator
begin_operator
goto p293 p318
0
1
0 0 216 244
30
end_operator
begin_operator
goto p294 p269
0
1
0 0 217 189
30
end_operator
begin_operator
goto p294 p293
0
1
0 0 217 216
30
end_operator
begin_operator
goto p294 p295
0
1
0 0 217 218
30
end_operator
begin_operator
goto p294 p319
0
1
0 0 217 245
30
end_operator
begin_operator
goto p295 p270
0
1
0 0 218 191
30
end_operator
begin_operator
goto p295 p294
0
1
0 0 218 217
30
end_operator
begin_operator
goto p295 p296
0
1
0 0 218 219
30
end_operator
begin_operator
goto p295 p320
0
1
0 0 218 247
30
end_operator
begin_operator
goto p296 p271
0
1
0 0 219 192
30
end_operator
begin_operator
goto p296 p295
0
1
0 0 219 218
30
end_operator
begin_operator
goto p296 p297
0
1
0 0 219 220
30
end_operator
begin_operator
goto p296 p321
0
1
0 0 219 248
30
end_operator
begin_operator
goto p297 p272
0
1
0 0 220 193
30
end_operator
begin_operator
goto p297 p296
0
1
0 0 220 219
30
end_operator
begin_operator
goto p297 p298
0
1
0 0 220 221
30
end_operator
begin_operator
goto p297 p322
0
1
0 0 220 249
30
end_operator
begin_operator
goto p298 p273
0
1
0 0 221 194
30
end_operator
begin_operator
goto p298 p297
0
1
0 0 221 220
30
end_operator
begin_operator
goto p298 p299
0
1
0 0 221 222
30
end_operator
begin_operator
goto p298 p323
0
1
0 0 221 250
30
end_operator
begin_operator
goto p299 p274
0
1
0 0 222 195
30
end_operator
begin_operator
goto p299 p298
0
1
0 0 222 221
30
end_operator
begin_operator
goto p299 p324
0
1
0 0 222 251
30
end_operator
begin_operator
goto p3 p2
0
1
0 0 223 112
30
end_operator
begin_operator
goto p3 p28
0
1
0 0 223 201
30
end_operator
begin_operator
goto p3 p4
0
1
0 0 223 334
30
end_operator
begin_operator
goto p30 p29
0
1
0 0 224 212
30
end_operator
begin_operator
goto p30 p31
0
1
0 0 224 235
30
end_operator
begin_operator
goto p30 p5
0
1
0 0 224 370
30
end_operator
begin_operator
goto p30 p55
0
1
0 0 224 376
30
end_operator
begin_operator
goto p300 p275
0
1
0 0 225 196
30
end_operator
begin_operator
goto p300 p301
0
1
0 0 225 226
30
end_operator
begin_operator
goto p300 p325
0
1
0 0 225 252
30
end_operator
begin_operator
goto p301 p276
0
1
0 0 226 197
30
end_operator
begin_operator
goto p301 p300
0
1
0 0 226 225
30
end_operator
begin_operator
goto p301 p302
0
1
0 0 226 227
30
end_operator
begin_operator
goto p301 p326
0
1
0 0 226 253
30
end_operator
begin_operator
goto p302 p277
0
1
0 0 227 198
30
end_operator
begin_operator
goto p302 p301
0
1
0 0 227 226
30
end_operator
begin_operator
goto p302 p303
0
1
0 0 227 228
30
end_operator
begin_operator
goto p302 p327
0
1
0 0 227 254
30
end_operator
begin_operator
goto p303 p278
0
1
0 0 228 199
30
end_operator
begin_operator
goto p303 p302
0
1
0 0 228 227
30
end_operator
begin_operator
goto p303 p304
0
1
0 0 228 229
30
end_operator
begin_operator
goto p303 p328
0
1
0 0 228 255
30
end_operator
begin_operator
goto p304 p279
0
1
0 0 229 200
30
end_operator
begin_operator
goto p304 p303
0
1
0 0 229 228
30
end_operator
begin_operator
goto p304 p305
0
1
0 0 229 230
30
end_operator
begin_operator
goto p304 p329
0
1
0 0 229 256
30
end_operator
begin_operator
goto p305 p280
0
1
0 0 230 202
30
end_operator
begin_operator
goto p305 p304
0
1
0 0 230 229
30
end_operator
begin_operator
goto p305 p306
0
1
0 0 230 231
30
end_operator
begin_operator
goto p305 p330
0
1
0 0 230 258
30
end_operator
begin_operator
goto p306 p281
0
1
0 0 231 203
30
end_operator
begin_operator
goto p306 p305
0
1
0 0 231 230
30
end_operator
begin_operator
goto p306 p307
0
1
0 0 231 232
30
end_operator
begin_operator
goto p306 p331
0
1
0 0 231 259
30
end_operator
begin_operator
goto p307 p282
0
1
0 0 232 204
30
end_operator
begin_operator
goto p307 p306
0
1
0 0 232 231
30
end_operator
begin_operator
goto p307 p308
0
1
0 0 232 233
30
end_operator
begin_operator
goto p307 p332
0
1
0 0 232 260
30
end_operator
begin_operator
goto p308 p283
0
1
0 0 233 205
30
end_operator
begin_operator
goto p308 p307
0
1
0 0 233 232
30
end_operator
begin_operator
goto p308 p309
0
1
0 0 233 234
30
end_operator
begin_operator
goto p308 p333
0
1
0 0 233 261
30
end_operator
begin_operator
goto p309 p284
0
1
0 0 234 206
30
end_operator
begin_operator
goto p309 p308
0
1
0 0 234 233
30
end_operator
begin_operator
goto p309 p310
0
1
0 0 234 236
30
end_operator
begin_operator
goto p309 p334
0
1
0 0 234 262
30
end_operator
begin_operator
goto p31 p30
0
1
0 0 235 224
30
end_operator
begin_operator
goto p31 p32
0
1
0 0 235 246
30
end_operator
begin_operator
goto p31 p56
0
1
0 0 235 377
30
end_operator
begin_operator
goto p31 p6
0
1
0 0 235 381
30
end_operator
begin_operator
goto p310 p285
0
1
0 0 236 207
30
end_operator
begin_operator
goto p310 p309
0
1
0 0 236 234
30
end_operator
begin_operator
goto p310 p311
0
1
0 0 236 237
30
end_operator
begin_operator
goto p310 p335
0
1
0 0 236 263
30
end_operator
begin_operator
goto p311 p286
0
1
0 0 237 208
30
end_operator
begin_operator
goto p311 p310
0
1
0 0 237 236
30
end_operator
begin_operator
goto p311 p312
0
1
0 0 237 238
30
end_operator
begin_operator
goto p311 p336
0
1
0 0 237 264
30
end_operator
begin_operator
goto p312 p287
0
1
0 0 238 209
30
end_operator
begin_operator
goto p312 p311
0
1
0 0 238 237
30
end_operator
begin_operator
goto p312 p313
0
1
0 0 238 239
30
end_operator
begin_operator
goto p312 p337
0
1
0 0 238 265
30
end_operator
begin_operator
goto p313 p288
0
1
0 0 239 210
30
end_operator
begin_operator
goto p313 p312
0
1
0 0 239 238
30
end_operator
begin_operator
goto p313 p314
0
1
0 0 239 240
30
end_operator
begin_operator
goto p313 p338
0
1
0 0 239 266
30
end_operator
begin_operator
goto p314 p289
0
1
0 0 240 211
30
end_operator
begin_operator
goto p314 p313
0
1
0 0 240 239
30
end_operator
begin_operator
goto p314 p315
0
1
0 0 240 241
30
end_operator
begin_operator
goto p314 p339
0
1
0 0 240 267
30
end_operator
begin_operator
goto p315 p290
0
1
0 0 241 213
30
end_operator
begin_operator
goto p315 p314
0
1
0 0 241 240
30
end_operator
begin_operator
goto p315 p316
0
1
0 0 241 242
30
end_operator
begin_operator
goto p315 p340
0
1
0 0 241 269
30
end_operator
begin_operator
goto p316 p291
0
1
0 0 242 214
30
end_operator
begin_operator
goto p316 p315
0
1
0 0 242 241
30
end_operator
begin_operator
goto p316 p317
0
1
0 0 242 243
30
end_operator
begin_operator
goto p316 p341
0
1
0 0 242 270
30
end_operator
begin_operator
goto p317 p292
0
1
0 0 243 215
30
end_operator
begin_operator
goto p317 p316
0
1
0 0 243 242
30
end_operator
begin_operator
goto p317 p318
0
1
0 0 243 244
30
end_operator
begin_operator
goto p317 p342
0
1
0 0 243 271
30
end_operator
begin_operator
goto p318 p293
0
1
0 0 244 216
30
end_operator
begin_operator
goto p318 p317
0
1
0 0 244 243
30
end_operator
begin_operator
goto p318 p319
0
1
0 0 244 245
30
end_operator
begin_operator
goto p318 p343
0
1
0 0 244 272
30
end_operator
begin_operator
goto p319 p294
0
1
0 0 245 217
30
end_operator
begin_operator
goto p319 p318
0
1
0 0 245 244
30
end_operator
begin_operator
goto p319 p320
0
1
0 0 245 247
30
end_operator
begin_operator
goto p319 p344
0
1
0 0 245 273
30
end_operator
begin_operator
goto p32 p31
0
1
0 0 246 235
30
end_operator
begin_operator
goto p32 p33
0
1
0 0 246 257
30
end_operator
begin_operator
goto p32 p57
0
1
0 0 246 378
30
end_operator
begin_operator
goto p32 p7
0
1
0 0 246 392
30
end_operator
begin_operator
goto p320 p295
0
1
0 0 247 218
30
end_operator
begin_operator
goto p320 p319
0
1
0 0 247 245
30
end_operator
begin_operator
goto p320 p321
0
1
0 0 247 248
30
end_operator
begin_operator
goto p320 p345
0
1
0 0 247 274
30
end_operator
begin_operator
goto p321 p296
0
1
0 0 248 219
30
end_operator
begin_operator
goto p321 p320
0
1
0 0 248 247
30
end_operator
begin_operator
goto p321 p322
0
1
0 0 248 249
30
end_operator
begin_operator
goto p321 p346
0
1
0 0 248 275
30
end_operator
begin_operator
goto p322 p297
0
1
0 0 249 220
30
end_operator
begin_operator
goto p322 p321
0
1
0 0 249 248
30
end_operator
begin_operator
goto p322 p323
0
1
0 0 249 250
30
end_operator
begin_operator
goto p322 p347
0
1
0 0 249 276
30
end_operator
begin_operator
goto p323 p298
0
1
0 0 250 221
30
end_operator
begin_operator
goto p323 p322
0
1
0 0 250 249
30
end_operator
begin_operator
goto p323 p324
0
1
0 0 250 251
30
end_operator
begin_operator
goto p323 p348
0
1
0 0 250 277
30
end_operator
begin_operator
goto p324 p299
0
1
0 0 251 222
30
end_operator
begin_operator
goto p324 p323
0
1
0 0 251 250
30
end_operator
begin_operator
goto p324 p349
0
1
0 0 251 278
30
end_operator
begin_operator
goto p325 p300
0
1
0 0 252 225
30
end_operator
begin_operator
goto p325 p326
0
1
0 0 252 253
30
end_operator
begin_operator
goto p325 p350
0
1
0 0 252 280
30
end_operator
begin_operator
goto p326 p301
0
1
0 0 253 226
30
end_operator
begin_operator
goto p326 p325
0
1
0 0 253 252
30
end_operator
begin_operator
goto p326 p327
0
1
0 0 253 254
30
end_operator
begin_operator
goto p326 p351
0
1
0 0 253 281
30
end_operator
begin_operator
goto p327 p302
0
1
0 0 254 227
30
end_operator
begin_operator
goto p327 p326
0
1
0 0 254 253
30
end_operator
begin_operator
goto p327 p328
0
1
0 0 254 255
30
end_operator
begin_operator
goto p327 p352
0
1
0 0 254 282
30
end_operator
begin_operator
goto p328 p303
0
1
0 0 255 228
30
end_operator
begin_operator
goto p328 p327
0
1
0 0 255 254
30
end_operator
begin_operator
goto p328 p329
0
1
0 0 255 256
30
end_operator
begin_operator
goto p328 p353
0
1
0 0 255 283
30
end_operator
begin_operator
goto p329 p304
0
1
0 0 256 229
30
end_operator
begin_operator
goto p329 p328
0
1
0 0 256 255
30
end_operator
begin_operator
goto p329 p330
0
1
0 0 256 258
30
end_operator
begin_operator
goto p329 p354
0
1
0 0 256 284
30
end_operator
begin_operator
goto p33 p32
0
1
0 0 257 246
30
end_operator
begin_operator
goto p33 p34
0
1
0 0 257 268
30
end_operator
begin_operator
goto p33 p58
0
1
0 0 257 379
30
end_operator
begin_operator
goto p33 p8
0
1
0 0 257 403
30
end_operator
begin_operator
goto p330 p305
0
1
0 0 258 230
30
end_operator
begin_operator
goto p330 p329
0
1
0 0 258 256
30
end_operator
begin_operator
goto p330 p331
0
1
0 0 258 259
30
end_operator
begin_operator
goto p330 p355
0
1
0 0 258 285
30
end_operator
begin_operator
goto p331 p306
0
1
0 0 259 231
30
end_operator
begin_operator
goto p331 p330
0
1
0 0 259 258
30
end_operator
begin_operator
goto p331 p332
0
1
0 0 259 260
30
end_operator
begin_operator
goto p331 p356
0
1
0 0 259 286
30
end_operator
begin_operator
goto p332 p307
0
1
0 0 260 232
30
end_operator
begin_operator
goto p332 p331
0
1
0 0 260 259
30
end_operator
begin_operator
goto p332 p333
0
1
0 0 260 261
30
end_operator
begin_operator
goto p332 p357
0
1
0 0 260 287
30
end_operator
begin_operator
goto p333 p308
0
1
0 0 261 233
30
end_operator
begin_operator
goto p333 p332
0
1
0 0 261 260
30
end_operator
begin_operator
goto p333 p334
0
1
0 0 261 262
30
end_operator
begin_operator
goto p333 p358
0
1
0 0 261 288
30
end_operator
begin_operator
goto p334 p309
0
1
0 0 262 234
30
end_operator
begin_operator
goto p334 p333
0
1
0 0 262 261
30
end_operator
begin_operator
goto p334 p335
0
1
0 0 262 263
30
end_operator
begin_operator
goto p334 p359
0
1
0 0 262 289
30
end_operator
begin_operator
goto p335 p310
0
1
0 0 263 236
30
end_operator
begin_operator
goto p335 p334
0
1
0 0 263 262
30
end_operator
begin_operator
goto p335 p336
0
1
0 0 263 264
30
end_operator
begin_operator
goto p335 p360
0
1
0 0 263 291
30
end_operator
begin_operator
goto p336 p311
0
1
0 0 264 237
30
end_operator
begin_operator
goto p336 p335
0
1
0 0 264 263
30
end_operator
begin_operator
goto p336 p337
0
1
0 0 264 265
30
end_operator
begin_operator
goto p336 p361
0
1
0 0 264 292
30
end_operator
begin_operator
goto p337 p312
0
1
0 0 265 238
30
end_operator
begin_operator
goto p337 p336
0
1
0 0 265 264
30
end_operator
begin_operator
goto p337 p338
0
1
0 0 265 266
30
end_operator
begin_operator
goto p337 p362
0
1
0 0 265 293
30
end_operator
begin_operator
goto p338 p313
0
1
0 0 266 239
30
end_operator
begin_operator
goto p338 p337
0
1
0 0 266 265
30
end_operator
begin_operator
goto p338 p339
0
1
0 0 266 267
30
end_operator
begin_operator
goto p338 p363
0
1
0 0 266 294
30
end_operator
begin_operator
goto p339 p314
0
1
0 0 267 240
30
end_operator
begin_operator
goto p339 p338
0
1
0 0 267 266
30
end_operator
begin_operator
goto p339 p340
0
1
0 0 267 269
30
end_operator
begin_operator
goto p339 p364
0
1
0 0 267 295
30
end_operator
begin_operator
goto p34 p33
0
1
0 0 268 257
30
end_operator
begin_operator
goto p34 p35
0
1
0 0 268 279
30
end_operator
begin_operator
goto p34 p59
0
1
0 0 268 380
30
end_operator
begin_operator
goto p34 p9
0
1
0 0 268 414
30
end_operator
begin_operator
goto p340 p315
0
1
0 0 269 241
30
end_operator
begin_operator
goto p340 p339
0
1
0 0 269 267
30
end_operator
begin_operator
goto p340 p341
0
1
0 0 269 270
30
end_operator
begin_operator
goto p340 p365
0
1
0 0 269 296
30
end_operator
begin_operator
goto p341 p316
0
1
0 0 270 242
30
end_operator
begin_operator
goto p341 p340
0
1
0 0 270 269
30
end_operator
begin_operator
goto p341 p342
0
1
0 0 270 271
30
end_operator
begin_operator
goto p341 p366
0
1
0 0 270 297
30
end_operator
begin_operator
goto p342 p317
0
1
0 0 271 243
30
end_operator
begin_operator
goto p342 p341
0
1
0 0 271 270
30
end_operator
begin_operator
goto p342 p343
0
1
0 0 271 272
30
end_operator
begin_operator
goto p342 p367
0
1
0 0 271 298
30
end_operator
begin_operator
goto p343 p318
0
1
0 0 272 244
30
end_operator
begin_operator
goto p343 p342
0
1
0 0 272 271
30
end_operator
begin_operator
goto p343 p344
0
1
0 0 272 273
30
end_operator
begin_operator
goto p343 p368
0
1
0 0 272 299
30
end_operator
begin_operator
goto p344 p319
0
1
0 0 273 245
30
end_operator
begin_operator
goto p344 p343
0
1
0 0 273 272
30
end_operator
begin_operator
goto p344 p345
0
1
0 0 273 274
30
end_operator
begin_operator
goto p344 p369
0
1
0 0 273 300
30
end_operator
begin_operator
goto p345 p320
0
1
0 0 274 247
30
end_operator
begin_operator
goto p345 p344
0
1
0 0 274 273
30
end_operator
begin_operator
goto p345 p346
0
1
0 0 274 275
30
end_operator
begin_operator
goto p345 p370
0
1
0 0 274 302
30
end_operator
begin_operator
goto p346 p321
0
1
0 0 275 248
30
end_operator
begin_operator
goto p346 p345
0
1
0 0 275 274
30
end_operator
begin_operator
goto p346 p347
0
1
0 0 275 276
30
end_operator
begin_operator
goto p346 p371
0
1
0 0 275 303
30
end_operator
begin_operator
goto p347 p322
0
1
0 0 276 249
30
end_operator
begin_operator
goto p347 p346
0
1
0 0 276 275
30
end_operator
begin_operator
goto p347 p348
0
1
0 0 276 277
30
end_operator
begin_operator
goto p347 p372
0
1
0 0 276 304
30
end_operator
begin_operator
goto p348 p323
0
1
0 0 277 250
30
end_operator
begin_operator
goto p348 p347
0
1
0 0 277 276
30
end_operator
begin_operator
goto p348 p349
0
1
0 0 277 278
30
end_operator
begin_operator
goto p348 p373
0
1
0 0 277 305
30
end_operator
begin_operator
goto p349 p324
0
1
0 0 278 251
30
end_operator
begin_operator
goto p349 p348
0
1
0 0 278 277
30
end_operator
begin_operator
goto p349 p374
0
1
0 0 278 306
30
end_operator
begin_operator
goto p35 p10
0
1
0 0 279 2
30
end_operator
begin_operator
goto p35 p34
0
1
0 0 279 268
30
end_operator
begin_operator
goto p35 p36
0
1
0 0 279 290
30
end_operator
begin_operator
goto p35 p60
0
1
0 0 279 382
30
end_operator
begin_operator
goto p350 p325
0
1
0 0 280 252
30
end_operator
begin_operator
goto p350 p351
0
1
0 0 280 281
30
end_operator
begin_operator
goto p350 p375
0
1
0 0 280 307
30
end_operator
begin_operator
goto p351 p326
0
1
0 0 281 253
30
end_operator
begin_operator
goto p351 p350
0
1
0 0 281 280
30
end_operator
begin_operator
goto p351 p352
0
1
0 0 281 282
30
end_operator
begin_operator
goto p351 p376
0
1
0 0 281 308
30
end_operator
begin_operator
goto p352 p327
0
1
0 0 282 254
30
end_operator
begin_operator
goto p352 p351
0
1
0 0 282 281
30
end_operator
begin_operator
goto p352 p353
0
1
0 0 282 283
30
end_operator
begin_operator
goto p352 p377
0
1
0 0 282 309
30
end_operator
begin_operator
goto p353 p328
0
1
0 0 283 255
30
end_operator
begin_operator
goto p353 p352
0
1
0 0 283 282
30
end_operator
begin_operator
goto p353 p354
0
1
0 0 283 284
30
end_operator
begin_operator
goto p353 p378
0
1
0 0 283 310
30
end_operator
begin_operator
goto p354 p329
0
1
0 0 284 256
30
end_operator
begin_operator
goto p354 p353
0
1
0 0 284 283
30
end_operator
begin_operator
goto p354 p355
0
1
0 0 284 285
30
end_operator
begin_operator
goto p354 p379
0
1
0 0 284 311
30
end_operator
begin_operator
goto p355 p330
0
1
0 0 285 258
30
end_operator
begin_operator
goto p355 p354
0
1
0 0 285 284
30
end_operator
begin_operator
goto p355 p356
0
1
0 0 285 286
30
end_operator
begin_operator
goto p355 p380
0
1
0 0 285 313
30
end_operator
begin_operator
goto p356 p331
0
1
0 0 286 259
30
end_operator
begin_operator
goto p356 p355
0
1
0 0 286 285
30
end_operator
begin_operator
goto p356 p357
0
1
0 0 286 287
30
end_operator
begin_operator
goto p356 p381
0
1
0 0 286 314
30
end_operator
begin_operator
goto p357 p332
0
1
0 0 287 260
30
end_operator
begin_operator
goto p357 p356
0
1
0 0 287 286
30
end_operator
begin_operator
goto p357 p358
0
1
0 0 287 288
30
end_operator
begin_operator
goto p357 p382
0
1
0 0 287 315
30
end_operator
begin_operator
goto p358 p333
0
1
0 0 288 261
30
end_operator
begin_operator
goto p358 p357
0
1
0 0 288 287
30
end_operator
begin_operator
goto p358 p359
0
1
0 0 288 289
30
end_operator
begin_operator
goto p358 p383
0
1
0 0 288 316
30
end_operator
begin_operator
goto p359 p334
0
1
0 0 289 262
30
end_operator
begin_operator
goto p359 p358
0
1
0 0 289 288
30
end_operator
begin_operator
goto p359 p360
0
1
0 0 289 291
30
end_operator
begin_operator
goto p359 p384
0
1
0 0 289 317
30
end_operator
begin_operator
goto p36 p11
0
1
0 0 290 13
30
end_operator
begin_operator
goto p36 p35
0
1
0 0 290 279
30
end_operator
begin_operator
goto p36 p37
0
1
0 0 290 301
30
end_operator
begin_operator
goto p36 p61
0
1
0 0 290 383
30
end_operator
begin_operator
goto p360 p335
0
1
0 0 291 263
30
end_operator
begin_operator
goto p360 p359
0
1
0 0 291 289
30
end_operator
begin_operator
goto p360 p361
0
1
0 0 291 292
30
end_operator
begin_operator
goto p360 p385
0
1
0 0 291 318
30
end_operator
begin_operator
goto p361 p336
0
1
0 0 292 264
30
end_operator
begin_operator
goto p361 p360
0
1
0 0 292 291
30
end_operator
begin_operator
goto p361 p362
0
1
0 0 292 293
30
end_operator
begin_operator
goto p361 p386
0
1
0 0 292 319
30
end_operator
begin_operator
goto p362 p337
0
1
0 0 293 265
30
end_operator
begin_operator
goto p362 p361
0
1
0 0 293 292
30
end_operator
begin_operator
goto p362 p363
0
1
0 0 293 294
30
end_operator
begin_operator
goto p362 p387
0
1
0 0 293 320
30
end_operator
begin_operator
goto p363 p338
0
1
0 0 294 266
30
end_operator
begin_operator
goto p363 p362
0
1
0 0 294 293
30
end_operator
begin_operator
goto p363 p364
0
1
0 0 294 295
30
end_operator
begin_operator
goto p363 p388
0
1
0 0 294 321
30
end_operator
begin_operator
goto p364 p339
0
1
0 0 295 267
30
end_operator
begin_operator
goto p364 p363
0
1
0 0 295 294
30
end_operator
begin_operator
goto p364 p365
0
1
0 0 295 296
30
end_operator
begin_operator
goto p364 p389
0
1
0 0 295 322
30
end_operator
begin_operator
goto p365 p340
0
1
0 0 296 269
30
end_operator
begin_operator
goto p365 p364
0
1
0 0 296 295
30
end_operator
begin_operator
goto p365 p366
0
1
0 0 296 297
30
end_operator
begin_operator
goto p365 p390
0
1
0 0 296 324
30
end_operator
begin_operator
goto p366 p341
0
1
0 0 297 270
30
end_operator
begin_operator
goto p366 p365
0
1
0 0 297 296
30
end_operator
begin_operator
goto p366 p367
0
1
0 0 297 298
30
end_operator
begin_operator
goto p366 p391
0
1
0 0 297 325
30
end_operator
begin_operator
goto p367 p342
0
1
0 0 298 271
30
end_operator
begin_operator
goto p367 p366
0
1
0 0 298 297
30
end_operator
begin_operator
goto p367 p368
0
1
0 0 298 299
30
end_operator
begin_operator
goto p367 p392
0
1
0 0 298 326
30
end_operator
begin_operator
goto p368 p343
0
1
0 0 299 272
30
end_operator
begin_operator
goto p368 p367
0
1
0 0 299 298
30
end_operator
begin_operator
goto p368 p369
0
1
0 0 299 300
30
end_operator
begin_operator
goto p368 p393
0
1
0 0 299 327
30
end_operator
begin_operator
goto p369 p344
0
1
0 0 300 273
30
end_operator
begin_operator
goto p369 p368
0
1
0 0 300 299
30
end_operator
begin_operator
goto p369 p370
0
1
0 0 300 302
30
end_operator
begin_operator
goto p369 p394
0
1
0 0 300 328
30
end_operator
begin_operator
goto p37 p12
0
1
0 0 301 24
30
end_operator
begin_operator
goto p37 p36
0
1
0 0 301 290
30
end_operator
begin_operator
goto p37 p38
0
1
0 0 301 312
30
end_operator
begin_operator
goto p37 p62
0
1
0 0 301 384
30
end_operator
begin_operator
goto p370 p345
0
1
0 0 302 274
30
end_operator
begin_operator
goto p370 p369
0
1
0 0 302 300
30
end_operator
begin_operator
goto p370 p371
0
1
0 0 302 303
30
end_operator
begin_operator
goto p370 p395
0
1
0 0 302 329
30
end_operator
begin_operator
goto p371 p346
0
1
0 0 303 275
30
end_operator
begin_operator
goto p371 p370
0
1
0 0 303 302
30
end_operator
begin_operator
goto p371 p372
0
1
0 0 303 304
30
end_operator
begin_operator
goto p371 p396
0
1
0 0 303 330
30
end_operator
begin_operator
goto p372 p347
0
1
0 0 304 276
30
end_operator
begin_operator
goto p372 p371
0
1
0 0 304 303
30
end_operator
begin_operator
goto p372 p373
0
1
0 0 304 305
30
end_operator
begin_operator
goto p372 p397
0
1
0 0 304 331
30
end_operator
begin_operator
goto p373 p348
0
1
0 0 305 277
30
end_operator
begin_operator
goto p373 p372
0
1
0 0 305 304
30
end_operator
begin_operator
goto p373 p374
0
1
0 0 305 306
30
end_operator
begin_operator
goto p373 p398
0
1
0 0 305 332
30
end_operator
begin_operator
goto p374 p349
0
1
0 0 306 278
30
end_operator
begin_operator
goto p374 p373
0
1
0 0 306 305
30
end_operator
begin_operator
goto p374 p399
0
1
0 0 306 333
30
end_operator
begin_operator
goto p375 p350
0
1
0 0 307 280
30
end_operator
begin_operator
goto p375 p376
0
1
0 0 307 308
30
end_operator
begin_operator
goto p375 p400
0
1
0 0 307 336
30
end_operator
begin_operator
goto p376 p351
0
1
0 0 308 281
30
end_operator
begin_operator
goto p376 p375
0
1
0 0 308 307
30
end_operator
begin_operator
goto p376 p377
0
1
0 0 308 309
30
end_operator
begin_operator
goto p376 p401
0
1
0 0 308 337
30
end_operator
begin_operator
goto p377 p352
0
1
0 0 309 282
30
end_operator
begin_operator
goto p377 p376
0
1
0 0 309 308
30
end_operator
begin_operator
goto p377 p378
0
1
0 0 309 310
30
end_operator
begin_operator
goto p377 p402
0
1
0 0 309 338
30
end_operator
begin_operator
goto p378 p353
0
1
0 0 310 283
30
end_operator
begin_operator
goto p378 p377
0
1
0 0 310 309
30
end_operator
begin_operator
goto p378 p379
0
1
0 0 310 311
30
end_operator
begin_operator
goto p378 p403
0
1
0 0 310 339
30
end_operator
begin_operator
goto p379 p354
0
1
0 0 311 284
30
end_operator
begin_operator
goto p379 p378
0
1
0 0 311 310
30
end_operator
begin_operator
goto p379 p380
0
1
0 0 311 313
30
end_operator
begin_operator
goto p379 p404
0
1
0 0 311 340
30
end_operator
begin_operator
goto p38 p13
0
1
0 0 312 35
30
end_operator
begin_operator
goto p38 p37
0
1
0 0 312 301
30
end_operator
begin_operator
goto p38 p39
0
1
0 0 312 323
30
end_operator
begin_operator
goto p38 p63
0
1
0 0 312 385
30
end_operator
begin_operator
goto p380 p355
0
1
0 0 313 285
30
end_operator
begin_operator
goto p380 p379
0
1
0 0 313 311
30
end_operator
begin_operator
goto p380 p381
0
1
0 0 313 314
30
end_operator
begin_operator
goto p380 p405
0
1
0 0 313 341
30
end_operator
begin_operator
goto p381 p356
0
1
0 0 314 286
30
end_operator
begin_operator
goto p381 p380
0
1
0 0 314 313
30
end_operator
begin_operator
goto p381 p382
0
1
0 0 314 315
30
end_operator
begin_operator
goto p381 p406
0
1
0 0 314 342
30
end_operator
begin_operator
goto p382 p357
0
1
0 0 315 287
30
end_operator
begin_operator
goto p382 p381
0
1
0 0 315 314
30
end_operator
begin_operator
goto p382 p383
0
1
0 0 315 316
30
end_operator
begin_operator
goto p382 p407
0
1
0 0 315 343
30
end_operator
begin_operator
goto p383 p358
0
1
0 0 316 288
30
end_operator
begin_operator
goto p383 p382
0
1
0 0 316 315
30
end_operator
begin_operator
goto p383 p384
0
1
0 0 316 317
30
end_operator
begin_operator
goto p383 p408
0
1
0 0 316 344
30
end_operator
begin_operator
goto p384 p359
0
1
0 0 317 289
30
end_operator
begin_operator
goto p384 p383
0
1
0 0 317 316
30
end_operator
begin_operator
goto p384 p385
0
1
0 0 317 318
30
end_operator
begin_operator
goto p384 p409
0
1
0 0 317 345
30
end_operator
begin_operator
goto p385 p360
0
1
0 0 318 291
30
end_operator
begin_operator
goto p385 p384
0
1
0 0 318 317
30
end_operator
begin_operator
goto p385 p386
0
1
0 0 318 319
30
end_operator
begin_operator
goto p385 p410
0
1
0 0 318 347
30
end_operator
begin_operator
goto p386 p361
0
1
0 0 319 292
30
end_operator
begin_operator
goto p386 p385
0
1
0 0 319 318
30
end_operator
begin_operator
goto p386 p387
0
1
0 0 319 320
30
end_operator
begin_operator
goto p386 p411
0
1
0 0 319 348
30
end_operator
begin_operator
goto p387 p362
0
1
0 0 320 293
30
end_operator
begin_operator
goto p387 p386
0
1
0 0 320 319
30
end_operator
begin_operator
goto p387 p388
0
1
0 0 320 321
30
end_operator
begin_operator
goto p387 p412
0
1
0 0 320 349
30
end_operator
begin_operator
goto p388 p363
0
1
0 0 321 294
30
end_operator
begin_operator
goto p388 p387
0
1
0 0 321 320
30
end_operator
begin_operator
goto p388 p389
0
1
0 0 321 322
30
end_operator
begin_operator
goto p388 p413
0
1
0 0 321 350
30
end_operator
begin_operator
goto p389 p364
0
1
0 0 322 295
30
end_operator
begin_operator
goto p389 p388
0
1
0 0 322 321
30
end_operator
begin_operator
goto p389 p390
0
1
0 0 322 324
30
end_operator
begin_operator
goto p389 p414
0
1
0 0 322 351
30
end_operator
begin_operator
goto p39 p14
0
1
0 0 323 46
30
end_operator
begin_operator
goto p39 p38
0
1
0 0 323 312
30
end_operator
begin_operator
goto p39 p40
0
1
0 0 323 335
30
end_operator
begin_operator
goto p39 p64
0
1
0 0 323 386
30
end_operator
begin_operator
goto p390 p365
0
1
0 0 324 296
30
end_operator
begin_operator
goto p390 p389
0
1
0 0 324 322
30
end_operator
begin_operator
goto p390 p391
0
1
0 0 324 325
30
end_operator
begin_operator
goto p390 p415
0
1
0 0 324 352
30
end_operator
begin_operator
goto p391 p366
0
1
0 0 325 297
30
end_operator
begin_operator
goto p391 p390
0
1
0 0 325 324
30
end_operator
begin_operator
goto p391 p392
0
1
0 0 325 326
30
end_operator
begin_operator
goto p391 p416
0
1
0 0 325 353
30
end_operator
begin_operator
goto p392 p367
0
1
0 0 326 298
30
end_operator
begin_operator
goto p392 p391
0
1
0 0 326 325
30
end_operator
begin_operator
goto p392 p393
0
1
0 0 326 327
30
end_operator
begin_operator
goto p392 p417
0
1
0 0 326 354
30
end_operator
begin_operator
goto p393 p368
0
1
0 0 327 299
30
end_operator
begin_operator
goto p393 p392
0
1
0 0 327 326
30
end_operator
begin_operator
goto p393 p394
0
1
0 0 327 328
30
end_operator
begin_operator
goto p393 p418
0
1
0 0 327 355
30
end_operator
begin_operator
goto p394 p369
0
1
0 0 328 300
30
end_operator
begin_operator
goto p394 p393
0
1
0 0 328 327
30
end_operator
begin_operator
goto p394 p395
0
1
0 0 328 329
30
end_operator
begin_operator
goto p394 p419
0
1
0 0 328 356
30
end_operator
begin_operator
goto p395 p370
0
1
0 0 329 302
30
end_operator
begin_operator
goto p395 p394
0
1
0 0 329 328
30
end_operator
begin_operator
goto p395 p396
0
1
0 0 329 330
30
end_operator
begin_operator
goto p395 p420
0
1
0 0 329 358
30
end_operator
begin_operator
goto p396 p371
0
1
0 0 330 303
30
end_operator
begin_operator
goto p396 p395
0
1
0 0 330 329
30
end_operator
begin_operator
goto p396 p397
0
1
0 0 330 331
30
end_operator
begin_operator
goto p396 p421
0
1
0 0 330 359
30
end_operator
begin_operator
goto p397 p372
0
1
0 0 331 304
30
end_operator
begin_operator
goto p397 p396
0
1
0 0 331 330
30
end_operator
begin_operator
goto p397 p398
0
1
0 0 331 332
30
end_operator
begin_operator
goto p397 p422
0
1
0 0 331 360
30
end_operator
begin_operator
goto p398 p373
0
1
0 0 332 305
30
end_operator
begin_operator
goto p398 p397
0
1
0 0 332 331
30
end_operator
begin_operator
goto p398 p399
0
1
0 0 332 333
30
end_operator
begin_operator
goto p398 p423
0
1
0 0 332 361
30
end_operator
begin_operator
goto p399 p374
0
1
0 0 333 306
30
end_operator
begin_operator
goto p399 p398
0
1
0 0 333 332
30
end_operator
begin_operator
goto p399 p424
0
1
0 0 333 362
30
end_operator
begin_operator
goto p4 p29
0
1
0 0 334 212
30
end_operator
begin_operator
goto p4 p3
0
1
0 0 334 223
30
end_operator
begin_operator
goto p4 p5
0
1
0 0 334 370
30
end_operator
begin_operator
goto p40 p15
0
1
0 0 335 57
30
end_operator
begin_operator
goto p40 p39
0
1
0 0 335 323
30
end_operator
begin_operator
goto p40 p41
0
1
0 0 335 346
30
end_operator
begin_operator
goto p40 p65
0
1
0 0 335 387
30
end_operator
begin_operator
goto p400 p375
0
1
0 0 336 307
30
end_operator
begin_operator
goto p400 p401
0
1
0 0 336 337
30
end_operator
begin_operator
goto p401 p376
0
1
0 0 337 308
30
end_operator
begin_operator
goto p401 p400
0
1
0 0 337 336
30
end_operator
begin_operator
goto p401 p402
0
1
0 0 337 338
30
end_operator
begin_operator
goto p402 p377
0
1
0 0 338 309
30
end_operator
begin_operator
goto p402 p401
0
1
0 0 338 337
30
end_operator
begin_operator
goto p402 p403
0
1
0 0 338 339
30
end_operator
begin_operator
goto p403 p378
0
1
0 0 339 310
30
end_operator
begin_operator
goto p403 p402
0
1
0 0 339 338
30
end_operator
begin_operator
goto p403 p404
0
1
0 0 339 340
30
end_operator
begin_operator
goto p404 p379
0
1
0 0 340 311
30
end_operator
begin_operator
goto p404 p403
0
1
0 0 340 339
30
end_operator
begin_operator
goto p404 p405
0
1
0 0 340 341
30
end_operator
begin_operator
goto p405 p380
0
1
0 0 341 313
30
end_operator
begin_operator
goto p405 p404
0
1
0 0 341 340
30
end_operator
begin_operator
goto p405 p406
0
1
0 0 341 342
30
end_operator
begin_operator
goto p406 p381
0
1
0 0 342 314
30
end_operator
begin_operator
goto p406 p405
0
1
0 0 342 341
30
end_operator
begin_operator
goto p406 p407
0
1
0 0 342 343
30
end_operator
begin_operator
goto p407 p382
0
1
0 0 343 315
30
end_operator
begin_operator
goto p407 p406
0
1
0 0 343 342
30
end_operator
begin_operator
goto p407 p408
0
1
0 0 343 344
30
end_operator
begin_operator
goto p408 p383
0
1
0 0 344 316
30
end_operator
begin_operator
goto p408 p407
0
1
0 0 344 343
30
end_operator
begin_operator
goto p408 p409
0
1
0 0 344 345
30
end_operator
begin_operator
goto p409 p384
0
1
0 0 345 317
30
end_operator
begin_operator
goto p409 p408
0
1
0 0 345 344
30
end_operator
begin_operator
goto p409 p410
0
1
0 0 345 347
30
end_operator
begin_operator
goto p41 p16
0
1
0 0 346 68
30
end_operator
begin_operator
goto p41 p40
0
1
0 0 346 335
30
end_operator
begin_operator
goto p41 p42
0
1
0 0 346 357
30
end_operator
begin_operator
goto p41 p66
0
1
0 0 346 388
30
end_operator
begin_operator
goto p410 p385
0
1
0 0 347 318
30
end_operator
begin_operator
goto p410 p409
0
1
0 0 347 345
30
end_operator
begin_operator
goto p410 p411
0
1
0 0 347 348
30
end_operator
begin_operator
goto p411 p386
0
1
0 0 348 319
30
end_operator
begin_operator
goto p411 p410
0
1
0 0 348 347
30
end_operator
begin_operator
goto p411 p412
0
1
0 0 348 349
30
end_operator
begin_operator
goto p412 p387
0
1
0 0 349 320
30
end_operator
begin_operator
goto p412 p411
0
1
0 0 349 348
30
end_operator
begin_operator
goto p412 p413
0
1
0 0 349 350
30
end_operator
begin_operator
goto p413 p388
0
1
0 0 350 321
30
end_operator
begin_operator
goto p413 p412
0
1
0 0 350 349
30
end_operator
begin_operator
goto p413 p414
0
1
0 0 350 351
30
end_operator
begin_operator
goto p414 p389
0
1
0 0 351 322
30
end_operator
begin_operator
goto p414 p413
0
1
0 0 351 350
30
end_operator
begin_operator
goto p414 p415
0
1
0 0 351 352
30
end_operator
begin_operator
goto p415 p390
0
1
0 0 352 324
30
end_operator
begin_operator
goto p415 p414
0
1
0 0 352 351
30
end_operator
begin_operator
goto p415 p416
0
1
0 0 352 353
30
end_operator
begin_operator
goto p416 p391
0
1
0 0 353 325
30
end_operator
begin_operator
goto p416 p415
0
1
0 0 353 352
30
end_operator
begin_operator
goto p416 p417
0
1
0 0 353 354
30
end_operator
begin_operator
goto p417 p392
0
1
0 0 354 326
30
end_operator
begin_operator
goto p417 p416
0
1
0 0 354 353
30
end_operator
begin_operator
goto p417 p418
0
1
0 0 354 355
30
end_operator
begin_operator
goto p418 p393
0
1
0 0 355 327
30
end_operator
begin_operator
goto p418 p417
0
1
0 0 355 354
30
end_operator
begin_operator
goto p418 p419
0
1
0 0 355 356
30
end_operator
begin_operator
goto p419 p394
0
1
0 0 356 328
30
end_operator
begin_operator
goto p419 p418
0
1
0 0 356 355
30
end_operator
begin_operator
goto p419 p420
0
1
0 0 356 358
30
end_operator
begin_operator
goto p42 p17
0
1
0 0 357 79
30
end_operator
begin_operator
goto p42 p41
0
1
0 0 357 346
30
end_operator
begin_operator
goto p42 p43
0
1
0 0 357 363
30
end_operator
begin_operator
goto p42 p67
0
1
0 0 357 389
30
end_operator
begin_operator
goto p420 p395
0
1
0 0 358 329
30
end_operator
begin_operator
goto p420 p419
0
1
0 0 358 356
30
end_operator
begin_operator
goto p420 p421
0
1
0 0 358 359
30
end_operator
begin_operator
goto p421 p396
0
1
0 0 359 330
30
end_operator
begin_operator
goto p421 p420
0
1
0 0 359 358
30
end_operator
begin_operator
goto p421 p422
0
1
0 0 359 360
30
end_operator
begin_operator
goto p422 p397
0
1
0 0 360 331
30
end_operator
begin_operator
goto p422 p421
0
1
0 0 360 359
30
end_operator
begin_operator
goto p422 p423
0
1
0 0 360 361
30
end_operator
begin_operator
goto p423 p398
0
1
0 0 361 332
30
end_operator
begin_operator
goto p423 p422
0
1
0 0 361 360
30
end_operator
begin_operator
goto p423 p424
0
1
0 0 361 362
30
end_operator
begin_operator
goto p424 p399
0
1
0 0 362 333
30
end_operator
begin_operator
goto p424 p423
0
1
0 0 362 361
30
end_operator
begin_operator
goto p43 p18
0
1
0 0 363 90
30
end_operator
begin_operator
goto p43 p42
0
1
0 0 363 357
30
end_operator
begin_operator
goto p43 p44
0
1
0 0 363 364
30
end_operator
begin_operator
goto p43 p68
0
1
0 0 363 390
30
end_operator
begin_operator
goto p44 p19
0
1
0 0 364 101
30
end_operator
begin_operator
goto p44 p43
0
1
0 0 364 363
30
end_operator
begin_operator
goto p44 p45
0
1
0 0 364 365
30
end_operator
begin_operator
goto p44 p69
0
1
0 0 364 391
30
end_operator
begin_operator
goto p45 p20
0
1
0 0 365 113
30
end_operator
begin_operator
goto p45 p44
0
1
0 0 365 364
30
end_operator
begin_operator
goto p45 p46
0
1
0 0 365 366
30
end_operator
begin_operator
goto p45 p70
0
1
0 0 365 393
30
end_operator
begin_operator
goto p46 p21
0
1
0 0 366 124
30
end_operator
begin_operator
goto p46 p45
0
1
0 0 366 365
30
end_operator
begin_operator
goto p46 p47
0
1
0 0 366 367
30
end_operator
begin_operator
goto p46 p71
0
1
0 0 366 394
30
end_operator
begin_operator
goto p47 p22
0
1
0 0 367 135
30
end_operator
begin_operator
goto p47 p46
0
1
0 0 367 366
30
end_operator
begin_operator
goto p47 p48
0
1
0 0 367 368
30
end_operator
begin_operator
goto p47 p72
0
1
0 0 367 395
30
end_operator
begin_operator
goto p48 p23
0
1
0 0 368 146
30
end_operator
begin_operator
goto p48 p47
0
1
0 0 368 367
30
end_operator
begin_operator
goto p48 p49
0
1
0 0 368 369
30
end_operator
begin_operator
goto p48 p73
0
1
0 0 368 396
30
end_operator
begin_operator
goto p49 p24
0
1
0 0 369 157
30
end_operator
begin_operator
goto p49 p48
0
1
0 0 369 368
30
end_operator
begin_operator
goto p49 p74
0
1
0 0 369 397
30
end_operator
begin_operator
goto p5 p30
0
1
0 0 370 224
30
end_operator
begin_operator
goto p5 p4
0
1
0 0 370 334
30
end_operator
begin_operator
goto p5 p6
0
1
0 0 370 381
30
end_operator
begin_operator
goto p50 p25
0
1
0 0 371 168
30
end_operator
begin_operator
goto p50 p51
0
1
0 0 371 372
30
end_operator
begin_operator
goto p50 p75
0
1
0 0 371 398
30
end_operator
begin_operator
goto p51 p26
0
1
0 0 372 179
30
end_operator
begin_operator
goto p51 p50
0
1
0 0 372 371
30
end_operator
begin_operator
goto p51 p52
0
1
0 0 372 373
30
end_operator
begin_operator
goto p51 p76
0
1
0 0 372 399
30
end_operator
begin_operator
goto p52 p27
0
1
0 0 373 190
30
end_operator
begin_operator
goto p52 p51
0
1
0 0 373 372
30
end_operator
begin_operator
goto p52 p53
0
1
0 0 373 374
30
end_operator
begin_operator
goto p52 p77
0
1
0 0 373 400
30
end_operator
begin_operator
goto p53 p28
0
1
0 0 374 201
30
end_operator
begin_operator
goto p53 p52
0
1
0 0 374 373
30
end_operator
begin_operator
goto p53 p54
0
1
0 0 374 375
30
end_operator
begin_operator
goto p53 p78
0
1
0 0 374 401
30
end_operator
begin_operator
goto p54 p29
0
1
0 0 375 212
30
end_operator
begin_operator
goto p54 p53
0
1
0 0 375 374
30
end_operator
begin_operator
goto p54 p55
0
1
0 0 375 376
30
end_operator
begin_operator
goto p54 p79
0
1
0 0 375 402
30
end_operator
begin_operator
goto p55 p30
0
1
0 0 376 224
30
end_operator
begin_operator
goto p55 p54
0
1
0 0 376 375
30
end_operator
begin_operator
goto p55 p56
0
1
0 0 376 377
30
end_operator
begin_operator
goto p55 p80
0
1
0 0 376 404
30
end_operator
begin_operator
goto p56 p31
0
1
0 0 377 235
30
end_operator
begin_operator
goto p56 p55
0
1
0 0 377 376
30
end_operator
begin_operator
goto p56 p57
0
1
0 0 377 378
30
end_operator
begin_operator
goto p56 p81
0
1
0 0 377 405
30
end_operator
begin_operator
goto p57 p32
0
1
0 0 378 246
30
end_operator
begin_operator
goto p57 p56
0
1
0 0 378 377
30
end_operator
begin_operator
goto p57 p58
0
1
0 0 378 379
30
end_operator
begin_operator
goto p57 p82
0
1
0 0 378 406
30
end_operator
begin_operator
goto p58 p33
0
1
0 0 379 257
30
end_operator
begin_operator
goto p58 p57
0
1
0 0 379 378
30
end_operator
begin_operator
goto p58 p59
0
1
0 0 379 380
30
end_operator
begin_operator
goto p58 p83
0
1
0 0 379 407
30
end_operator
begin_operator
goto p59 p34
0
1
0 0 380 268
30
end_operator
begin_operator
goto p59 p58
0
1
0 0 380 379
30
end_operator
begin_operator
goto p59 p60
0
1
0 0 380 382
30
end_operator
begin_operator
goto p59 p84
0
1
0 0 380 408
30
end_operator
begin_operator
goto p6 p31
0
1
0 0 381 235
30
end_operator
begin_operator
goto p6 p5
0
1
0 0 381 370
30
end_operator
begin_operator
goto p6 p7
0
1
0 0 381 392
30
end_operator
begin_operator
goto p60 p35
0
1
0 0 382 279
30
end_operator
begin_operator
goto p60 p59
0
1
0 0 382 380
30
end_operator
begin_operator
goto p60 p61
0
1
0 0 382 383
30
end_operator
begin_operator
goto p60 p85
0
1
0 0 382 409
30
end_operator
begin_operator
goto p61 p36
0
1
0 0 383 290
30
end_operator
begin_operator
goto p61 p60
0
1
0 0 383 382
30
end_operator
begin_operator
goto p61 p62
0
1
0 0 383 384
30
end_operator
begin_operator
goto p61 p86
0
1
0 0 383 410
30
end_operator
begin_operator
goto p62 p37
0
1
0 0 384 301
30
end_operator
begin_operator
goto p62 p61
0
1
0 0 384 383
30
end_operator
begin_operator
goto p62 p63
0
1
0 0 384 385
30
end_operator
begin_operator
goto p62 p87
0
1
0 0 384 411
30
end_operator
begin_operator
goto p63 p38
0
1
0 0 385 312
30
end_operator
begin_operator
goto p63 p62
0
1
0 0 385 384
30
end_operator
begin_operator
goto p63 p64
0
1
0 0 385 386
30
end_operator
begin_operator
goto p63 p88
0
1
0 0 385 412
30
end_operator
begin_operator
goto p64 p39
0
1
0 0 386 323
30
end_operator
begin_operator
goto p64 p63
0
1
0 0 386 385
30
end_operator
begin_operator
goto p64 p65
0
1
0 0 386 387
30
end_operator
begin_operator
goto p64 p89
0
1
0 0 386 413
30
end_operator
begin_operator
goto p65 p40
0
1
0 0 387 335
30
end_operator
begin_operator
goto p65 p64
0
1
0 0 387 386
30
end_operator
begin_operator
goto p65 p66
0
1
0 0 387 388
30
end_operator
begin_operator
goto p65 p90
0
1
0 0 387 415
30
end_operator
begin_operator
goto p66 p41
0
1
0 0 388 346
30
end_operator
begin_operator
goto p66 p65
0
1
0 0 388 387
30
end_operator
begin_operator
goto p66 p67
0
1
0 0 388 389
30
end_operator
begin_operator
goto p66 p91
0
1
0 0 388 416
30
end_operator
begin_operator
goto p67 p42
0
1
0 0 389 357
30
end_operator
begin_operator
goto p67 p66
0
1
0 0 389 388
30
end_operator
begin_operator
goto p67 p68
0
1
0 0 389 390
30
end_operator
begin_operator
goto p67 p92
0
1
0 0 389 417
30
end_operator
begin_operator
goto p68 p43
0
1
0 0 390 363
30
end_operator
begin_operator
goto p68 p67
0
1
0 0 390 389
30
end_operator
begin_operator
goto p68 p69
0
1
0 0 390 391
30
end_operator
begin_operator
goto p68 p93
0
1
0 0 390 418
30
end_operator
begin_operator
goto p69 p44
0
1
0 0 391 364
30
end_operator
begin_operator
goto p69 p68
0
1
0 0 391 390
30
end_operator
begin_operator
goto p69 p70
0
1
0 0 391 393
30
end_operator
begin_operator
goto p69 p94
0
1
0 0 391 419
30
end_operator
begin_operator
goto p7 p32
0
1
0 0 392 246
30
end_operator
begin_operator
goto p7 p6
0
1
0 0 392 381
30
end_operator
begin_operator
goto p7 p8
0
1
0 0 392 403
30
end_operator
begin_operator
goto p70 p45
0
1
0 0 393 365
30
end_operator
begin_operator
goto p70 p69
0
1
0 0 393 391
30
end_operator
begin_operator
goto p70 p71
0
1
0 0 393 394
30
end_operator
begin_operator
goto p70 p95
0
1
0 0 393 420
30
end_operator
begin_operator
goto p71 p46
0
1
0 0 394 366
30
end_operator
begin_operator
goto p71 p70
0
1
0 0 394 393
30
end_operator
begin_operator
goto p71 p72
0
1
0 0 394 395
30
end_operator
begin_operator
goto p71 p96
0
1
0 0 394 421
30
end_operator
begin_operator
goto p72 p47
0
1
0 0 395 367
30
end_operator
begin_operator
goto p72 p71
0
1
0 0 395 394
30
end_operator
begin_operator
goto p72 p73
0
1
0 0 395 396
30
end_operator
begin_operator
goto p72 p97
0
1
0 0 395 422
30
end_operator
begin_operator
goto p73 p48
0
1
0 0 396 368
30
end_operator
begin_operator
goto p73 p72
0
1
0 0 396 395
30
end_operator
begin_operator
goto p73 p74
0
1
0 0 396 397
30
end_operator
begin_operator
goto p73 p98
0
1
0 0 396 423
30
end_operator
begin_operator
goto p74 p49
0
1
0 0 397 369
30
end_operator
begin_operator
goto p74 p73
0
1
0 0 397 396
30
end_operator
begin_operator
goto p74 p99
0
1
0 0 397 424
30
end_operator
begin_operator
goto p75 p100
0
1
0 0 398 3
30
end_operator
begin_operator
goto p75 p50
0
1
0 0 398 371
30
end_operator
begin_operator
goto p75 p76
0
1
0 0 398 399
30
end_operator
begin_operator
goto p76 p101
0
1
0 0 399 4
30
end_operator
begin_operator
goto p76 p51
0
1
0 0 399 372
30
end_operator
begin_operator
goto p76 p75
0
1
0 0 399 398
30
end_operator
begin_operator
goto p76 p77
0
1
0 0 399 400
30
end_operator
begin_operator
goto p77 p102
0
1
0 0 400 5
30
end_operator
begin_operator
goto p77 p52
0
1
0 0 400 373
30
end_operator
begin_operator
goto p77 p76
0
1
0 0 400 399
30
end_operator
begin_operator
goto p77 p78
0
1
0 0 400 401
30
end_operator
begin_operator
goto p78 p103
0
1
0 0 401 6
30
end_operator
begin_operator
goto p78 p53
0
1
0 0 401 374
30
end_operator
begin_operator
goto p78 p77
0
1
0 0 401 400
30
end_operator
begin_operator
goto p78 p79
0
1
0 0 401 402
30
end_operator
begin_operator
goto p79 p104
0
1
0 0 402 7
30
end_operator
begin_operator
goto p79 p54
0
1
0 0 402 375
30
end_operator
begin_operator
goto p79 p78
0
1
0 0 402 401
30
end_operator
begin_operator
goto p79 p80
0
1
0 0 402 404
30
end_operator
begin_operator
goto p8 p33
0
1
0 0 403 257
30
end_operator
begin_operator
goto p8 p7
0
1
0 0 403 392
30
end_operator
begin_operator
goto p8 p9
0
1
0 0 403 414
30
end_operator
begin_operator
goto p80 p105
0
1
0 0 404 8
30
end_operator
begin_operator
goto p80 p55
0
1
0 0 404 376
30
end_operator
begin_operator
goto p80 p79
0
1
0 0 404 402
30
end_operator
begin_operator
goto p80 p81
0
1
0 0 404 405
30
end_operator
begin_operator
goto p81 p106
0
1
0 0 405 9
30
end_operator
begin_operator
goto p81 p56
0
1
0 0 405 377
30
end_operator
begin_operator
goto p81 p80
0
1
0 0 405 404
30
end_operator
begin_operator
goto p81 p82
0
1
0 0 405 406
30
end_operator
begin_operator
goto p82 p107
0
1
0 0 406 10
30
end_operator
begin_operator
goto p82 p57
0
1
0 0 406 378
30
end_operator
begin_operator
goto p82 p81
0
1
0 0 406 405
30
end_operator
begin_operator
goto p82 p83
0
1
0 0 406 407
30
end_operator
begin_operator
goto p83 p108
0
1
0 0 407 11
30
end_operator
begin_operator
goto p83 p58
0
1
0 0 407 379
30
end_operator
begin_operator
goto p83 p82
0
1
0 0 407 406
30
end_operator
begin_operator
goto p83 p84
0
1
0 0 407 408
30
end_operator
begin_operator
goto p84 p109
0
1
0 0 408 12
30
end_operator
begin_operator
goto p84 p59
0
1
0 0 408 380
30
end_operator
begin_operator
goto p84 p83
0
1
0 0 408 407
30
end_operator
begin_operator
goto p84 p85
0
1
0 0 408 409
30
end_operator
begin_operator
goto p85 p110
0
1
0 0 409 14
30
end_operator
begin_operator
goto p85 p60
0
1
0 0 409 382
30
end_operator
begin_operator
goto p85 p84
0
1
0 0 409 408
30
end_operator
begin_operator
goto p85 p86
0
1
0 0 409 410
30
end_operator
begin_operator
goto p86 p111
0
1
0 0 410 15
30
end_operator
begin_operator
goto p86 p61
0
1
0 0 410 383
30
end_operator
begin_operator
goto p86 p85
0
1
0 0 410 409
30
end_operator
begin_operator
goto p86 p87
0
1
0 0 410 411
30
end_operator
begin_operator
goto p87 p112
0
1
0 0 411 16
30
end_operator
begin_operator
goto p87 p62
0
1
0 0 411 384
30
end_operator
begin_operator
goto p87 p86
0
1
0 0 411 410
30
end_operator
begin_operator
goto p87 p88
0
1
0 0 411 412
30
end_operator
begin_operator
goto p88 p113
0
1
0 0 412 17
30
end_operator
begin_operator
goto p88 p63
0
1
0 0 412 385
30
end_operator
begin_operator
goto p88 p87
0
1
0 0 412 411
30
end_operator
begin_operator
goto p88 p89
0
1
0 0 412 413
30
end_operator
begin_operator
goto p89 p114
0
1
0 0 413 18
30
end_operator
begin_operator
goto p89 p64
0
1
0 0 413 386
30
end_operator
begin_operator
goto p89 p88
0
1
0 0 413 412
30
end_operator
begin_operator
goto p89 p90
0
1
0 0 413 415
30
end_operator
begin_operator
goto p9 p10
0
1
0 0 414 2
30
end_operator
begin_operator
goto p9 p34
0
1
0 0 414 268
30
end_operator
begin_operator
goto p9 p8
0
1
0 0 414 403
30
end_operator
begin_operator
goto p90 p115
0
1
0 0 415 19
30
end_operator
begin_operator
goto p90 p65
0
1
0 0 415 387
30
end_operator
begin_operator
goto p90 p89
0
1
0 0 415 413
30
end_operator
begin_operator
goto p90 p91
0
1
0 0 415 416
30
end_operator
begin_operator
goto p91 p116
0
1
0 0 416 20
30
end_operator
begin_operator
goto p91 p66
0
1
0 0 416 388
30
end_operator
begin_operator
goto p91 p90
0
1
0 0 416 415
30
end_operator
begin_operator
goto p91 p92
0
1
0 0 416 417
30
end_operator
begin_operator
goto p92 p117
0
1
0 0 417 21
30
end_operator
begin_operator
goto p92 p67
0
1
0 0 417 389
30
end_operator
begin_operator
goto p92 p91
0
1
0 0 417 416
30
end_operator
begin_operator
goto p92 p93
0
1
0 0 417 418
30
end_operator
begin_operator
goto p93 p118
0
1
0 0 418 22
30
end_operator
begin_operator
goto p93 p68
0
1
0 0 418 390
30
end_operator
begin_operator
goto p93 p92
0
1
0 0 418 417
30
end_operator
begin_operator
goto p93 p94
0
1
0 0 418 419
30
end_operator
begin_operator
goto p94 p119
0
1
0 0 419 23
30
end_operator
begin_operator
goto p94 p69
0
1
0 0 419 391
30
end_operator
begin_operator
goto p94 p93
0
1
0 0 419 418
30
end_operator
begin_operator
goto p94 p95
0
1
0 0 419 420
30
end_operator
begin_operator
goto p95 p120
0
1
0 0 420 25
30
end_operator
begin_operator
goto p95 p70
0
1
0 0 420 393
30
end_operator
begin_operator
goto p95 p94
0
1
0 0 420 419
30
end_operator
begin_operator
goto p95 p96
0
1
0 0 420 421
30
end_operator
begin_operator
goto p96 p121
0
1
0 0 421 26
30
end_operator
begin_operator
goto p96 p71
0
1
0 0 421 394
30
end_operator
begin_operator
goto p96 p95
0
1
0 0 421 420
30
end_operator
begin_operator
goto p96 p97
0
1
0 0 421 422
30
end_operator
begin_operator
goto p97 p122
0
1
0 0 422 27
30
end_operator
begin_operator
goto p97 p72
0
1
0 0 422 395
30
end_operator
begin_operator
goto p97 p96
0
1
0 0 422 421
30
end_operator
begin_operator
goto p97 p98
0
1
0 0 422 423
30
end_operator
begin_operator
goto p98 p123
0
1
0 0 423 28
30
end_operator
begin_operator
goto p98 p73
0
1
0 0 423 396
30
end_operator
begin_operator
goto p98 p97
0
1
0 0 423 422
30
end_operator
begin_operator
goto p98 p99
0
1
0 0 423 424
30
end_operator
begin_operator
goto p99 p124
0
1
0 0 424 29
30
end_operator
begin_operator
goto p99 p74
0
1
0 0 424 397
30
end_operator
begin_operator
goto p99 p98
0
1
0 0 424 423
30
end_operator
begin_operator
observe p104
1
0 7
3
0 74 -1 0
0 18 -1 0
0 1 1 0
36
end_operator
begin_operator
observe p105
1
0 8
3
0 74 -1 0
0 20 -1 0
0 2 1 0
36
end_operator
begin_operator
observe p106
1
0 9
3
0 74 -1 0
0 22 -1 0
0 3 1 0
36
end_operator
begin_operator
observe p118
1
0 22
3
0 76 -1 0
0 24 -1 0
0 4 1 0
36
end_operator
begin_operator
observe p119
1
0 23
3
0 76 -1 0
0 26 -1 0
0 5 1 0
36
end_operator
begin_operator
observe p120
1
0 25
3
0 76 -1 0
0 28 -1 0
0 6 1 0
36
end_operator
begin_operator
observe p128
1
0 33
2
0 18 -1 0
0 7 1 0
36
end_operator
begin_operator
observe p129
1
0 34
3
0 18 -1 0
0 20 -1 0
0 8 1 0
36
end_operator
begin_operator
observe p130
1
0 36
6
0 74 -1 0
0 18 -1 0
0 20 -1 0
0 22 -1 0
0 30 -1 0
0 9 1 0
36
end_operator
begin_operator
observe p131
1
0 37
3
0 20 -1 0
0 22 -1 0
0 10 1 0
36
end_operator
begin_operator
observe p132
1
0 38
2
0 22 -1 0
0 11 1 0
36
end_operator
begin_operator
observe p142
1
0 49
2
0 24 -1 0
0 12 1 0
36
end_operator
begin_operator
observe p143
1
0 50
3
0 24 -1 0
0 26 -1 0
0 13 1 0
36
end_operator
begin_operator
observe p144
1
0 51
6
0 76 -1 0
0 24 -1 0
0 26 -1 0
0 28 -1 0
0 32 -1 0
0 14 1 0
36
end_operator
begin_operator
observe p145
1
0 52
3
0 26 -1 0
0 28 -1 0
0 15 1 0
36
end_operator
begin_operator
observe p146
1
0 53
2
0 28 -1 0
0 16 1 0
36
end_operator
begin_operator
observe p154
1
0 62
3
0 18 -1 0
0 30 -1 0
0 17 1 0
36
end_operator
begin_operator
observe p155
1
0 63
3
0 20 -1 0
0 30 -1 0
0 19 1 0
36
end_operator
begin_operator
observe p156
1
0 64
3
0 22 -1 0
0 30 -1 0
0 21 1 0
36
end_operator
begin_operator
observe p168
1
0 77
3
0 24 -1 0
0 32 -1 0
0 23 1 0
36
end_operator
begin_operator
observe p169
1
0 78
3
0 26 -1 0
0 32 -1 0
0 25 1 0
36
end_operator
begin_operator
observe p170
1
0 80
3
0 28 -1 0
0 32 -1 0
0 27 1 0
36
end_operator
begin_operator
observe p180
1
0 91
2
0 30 -1 0
0 29 1 0
36
end_operator
begin_operator
observe p194
1
0 106
2
0 32 -1 0
0 31 1 0
36
end_operator
begin_operator
observe p219
1
0 134
2
0 43 -1 0
0 33 1 0
36
end_operator
begin_operator
observe p230
1
0 147
2
0 48 -1 0
0 34 1 0
36
end_operator
begin_operator
observe p243
1
0 161
2
0 43 -1 0
0 35 1 0
36
end_operator
begin_operator
observe p244
1
0 162
3
0 43 -1 0
0 54 -1 0
0 36 1 0
36
end_operator
begin_operator
observe p245
1
0 163
2
0 43 -1 0
0 37 1 0
36
end_operator
begin_operator
observe p254
1
0 173
3
0 48 -1 0
0 58 -1 0
0 38 1 0
36
end_operator
begin_operator
observe p255
1
0 174
3
0 48 -1 0
0 60 -1 0
0 39 1 0
36
end_operator
begin_operator
observe p256
1
0 175
3
0 48 -1 0
0 62 -1 0
0 40 1 0
36
end_operator
begin_operator
observe p268
1
0 188
3
0 54 -1 0
0 64 -1 0
0 41 1 0
36
end_operator
begin_operator
observe p269
1
0 189
4
0 43 -1 0
0 54 -1 0
0 66 -1 0
0 42 1 0
36
end_operator
begin_operator
observe p270
1
0 191
3
0 54 -1 0
0 68 -1 0
0 44 1 0
36
end_operator
begin_operator
observe p278
1
0 199
2
0 58 -1 0
0 45 1 0
36
end_operator
begin_operator
observe p279
1
0 200
3
0 58 -1 0
0 60 -1 0
0 46 1 0
36
end_operator
begin_operator
observe p280
1
0 202
6
0 48 -1 0
0 58 -1 0
0 60 -1 0
0 62 -1 0
0 70 -1 0
0 47 1 0
36
end_operator
begin_operator
observe p281
1
0 203
3
0 60 -1 0
0 62 -1 0
0 49 1 0
36
end_operator
begin_operator
observe p282
1
0 204
2
0 62 -1 0
0 50 1 0
36
end_operator
begin_operator
observe p292
1
0 215
2
0 64 -1 0
0 51 1 0
36
end_operator
begin_operator
observe p293
1
0 216
3
0 64 -1 0
0 66 -1 0
0 52 1 0
36
end_operator
begin_operator
observe p294
1
0 217
6
0 54 -1 0
0 64 -1 0
0 66 -1 0
0 68 -1 0
0 72 -1 0
0 53 1 0
36
end_operator
begin_operator
observe p295
1
0 218
3
0 66 -1 0
0 68 -1 0
0 55 1 0
36
end_operator
begin_operator
observe p296
1
0 219
2
0 68 -1 0
0 56 1 0
36
end_operator
begin_operator
observe p304
1
0 229
3
0 58 -1 0
0 70 -1 0
0 57 1 0
36
end_operator
begin_operator
observe p305
1
0 230
3
0 60 -1 0
0 70 -1 0
0 59 1 0
36
end_operator
begin_operator
observe p306
1
0 231
3
0 62 -1 0
0 70 -1 0
0 61 1 0
36
end_operator
begin_operator
observe p318
1
0 244
3
0 64 -1 0
0 72 -1 0
0 63 1 0
36
end_operator
begin_operator
observe p319
1
0 245
3
0 66 -1 0
0 72 -1 0
0 65 1 0
36
end_operator
begin_operator
observe p320
1
0 247
3
0 68 -1 0
0 72 -1 0
0 67 1 0
36
end_operator
begin_operator
observe p330
1
0 258
2
0 70 -1 0
0 69 1 0
36
end_operator
begin_operator
observe p344
1
0 273
2
0 72 -1 0
0 71 1 0
36
end_operator
begin_operator
observe p80
1
0 404
2
0 74 -1 0
0 73 1 0
36
end_operator
begin_operator
observe p94
1
0 419
2
0 76 -1 0
0 75 1 0
36
end_operator
0
