begin_version
3
end_version
begin_metric
1
end_metric
260
begin_variable
var0
-1
2
Atom ended()
Atom flying()
end_variable
begin_variable
var1
-1
131
Atom at(p0)
Atom at(p10)
Atom at(p105)
Atom at(p11)
Atom at(p12)
Atom at(p123)
Atom at(p124)
Atom at(p13)
Atom at(p14)
Atom at(p148)
Atom at(p149)
Atom at(p15)
Atom at(p150)
Atom at(p16)
Atom at(p17)
Atom at(p173)
Atom at(p174)
Atom at(p175)
Atom at(p18)
Atom at(p19)
Atom at(p198)
Atom at(p199)
Atom at(p20)
Atom at(p200)
Atom at(p21)
Atom at(p22)
Atom at(p223)
Atom at(p224)
Atom at(p225)
Atom at(p23)
Atom at(p24)
Atom at(p248)
Atom at(p249)
Atom at(p250)
Atom at(p251)
Atom at(p273)
Atom at(p274)
Atom at(p275)
Atom at(p276)
Atom at(p298)
Atom at(p299)
Atom at(p3)
Atom at(p300)
Atom at(p301)
Atom at(p32)
Atom at(p323)
Atom at(p324)
Atom at(p325)
Atom at(p326)
Atom at(p33)
Atom at(p34)
Atom at(p348)
Atom at(p349)
Atom at(p35)
Atom at(p350)
Atom at(p351)
Atom at(p352)
Atom at(p36)
Atom at(p37)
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
Atom at(p39)
Atom at(p392)
Atom at(p393)
Atom at(p394)
Atom at(p395)
Atom at(p396)
Atom at(p397)
Atom at(p398)
Atom at(p399)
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
Atom at(p54)
Atom at(p56)
Atom at(p57)
Atom at(p58)
Atom at(p59)
Atom at(p7)
Atom at(p72)
Atom at(p73)
Atom at(p74)
Atom at(p79)
Atom at(p8)
Atom at(p81)
Atom at(p82)
Atom at(p83)
Atom at(p9)
Atom at(p98)
Atom at(p99)
end_variable
begin_variable
var258
-1
2
Atom observed(p10)
NegatedAtom observed(p10)
end_variable
begin_variable
var259
-1
2
Atom done(p10)
NegatedAtom done(p10)
end_variable
begin_variable
var256
-1
2
Atom observed(p11)
NegatedAtom observed(p11)
end_variable
begin_variable
var257
-1
2
Atom done(p11)
NegatedAtom done(p11)
end_variable
begin_variable
var254
-1
2
Atom observed(p12)
NegatedAtom observed(p12)
end_variable
begin_variable
var255
-1
2
Atom done(p12)
NegatedAtom done(p12)
end_variable
begin_variable
var252
-1
2
Atom observed(p123)
NegatedAtom observed(p123)
end_variable
begin_variable
var253
-1
2
Atom done(p123)
NegatedAtom done(p123)
end_variable
begin_variable
var250
-1
2
Atom observed(p124)
NegatedAtom observed(p124)
end_variable
begin_variable
var251
-1
2
Atom done(p124)
NegatedAtom done(p124)
end_variable
begin_variable
var248
-1
2
Atom observed(p13)
NegatedAtom observed(p13)
end_variable
begin_variable
var249
-1
2
Atom done(p13)
NegatedAtom done(p13)
end_variable
begin_variable
var246
-1
2
Atom observed(p14)
NegatedAtom observed(p14)
end_variable
begin_variable
var247
-1
2
Atom done(p14)
NegatedAtom done(p14)
end_variable
begin_variable
var244
-1
2
Atom observed(p148)
NegatedAtom observed(p148)
end_variable
begin_variable
var245
-1
2
Atom done(p148)
NegatedAtom done(p148)
end_variable
begin_variable
var242
-1
2
Atom observed(p149)
NegatedAtom observed(p149)
end_variable
begin_variable
var243
-1
2
Atom done(p149)
NegatedAtom done(p149)
end_variable
begin_variable
var240
-1
2
Atom observed(p15)
NegatedAtom observed(p15)
end_variable
begin_variable
var241
-1
2
Atom done(p15)
NegatedAtom done(p15)
end_variable
begin_variable
var238
-1
2
Atom observed(p150)
NegatedAtom observed(p150)
end_variable
begin_variable
var239
-1
2
Atom done(p150)
NegatedAtom done(p150)
end_variable
begin_variable
var236
-1
2
Atom observed(p16)
NegatedAtom observed(p16)
end_variable
begin_variable
var237
-1
2
Atom done(p16)
NegatedAtom done(p16)
end_variable
begin_variable
var234
-1
2
Atom observed(p17)
NegatedAtom observed(p17)
end_variable
begin_variable
var235
-1
2
Atom done(p17)
NegatedAtom done(p17)
end_variable
begin_variable
var232
-1
2
Atom observed(p173)
NegatedAtom observed(p173)
end_variable
begin_variable
var233
-1
2
Atom done(p173)
NegatedAtom done(p173)
end_variable
begin_variable
var230
-1
2
Atom observed(p174)
NegatedAtom observed(p174)
end_variable
begin_variable
var231
-1
2
Atom done(p174)
NegatedAtom done(p174)
end_variable
begin_variable
var228
-1
2
Atom observed(p175)
NegatedAtom observed(p175)
end_variable
begin_variable
var229
-1
2
Atom done(p175)
NegatedAtom done(p175)
end_variable
begin_variable
var226
-1
2
Atom observed(p18)
NegatedAtom observed(p18)
end_variable
begin_variable
var227
-1
2
Atom done(p18)
NegatedAtom done(p18)
end_variable
begin_variable
var224
-1
2
Atom observed(p19)
NegatedAtom observed(p19)
end_variable
begin_variable
var225
-1
2
Atom done(p19)
NegatedAtom done(p19)
end_variable
begin_variable
var222
-1
2
Atom observed(p198)
NegatedAtom observed(p198)
end_variable
begin_variable
var223
-1
2
Atom done(p198)
NegatedAtom done(p198)
end_variable
begin_variable
var220
-1
2
Atom observed(p199)
NegatedAtom observed(p199)
end_variable
begin_variable
var221
-1
2
Atom done(p199)
NegatedAtom done(p199)
end_variable
begin_variable
var218
-1
2
Atom observed(p20)
NegatedAtom observed(p20)
end_variable
begin_variable
var219
-1
2
Atom done(p20)
NegatedAtom done(p20)
end_variable
begin_variable
var216
-1
2
Atom observed(p200)
NegatedAtom observed(p200)
end_variable
begin_variable
var217
-1
2
Atom done(p200)
NegatedAtom done(p200)
end_variable
begin_variable
var214
-1
2
Atom observed(p21)
NegatedAtom observed(p21)
end_variable
begin_variable
var215
-1
2
Atom done(p21)
NegatedAtom done(p21)
end_variable
begin_variable
var212
-1
2
Atom observed(p22)
NegatedAtom observed(p22)
end_variable
begin_variable
var213
-1
2
Atom done(p22)
NegatedAtom done(p22)
end_variable
begin_variable
var210
-1
2
Atom observed(p223)
NegatedAtom observed(p223)
end_variable
begin_variable
var211
-1
2
Atom done(p223)
NegatedAtom done(p223)
end_variable
begin_variable
var208
-1
2
Atom observed(p224)
NegatedAtom observed(p224)
end_variable
begin_variable
var209
-1
2
Atom done(p224)
NegatedAtom done(p224)
end_variable
begin_variable
var206
-1
2
Atom observed(p225)
NegatedAtom observed(p225)
end_variable
begin_variable
var207
-1
2
Atom done(p225)
NegatedAtom done(p225)
end_variable
begin_variable
var204
-1
2
Atom observed(p23)
NegatedAtom observed(p23)
end_variable
begin_variable
var205
-1
2
Atom done(p23)
NegatedAtom done(p23)
end_variable
begin_variable
var202
-1
2
Atom observed(p24)
NegatedAtom observed(p24)
end_variable
begin_variable
var203
-1
2
Atom done(p24)
NegatedAtom done(p24)
end_variable
begin_variable
var200
-1
2
Atom observed(p248)
NegatedAtom observed(p248)
end_variable
begin_variable
var201
-1
2
Atom done(p248)
NegatedAtom done(p248)
end_variable
begin_variable
var198
-1
2
Atom observed(p249)
NegatedAtom observed(p249)
end_variable
begin_variable
var199
-1
2
Atom done(p249)
NegatedAtom done(p249)
end_variable
begin_variable
var196
-1
2
Atom observed(p250)
NegatedAtom observed(p250)
end_variable
begin_variable
var197
-1
2
Atom done(p250)
NegatedAtom done(p250)
end_variable
begin_variable
var194
-1
2
Atom observed(p251)
NegatedAtom observed(p251)
end_variable
begin_variable
var195
-1
2
Atom done(p251)
NegatedAtom done(p251)
end_variable
begin_variable
var192
-1
2
Atom observed(p273)
NegatedAtom observed(p273)
end_variable
begin_variable
var193
-1
2
Atom done(p273)
NegatedAtom done(p273)
end_variable
begin_variable
var190
-1
2
Atom observed(p274)
NegatedAtom observed(p274)
end_variable
begin_variable
var191
-1
2
Atom done(p274)
NegatedAtom done(p274)
end_variable
begin_variable
var188
-1
2
Atom observed(p275)
NegatedAtom observed(p275)
end_variable
begin_variable
var189
-1
2
Atom done(p275)
NegatedAtom done(p275)
end_variable
begin_variable
var186
-1
2
Atom observed(p276)
NegatedAtom observed(p276)
end_variable
begin_variable
var187
-1
2
Atom done(p276)
NegatedAtom done(p276)
end_variable
begin_variable
var184
-1
2
Atom observed(p298)
NegatedAtom observed(p298)
end_variable
begin_variable
var185
-1
2
Atom done(p298)
NegatedAtom done(p298)
end_variable
begin_variable
var182
-1
2
Atom observed(p299)
NegatedAtom observed(p299)
end_variable
begin_variable
var183
-1
2
Atom done(p299)
NegatedAtom done(p299)
end_variable
begin_variable
var180
-1
2
Atom observed(p3)
NegatedAtom observed(p3)
end_variable
begin_variable
var181
-1
2
Atom done(p3)
NegatedAtom done(p3)
end_variable
begin_variable
var178
-1
2
Atom observed(p300)
NegatedAtom observed(p300)
end_variable
begin_variable
var179
-1
2
Atom done(p300)
NegatedAtom done(p300)
end_variable
begin_variable
var176
-1
2
Atom observed(p301)
NegatedAtom observed(p301)
end_variable
begin_variable
var177
-1
2
Atom done(p301)
NegatedAtom done(p301)
end_variable
begin_variable
var174
-1
2
Atom observed(p32)
NegatedAtom observed(p32)
end_variable
begin_variable
var175
-1
2
Atom done(p32)
NegatedAtom done(p32)
end_variable
begin_variable
var172
-1
2
Atom observed(p323)
NegatedAtom observed(p323)
end_variable
begin_variable
var173
-1
2
Atom done(p323)
NegatedAtom done(p323)
end_variable
begin_variable
var170
-1
2
Atom observed(p324)
NegatedAtom observed(p324)
end_variable
begin_variable
var171
-1
2
Atom done(p324)
NegatedAtom done(p324)
end_variable
begin_variable
var168
-1
2
Atom observed(p325)
NegatedAtom observed(p325)
end_variable
begin_variable
var169
-1
2
Atom done(p325)
NegatedAtom done(p325)
end_variable
begin_variable
var166
-1
2
Atom observed(p326)
NegatedAtom observed(p326)
end_variable
begin_variable
var167
-1
2
Atom done(p326)
NegatedAtom done(p326)
end_variable
begin_variable
var164
-1
2
Atom observed(p33)
NegatedAtom observed(p33)
end_variable
begin_variable
var165
-1
2
Atom done(p33)
NegatedAtom done(p33)
end_variable
begin_variable
var162
-1
2
Atom observed(p34)
NegatedAtom observed(p34)
end_variable
begin_variable
var163
-1
2
Atom done(p34)
NegatedAtom done(p34)
end_variable
begin_variable
var160
-1
2
Atom observed(p348)
NegatedAtom observed(p348)
end_variable
begin_variable
var161
-1
2
Atom done(p348)
NegatedAtom done(p348)
end_variable
begin_variable
var158
-1
2
Atom observed(p349)
NegatedAtom observed(p349)
end_variable
begin_variable
var159
-1
2
Atom done(p349)
NegatedAtom done(p349)
end_variable
begin_variable
var156
-1
2
Atom observed(p35)
NegatedAtom observed(p35)
end_variable
begin_variable
var157
-1
2
Atom done(p35)
NegatedAtom done(p35)
end_variable
begin_variable
var154
-1
2
Atom observed(p350)
NegatedAtom observed(p350)
end_variable
begin_variable
var155
-1
2
Atom done(p350)
NegatedAtom done(p350)
end_variable
begin_variable
var152
-1
2
Atom observed(p351)
NegatedAtom observed(p351)
end_variable
begin_variable
var153
-1
2
Atom done(p351)
NegatedAtom done(p351)
end_variable
begin_variable
var150
-1
2
Atom observed(p352)
NegatedAtom observed(p352)
end_variable
begin_variable
var151
-1
2
Atom done(p352)
NegatedAtom done(p352)
end_variable
begin_variable
var148
-1
2
Atom observed(p36)
NegatedAtom observed(p36)
end_variable
begin_variable
var149
-1
2
Atom done(p36)
NegatedAtom done(p36)
end_variable
begin_variable
var146
-1
2
Atom observed(p37)
NegatedAtom observed(p37)
end_variable
begin_variable
var147
-1
2
Atom done(p37)
NegatedAtom done(p37)
end_variable
begin_variable
var144
-1
2
Atom observed(p372)
NegatedAtom observed(p372)
end_variable
begin_variable
var145
-1
2
Atom done(p372)
NegatedAtom done(p372)
end_variable
begin_variable
var142
-1
2
Atom observed(p373)
NegatedAtom observed(p373)
end_variable
begin_variable
var143
-1
2
Atom done(p373)
NegatedAtom done(p373)
end_variable
begin_variable
var140
-1
2
Atom observed(p374)
NegatedAtom observed(p374)
end_variable
begin_variable
var141
-1
2
Atom done(p374)
NegatedAtom done(p374)
end_variable
begin_variable
var138
-1
2
Atom observed(p375)
NegatedAtom observed(p375)
end_variable
begin_variable
var139
-1
2
Atom done(p375)
NegatedAtom done(p375)
end_variable
begin_variable
var136
-1
2
Atom observed(p376)
NegatedAtom observed(p376)
end_variable
begin_variable
var137
-1
2
Atom done(p376)
NegatedAtom done(p376)
end_variable
begin_variable
var134
-1
2
Atom observed(p377)
NegatedAtom observed(p377)
end_variable
begin_variable
var135
-1
2
Atom done(p377)
NegatedAtom done(p377)
end_variable
begin_variable
var132
-1
2
Atom observed(p378)
NegatedAtom observed(p378)
end_variable
begin_variable
var133
-1
2
Atom done(p378)
NegatedAtom done(p378)
end_variable
begin_variable
var130
-1
2
Atom observed(p379)
NegatedAtom observed(p379)
end_variable
begin_variable
var131
-1
2
Atom done(p379)
NegatedAtom done(p379)
end_variable
begin_variable
var128
-1
2
Atom observed(p38)
NegatedAtom observed(p38)
end_variable
begin_variable
var129
-1
2
Atom done(p38)
NegatedAtom done(p38)
end_variable
begin_variable
var126
-1
2
Atom observed(p380)
NegatedAtom observed(p380)
end_variable
begin_variable
var127
-1
2
Atom done(p380)
NegatedAtom done(p380)
end_variable
begin_variable
var124
-1
2
Atom observed(p381)
NegatedAtom observed(p381)
end_variable
begin_variable
var125
-1
2
Atom done(p381)
NegatedAtom done(p381)
end_variable
begin_variable
var122
-1
2
Atom observed(p382)
NegatedAtom observed(p382)
end_variable
begin_variable
var123
-1
2
Atom done(p382)
NegatedAtom done(p382)
end_variable
begin_variable
var120
-1
2
Atom observed(p39)
NegatedAtom observed(p39)
end_variable
begin_variable
var121
-1
2
Atom done(p39)
NegatedAtom done(p39)
end_variable
begin_variable
var118
-1
2
Atom observed(p392)
NegatedAtom observed(p392)
end_variable
begin_variable
var119
-1
2
Atom done(p392)
NegatedAtom done(p392)
end_variable
begin_variable
var116
-1
2
Atom observed(p393)
NegatedAtom observed(p393)
end_variable
begin_variable
var117
-1
2
Atom done(p393)
NegatedAtom done(p393)
end_variable
begin_variable
var114
-1
2
Atom observed(p394)
NegatedAtom observed(p394)
end_variable
begin_variable
var115
-1
2
Atom done(p394)
NegatedAtom done(p394)
end_variable
begin_variable
var112
-1
2
Atom observed(p395)
NegatedAtom observed(p395)
end_variable
begin_variable
var113
-1
2
Atom done(p395)
NegatedAtom done(p395)
end_variable
begin_variable
var110
-1
2
Atom observed(p396)
NegatedAtom observed(p396)
end_variable
begin_variable
var111
-1
2
Atom done(p396)
NegatedAtom done(p396)
end_variable
begin_variable
var108
-1
2
Atom observed(p397)
NegatedAtom observed(p397)
end_variable
begin_variable
var109
-1
2
Atom done(p397)
NegatedAtom done(p397)
end_variable
begin_variable
var106
-1
2
Atom observed(p398)
NegatedAtom observed(p398)
end_variable
begin_variable
var107
-1
2
Atom done(p398)
NegatedAtom done(p398)
end_variable
begin_variable
var104
-1
2
Atom observed(p399)
NegatedAtom observed(p399)
end_variable
begin_variable
var105
-1
2
Atom done(p399)
NegatedAtom done(p399)
end_variable
begin_variable
var102
-1
2
Atom observed(p40)
NegatedAtom observed(p40)
end_variable
begin_variable
var103
-1
2
Atom done(p40)
NegatedAtom done(p40)
end_variable
begin_variable
var100
-1
2
Atom observed(p400)
NegatedAtom observed(p400)
end_variable
begin_variable
var101
-1
2
Atom done(p400)
NegatedAtom done(p400)
end_variable
begin_variable
var98
-1
2
Atom observed(p401)
NegatedAtom observed(p401)
end_variable
begin_variable
var99
-1
2
Atom done(p401)
NegatedAtom done(p401)
end_variable
begin_variable
var96
-1
2
Atom observed(p402)
NegatedAtom observed(p402)
end_variable
begin_variable
var97
-1
2
Atom done(p402)
NegatedAtom done(p402)
end_variable
begin_variable
var94
-1
2
Atom observed(p403)
NegatedAtom observed(p403)
end_variable
begin_variable
var95
-1
2
Atom done(p403)
NegatedAtom done(p403)
end_variable
begin_variable
var92
-1
2
Atom observed(p404)
NegatedAtom observed(p404)
end_variable
begin_variable
var93
-1
2
Atom done(p404)
NegatedAtom done(p404)
end_variable
begin_variable
var90
-1
2
Atom observed(p405)
NegatedAtom observed(p405)
end_variable
begin_variable
var91
-1
2
Atom done(p405)
NegatedAtom done(p405)
end_variable
begin_variable
var88
-1
2
Atom observed(p406)
NegatedAtom observed(p406)
end_variable
begin_variable
var89
-1
2
Atom done(p406)
NegatedAtom done(p406)
end_variable
begin_variable
var86
-1
2
Atom observed(p407)
NegatedAtom observed(p407)
end_variable
begin_variable
var87
-1
2
Atom done(p407)
NegatedAtom done(p407)
end_variable
begin_variable
var84
-1
2
Atom observed(p408)
NegatedAtom observed(p408)
end_variable
begin_variable
var85
-1
2
Atom done(p408)
NegatedAtom done(p408)
end_variable
begin_variable
var82
-1
2
Atom observed(p409)
NegatedAtom observed(p409)
end_variable
begin_variable
var83
-1
2
Atom done(p409)
NegatedAtom done(p409)
end_variable
begin_variable
var80
-1
2
Atom observed(p410)
NegatedAtom observed(p410)
end_variable
begin_variable
var81
-1
2
Atom done(p410)
NegatedAtom done(p410)
end_variable
begin_variable
var78
-1
2
Atom observed(p411)
NegatedAtom observed(p411)
end_variable
begin_variable
var79
-1
2
Atom done(p411)
NegatedAtom done(p411)
end_variable
begin_variable
var76
-1
2
Atom observed(p412)
NegatedAtom observed(p412)
end_variable
begin_variable
var77
-1
2
Atom done(p412)
NegatedAtom done(p412)
end_variable
begin_variable
var74
-1
2
Atom observed(p413)
NegatedAtom observed(p413)
end_variable
begin_variable
var75
-1
2
Atom done(p413)
NegatedAtom done(p413)
end_variable
begin_variable
var72
-1
2
Atom observed(p414)
NegatedAtom observed(p414)
end_variable
begin_variable
var73
-1
2
Atom done(p414)
NegatedAtom done(p414)
end_variable
begin_variable
var70
-1
2
Atom observed(p415)
NegatedAtom observed(p415)
end_variable
begin_variable
var71
-1
2
Atom done(p415)
NegatedAtom done(p415)
end_variable
begin_variable
var68
-1
2
Atom observed(p416)
NegatedAtom observed(p416)
end_variable
begin_variable
var69
-1
2
Atom done(p416)
NegatedAtom done(p416)
end_variable
begin_variable
var66
-1
2
Atom observed(p417)
NegatedAtom observed(p417)
end_variable
begin_variable
var67
-1
2
Atom done(p417)
NegatedAtom done(p417)
end_variable
begin_variable
var64
-1
2
Atom observed(p418)
NegatedAtom observed(p418)
end_variable
begin_variable
var65
-1
2
Atom done(p418)
NegatedAtom done(p418)
end_variable
begin_variable
var62
-1
2
Atom observed(p419)
NegatedAtom observed(p419)
end_variable
begin_variable
var63
-1
2
Atom done(p419)
NegatedAtom done(p419)
end_variable
begin_variable
var60
-1
2
Atom observed(p42)
NegatedAtom observed(p42)
end_variable
begin_variable
var61
-1
2
Atom done(p42)
NegatedAtom done(p42)
end_variable
begin_variable
var58
-1
2
Atom observed(p420)
NegatedAtom observed(p420)
end_variable
begin_variable
var59
-1
2
Atom done(p420)
NegatedAtom done(p420)
end_variable
begin_variable
var56
-1
2
Atom observed(p421)
NegatedAtom observed(p421)
end_variable
begin_variable
var57
-1
2
Atom done(p421)
NegatedAtom done(p421)
end_variable
begin_variable
var54
-1
2
Atom observed(p422)
NegatedAtom observed(p422)
end_variable
begin_variable
var55
-1
2
Atom done(p422)
NegatedAtom done(p422)
end_variable
begin_variable
var52
-1
2
Atom observed(p423)
NegatedAtom observed(p423)
end_variable
begin_variable
var53
-1
2
Atom done(p423)
NegatedAtom done(p423)
end_variable
begin_variable
var50
-1
2
Atom observed(p424)
NegatedAtom observed(p424)
end_variable
begin_variable
var51
-1
2
Atom done(p424)
NegatedAtom done(p424)
end_variable
begin_variable
var48
-1
2
Atom observed(p43)
NegatedAtom observed(p43)
end_variable
begin_variable
var49
-1
2
Atom done(p43)
NegatedAtom done(p43)
end_variable
begin_variable
var46
-1
2
Atom observed(p44)
NegatedAtom observed(p44)
end_variable
begin_variable
var47
-1
2
Atom done(p44)
NegatedAtom done(p44)
end_variable
begin_variable
var44
-1
2
Atom observed(p45)
NegatedAtom observed(p45)
end_variable
begin_variable
var45
-1
2
Atom done(p45)
NegatedAtom done(p45)
end_variable
begin_variable
var42
-1
2
Atom observed(p46)
NegatedAtom observed(p46)
end_variable
begin_variable
var43
-1
2
Atom done(p46)
NegatedAtom done(p46)
end_variable
begin_variable
var40
-1
2
Atom observed(p47)
NegatedAtom observed(p47)
end_variable
begin_variable
var41
-1
2
Atom done(p47)
NegatedAtom done(p47)
end_variable
begin_variable
var38
-1
2
Atom observed(p48)
NegatedAtom observed(p48)
end_variable
begin_variable
var39
-1
2
Atom done(p48)
NegatedAtom done(p48)
end_variable
begin_variable
var36
-1
2
Atom observed(p49)
NegatedAtom observed(p49)
end_variable
begin_variable
var37
-1
2
Atom done(p49)
NegatedAtom done(p49)
end_variable
begin_variable
var34
-1
2
Atom observed(p54)
NegatedAtom observed(p54)
end_variable
begin_variable
var35
-1
2
Atom done(p54)
NegatedAtom done(p54)
end_variable
begin_variable
var32
-1
2
Atom observed(p56)
NegatedAtom observed(p56)
end_variable
begin_variable
var33
-1
2
Atom done(p56)
NegatedAtom done(p56)
end_variable
begin_variable
var30
-1
2
Atom observed(p57)
NegatedAtom observed(p57)
end_variable
begin_variable
var31
-1
2
Atom done(p57)
NegatedAtom done(p57)
end_variable
begin_variable
var28
-1
2
Atom observed(p58)
NegatedAtom observed(p58)
end_variable
begin_variable
var29
-1
2
Atom done(p58)
NegatedAtom done(p58)
end_variable
begin_variable
var26
-1
2
Atom observed(p59)
NegatedAtom observed(p59)
end_variable
begin_variable
var27
-1
2
Atom done(p59)
NegatedAtom done(p59)
end_variable
begin_variable
var24
-1
2
Atom observed(p7)
NegatedAtom observed(p7)
end_variable
begin_variable
var25
-1
2
Atom done(p7)
NegatedAtom done(p7)
end_variable
begin_variable
var22
-1
2
Atom observed(p72)
NegatedAtom observed(p72)
end_variable
begin_variable
var23
-1
2
Atom done(p72)
NegatedAtom done(p72)
end_variable
begin_variable
var20
-1
2
Atom observed(p73)
NegatedAtom observed(p73)
end_variable
begin_variable
var21
-1
2
Atom done(p73)
NegatedAtom done(p73)
end_variable
begin_variable
var18
-1
2
Atom observed(p74)
NegatedAtom observed(p74)
end_variable
begin_variable
var19
-1
2
Atom done(p74)
NegatedAtom done(p74)
end_variable
begin_variable
var16
-1
2
Atom observed(p79)
NegatedAtom observed(p79)
end_variable
begin_variable
var17
-1
2
Atom done(p79)
NegatedAtom done(p79)
end_variable
begin_variable
var14
-1
2
Atom observed(p8)
NegatedAtom observed(p8)
end_variable
begin_variable
var15
-1
2
Atom done(p8)
NegatedAtom done(p8)
end_variable
begin_variable
var12
-1
2
Atom observed(p81)
NegatedAtom observed(p81)
end_variable
begin_variable
var13
-1
2
Atom done(p81)
NegatedAtom done(p81)
end_variable
begin_variable
var10
-1
2
Atom observed(p82)
NegatedAtom observed(p82)
end_variable
begin_variable
var11
-1
2
Atom done(p82)
NegatedAtom done(p82)
end_variable
begin_variable
var8
-1
2
Atom observed(p83)
NegatedAtom observed(p83)
end_variable
begin_variable
var9
-1
2
Atom done(p83)
NegatedAtom done(p83)
end_variable
begin_variable
var6
-1
2
Atom observed(p9)
NegatedAtom observed(p9)
end_variable
begin_variable
var7
-1
2
Atom done(p9)
NegatedAtom done(p9)
end_variable
begin_variable
var4
-1
2
Atom observed(p98)
NegatedAtom observed(p98)
end_variable
begin_variable
var5
-1
2
Atom done(p98)
NegatedAtom done(p98)
end_variable
begin_variable
var2
-1
2
Atom observed(p99)
NegatedAtom observed(p99)
end_variable
begin_variable
var3
-1
2
Atom done(p99)
NegatedAtom done(p99)
end_variable
17029
begin_mutex_group
fw
2
0 1
3 0
end_mutex_group
begin_mutex_group
fw
2
0 1
5 0
end_mutex_group
begin_mutex_group
fw
2
0 1
7 0
end_mutex_group
begin_mutex_group
fw
2
0 1
9 0
end_mutex_group
begin_mutex_group
fw
2
0 1
11 0
end_mutex_group
begin_mutex_group
fw
2
0 1
13 0
end_mutex_group
begin_mutex_group
fw
2
0 1
15 0
end_mutex_group
begin_mutex_group
fw
2
0 1
17 0
end_mutex_group
begin_mutex_group
fw
2
0 1
19 0
end_mutex_group
begin_mutex_group
fw
2
0 1
21 0
end_mutex_group
begin_mutex_group
fw
2
0 1
23 0
end_mutex_group
begin_mutex_group
fw
2
0 1
25 0
end_mutex_group
begin_mutex_group
fw
2
0 1
27 0
end_mutex_group
begin_mutex_group
fw
2
0 1
29 0
end_mutex_group
begin_mutex_group
fw
2
0 1
31 0
end_mutex_group
begin_mutex_group
fw
2
0 1
33 0
end_mutex_group
begin_mutex_group
fw
2
0 1
35 0
end_mutex_group
begin_mutex_group
fw
2
0 1
37 0
end_mutex_group
begin_mutex_group
fw
2
0 1
39 0
end_mutex_group
begin_mutex_group
fw
2
0 1
41 0
end_mutex_group
begin_mutex_group
fw
2
0 1
43 0
end_mutex_group
begin_mutex_group
fw
2
0 1
45 0
end_mutex_group
begin_mutex_group
fw
2
0 1
47 0
end_mutex_group
begin_mutex_group
fw
2
0 1
49 0
end_mutex_group
begin_mutex_group
fw
2
0 1
51 0
end_mutex_group
begin_mutex_group
fw
2
0 1
53 0
end_mutex_group
begin_mutex_group
fw
2
0 1
55 0
end_mutex_group
begin_mutex_group
fw
2
0 1
57 0
end_mutex_group
begin_mutex_group
fw
2
0 1
59 0
end_mutex_group
begin_mutex_group
fw
2
0 1
61 0
end_mutex_group
begin_mutex_group
fw
2
0 1
63 0
end_mutex_group
begin_mutex_group
fw
2
0 1
65 0
end_mutex_group
begin_mutex_group
fw
2
0 1
67 0
end_mutex_group
begin_mutex_group
fw
2
0 1
69 0
end_mutex_group
begin_mutex_group
fw
2
0 1
71 0
end_mutex_group
begin_mutex_group
fw
2
0 1
73 0
end_mutex_group
begin_mutex_group
fw
2
0 1
75 0
end_mutex_group
begin_mutex_group
fw
2
0 1
77 0
end_mutex_group
begin_mutex_group
fw
2
0 1
79 0
end_mutex_group
begin_mutex_group
fw
2
0 1
81 0
end_mutex_group
begin_mutex_group
fw
2
0 1
83 0
end_mutex_group
begin_mutex_group
fw
2
0 1
85 0
end_mutex_group
begin_mutex_group
fw
2
0 1
87 0
end_mutex_group
begin_mutex_group
fw
2
0 1
89 0
end_mutex_group
begin_mutex_group
fw
2
0 1
91 0
end_mutex_group
begin_mutex_group
fw
2
0 1
93 0
end_mutex_group
begin_mutex_group
fw
2
0 1
95 0
end_mutex_group
begin_mutex_group
fw
2
0 1
97 0
end_mutex_group
begin_mutex_group
fw
2
0 1
99 0
end_mutex_group
begin_mutex_group
fw
2
0 1
101 0
end_mutex_group
begin_mutex_group
fw
2
0 1
103 0
end_mutex_group
begin_mutex_group
fw
2
0 1
105 0
end_mutex_group
begin_mutex_group
fw
2
0 1
107 0
end_mutex_group
begin_mutex_group
fw
2
0 1
109 0
end_mutex_group
begin_mutex_group
fw
2
0 1
111 0
end_mutex_group
begin_mutex_group
fw
2
0 1
113 0
end_mutex_group
begin_mutex_group
fw
2
0 1
115 0
end_mutex_group
begin_mutex_group
fw
2
0 1
117 0
end_mutex_group
begin_mutex_group
fw
2
0 1
119 0
end_mutex_group
begin_mutex_group
fw
2
0 1
121 0
end_mutex_group
begin_mutex_group
fw
2
0 1
123 0
end_mutex_group
begin_mutex_group
fw
2
0 1
125 0
end_mutex_group
begin_mutex_group
fw
2
0 1
127 0
end_mutex_group
begin_mutex_group
fw
2
0 1
129 0
end_mutex_group
begin_mutex_group
fw
2
0 1
131 0
end_mutex_group
begin_mutex_group
fw
2
0 1
133 0
end_mutex_group
begin_mutex_group
fw
2
0 1
135 0
end_mutex_group
begin_mutex_group
fw
2
0 1
137 0
end_mutex_group
begin_mutex_group
fw
2
0 1
139 0
end_mutex_group
begin_mutex_group
fw
2
0 1
141 0
end_mutex_group
begin_mutex_group
fw
2
0 1
143 0
end_mutex_group
begin_mutex_group
fw
2
0 1
145 0
end_mutex_group
begin_mutex_group
fw
2
0 1
147 0
end_mutex_group
begin_mutex_group
fw
2
0 1
149 0
end_mutex_group
begin_mutex_group
fw
2
0 1
151 0
end_mutex_group
begin_mutex_group
fw
2
0 1
153 0
end_mutex_group
begin_mutex_group
fw
2
0 1
155 0
end_mutex_group
begin_mutex_group
fw
2
0 1
157 0
end_mutex_group
begin_mutex_group
fw
2
0 1
159 0
end_mutex_group
begin_mutex_group
fw
2
0 1
161 0
end_mutex_group
begin_mutex_group
fw
2
0 1
163 0
end_mutex_group
begin_mutex_group
fw
2
0 1
165 0
end_mutex_group
begin_mutex_group
fw
2
0 1
167 0
end_mutex_group
begin_mutex_group
fw
2
0 1
169 0
end_mutex_group
begin_mutex_group
fw
2
0 1
171 0
end_mutex_group
begin_mutex_group
fw
2
0 1
173 0
end_mutex_group
begin_mutex_group
fw
2
0 1
175 0
end_mutex_group
begin_mutex_group
fw
2
0 1
177 0
end_mutex_group
begin_mutex_group
fw
2
0 1
179 0
end_mutex_group
begin_mutex_group
fw
2
0 1
181 0
end_mutex_group
begin_mutex_group
fw
2
0 1
183 0
end_mutex_group
begin_mutex_group
fw
2
0 1
185 0
end_mutex_group
begin_mutex_group
fw
2
0 1
187 0
end_mutex_group
begin_mutex_group
fw
2
0 1
189 0
end_mutex_group
begin_mutex_group
fw
2
0 1
191 0
end_mutex_group
begin_mutex_group
fw
2
0 1
193 0
end_mutex_group
begin_mutex_group
fw
2
0 1
195 0
end_mutex_group
begin_mutex_group
fw
2
0 1
197 0
end_mutex_group
begin_mutex_group
fw
2
0 1
199 0
end_mutex_group
begin_mutex_group
fw
2
0 1
201 0
end_mutex_group
begin_mutex_group
fw
2
0 1
203 0
end_mutex_group
begin_mutex_group
fw
2
0 1
205 0
end_mutex_group
begin_mutex_group
fw
2
0 1
207 0
end_mutex_group
begin_mutex_group
fw
2
0 1
209 0
end_mutex_group
begin_mutex_group
fw
2
0 1
211 0
end_mutex_group
begin_mutex_group
fw
2
0 1
213 0
end_mutex_group
begin_mutex_group
fw
2
0 1
215 0
end_mutex_group
begin_mutex_group
fw
2
0 1
217 0
end_mutex_group
begin_mutex_group
fw
2
0 1
219 0
end_mutex_group
begin_mutex_group
fw
2
0 1
221 0
end_mutex_group
begin_mutex_group
fw
2
0 1
223 0
end_mutex_group
begin_mutex_group
fw
2
0 1
225 0
end_mutex_group
begin_mutex_group
fw
2
0 1
227 0
end_mutex_group
begin_mutex_group
fw
2
0 1
229 0
end_mutex_group
begin_mutex_group
fw
2
0 1
231 0
end_mutex_group
begin_mutex_group
fw
2
0 1
233 0
end_mutex_group
begin_mutex_group
fw
2
0 1
235 0
end_mutex_group
begin_mutex_group
fw
2
0 1
237 0
end_mutex_group
begin_mutex_group
fw
2
0 1
239 0
end_mutex_group
begin_mutex_group
fw
2
0 1
241 0
end_mutex_group
begin_mutex_group
fw
2
0 1
243 0
end_mutex_group
begin_mutex_group
fw
2
0 1
245 0
end_mutex_group
begin_mutex_group
fw
2
0 1
247 0
end_mutex_group
begin_mutex_group
fw
2
0 1
249 0
end_mutex_group
begin_mutex_group
fw
2
0 1
251 0
end_mutex_group
begin_mutex_group
fw
2
0 1
253 0
end_mutex_group
begin_mutex_group
fw
2
0 1
255 0
end_mutex_group
begin_mutex_group
fw
2
0 1
257 0
end_mutex_group
begin_mutex_group
fw
2
0 1
259 0
end_mutex_group
begin_mutex_group
bw
2
0 0
1 1
end_mutex_group
begin_mutex_group
bw
2
0 0
1 2
end_mutex_group
begin_mutex_group
bw
2
0 0
1 3
end_mutex_group
begin_mutex_group
bw
2
0 0
1 4
end_mutex_group
begin_mutex_group
bw
2
0 0
1 5
end_mutex_group
begin_mutex_group
bw
2
0 0
1 6
end_mutex_group
begin_mutex_group
bw
2
0 0
1 7
end_mutex_group
begin_mutex_group
bw
2
0 0
1 8
end_mutex_group
begin_mutex_group
bw
2
0 0
1 9
end_mutex_group
begin_mutex_group
bw
2
0 0
1 10
end_mutex_group
begin_mutex_group
bw
2
0 0
1 11
end_mutex_group
begin_mutex_group
bw
2
0 0
1 12
end_mutex_group
begin_mutex_group
bw
2
0 0
1 13
end_mutex_group
begin_mutex_group
bw
2
0 0
1 14
end_mutex_group
begin_mutex_group
bw
2
0 0
1 15
end_mutex_group
begin_mutex_group
bw
2
0 0
1 16
end_mutex_group
begin_mutex_group
bw
2
0 0
1 17
end_mutex_group
begin_mutex_group
bw
2
0 0
1 18
end_mutex_group
begin_mutex_group
bw
2
0 0
1 19
end_mutex_group
begin_mutex_group
bw
2
0 0
1 20
end_mutex_group
begin_mutex_group
bw
2
0 0
1 21
end_mutex_group
begin_mutex_group
bw
2
0 0
1 22
end_mutex_group
begin_mutex_group
bw
2
0 0
1 23
end_mutex_group
begin_mutex_group
bw
2
0 0
1 24
end_mutex_group
begin_mutex_group
bw
2
0 0
1 25
end_mutex_group
begin_mutex_group
bw
2
0 0
1 26
end_mutex_group
begin_mutex_group
bw
2
0 0
1 27
end_mutex_group
begin_mutex_group
bw
2
0 0
1 28
end_mutex_group
begin_mutex_group
bw
2
0 0
1 29
end_mutex_group
begin_mutex_group
bw
2
0 0
1 30
end_mutex_group
begin_mutex_group
bw
2
0 0
1 31
end_mutex_group
begin_mutex_group
bw
2
0 0
1 32
end_mutex_group
begin_mutex_group
bw
2
0 0
1 33
end_mutex_group
begin_mutex_group
bw
2
0 0
1 34
end_mutex_group
begin_mutex_group
bw
2
0 0
1 35
end_mutex_group
begin_mutex_group
bw
2
0 0
1 36
end_mutex_group
begin_mutex_group
bw
2
0 0
1 37
end_mutex_group
begin_mutex_group
bw
2
0 0
1 38
end_mutex_group
begin_mutex_group
bw
2
0 0
1 39
end_mutex_group
begin_mutex_group
bw
2
0 0
1 40
end_mutex_group
begin_mutex_group
bw
2
0 0
1 41
end_mutex_group
begin_mutex_group
bw
2
0 0
1 42
end_mutex_group
begin_mutex_group
bw
2
0 0
1 43
end_mutex_group
begin_mutex_group
bw
2
0 0
1 44
end_mutex_group
begin_mutex_group
bw
2
0 0
1 45
end_mutex_group
begin_mutex_group
bw
2
0 0
1 46
end_mutex_group
begin_mutex_group
bw
2
0 0
1 47
end_mutex_group
begin_mutex_group
bw
2
0 0
1 48
end_mutex_group
begin_mutex_group
bw
2
0 0
1 49
end_mutex_group
begin_mutex_group
bw
2
0 0
1 50
end_mutex_group
begin_mutex_group
bw
2
0 0
1 51
end_mutex_group
begin_mutex_group
bw
2
0 0
1 52
end_mutex_group
begin_mutex_group
bw
2
0 0
1 53
end_mutex_group
begin_mutex_group
bw
2
0 0
1 54
end_mutex_group
begin_mutex_group
bw
2
0 0
1 55
end_mutex_group
begin_mutex_group
bw
2
0 0
1 56
end_mutex_group
begin_mutex_group
bw
2
0 0
1 57
end_mutex_group
begin_mutex_group
bw
2
0 0
1 58
end_mutex_group
begin_mutex_group
bw
2
0 0
1 59
end_mutex_group
begin_mutex_group
bw
2
0 0
1 60
end_mutex_group
begin_mutex_group
bw
2
0 0
1 61
end_mutex_group
begin_mutex_group
bw
2
0 0
1 62
end_mutex_group
begin_mutex_group
bw
2
0 0
1 63
end_mutex_group
begin_mutex_group
bw
2
0 0
1 64
end_mutex_group
begin_mutex_group
bw
2
0 0
1 65
end_mutex_group
begin_mutex_group
bw
2
0 0
1 66
end_mutex_group
begin_mutex_group
bw
2
0 0
1 67
end_mutex_group
begin_mutex_group
bw
2
0 0
1 68
end_mutex_group
begin_mutex_group
bw
2
0 0
1 69
end_mutex_group
begin_mutex_group
bw
2
0 0
1 70
end_mutex_group
begin_mutex_group
bw
2
0 0
1 71
end_mutex_group
begin_mutex_group
bw
2
0 0
1 72
end_mutex_group
begin_mutex_group
bw
2
0 0
1 73
end_mutex_group
begin_mutex_group
bw
2
0 0
1 74
end_mutex_group
begin_mutex_group
bw
2
0 0
1 75
end_mutex_group
begin_mutex_group
bw
2
0 0
1 76
end_mutex_group
begin_mutex_group
bw
2
0 0
1 77
end_mutex_group
begin_mutex_group
bw
2
0 0
1 78
end_mutex_group
begin_mutex_group
bw
2
0 0
1 79
end_mutex_group
begin_mutex_group
bw
2
0 0
1 80
end_mutex_group
begin_mutex_group
bw
2
0 0
1 81
end_mutex_group
begin_mutex_group
bw
2
0 0
1 82
end_mutex_group
begin_mutex_group
bw
2
0 0
1 83
end_mutex_group
begin_mutex_group
bw
2
0 0
1 84
end_mutex_group
begin_mutex_group
bw
2
0 0
1 85
end_mutex_group
begin_mutex_group
bw
2
0 0
1 86
end_mutex_group
begin_mutex_group
bw
2
0 0
1 87
end_mutex_group
begin_mutex_group
bw
2
0 0
1 88
end_mutex_group
begin_mutex_group
bw
2
0 0
1 89
end_mutex_group
begin_mutex_group
bw
2
0 0
1 90
end_mutex_group
begin_mutex_group
bw
2
0 0
1 91
end_mutex_group
begin_mutex_group
bw
2
0 0
1 92
end_mutex_group
begin_mutex_group
bw
2
0 0
1 93
end_mutex_group
begin_mutex_group
bw
2
0 0
1 94
end_mutex_group
begin_mutex_group
bw
2
0 0
1 95
end_mutex_group
begin_mutex_group
bw
2
0 0
1 96
end_mutex_group
begin_mutex_group
bw
2
0 0
1 97
end_mutex_group
begin_mutex_group
bw
2
0 0
1 98
end_mutex_group
begin_mutex_group
bw
2
0 0
1 99
end_mutex_group
begin_mutex_group
bw
2
0 0
1 100
end_mutex_group
begin_mutex_group
bw
2
0 0
1 101
end_mutex_group
begin_mutex_group
bw
2
0 0
1 102
end_mutex_group
begin_mutex_group
bw
2
0 0
1 103
end_mutex_group
begin_mutex_group
bw
2
0 0
1 104
end_mutex_group
begin_mutex_group
bw
2
0 0
1 105
end_mutex_group
begin_mutex_group
bw
2
0 0
1 106
end_mutex_group
begin_mutex_group
bw
2
0 0
1 107
end_mutex_group
begin_mutex_group
bw
2
0 0
1 108
end_mutex_group
begin_mutex_group
bw
2
0 0
1 109
end_mutex_group
begin_mutex_group
bw
2
0 0
1 110
end_mutex_group
begin_mutex_group
bw
2
0 0
1 111
end_mutex_group
begin_mutex_group
bw
2
0 0
1 112
end_mutex_group
begin_mutex_group
bw
2
0 0
1 113
end_mutex_group
begin_mutex_group
bw
2
0 0
1 114
end_mutex_group
begin_mutex_group
bw
2
0 0
1 115
end_mutex_group
begin_mutex_group
bw
2
0 0
1 116
end_mutex_group
begin_mutex_group
bw
2
0 0
1 117
end_mutex_group
begin_mutex_group
bw
2
0 0
1 118
end_mutex_group
begin_mutex_group
bw
2
0 0
1 119
end_mutex_group
begin_mutex_group
bw
2
0 0
1 120
end_mutex_group
begin_mutex_group
bw
2
0 0
1 121
end_mutex_group
begin_mutex_group
bw
2
0 0
1 122
end_mutex_group
begin_mutex_group
bw
2
0 0
1 123
end_mutex_group
begin_mutex_group
bw
2
0 0
1 124
end_mutex_group
begin_mutex_group
bw
2
0 0
1 125
end_mutex_group
begin_mutex_group
bw
2
0 0
1 126
end_mutex_group
begin_mutex_group
bw
2
0 0
1 127
end_mutex_group
begin_mutex_group
bw
2
0 0
1 128
end_mutex_group
begin_mutex_group
bw
2
0 0
1 129
end_mutex_group
begin_mutex_group
bw
2
0 0
1 130
end_mutex_group
begin_mutex_group
bw
2
1 1
3 0
end_mutex_group
begin_mutex_group
bw
2
1 1
5 0
end_mutex_group
begin_mutex_group
bw
2
1 1
7 0
end_mutex_group
begin_mutex_group
bw
2
1 1
9 0
end_mutex_group
begin_mutex_group
bw
2
1 1
11 0
end_mutex_group
begin_mutex_group
bw
2
1 1
13 0
end_mutex_group
begin_mutex_group
bw
2
1 1
15 0
end_mutex_group
begin_mutex_group
bw
2
1 1
17 0
end_mutex_group
begin_mutex_group
bw
2
1 1
19 0
end_mutex_group
begin_mutex_group
bw
2
1 1
21 0
end_mutex_group
begin_mutex_group
bw
2
1 1
23 0
end_mutex_group
begin_mutex_group
bw
2
1 1
25 0
end_mutex_group
begin_mutex_group
bw
2
1 1
27 0
end_mutex_group
begin_mutex_group
bw
2
1 1
29 0
end_mutex_group
begin_mutex_group
bw
2
1 1
31 0
end_mutex_group
begin_mutex_group
bw
2
1 1
33 0
end_mutex_group
begin_mutex_group
bw
2
1 1
35 0
end_mutex_group
begin_mutex_group
bw
2
1 1
37 0
end_mutex_group
begin_mutex_group
bw
2
1 1
39 0
end_mutex_group
begin_mutex_group
bw
2
1 1
41 0
end_mutex_group
begin_mutex_group
bw
2
1 1
43 0
end_mutex_group
begin_mutex_group
bw
2
1 1
45 0
end_mutex_group
begin_mutex_group
bw
2
1 1
47 0
end_mutex_group
begin_mutex_group
bw
2
1 1
49 0
end_mutex_group
begin_mutex_group
bw
2
1 1
51 0
end_mutex_group
begin_mutex_group
bw
2
1 1
53 0
end_mutex_group
begin_mutex_group
bw
2
1 1
55 0
end_mutex_group
begin_mutex_group
bw
2
1 1
57 0
end_mutex_group
begin_mutex_group
bw
2
1 1
59 0
end_mutex_group
begin_mutex_group
bw
2
1 1
61 0
end_mutex_group
begin_mutex_group
bw
2
1 1
63 0
end_mutex_group
begin_mutex_group
bw
2
1 1
65 0
end_mutex_group
begin_mutex_group
bw
2
1 1
67 0
end_mutex_group
begin_mutex_group
bw
2
1 1
69 0
end_mutex_group
begin_mutex_group
bw
2
1 1
71 0
end_mutex_group
begin_mutex_group
bw
2
1 1
73 0
end_mutex_group
begin_mutex_group
bw
2
1 1
75 0
end_mutex_group
begin_mutex_group
bw
2
1 1
77 0
end_mutex_group
begin_mutex_group
bw
2
1 1
79 0
end_mutex_group
begin_mutex_group
bw
2
1 1
81 0
end_mutex_group
begin_mutex_group
bw
2
1 1
83 0
end_mutex_group
begin_mutex_group
bw
2
1 1
85 0
end_mutex_group
begin_mutex_group
bw
2
1 1
87 0
end_mutex_group
begin_mutex_group
bw
2
1 1
89 0
end_mutex_group
begin_mutex_group
bw
2
1 1
91 0
end_mutex_group
begin_mutex_group
bw
2
1 1
93 0
end_mutex_group
begin_mutex_group
bw
2
1 1
95 0
end_mutex_group
begin_mutex_group
bw
2
1 1
97 0
end_mutex_group
begin_mutex_group
bw
2
1 1
99 0
end_mutex_group
begin_mutex_group
bw
2
1 1
101 0
end_mutex_group
begin_mutex_group
bw
2
1 1
103 0
end_mutex_group
begin_mutex_group
bw
2
1 1
105 0
end_mutex_group
begin_mutex_group
bw
2
1 1
107 0
end_mutex_group
begin_mutex_group
bw
2
1 1
109 0
end_mutex_group
begin_mutex_group
bw
2
1 1
111 0
end_mutex_group
begin_mutex_group
bw
2
1 1
113 0
end_mutex_group
begin_mutex_group
bw
2
1 1
115 0
end_mutex_group
begin_mutex_group
bw
2
1 1
117 0
end_mutex_group
begin_mutex_group
bw
2
1 1
119 0
end_mutex_group
begin_mutex_group
bw
2
1 1
121 0
end_mutex_group
begin_mutex_group
bw
2
1 1
123 0
end_mutex_group
begin_mutex_group
bw
2
1 1
125 0
end_mutex_group
begin_mutex_group
bw
2
1 1
127 0
end_mutex_group
begin_mutex_group
bw
2
1 1
129 0
end_mutex_group
begin_mutex_group
bw
2
1 1
131 0
end_mutex_group
begin_mutex_group
bw
2
1 1
133 0
end_mutex_group
begin_mutex_group
bw
2
1 1
135 0
end_mutex_group
begin_mutex_group
bw
2
1 1
137 0
end_mutex_group
begin_mutex_group
bw
2
1 1
139 0
end_mutex_group
begin_mutex_group
bw
2
1 1
141 0
end_mutex_group
begin_mutex_group
bw
2
1 1
143 0
end_mutex_group
begin_mutex_group
bw
2
1 1
145 0
end_mutex_group
begin_mutex_group
bw
2
1 1
147 0
end_mutex_group
begin_mutex_group
bw
2
1 1
149 0
end_mutex_group
begin_mutex_group
bw
2
1 1
151 0
end_mutex_group
begin_mutex_group
bw
2
1 1
153 0
end_mutex_group
begin_mutex_group
bw
2
1 1
155 0
end_mutex_group
begin_mutex_group
bw
2
1 1
157 0
end_mutex_group
begin_mutex_group
bw
2
1 1
159 0
end_mutex_group
begin_mutex_group
bw
2
1 1
161 0
end_mutex_group
begin_mutex_group
bw
2
1 1
163 0
end_mutex_group
begin_mutex_group
bw
2
1 1
165 0
end_mutex_group
begin_mutex_group
bw
2
1 1
167 0
end_mutex_group
begin_mutex_group
bw
2
1 1
169 0
end_mutex_group
begin_mutex_group
bw
2
1 1
171 0
end_mutex_group
begin_mutex_group
bw
2
1 1
173 0
end_mutex_group
begin_mutex_group
bw
2
1 1
175 0
end_mutex_group
begin_mutex_group
bw
2
1 1
177 0
end_mutex_group
begin_mutex_group
bw
2
1 1
179 0
end_mutex_group
begin_mutex_group
bw
2
1 1
181 0
end_mutex_group
begin_mutex_group
bw
2
1 1
183 0
end_mutex_group
begin_mutex_group
bw
2
1 1
185 0
end_mutex_group
begin_mutex_group
bw
2
1 1
187 0
end_mutex_group
begin_mutex_group
bw
2
1 1
189 0
end_mutex_group
begin_mutex_group
bw
2
1 1
191 0
end_mutex_group
begin_mutex_group
bw
2
1 1
193 0
end_mutex_group
begin_mutex_group
bw
2
1 1
195 0
end_mutex_group
begin_mutex_group
bw
2
1 1
197 0
end_mutex_group
begin_mutex_group
bw
2
1 1
199 0
end_mutex_group
begin_mutex_group
bw
2
1 1
201 0
end_mutex_group
begin_mutex_group
bw
2
1 1
203 0
end_mutex_group
begin_mutex_group
bw
2
1 1
205 0
end_mutex_group
begin_mutex_group
bw
2
1 1
207 0
end_mutex_group
begin_mutex_group
bw
2
1 1
209 0
end_mutex_group
begin_mutex_group
bw
2
1 1
211 0
end_mutex_group
begin_mutex_group
bw
2
1 1
213 0
end_mutex_group
begin_mutex_group
bw
2
1 1
215 0
end_mutex_group
begin_mutex_group
bw
2
1 1
217 0
end_mutex_group
begin_mutex_group
bw
2
1 1
219 0
end_mutex_group
begin_mutex_group
bw
2
1 1
221 0
end_mutex_group
begin_mutex_group
bw
2
1 1
223 0
end_mutex_group
begin_mutex_group
bw
2
1 1
225 0
end_mutex_group
begin_mutex_group
bw
2
1 1
227 0
end_mutex_group
begin_mutex_group
bw
2
1 1
229 0
end_mutex_group
begin_mutex_group
bw
2
1 1
231 0
end_mutex_group
begin_mutex_group
bw
2
1 1
233 0
end_mutex_group
begin_mutex_group
bw
2
1 1
235 0
end_mutex_group
begin_mutex_group
bw
2
1 1
237 0
end_mutex_group
begin_mutex_group
bw
2
1 1
239 0
end_mutex_group
begin_mutex_group
bw
2
1 1
241 0
end_mutex_group
begin_mutex_group
bw
2
1 1
243 0
end_mutex_group
begin_mutex_group
bw
2
1 1
245 0
end_mutex_group
begin_mutex_group
bw
2
1 1
247 0
end_mutex_group
begin_mutex_group
bw
2
1 1
249 0
end_mutex_group
begin_mutex_group
bw
2
1 1
251 0
end_mutex_group
begin_mutex_group
bw
2
1 1
253 0
end_mutex_group
begin_mutex_group
bw
2
1 1
255 0
end_mutex_group
begin_mutex_group
bw
2
1 1
257 0
end_mutex_group
begin_mutex_group
bw
2
1 1
259 0
end_mutex_group
begin_mutex_group
bw
2
1 2
3 0
end_mutex_group
begin_mutex_group
bw
2
1 2
5 0
end_mutex_group
begin_mutex_group
bw
2
1 2
7 0
end_mutex_group
begin_mutex_group
bw
2
1 2
9 0
end_mutex_group
begin_mutex_group
bw
2
1 2
11 0
end_mutex_group
begin_mutex_group
bw
2
1 2
13 0
end_mutex_group
begin_mutex_group
bw
2
1 2
15 0
end_mutex_group
begin_mutex_group
bw
2
1 2
17 0
end_mutex_group
begin_mutex_group
bw
2
1 2
19 0
end_mutex_group
begin_mutex_group
bw
2
1 2
21 0
end_mutex_group
begin_mutex_group
bw
2
1 2
23 0
end_mutex_group
begin_mutex_group
bw
2
1 2
25 0
end_mutex_group
begin_mutex_group
bw
2
1 2
27 0
end_mutex_group
begin_mutex_group
bw
2
1 2
29 0
end_mutex_group
begin_mutex_group
bw
2
1 2
31 0
end_mutex_group
begin_mutex_group
bw
2
1 2
33 0
end_mutex_group
begin_mutex_group
bw
2
1 2
35 0
end_mutex_group
begin_mutex_group
bw
2
1 2
37 0
end_mutex_group
begin_mutex_group
bw
2
1 2
39 0
end_mutex_group
begin_mutex_group
bw
2
1 2
41 0
end_mutex_group
begin_mutex_group
bw
2
1 2
43 0
end_mutex_group
begin_mutex_group
bw
2
1 2
45 0
end_mutex_group
begin_mutex_group
bw
2
1 2
47 0
end_mutex_group
begin_mutex_group
bw
2
1 2
49 0
end_mutex_group
begin_mutex_group
bw
2
1 2
51 0
end_mutex_group
begin_mutex_group
bw
2
1 2
53 0
end_mutex_group
begin_mutex_group
bw
2
1 2
55 0
end_mutex_group
begin_mutex_group
bw
2
1 2
57 0
end_mutex_group
begin_mutex_group
bw
2
1 2
59 0
end_mutex_group
begin_mutex_group
bw
2
1 2
61 0
end_mutex_group
begin_mutex_group
bw
2
1 2
63 0
end_mutex_group
begin_mutex_group
bw
2
1 2
65 0
end_mutex_group
begin_mutex_group
bw
2
1 2
67 0
end_mutex_group
begin_mutex_group
bw
2
1 2
69 0
end_mutex_group
begin_mutex_group
bw
2
1 2
71 0
end_mutex_group
begin_mutex_group
bw
2
1 2
73 0
end_mutex_group
begin_mutex_group
bw
2
1 2
75 0
end_mutex_group
begin_mutex_group
bw
2
1 2
77 0
end_mutex_group
begin_mutex_group
bw
2
1 2
79 0
end_mutex_group
begin_mutex_group
bw
2
1 2
81 0
end_mutex_group
begin_mutex_group
bw
2
1 2
83 0
end_mutex_group
begin_mutex_group
bw
2
1 2
85 0
end_mutex_group
begin_mutex_group
bw
2
1 2
87 0
end_mutex_group
begin_mutex_group
bw
2
1 2
89 0
end_mutex_group
begin_mutex_group
bw
2
1 2
91 0
end_mutex_group
begin_mutex_group
bw
2
1 2
93 0
end_mutex_group
begin_mutex_group
bw
2
1 2
95 0
end_mutex_group
begin_mutex_group
bw
2
1 2
97 0
end_mutex_group
begin_mutex_group
bw
2
1 2
99 0
end_mutex_group
begin_mutex_group
bw
2
1 2
101 0
end_mutex_group
begin_mutex_group
bw
2
1 2
103 0
end_mutex_group
begin_mutex_group
bw
2
1 2
105 0
end_mutex_group
begin_mutex_group
bw
2
1 2
107 0
end_mutex_group
begin_mutex_group
bw
2
1 2
109 0
end_mutex_group
begin_mutex_group
bw
2
1 2
111 0
end_mutex_group
begin_mutex_group
bw
2
1 2
113 0
end_mutex_group
begin_mutex_group
bw
2
1 2
115 0
end_mutex_group
begin_mutex_group
bw
2
1 2
117 0
end_mutex_group
begin_mutex_group
bw
2
1 2
119 0
end_mutex_group
begin_mutex_group
bw
2
1 2
121 0
end_mutex_group
begin_mutex_group
bw
2
1 2
123 0
end_mutex_group
begin_mutex_group
bw
2
1 2
125 0
end_mutex_group
begin_mutex_group
bw
2
1 2
127 0
end_mutex_group
begin_mutex_group
bw
2
1 2
129 0
end_mutex_group
begin_mutex_group
bw
2
1 2
131 0
end_mutex_group
begin_mutex_group
bw
2
1 2
133 0
end_mutex_group
begin_mutex_group
bw
2
1 2
135 0
end_mutex_group
begin_mutex_group
bw
2
1 2
137 0
end_mutex_group
begin_mutex_group
bw
2
1 2
139 0
end_mutex_group
begin_mutex_group
bw
2
1 2
141 0
end_mutex_group
begin_mutex_group
bw
2
1 2
143 0
end_mutex_group
begin_mutex_group
bw
2
1 2
145 0
end_mutex_group
begin_mutex_group
bw
2
1 2
147 0
end_mutex_group
begin_mutex_group
bw
2
1 2
149 0
end_mutex_group
begin_mutex_group
bw
2
1 2
151 0
end_mutex_group
begin_mutex_group
bw
2
1 2
153 0
end_mutex_group
begin_mutex_group
bw
2
1 2
155 0
end_mutex_group
begin_mutex_group
bw
2
1 2
157 0
end_mutex_group
begin_mutex_group
bw
2
1 2
159 0
end_mutex_group
begin_mutex_group
bw
2
1 2
161 0
end_mutex_group
begin_mutex_group
bw
2
1 2
163 0
end_mutex_group
begin_mutex_group
bw
2
1 2
165 0
end_mutex_group
begin_mutex_group
bw
2
1 2
167 0
end_mutex_group
begin_mutex_group
bw
2
1 2
169 0
end_mutex_group
begin_mutex_group
bw
2
1 2
171 0
end_mutex_group
begin_mutex_group
bw
2
1 2
173 0
end_mutex_group
begin_mutex_group
bw
2
1 2
175 0
end_mutex_group
begin_mutex_group
bw
2
1 2
177 0
end_mutex_group
begin_mutex_group
bw
2
1 2
179 0
end_mutex_group
begin_mutex_group
bw
2
1 2
181 0
end_mutex_group
begin_mutex_group
bw
2
1 2
183 0
end_mutex_group
begin_mutex_group
bw
2
1 2
185 0
end_mutex_group
begin_mutex_group
bw
2
1 2
187 0
end_mutex_group
begin_mutex_group
bw
2
1 2
189 0
end_mutex_group
begin_mutex_group
bw
2
1 2
191 0
end_mutex_group
begin_mutex_group
bw
2
1 2
193 0
end_mutex_group
begin_mutex_group
bw
2
1 2
195 0
end_mutex_group
begin_mutex_group
bw
2
1 2
197 0
end_mutex_group
begin_mutex_group
bw
2
1 2
199 0
end_mutex_group
begin_mutex_group
bw
2
1 2
201 0
end_mutex_group
begin_mutex_group
bw
2
1 2
203 0
end_mutex_group
begin_mutex_group
bw
2
1 2
205 0
end_mutex_group
begin_mutex_group
bw
2
1 2
207 0
end_mutex_group
begin_mutex_group
bw
2
1 2
209 0
end_mutex_group
begin_mutex_group
bw
2
1 2
211 0
end_mutex_group
begin_mutex_group
bw
2
1 2
213 0
end_mutex_group
begin_mutex_group
bw
2
1 2
215 0
end_mutex_group
begin_mutex_group
bw
2
1 2
217 0
end_mutex_group
begin_mutex_group
bw
2
1 2
219 0
end_mutex_group
begin_mutex_group
bw
2
1 2
221 0
end_mutex_group
begin_mutex_group
bw
2
1 2
223 0
end_mutex_group
begin_mutex_group
bw
2
1 2
225 0
end_mutex_group
begin_mutex_group
bw
2
1 2
227 0
end_mutex_group
begin_mutex_group
bw
2
1 2
229 0
end_mutex_group
begin_mutex_group
bw
2
1 2
231 0
end_mutex_group
begin_mutex_group
bw
2
1 2
233 0
end_mutex_group
begin_mutex_group
bw
2
1 2
235 0
end_mutex_group
begin_mutex_group
bw
2
1 2
237 0
end_mutex_group
begin_mutex_group
bw
2
1 2
239 0
end_mutex_group
begin_mutex_group
bw
2
1 2
241 0
end_mutex_group
begin_mutex_group
bw
2
1 2
243 0
end_mutex_group
begin_mutex_group
bw
2
1 2
245 0
end_mutex_group
begin_mutex_group
bw
2
1 2
247 0
end_mutex_group
begin_mutex_group
bw
2
1 2
249 0
end_mutex_group
begin_mutex_group
bw
2
1 2
251 0
end_mutex_group
begin_mutex_group
bw
2
1 2
253 0
end_mutex_group
begin_mutex_group
bw
2
1 2
255 0
end_mutex_group
begin_mutex_group
bw
2
1 2
257 0
end_mutex_group
begin_mutex_group
bw
2
1 2
259 0
end_mutex_group
begin_mutex_group
bw
2
1 3
3 0
end_mutex_group
begin_mutex_group
bw
2
1 3
5 0
end_mutex_group
begin_mutex_group
bw
2
1 3
7 0
end_mutex_group
begin_mutex_group
bw
2
1 3
9 0
end_mutex_group
begin_mutex_group
bw
2
1 3
11 0
end_mutex_group
begin_mutex_group
bw
2
1 3
13 0
end_mutex_group
begin_mutex_group
bw
2
1 3
15 0
end_mutex_group
begin_mutex_group
bw
2
1 3
17 0
end_mutex_group
begin_mutex_group
bw
2
1 3
19 0
end_mutex_group
begin_mutex_group
bw
2
1 3
21 0
end_mutex_group
begin_mutex_group
bw
2
1 3
23 0
end_mutex_group
begin_mutex_group
bw
2
1 3
25 0
end_mutex_group
begin_mutex_group
bw
2
1 3
27 0
end_mutex_group
begin_mutex_group
bw
2
1 3
29 0
end_mutex_group
begin_mutex_group
bw
2
1 3
31 0
end_mutex_group
begin_mutex_group
bw
2
1 3
33 0
end_mutex_group
begin_mutex_group
bw
2
1 3
35 0
end_mutex_group
begin_mutex_group
bw
2
1 3
37 0
end_mutex_group
begin_mutex_group
bw
2
1 3
39 0
end_mutex_group
begin_mutex_group
bw
2
1 3
41 0
end_mutex_group
begin_mutex_group
bw
2
1 3
43 0
end_mutex_group
begin_mutex_group
bw
2
1 3
45 0
end_mutex_group
begin_mutex_group
bw
2
1 3
47 0
end_mutex_group
begin_mutex_group
bw
2
1 3
49 0
end_mutex_group
begin_mutex_group
bw
2
1 3
51 0
end_mutex_group
begin_mutex_group
bw
2
1 3
53 0
end_mutex_group
begin_mutex_group
bw
2
1 3
55 0
end_mutex_group
begin_mutex_group
bw
2
1 3
57 0
end_mutex_group
begin_mutex_group
bw
2
1 3
59 0
end_mutex_group
begin_mutex_group
bw
2
1 3
61 0
end_mutex_group
begin_mutex_group
bw
2
1 3
63 0
end_mutex_group
begin_mutex_group
bw
2
1 3
65 0
end_mutex_group
begin_mutex_group
bw
2
1 3
67 0
end_mutex_group
begin_mutex_group
bw
2
1 3
69 0
end_mutex_group
begin_mutex_group
bw
2
1 3
71 0
end_mutex_group
begin_mutex_group
bw
2
1 3
73 0
end_mutex_group
begin_mutex_group
bw
2
1 3
75 0
end_mutex_group
begin_mutex_group
bw
2
1 3
77 0
end_mutex_group
begin_mutex_group
bw
2
1 3
79 0
end_mutex_group
begin_mutex_group
bw
2
1 3
81 0
end_mutex_group
begin_mutex_group
bw
2
1 3
83 0
end_mutex_group
begin_mutex_group
bw
2
1 3
85 0
end_mutex_group
begin_mutex_group
bw
2
1 3
87 0
end_mutex_group
begin_mutex_group
bw
2
1 3
89 0
end_mutex_group
begin_mutex_group
bw
2
1 3
91 0
end_mutex_group
begin_mutex_group
bw
2
1 3
93 0
end_mutex_group
begin_mutex_group
bw
2
1 3
95 0
end_mutex_group
begin_mutex_group
bw
2
1 3
97 0
end_mutex_group
begin_mutex_group
bw
2
1 3
99 0
end_mutex_group
begin_mutex_group
bw
2
1 3
101 0
end_mutex_group
begin_mutex_group
bw
2
1 3
103 0
end_mutex_group
begin_mutex_group
bw
2
1 3
105 0
end_mutex_group
begin_mutex_group
bw
2
1 3
107 0
end_mutex_group
begin_mutex_group
bw
2
1 3
109 0
end_mutex_group
begin_mutex_group
bw
2
1 3
111 0
end_mutex_group
begin_mutex_group
bw
2
1 3
113 0
end_mutex_group
begin_mutex_group
bw
2
1 3
115 0
end_mutex_group
begin_mutex_group
bw
2
1 3
117 0
end_mutex_group
begin_mutex_group
bw
2
1 3
119 0
end_mutex_group
begin_mutex_group
bw
2
1 3
121 0
end_mutex_group
begin_mutex_group
bw
2
1 3
123 0
end_mutex_group
begin_mutex_group
bw
2
1 3
125 0
end_mutex_group
begin_mutex_group
bw
2
1 3
127 0
end_mutex_group
begin_mutex_group
bw
2
1 3
129 0
end_mutex_group
begin_mutex_group
bw
2
1 3
131 0
end_mutex_group
begin_mutex_group
bw
2
1 3
133 0
end_mutex_group
begin_mutex_group
bw
2
1 3
135 0
end_mutex_group
begin_mutex_group
bw
2
1 3
137 0
end_mutex_group
begin_mutex_group
bw
2
1 3
139 0
end_mutex_group
begin_mutex_group
bw
2
1 3
141 0
end_mutex_group
begin_mutex_group
bw
2
1 3
143 0
end_mutex_group
begin_mutex_group
bw
2
1 3
145 0
end_mutex_group
begin_mutex_group
bw
2
1 3
147 0
end_mutex_group
begin_mutex_group
bw
2
1 3
149 0
end_mutex_group
begin_mutex_group
bw
2
1 3
151 0
end_mutex_group
begin_mutex_group
bw
2
1 3
153 0
end_mutex_group
begin_mutex_group
bw
2
1 3
155 0
end_mutex_group
begin_mutex_group
bw
2
1 3
157 0
end_mutex_group
begin_mutex_group
bw
2
1 3
159 0
end_mutex_group
begin_mutex_group
bw
2
1 3
161 0
end_mutex_group
begin_mutex_group
bw
2
1 3
163 0
end_mutex_group
begin_mutex_group
bw
2
1 3
165 0
end_mutex_group
begin_mutex_group
bw
2
1 3
167 0
end_mutex_group
begin_mutex_group
bw
2
1 3
169 0
end_mutex_group
begin_mutex_group
bw
2
1 3
171 0
end_mutex_group
begin_mutex_group
bw
2
1 3
173 0
end_mutex_group
begin_mutex_group
bw
2
1 3
175 0
end_mutex_group
begin_mutex_group
bw
2
1 3
177 0
end_mutex_group
begin_mutex_group
bw
2
1 3
179 0
end_mutex_group
begin_mutex_group
bw
2
1 3
181 0
end_mutex_group
begin_mutex_group
bw
2
1 3
183 0
end_mutex_group
begin_mutex_group
bw
2
1 3
185 0
end_mutex_group
begin_mutex_group
bw
2
1 3
187 0
end_mutex_group
begin_mutex_group
bw
2
1 3
189 0
end_mutex_group
begin_mutex_group
bw
2
1 3
191 0
end_mutex_group
begin_mutex_group
bw
2
1 3
193 0
end_mutex_group
begin_mutex_group
bw
2
1 3
195 0
end_mutex_group
begin_mutex_group
bw
2
1 3
197 0
end_mutex_group
begin_mutex_group
bw
2
1 3
199 0
end_mutex_group
begin_mutex_group
bw
2
1 3
201 0
end_mutex_group
begin_mutex_group
bw
2
1 3
203 0
end_mutex_group
begin_mutex_group
bw
2
1 3
205 0
end_mutex_group
begin_mutex_group
bw
2
1 3
207 0
end_mutex_group
begin_mutex_group
bw
2
1 3
209 0
end_mutex_group
begin_mutex_group
bw
2
1 3
211 0
end_mutex_group
begin_mutex_group
bw
2
1 3
213 0
end_mutex_group
begin_mutex_group
bw
2
1 3
215 0
end_mutex_group
begin_mutex_group
bw
2
1 3
217 0
end_mutex_group
begin_mutex_group
bw
2
1 3
219 0
end_mutex_group
begin_mutex_group
bw
2
1 3
221 0
end_mutex_group
begin_mutex_group
bw
2
1 3
223 0
end_mutex_group
begin_mutex_group
bw
2
1 3
225 0
end_mutex_group
begin_mutex_group
bw
2
1 3
227 0
end_mutex_group
begin_mutex_group
bw
2
1 3
229 0
end_mutex_group
begin_mutex_group
bw
2
1 3
231 0
end_mutex_group
begin_mutex_group
bw
2
1 3
233 0
end_mutex_group
begin_mutex_group
bw
2
1 3
235 0
end_mutex_group
begin_mutex_group
bw
2
1 3
237 0
end_mutex_group
begin_mutex_group
bw
2
1 3
239 0
end_mutex_group
begin_mutex_group
bw
2
1 3
241 0
end_mutex_group
begin_mutex_group
bw
2
1 3
243 0
end_mutex_group
begin_mutex_group
bw
2
1 3
245 0
end_mutex_group
begin_mutex_group
bw
2
1 3
247 0
end_mutex_group
begin_mutex_group
bw
2
1 3
249 0
end_mutex_group
begin_mutex_group
bw
2
1 3
251 0
end_mutex_group
begin_mutex_group
bw
2
1 3
253 0
end_mutex_group
begin_mutex_group
bw
2
1 3
255 0
end_mutex_group
begin_mutex_group
bw
2
1 3
257 0
end_mutex_group
begin_mutex_group
bw
2
1 3
259 0
end_mutex_group
begin_mutex_group
bw
2
1 4
3 0
end_mutex_group
begin_mutex_group
bw
2
1 4
5 0
end_mutex_group
begin_mutex_group
bw
2
1 4
7 0
end_mutex_group
begin_mutex_group
bw
2
1 4
9 0
end_mutex_group
begin_mutex_group
bw
2
1 4
11 0
end_mutex_group
begin_mutex_group
bw
2
1 4
13 0
end_mutex_group
begin_mutex_group
bw
2
1 4
15 0
end_mutex_group
begin_mutex_group
bw
2
1 4
17 0
end_mutex_group
begin_mutex_group
bw
2
1 4
19 0
end_mutex_group
begin_mutex_group
bw
2
1 4
21 0
end_mutex_group
begin_mutex_group
bw
2
1 4
23 0
end_mutex_group
begin_mutex_group
bw
2
1 4
25 0
end_mutex_group
begin_mutex_group
bw
2
1 4
27 0
end_mutex_group
begin_mutex_group
bw
2
1 4
29 0
end_mutex_group
begin_mutex_group
bw
2
1 4
31 0
end_mutex_group
begin_mutex_group
bw
2
1 4
33 0
end_mutex_group
begin_mutex_group
bw
2
1 4
35 0
end_mutex_group
begin_mutex_group
bw
2
1 4
37 0
end_mutex_group
begin_mutex_group
bw
2
1 4
39 0
end_mutex_group
begin_mutex_group
bw
2
1 4
41 0
end_mutex_group
begin_mutex_group
bw
2
1 4
43 0
end_mutex_group
begin_mutex_group
bw
2
1 4
45 0
end_mutex_group
begin_mutex_group
bw
2
1 4
47 0
end_mutex_group
begin_mutex_group
bw
2
1 4
49 0
end_mutex_group
begin_mutex_group
bw
2
1 4
51 0
end_mutex_group
begin_mutex_group
bw
2
1 4
53 0
end_mutex_group
begin_mutex_group
bw
2
1 4
55 0
end_mutex_group
begin_mutex_group
bw
2
1 4
57 0
end_mutex_group
begin_mutex_group
bw
2
1 4
59 0
end_mutex_group
begin_mutex_group
bw
2
1 4
61 0
end_mutex_group
begin_mutex_group
bw
2
1 4
63 0
end_mutex_group
begin_mutex_group
bw
2
1 4
65 0
end_mutex_group
begin_mutex_group
bw
2
1 4
67 0
end_mutex_group
begin_mutex_group
bw
2
1 4
69 0
end_mutex_group
begin_mutex_group
bw
2
1 4
71 0
end_mutex_group
begin_mutex_group
bw
2
1 4
73 0
end_mutex_group
begin_mutex_group
bw
2
1 4
75 0
end_mutex_group
begin_mutex_group
bw
2
1 4
77 0
end_mutex_group
begin_mutex_group
bw
2
1 4
79 0
end_mutex_group
begin_mutex_group
bw
2
1 4
81 0
end_mutex_group
begin_mutex_group
bw
2
1 4
83 0
end_mutex_group
begin_mutex_group
bw
2
1 4
85 0
end_mutex_group
begin_mutex_group
bw
2
1 4
87 0
end_mutex_group
begin_mutex_group
bw
2
1 4
89 0
end_mutex_group
begin_mutex_group
bw
2
1 4
91 0
end_mutex_group
begin_mutex_group
bw
2
1 4
93 0
end_mutex_group
begin_mutex_group
bw
2
1 4
95 0
end_mutex_group
begin_mutex_group
bw
2
1 4
97 0
end_mutex_group
begin_mutex_group
bw
2
1 4
99 0
end_mutex_group
begin_mutex_group
bw
2
1 4
101 0
end_mutex_group
begin_mutex_group
bw
2
1 4
103 0
end_mutex_group
begin_mutex_group
bw
2
1 4
105 0
end_mutex_group
begin_mutex_group
bw
2
1 4
107 0
end_mutex_group
begin_mutex_group
bw
2
1 4
109 0
end_mutex_group
begin_mutex_group
bw
2
1 4
111 0
end_mutex_group
begin_mutex_group
bw
2
1 4
113 0
end_mutex_group
begin_mutex_group
bw
2
1 4
115 0
end_mutex_group
begin_mutex_group
bw
2
1 4
117 0
end_mutex_group
begin_mutex_group
bw
2
1 4
119 0
end_mutex_group
begin_mutex_group
bw
2
1 4
121 0
end_mutex_group
begin_mutex_group
bw
2
1 4
123 0
end_mutex_group
begin_mutex_group
bw
2
1 4
125 0
end_mutex_group
begin_mutex_group
bw
2
1 4
127 0
end_mutex_group
begin_mutex_group
bw
2
1 4
129 0
end_mutex_group
begin_mutex_group
bw
2
1 4
131 0
end_mutex_group
begin_mutex_group
bw
2
1 4
133 0
end_mutex_group
begin_mutex_group
bw
2
1 4
135 0
end_mutex_group
begin_mutex_group
bw
2
1 4
137 0
end_mutex_group
begin_mutex_group
bw
2
1 4
139 0
end_mutex_group
begin_mutex_group
bw
2
1 4
141 0
end_mutex_group
begin_mutex_group
bw
2
1 4
143 0
end_mutex_group
begin_mutex_group
bw
2
1 4
145 0
end_mutex_group
begin_mutex_group
bw
2
1 4
147 0
end_mutex_group
begin_mutex_group
bw
2
1 4
149 0
end_mutex_group
begin_mutex_group
bw
2
1 4
151 0
end_mutex_group
begin_mutex_group
bw
2
1 4
153 0
end_mutex_group
begin_mutex_group
bw
2
1 4
155 0
end_mutex_group
begin_mutex_group
bw
2
1 4
157 0
end_mutex_group
begin_mutex_group
bw
2
1 4
159 0
end_mutex_group
begin_mutex_group
bw
2
1 4
161 0
end_mutex_group
begin_mutex_group
bw
2
1 4
163 0
end_mutex_group
begin_mutex_group
bw
2
1 4
165 0
end_mutex_group
begin_mutex_group
bw
2
1 4
167 0
end_mutex_group
begin_mutex_group
bw
2
1 4
169 0
end_mutex_group
begin_mutex_group
bw
2
1 4
171 0
end_mutex_group
begin_mutex_group
bw
2
1 4
173 0
end_mutex_group
begin_mutex_group
bw
2
1 4
175 0
end_mutex_group
begin_mutex_group
bw
2
1 4
177 0
end_mutex_group
begin_mutex_group
bw
2
1 4
179 0
end_mutex_group
begin_mutex_group
bw
2
1 4
181 0
end_mutex_group
begin_mutex_group
bw
2
1 4
183 0
end_mutex_group
begin_mutex_group
bw
2
1 4
185 0
end_mutex_group
begin_mutex_group
bw
2
1 4
187 0
end_mutex_group
begin_mutex_group
bw
2
1 4
189 0
end_mutex_group
begin_mutex_group
bw
2
1 4
191 0
end_mutex_group
begin_mutex_group
bw
2
1 4
193 0
end_mutex_group
begin_mutex_group
bw
2
1 4
195 0
end_mutex_group
begin_mutex_group
bw
2
1 4
197 0
end_mutex_group
begin_mutex_group
bw
2
1 4
199 0
end_mutex_group
begin_mutex_group
bw
2
1 4
201 0
end_mutex_group
begin_mutex_group
bw
2
1 4
203 0
end_mutex_group
begin_mutex_group
bw
2
1 4
205 0
end_mutex_group
begin_mutex_group
bw
2
1 4
207 0
end_mutex_group
begin_mutex_group
bw
2
1 4
209 0
end_mutex_group
begin_mutex_group
bw
2
1 4
211 0
end_mutex_group
begin_mutex_group
bw
2
1 4
213 0
end_mutex_group
begin_mutex_group
bw
2
1 4
215 0
end_mutex_group
begin_mutex_group
bw
2
1 4
217 0
end_mutex_group
begin_mutex_group
bw
2
1 4
219 0
end_mutex_group
begin_mutex_group
bw
2
1 4
221 0
end_mutex_group
begin_mutex_group
bw
2
1 4
223 0
end_mutex_group
begin_mutex_group
bw
2
1 4
225 0
end_mutex_group
begin_mutex_group
bw
2
1 4
227 0
end_mutex_group
begin_mutex_group
bw
2
1 4
229 0
end_mutex_group
begin_mutex_group
bw
2
1 4
231 0
end_mutex_group
begin_mutex_group
bw
2
1 4
233 0
end_mutex_group
begin_mutex_group
bw
2
1 4
235 0
end_mutex_group
begin_mutex_group
bw
2
1 4
237 0
end_mutex_group
begin_mutex_group
bw
2
1 4
239 0
end_mutex_group
begin_mutex_group
bw
2
1 4
241 0
end_mutex_group
begin_mutex_group
bw
2
1 4
243 0
end_mutex_group
begin_mutex_group
bw
2
1 4
245 0
end_mutex_group
begin_mutex_group
bw
2
1 4
247 0
end_mutex_group
begin_mutex_group
bw
2
1 4
249 0
end_mutex_group
begin_mutex_group
bw
2
1 4
251 0
end_mutex_group
begin_mutex_group
bw
2
1 4
253 0
end_mutex_group
begin_mutex_group
bw
2
1 4
255 0
end_mutex_group
begin_mutex_group
bw
2
1 4
257 0
end_mutex_group
begin_mutex_group
bw
2
1 4
259 0
end_mutex_group
begin_mutex_group
bw
2
1 5
3 0
end_mutex_group
begin_mutex_group
bw
2
1 5
5 0
end_mutex_group
begin_mutex_group
bw
2
1 5
7 0
end_mutex_group
begin_mutex_group
bw
2
1 5
9 0
end_mutex_group
begin_mutex_group
bw
2
1 5
11 0
end_mutex_group
begin_mutex_group
bw
2
1 5
13 0
end_mutex_group
begin_mutex_group
bw
2
1 5
15 0
end_mutex_group
begin_mutex_group
bw
2
1 5
17 0
end_mutex_group
begin_mutex_group
bw
2
1 5
19 0
end_mutex_group
begin_mutex_group
bw
2
1 5
21 0
end_mutex_group
begin_mutex_group
bw
2
1 5
23 0
end_mutex_group
begin_mutex_group
bw
2
1 5
25 0
end_mutex_group
begin_mutex_group
bw
2
1 5
27 0
end_mutex_group
begin_mutex_group
bw
2
1 5
29 0
end_mutex_group
begin_mutex_group
bw
2
1 5
31 0
end_mutex_group
begin_mutex_group
bw
2
1 5
33 0
end_mutex_group
begin_mutex_group
bw
2
1 5
35 0
end_mutex_group
begin_mutex_group
bw
2
1 5
37 0
end_mutex_group
begin_mutex_group
bw
2
1 5
39 0
end_mutex_group
begin_mutex_group
bw
2
1 5
41 0
end_mutex_group
begin_mutex_group
bw
2
1 5
43 0
end_mutex_group
begin_mutex_group
bw
2
1 5
45 0
end_mutex_group
begin_mutex_group
bw
2
1 5
47 0
end_mutex_group
begin_mutex_group
bw
2
1 5
49 0
end_mutex_group
begin_mutex_group
bw
2
1 5
51 0
end_mutex_group
begin_mutex_group
bw
2
1 5
53 0
end_mutex_group
begin_mutex_group
bw
2
1 5
55 0
end_mutex_group
begin_mutex_group
bw
2
1 5
57 0
end_mutex_group
begin_mutex_group
bw
2
1 5
59 0
end_mutex_group
begin_mutex_group
bw
2
1 5
61 0
end_mutex_group
begin_mutex_group
bw
2
1 5
63 0
end_mutex_group
begin_mutex_group
bw
2
1 5
65 0
end_mutex_group
begin_mutex_group
bw
2
1 5
67 0
end_mutex_group
begin_mutex_group
bw
2
1 5
69 0
end_mutex_group
begin_mutex_group
bw
2
1 5
71 0
end_mutex_group
begin_mutex_group
bw
2
1 5
73 0
end_mutex_group
begin_mutex_group
bw
2
1 5
75 0
end_mutex_group
begin_mutex_group
bw
2
1 5
77 0
end_mutex_group
begin_mutex_group
bw
2
1 5
79 0
end_mutex_group
begin_mutex_group
bw
2
1 5
81 0
end_mutex_group
begin_mutex_group
bw
2
1 5
83 0
end_mutex_group
begin_mutex_group
bw
2
1 5
85 0
end_mutex_group
begin_mutex_group
bw
2
1 5
87 0
end_mutex_group
begin_mutex_group
bw
2
1 5
89 0
end_mutex_group
begin_mutex_group
bw
2
1 5
91 0
end_mutex_group
begin_mutex_group
bw
2
1 5
93 0
end_mutex_group
begin_mutex_group
bw
2
1 5
95 0
end_mutex_group
begin_mutex_group
bw
2
1 5
97 0
end_mutex_group
begin_mutex_group
bw
2
1 5
99 0
end_mutex_group
begin_mutex_group
bw
2
1 5
101 0
end_mutex_group
begin_mutex_group
bw
2
1 5
103 0
end_mutex_group
begin_mutex_group
bw
2
1 5
105 0
end_mutex_group
begin_mutex_group
bw
2
1 5
107 0
end_mutex_group
begin_mutex_group
bw
2
1 5
109 0
end_mutex_group
begin_mutex_group
bw
2
1 5
111 0
end_mutex_group
begin_mutex_group
bw
2
1 5
113 0
end_mutex_group
begin_mutex_group
bw
2
1 5
115 0
end_mutex_group
begin_mutex_group
bw
2
1 5
117 0
end_mutex_group
begin_mutex_group
bw
2
1 5
119 0
end_mutex_group
begin_mutex_group
bw
2
1 5
121 0
end_mutex_group
begin_mutex_group
bw
2
1 5
123 0
end_mutex_group
begin_mutex_group
bw
2
1 5
125 0
end_mutex_group
begin_mutex_group
bw
2
1 5
127 0
end_mutex_group
begin_mutex_group
bw
2
1 5
129 0
end_mutex_group
begin_mutex_group
bw
2
1 5
131 0
end_mutex_group
begin_mutex_group
bw
2
1 5
133 0
end_mutex_group
begin_mutex_group
bw
2
1 5
135 0
end_mutex_group
begin_mutex_group
bw
2
1 5
137 0
end_mutex_group
begin_mutex_group
bw
2
1 5
139 0
end_mutex_group
begin_mutex_group
bw
2
1 5
141 0
end_mutex_group
begin_mutex_group
bw
2
1 5
143 0
end_mutex_group
begin_mutex_group
bw
2
1 5
145 0
end_mutex_group
begin_mutex_group
bw
2
1 5
147 0
end_mutex_group
begin_mutex_group
bw
2
1 5
149 0
end_mutex_group
begin_mutex_group
bw
2
1 5
151 0
end_mutex_group
begin_mutex_group
bw
2
1 5
153 0
end_mutex_group
begin_mutex_group
bw
2
1 5
155 0
end_mutex_group
begin_mutex_group
bw
2
1 5
157 0
end_mutex_group
begin_mutex_group
bw
2
1 5
159 0
end_mutex_group
begin_mutex_group
bw
2
1 5
161 0
end_mutex_group
begin_mutex_group
bw
2
1 5
163 0
end_mutex_group
begin_mutex_group
bw
2
1 5
165 0
end_mutex_group
begin_mutex_group
bw
2
1 5
167 0
end_mutex_group
begin_mutex_group
bw
2
1 5
169 0
end_mutex_group
begin_mutex_group
bw
2
1 5
171 0
end_mutex_group
begin_mutex_group
bw
2
1 5
173 0
end_mutex_group
begin_mutex_group
bw
2
1 5
175 0
end_mutex_group
begin_mutex_group
bw
2
1 5
177 0
end_mutex_group
begin_mutex_group
bw
2
1 5
179 0
end_mutex_group
begin_mutex_group
bw
2
1 5
181 0
end_mutex_group
begin_mutex_group
bw
2
1 5
183 0
end_mutex_group
begin_mutex_group
bw
2
1 5
185 0
end_mutex_group
begin_mutex_group
bw
2
1 5
187 0
end_mutex_group
begin_mutex_group
bw
2
1 5
189 0
end_mutex_group
begin_mutex_group
bw
2
1 5
191 0
end_mutex_group
begin_mutex_group
bw
2
1 5
193 0
end_mutex_group
begin_mutex_group
bw
2
1 5
195 0
end_mutex_group
begin_mutex_group
bw
2
1 5
197 0
end_mutex_group
begin_mutex_group
bw
2
1 5
199 0
end_mutex_group
begin_mutex_group
bw
2
1 5
201 0
end_mutex_group
begin_mutex_group
bw
2
1 5
203 0
end_mutex_group
begin_mutex_group
bw
2
1 5
205 0
end_mutex_group
begin_mutex_group
bw
2
1 5
207 0
end_mutex_group
begin_mutex_group
bw
2
1 5
209 0
end_mutex_group
begin_mutex_group
bw
2
1 5
211 0
end_mutex_group
begin_mutex_group
bw
2
1 5
213 0
end_mutex_group
begin_mutex_group
bw
2
1 5
215 0
end_mutex_group
begin_mutex_group
bw
2
1 5
217 0
end_mutex_group
begin_mutex_group
bw
2
1 5
219 0
end_mutex_group
begin_mutex_group
bw
2
1 5
221 0
end_mutex_group
begin_mutex_group
bw
2
1 5
223 0
end_mutex_group
begin_mutex_group
bw
2
1 5
225 0
end_mutex_group
begin_mutex_group
bw
2
1 5
227 0
end_mutex_group
begin_mutex_group
bw
2
1 5
229 0
end_mutex_group
begin_mutex_group
bw
2
1 5
231 0
end_mutex_group
begin_mutex_group
bw
2
1 5
233 0
end_mutex_group
begin_mutex_group
bw
2
1 5
235 0
end_mutex_group
begin_mutex_group
bw
2
1 5
237 0
end_mutex_group
begin_mutex_group
bw
2
1 5
239 0
end_mutex_group
begin_mutex_group
bw
2
1 5
241 0
end_mutex_group
begin_mutex_group
bw
2
1 5
243 0
end_mutex_group
begin_mutex_group
bw
2
1 5
245 0
end_mutex_group
begin_mutex_group
bw
2
1 5
247 0
end_mutex_group
begin_mutex_group
bw
2
1 5
249 0
end_mutex_group
begin_mutex_group
bw
2
1 5
251 0
end_mutex_group
begin_mutex_group
bw
2
1 5
253 0
end_mutex_group
begin_mutex_group
bw
2
1 5
255 0
end_mutex_group
begin_mutex_group
bw
2
1 5
257 0
end_mutex_group
begin_mutex_group
bw
2
1 5
259 0
end_mutex_group
begin_mutex_group
bw
2
1 6
3 0
end_mutex_group
begin_mutex_group
bw
2
1 6
5 0
end_mutex_group
begin_mutex_group
bw
2
1 6
7 0
end_mutex_group
begin_mutex_group
bw
2
1 6
9 0
end_mutex_group
begin_mutex_group
bw
2
1 6
11 0
end_mutex_group
begin_mutex_group
bw
2
1 6
13 0
end_mutex_group
begin_mutex_group
bw
2
1 6
15 0
end_mutex_group
begin_mutex_group
bw
2
1 6
17 0
end_mutex_group
begin_mutex_group
bw
2
1 6
19 0
end_mutex_group
begin_mutex_group
bw
2
1 6
21 0
end_mutex_group
begin_mutex_group
bw
2
1 6
23 0
end_mutex_group
begin_mutex_group
bw
2
1 6
25 0
end_mutex_group
begin_mutex_group
bw
2
1 6
27 0
end_mutex_group
begin_mutex_group
bw
2
1 6
29 0
end_mutex_group
begin_mutex_group
bw
2
1 6
31 0
end_mutex_group
begin_mutex_group
bw
2
1 6
33 0
end_mutex_group
begin_mutex_group
bw
2
1 6
35 0
end_mutex_group
begin_mutex_group
bw
2
1 6
37 0
end_mutex_group
begin_mutex_group
bw
2
1 6
39 0
end_mutex_group
begin_mutex_group
bw
2
1 6
41 0
end_mutex_group
begin_mutex_group
bw
2
1 6
43 0
end_mutex_group
begin_mutex_group
bw
2
1 6
45 0
end_mutex_group
begin_mutex_group
bw
2
1 6
47 0
end_mutex_group
begin_mutex_group
bw
2
1 6
49 0
end_mutex_group
begin_mutex_group
bw
2
1 6
51 0
end_mutex_group
begin_mutex_group
bw
2
1 6
53 0
end_mutex_group
begin_mutex_group
bw
2
1 6
55 0
end_mutex_group
begin_mutex_group
bw
2
1 6
57 0
end_mutex_group
begin_mutex_group
bw
2
1 6
59 0
end_mutex_group
begin_mutex_group
bw
2
1 6
61 0
end_mutex_group
begin_mutex_group
bw
2
1 6
63 0
end_mutex_group
begin_mutex_group
bw
2
1 6
65 0
end_mutex_group
begin_mutex_group
bw
2
1 6
67 0
end_mutex_group
begin_mutex_group
bw
2
1 6
69 0
end_mutex_group
begin_mutex_group
bw
2
1 6
71 0
end_mutex_group
begin_mutex_group
bw
2
1 6
73 0
end_mutex_group
begin_mutex_group
bw
2
1 6
75 0
end_mutex_group
begin_mutex_group
bw
2
1 6
77 0
end_mutex_group
begin_mutex_group
bw
2
1 6
79 0
end_mutex_group
begin_mutex_group
bw
2
1 6
81 0
end_mutex_group
begin_mutex_group
bw
2
1 6
83 0
end_mutex_group
begin_mutex_group
bw
2
1 6
85 0
end_mutex_group
begin_mutex_group
bw
2
1 6
87 0
end_mutex_group
begin_mutex_group
bw
2
1 6
89 0
end_mutex_group
begin_mutex_group
bw
2
1 6
91 0
end_mutex_group
begin_mutex_group
bw
2
1 6
93 0
end_mutex_group
begin_mutex_group
bw
2
1 6
95 0
end_mutex_group
begin_mutex_group
bw
2
1 6
97 0
end_mutex_group
begin_mutex_group
bw
2
1 6
99 0
end_mutex_group
begin_mutex_group
bw
2
1 6
101 0
end_mutex_group
begin_mutex_group
bw
2
1 6
103 0
end_mutex_group
begin_mutex_group
bw
2
1 6
105 0
end_mutex_group
begin_mutex_group
bw
2
1 6
107 0
end_mutex_group
begin_mutex_group
bw
2
1 6
109 0
end_mutex_group
begin_mutex_group
bw
2
1 6
111 0
end_mutex_group
begin_mutex_group
bw
2
1 6
113 0
end_mutex_group
begin_mutex_group
bw
2
1 6
115 0
end_mutex_group
begin_mutex_group
bw
2
1 6
117 0
end_mutex_group
begin_mutex_group
bw
2
1 6
119 0
end_mutex_group
begin_mutex_group
bw
2
1 6
121 0
end_mutex_group
begin_mutex_group
bw
2
1 6
123 0
end_mutex_group
begin_mutex_group
bw
2
1 6
125 0
end_mutex_group
begin_mutex_group
bw
2
1 6
127 0
end_mutex_group
begin_mutex_group
bw
2
1 6
129 0
end_mutex_group
begin_mutex_group
bw
2
1 6
131 0
end_mutex_group
begin_mutex_group
bw
2
1 6
133 0
end_mutex_group
begin_mutex_group
bw
2
1 6
135 0
end_mutex_group
begin_mutex_group
bw
2
1 6
137 0
end_mutex_group
begin_mutex_group
bw
2
1 6
139 0
end_mutex_group
begin_mutex_group
bw
2
1 6
141 0
end_mutex_group
begin_mutex_group
bw
2
1 6
143 0
end_mutex_group
begin_mutex_group
bw
2
1 6
145 0
end_mutex_group
begin_mutex_group
bw
2
1 6
147 0
end_mutex_group
begin_mutex_group
bw
2
1 6
149 0
end_mutex_group
begin_mutex_group
bw
2
1 6
151 0
end_mutex_group
begin_mutex_group
bw
2
1 6
153 0
end_mutex_group
begin_mutex_group
bw
2
1 6
155 0
end_mutex_group
begin_mutex_group
bw
2
1 6
157 0
end_mutex_group
begin_mutex_group
bw
2
1 6
159 0
end_mutex_group
begin_mutex_group
bw
2
1 6
161 0
end_mutex_group
begin_mutex_group
bw
2
1 6
163 0
end_mutex_group
begin_mutex_group
bw
2
1 6
165 0
end_mutex_group
begin_mutex_group
bw
2
1 6
167 0
end_mutex_group
begin_mutex_group
bw
2
1 6
169 0
end_mutex_group
begin_mutex_group
bw
2
1 6
171 0
end_mutex_group
begin_mutex_group
bw
2
1 6
173 0
end_mutex_group
begin_mutex_group
bw
2
1 6
175 0
end_mutex_group
begin_mutex_group
bw
2
1 6
177 0
end_mutex_group
begin_mutex_group
bw
2
1 6
179 0
end_mutex_group
begin_mutex_group
bw
2
1 6
181 0
end_mutex_group
begin_mutex_group
bw
2
1 6
183 0
end_mutex_group
begin_mutex_group
bw
2
1 6
185 0
end_mutex_group
begin_mutex_group
bw
2
1 6
187 0
end_mutex_group
begin_mutex_group
bw
2
1 6
189 0
end_mutex_group
begin_mutex_group
bw
2
1 6
191 0
end_mutex_group
begin_mutex_group
bw
2
1 6
193 0
end_mutex_group
begin_mutex_group
bw
2
1 6
195 0
end_mutex_group
begin_mutex_group
bw
2
1 6
197 0
end_mutex_group
begin_mutex_group
bw
2
1 6
199 0
end_mutex_group
begin_mutex_group
bw
2
1 6
201 0
end_mutex_group
begin_mutex_group
bw
2
1 6
203 0
end_mutex_group
begin_mutex_group
bw
2
1 6
205 0
end_mutex_group
begin_mutex_group
bw
2
1 6
207 0
end_mutex_group
begin_mutex_group
bw
2
1 6
209 0
end_mutex_group
begin_mutex_group
bw
2
1 6
211 0
end_mutex_group
begin_mutex_group
bw
2
1 6
213 0
end_mutex_group
begin_mutex_group
bw
2
1 6
215 0
end_mutex_group
begin_mutex_group
bw
2
1 6
217 0
end_mutex_group
begin_mutex_group
bw
2
1 6
219 0
end_mutex_group
begin_mutex_group
bw
2
1 6
221 0
end_mutex_group
begin_mutex_group
bw
2
1 6
223 0
end_mutex_group
begin_mutex_group
bw
2
1 6
225 0
end_mutex_group
begin_mutex_group
bw
2
1 6
227 0
end_mutex_group
begin_mutex_group
bw
2
1 6
229 0
end_mutex_group
begin_mutex_group
bw
2
1 6
231 0
end_mutex_group
begin_mutex_group
bw
2
1 6
233 0
end_mutex_group
begin_mutex_group
bw
2
1 6
235 0
end_mutex_group
begin_mutex_group
bw
2
1 6
237 0
end_mutex_group
begin_mutex_group
bw
2
1 6
239 0
end_mutex_group
begin_mutex_group
bw
2
1 6
241 0
end_mutex_group
begin_mutex_group
bw
2
1 6
243 0
end_mutex_group
begin_mutex_group
bw
2
1 6
245 0
end_mutex_group
begin_mutex_group
bw
2
1 6
247 0
end_mutex_group
begin_mutex_group
bw
2
1 6
249 0
end_mutex_group
begin_mutex_group
bw
2
1 6
251 0
end_mutex_group
begin_mutex_group
bw
2
1 6
253 0
end_mutex_group
begin_mutex_group
bw
2
1 6
255 0
end_mutex_group
begin_mutex_group
bw
2
1 6
257 0
end_mutex_group
begin_mutex_group
bw
2
1 6
259 0
end_mutex_group
begin_mutex_group
bw
2
1 7
3 0
end_mutex_group
begin_mutex_group
bw
2
1 7
5 0
end_mutex_group
begin_mutex_group
bw
2
1 7
7 0
end_mutex_group
begin_mutex_group
bw
2
1 7
9 0
end_mutex_group
begin_mutex_group
bw
2
1 7
11 0
end_mutex_group
begin_mutex_group
bw
2
1 7
13 0
end_mutex_group
begin_mutex_group
bw
2
1 7
15 0
end_mutex_group
begin_mutex_group
bw
2
1 7
17 0
end_mutex_group
begin_mutex_group
bw
2
1 7
19 0
end_mutex_group
begin_mutex_group
bw
2
1 7
21 0
end_mutex_group
begin_mutex_group
bw
2
1 7
23 0
end_mutex_group
begin_mutex_group
bw
2
1 7
25 0
end_mutex_group
begin_mutex_group
bw
2
1 7
27 0
end_mutex_group
begin_mutex_group
bw
2
1 7
29 0
end_mutex_group
begin_mutex_group
bw
2
1 7
31 0
end_mutex_group
begin_mutex_group
bw
2
1 7
33 0
end_mutex_group
begin_mutex_group
bw
2
1 7
35 0
end_mutex_group
begin_mutex_group
bw
2
1 7
37 0
end_mutex_group
begin_mutex_group
bw
2
1 7
39 0
end_mutex_group
begin_mutex_group
bw
2
1 7
41 0
end_mutex_group
begin_mutex_group
bw
2
1 7
43 0
end_mutex_group
begin_mutex_group
bw
2
1 7
45 0
end_mutex_group
begin_mutex_group
bw
2
1 7
47 0
end_mutex_group
begin_mutex_group
bw
2
1 7
49 0
end_mutex_group
begin_mutex_group
bw
2
1 7
51 0
end_mutex_group
begin_mutex_group
bw
2
1 7
53 0
end_mutex_group
begin_mutex_group
bw
2
1 7
55 0
end_mutex_group
begin_mutex_group
bw
2
1 7
57 0
end_mutex_group
begin_mutex_group
bw
2
1 7
59 0
end_mutex_group
begin_mutex_group
bw
2
1 7
61 0
end_mutex_group
begin_mutex_group
bw
2
1 7
63 0
end_mutex_group
begin_mutex_group
bw
2
1 7
65 0
end_mutex_group
begin_mutex_group
bw
2
1 7
67 0
end_mutex_group
begin_mutex_group
bw
2
1 7
69 0
end_mutex_group
begin_mutex_group
bw
2
1 7
71 0
end_mutex_group
begin_mutex_group
bw
2
1 7
73 0
end_mutex_group
begin_mutex_group
bw
2
1 7
75 0
end_mutex_group
begin_mutex_group
bw
2
1 7
77 0
end_mutex_group
begin_mutex_group
bw
2
1 7
79 0
end_mutex_group
begin_mutex_group
bw
2
1 7
81 0
end_mutex_group
begin_mutex_group
bw
2
1 7
83 0
end_mutex_group
begin_mutex_group
bw
2
1 7
85 0
end_mutex_group
begin_mutex_group
bw
2
1 7
87 0
end_mutex_group
begin_mutex_group
bw
2
1 7
89 0
end_mutex_group
begin_mutex_group
bw
2
1 7
91 0
end_mutex_group
begin_mutex_group
bw
2
1 7
93 0
end_mutex_group
begin_mutex_group
bw
2
1 7
95 0
end_mutex_group
begin_mutex_group
bw
2
1 7
97 0
end_mutex_group
begin_mutex_group
bw
2
1 7
99 0
end_mutex_group
begin_mutex_group
bw
2
1 7
101 0
end_mutex_group
begin_mutex_group
bw
2
1 7
103 0
end_mutex_group
begin_mutex_group
bw
2
1 7
105 0
end_mutex_group
begin_mutex_group
bw
2
1 7
107 0
end_mutex_group
begin_mutex_group
bw
2
1 7
109 0
end_mutex_group
begin_mutex_group
bw
2
1 7
111 0
end_mutex_group
begin_mutex_group
bw
2
1 7
113 0
end_mutex_group
begin_mutex_group
bw
2
1 7
115 0
end_mutex_group
begin_mutex_group
bw
2
1 7
117 0
end_mutex_group
begin_mutex_group
bw
2
1 7
119 0
end_mutex_group
begin_mutex_group
bw
2
1 7
121 0
end_mutex_group
begin_mutex_group
bw
2
1 7
123 0
end_mutex_group
begin_mutex_group
bw
2
1 7
125 0
end_mutex_group
begin_mutex_group
bw
2
1 7
127 0
end_mutex_group
begin_mutex_group
bw
2
1 7
129 0
end_mutex_group
begin_mutex_group
bw
2
1 7
131 0
end_mutex_group
begin_mutex_group
bw
2
1 7
133 0
end_mutex_group
begin_mutex_group
bw
2
1 7
135 0
end_mutex_group
begin_mutex_group
bw
2
1 7
137 0
end_mutex_group
begin_mutex_group
bw
2
1 7
139 0
end_mutex_group
begin_mutex_group
bw
2
1 7
141 0
end_mutex_group
begin_mutex_group
bw
2
1 7
143 0
end_mutex_group
begin_mutex_group
bw
2
1 7
145 0
end_mutex_group
begin_mutex_group
bw
2
1 7
147 0
end_mutex_group
begin_mutex_group
bw
2
1 7
149 0
end_mutex_group
begin_mutex_group
bw
2
1 7
151 0
end_mutex_group
begin_mutex_group
bw
2
1 7
153 0
end_mutex_group
begin_mutex_group
bw
2
1 7
155 0
end_mutex_group
begin_mutex_group
bw
2
1 7
157 0
end_mutex_group
begin_mutex_group
bw
2
1 7
159 0
end_mutex_group
begin_mutex_group
bw
2
1 7
161 0
end_mutex_group
begin_mutex_group
bw
2
1 7
163 0
end_mutex_group
begin_mutex_group
bw
2
1 7
165 0
end_mutex_group
begin_mutex_group
bw
2
1 7
167 0
end_mutex_group
begin_mutex_group
bw
2
1 7
169 0
end_mutex_group
begin_mutex_group
bw
2
1 7
171 0
end_mutex_group
begin_mutex_group
bw
2
1 7
173 0
end_mutex_group
begin_mutex_group
bw
2
1 7
175 0
end_mutex_group
begin_mutex_group
bw
2
1 7
177 0
end_mutex_group
begin_mutex_group
bw
2
1 7
179 0
end_mutex_group
begin_mutex_group
bw
2
1 7
181 0
end_mutex_group
begin_mutex_group
bw
2
1 7
183 0
end_mutex_group
begin_mutex_group
bw
2
1 7
185 0
end_mutex_group
begin_mutex_group
bw
2
1 7
187 0
end_mutex_group
begin_mutex_group
bw
2
1 7
189 0
end_mutex_group
begin_mutex_group
bw
2
1 7
191 0
end_mutex_group
begin_mutex_group
bw
2
1 7
193 0
end_mutex_group
begin_mutex_group
bw
2
1 7
195 0
end_mutex_group
begin_mutex_group
bw
2
1 7
197 0
end_mutex_group
begin_mutex_group
bw
2
1 7
199 0
end_mutex_group
begin_mutex_group
bw
2
1 7
201 0
end_mutex_group
begin_mutex_group
bw
2
1 7
203 0
end_mutex_group
begin_mutex_group
bw
2
1 7
205 0
end_mutex_group
begin_mutex_group
bw
2
1 7
207 0
end_mutex_group
begin_mutex_group
bw
2
1 7
209 0
end_mutex_group
begin_mutex_group
bw
2
1 7
211 0
end_mutex_group
begin_mutex_group
bw
2
1 7
213 0
end_mutex_group
begin_mutex_group
bw
2
1 7
215 0
end_mutex_group
begin_mutex_group
bw
2
1 7
217 0
end_mutex_group
begin_mutex_group
bw
2
1 7
219 0
end_mutex_group
begin_mutex_group
bw
2
1 7
221 0
end_mutex_group
begin_mutex_group
bw
2
1 7
223 0
end_mutex_group
begin_mutex_group
bw
2
1 7
225 0
end_mutex_group
begin_mutex_group
bw
2
1 7
227 0
end_mutex_group
begin_mutex_group
bw
2
1 7
229 0
end_mutex_group
begin_mutex_group
bw
2
1 7
231 0
end_mutex_group
begin_mutex_group
bw
2
1 7
233 0
end_mutex_group
begin_mutex_group
bw
2
1 7
235 0
end_mutex_group
begin_mutex_group
bw
2
1 7
237 0
end_mutex_group
begin_mutex_group
bw
2
1 7
239 0
end_mutex_group
begin_mutex_group
bw
2
1 7
241 0
end_mutex_group
begin_mutex_group
bw
2
1 7
243 0
end_mutex_group
begin_mutex_group
bw
2
1 7
245 0
end_mutex_group
begin_mutex_group
bw
2
1 7
247 0
end_mutex_group
begin_mutex_group
bw
2
1 7
249 0
end_mutex_group
begin_mutex_group
bw
2
1 7
251 0
end_mutex_group
begin_mutex_group
bw
2
1 7
253 0
end_mutex_group
begin_mutex_group
bw
2
1 7
255 0
end_mutex_group
begin_mutex_group
bw
2
1 7
257 0
end_mutex_group
begin_mutex_group
bw
2
1 7
259 0
end_mutex_group
begin_mutex_group
bw
2
1 8
3 0
end_mutex_group
begin_mutex_group
bw
2
1 8
5 0
end_mutex_group
begin_mutex_group
bw
2
1 8
7 0
end_mutex_group
begin_mutex_group
bw
2
1 8
9 0
end_mutex_group
begin_mutex_group
bw
2
1 8
11 0
end_mutex_group
begin_mutex_group
bw
2
1 8
13 0
end_mutex_group
begin_mutex_group
bw
2
1 8
15 0
end_mutex_group
begin_mutex_group
bw
2
1 8
17 0
end_mutex_group
begin_mutex_group
bw
2
1 8
19 0
end_mutex_group
begin_mutex_group
bw
2
1 8
21 0
end_mutex_group
begin_mutex_group
bw
2
1 8
23 0
end_mutex_group
begin_mutex_group
bw
2
1 8
25 0
end_mutex_group
begin_mutex_group
bw
2
1 8
27 0
end_mutex_group
begin_mutex_group
bw
2
1 8
29 0
end_mutex_group
begin_mutex_group
bw
2
1 8
31 0
end_mutex_group
begin_mutex_group
bw
2
1 8
33 0
end_mutex_group
begin_mutex_group
bw
2
1 8
35 0
end_mutex_group
begin_mutex_group
bw
2
1 8
37 0
end_mutex_group
begin_mutex_group
bw
2
1 8
39 0
end_mutex_group
begin_mutex_group
bw
2
1 8
41 0
end_mutex_group
begin_mutex_group
bw
2
1 8
43 0
end_mutex_group
begin_mutex_group
bw
2
1 8
45 0
end_mutex_group
begin_mutex_group
bw
2
1 8
47 0
end_mutex_group
begin_mutex_group
bw
2
1 8
49 0
end_mutex_group
begin_mutex_group
bw
2
1 8
51 0
end_mutex_group
begin_mutex_group
bw
2
1 8
53 0
end_mutex_group
begin_mutex_group
bw
2
1 8
55 0
end_mutex_group
begin_mutex_group
bw
2
1 8
57 0
end_mutex_group
begin_mutex_group
bw
2
1 8
59 0
end_mutex_group
begin_mutex_group
bw
2
1 8
61 0
end_mutex_group
begin_mutex_group
bw
2
1 8
63 0
end_mutex_group
begin_mutex_group
bw
2
1 8
65 0
end_mutex_group
begin_mutex_group
bw
2
1 8
67 0
end_mutex_group
begin_mutex_group
bw
2
1 8
69 0
end_mutex_group
begin_mutex_group
bw
2
1 8
71 0
end_mutex_group
begin_mutex_group
bw
2
1 8
73 0
end_mutex_group
begin_mutex_group
bw
2
1 8
75 0
end_mutex_group
begin_mutex_group
bw
2
1 8
77 0
end_mutex_group
begin_mutex_group
bw
2
1 8
79 0
end_mutex_group
begin_mutex_group
bw
2
1 8
81 0
end_mutex_group
begin_mutex_group
bw
2
1 8
83 0
end_mutex_group
begin_mutex_group
bw
2
1 8
85 0
end_mutex_group
begin_mutex_group
bw
2
1 8
87 0
end_mutex_group
begin_mutex_group
bw
2
1 8
89 0
end_mutex_group
begin_mutex_group
bw
2
1 8
91 0
end_mutex_group
begin_mutex_group
bw
2
1 8
93 0
end_mutex_group
begin_mutex_group
bw
2
1 8
95 0
end_mutex_group
begin_mutex_group
bw
2
1 8
97 0
end_mutex_group
begin_mutex_group
bw
2
1 8
99 0
end_mutex_group
begin_mutex_group
bw
2
1 8
101 0
end_mutex_group
begin_mutex_group
bw
2
1 8
103 0
end_mutex_group
begin_mutex_group
bw
2
1 8
105 0
end_mutex_group
begin_mutex_group
bw
2
1 8
107 0
end_mutex_group
begin_mutex_group
bw
2
1 8
109 0
end_mutex_group
begin_mutex_group
bw
2
1 8
111 0
end_mutex_group
begin_mutex_group
bw
2
1 8
113 0
end_mutex_group
begin_mutex_group
bw
2
1 8
115 0
end_mutex_group
begin_mutex_group
bw
2
1 8
117 0
end_mutex_group
begin_mutex_group
bw
2
1 8
119 0
end_mutex_group
begin_mutex_group
bw
2
1 8
121 0
end_mutex_group
begin_mutex_group
bw
2
1 8
123 0
end_mutex_group
begin_mutex_group
bw
2
1 8
125 0
end_mutex_group
begin_mutex_group
bw
2
1 8
127 0
end_mutex_group
begin_mutex_group
bw
2
1 8
129 0
end_mutex_group
begin_mutex_group
bw
2
1 8
131 0
end_mutex_group
begin_mutex_group
bw
2
1 8
133 0
end_mutex_group
begin_mutex_group
bw
2
1 8
135 0
end_mutex_group
begin_mutex_group
bw
2
1 8
137 0
end_mutex_group
begin_mutex_group
bw
2
1 8
139 0
end_mutex_group
begin_mutex_group
bw
2
1 8
141 0
end_mutex_group
begin_mutex_group
bw
2
1 8
143 0
end_mutex_group
begin_mutex_group
bw
2
1 8
145 0
end_mutex_group
begin_mutex_group
bw
2
1 8
147 0
end_mutex_group
begin_mutex_group
bw
2
1 8
149 0
end_mutex_group
begin_mutex_group
bw
2
1 8
151 0
end_mutex_group
begin_mutex_group
bw
2
1 8
153 0
end_mutex_group
begin_mutex_group
bw
2
1 8
155 0
end_mutex_group
begin_mutex_group
bw
2
1 8
157 0
end_mutex_group
begin_mutex_group
bw
2
1 8
159 0
end_mutex_group
begin_mutex_group
bw
2
1 8
161 0
end_mutex_group
begin_mutex_group
bw
2
1 8
163 0
end_mutex_group
begin_mutex_group
bw
2
1 8
165 0
end_mutex_group
begin_mutex_group
bw
2
1 8
167 0
end_mutex_group
begin_mutex_group
bw
2
1 8
169 0
end_mutex_group
begin_mutex_group
bw
2
1 8
171 0
end_mutex_group
begin_mutex_group
bw
2
1 8
173 0
end_mutex_group
begin_mutex_group
bw
2
1 8
175 0
end_mutex_group
begin_mutex_group
bw
2
1 8
177 0
end_mutex_group
begin_mutex_group
bw
2
1 8
179 0
end_mutex_group
begin_mutex_group
bw
2
1 8
181 0
end_mutex_group
begin_mutex_group
bw
2
1 8
183 0
end_mutex_group
begin_mutex_group
bw
2
1 8
185 0
end_mutex_group
begin_mutex_group
bw
2
1 8
187 0
end_mutex_group
begin_mutex_group
bw
2
1 8
189 0
end_mutex_group
begin_mutex_group
bw
2
1 8
191 0
end_mutex_group
begin_mutex_group
bw
2
1 8
193 0
end_mutex_group
begin_mutex_group
bw
2
1 8
195 0
end_mutex_group
begin_mutex_group
bw
2
1 8
197 0
end_mutex_group
begin_mutex_group
bw
2
1 8
199 0
end_mutex_group
begin_mutex_group
bw
2
1 8
201 0
end_mutex_group
begin_mutex_group
bw
2
1 8
203 0
end_mutex_group
begin_mutex_group
bw
2
1 8
205 0
end_mutex_group
begin_mutex_group
bw
2
1 8
207 0
end_mutex_group
begin_mutex_group
bw
2
1 8
209 0
end_mutex_group
begin_mutex_group
bw
2
1 8
211 0
end_mutex_group
begin_mutex_group
bw
2
1 8
213 0
end_mutex_group
begin_mutex_group
bw
2
1 8
215 0
end_mutex_group
begin_mutex_group
bw
2
1 8
217 0
end_mutex_group
begin_mutex_group
bw
2
1 8
219 0
end_mutex_group
begin_mutex_group
bw
2
1 8
221 0
end_mutex_group
begin_mutex_group
bw
2
1 8
223 0
end_mutex_group
begin_mutex_group
bw
2
1 8
225 0
end_mutex_group
begin_mutex_group
bw
2
1 8
227 0
end_mutex_group
begin_mutex_group
bw
2
1 8
229 0
end_mutex_group
begin_mutex_group
bw
2
1 8
231 0
end_mutex_group
begin_mutex_group
bw
2
1 8
233 0
end_mutex_group
begin_mutex_group
bw
2
1 8
235 0
end_mutex_group
begin_mutex_group
bw
2
1 8
237 0
end_mutex_group
begin_mutex_group
bw
2
1 8
239 0
end_mutex_group
begin_mutex_group
bw
2
1 8
241 0
end_mutex_group
begin_mutex_group
bw
2
1 8
243 0
end_mutex_group
begin_mutex_group
bw
2
1 8
245 0
end_mutex_group
begin_mutex_group
bw
2
1 8
247 0
end_mutex_group
begin_mutex_group
bw
2
1 8
249 0
end_mutex_group
begin_mutex_group
bw
2
1 8
251 0
end_mutex_group
begin_mutex_group
bw
2
1 8
253 0
end_mutex_group
begin_mutex_group
bw
2
1 8
255 0
end_mutex_group
begin_mutex_group
bw
2
1 8
257 0
end_mutex_group
begin_mutex_group
bw
2
1 8
259 0
end_mutex_group
begin_mutex_group
bw
2
1 9
3 0
end_mutex_group
begin_mutex_group
bw
2
1 9
5 0
end_mutex_group
begin_mutex_group
bw
2
1 9
7 0
end_mutex_group
begin_mutex_group
bw
2
1 9
9 0
end_mutex_group
begin_mutex_group
bw
2
1 9
11 0
end_mutex_group
begin_mutex_group
bw
2
1 9
13 0
end_mutex_group
begin_mutex_group
bw
2
1 9
15 0
end_mutex_group
begin_mutex_group
bw
2
1 9
17 0
end_mutex_group
begin_mutex_group
bw
2
1 9
19 0
end_mutex_group
begin_mutex_group
bw
2
1 9
21 0
end_mutex_group
begin_mutex_group
bw
2
1 9
23 0
end_mutex_group
begin_mutex_group
bw
2
1 9
25 0
end_mutex_group
begin_mutex_group
bw
2
1 9
27 0
end_mutex_group
begin_mutex_group
bw
2
1 9
29 0
end_mutex_group
begin_mutex_group
bw
2
1 9
31 0
end_mutex_group
begin_mutex_group
bw
2
1 9
33 0
end_mutex_group
begin_mutex_group
bw
2
1 9
35 0
end_mutex_group
begin_mutex_group
bw
2
1 9
37 0
end_mutex_group
begin_mutex_group
bw
2
1 9
39 0
end_mutex_group
begin_mutex_group
bw
2
1 9
41 0
end_mutex_group
begin_mutex_group
bw
2
1 9
43 0
end_mutex_group
begin_mutex_group
bw
2
1 9
45 0
end_mutex_group
begin_mutex_group
bw
2
1 9
47 0
end_mutex_group
begin_mutex_group
bw
2
1 9
49 0
end_mutex_group
begin_mutex_group
bw
2
1 9
51 0
end_mutex_group
begin_mutex_group
bw
2
1 9
53 0
end_mutex_group
begin_mutex_group
bw
2
1 9
55 0
end_mutex_group
begin_mutex_group
bw
2
1 9
57 0
end_mutex_group
begin_mutex_group
bw
2
1 9
59 0
end_mutex_group
begin_mutex_group
bw
2
1 9
61 0
end_mutex_group
begin_mutex_group
bw
2
1 9
63 0
end_mutex_group
begin_mutex_group
bw
2
1 9
65 0
end_mutex_group
begin_mutex_group
bw
2
1 9
67 0
end_mutex_group
begin_mutex_group
bw
2
1 9
69 0
end_mutex_group
begin_mutex_group
bw
2
1 9
71 0
end_mutex_group
begin_mutex_group
bw
2
1 9
73 0
end_mutex_group
begin_mutex_group
bw
2
1 9
75 0
end_mutex_group
begin_mutex_group
bw
2
1 9
77 0
end_mutex_group
begin_mutex_group
bw
2
1 9
79 0
end_mutex_group
begin_mutex_group
bw
2
1 9
81 0
end_mutex_group
begin_mutex_group
bw
2
1 9
83 0
end_mutex_group
begin_mutex_group
bw
2
1 9
85 0
end_mutex_group
begin_mutex_group
bw
2
1 9
87 0
end_mutex_group
begin_mutex_group
bw
2
1 9
89 0
end_mutex_group
begin_mutex_group
bw
2
1 9
91 0
end_mutex_group
begin_mutex_group
bw
2
1 9
93 0
end_mutex_group
begin_mutex_group
bw
2
1 9
95 0
end_mutex_group
begin_mutex_group
bw
2
1 9
97 0
end_mutex_group
begin_mutex_group
bw
2
1 9
99 0
end_mutex_group
begin_mutex_group
bw
2
1 9
101 0
end_mutex_group
begin_mutex_group
bw
2
1 9
103 0
end_mutex_group
begin_mutex_group
bw
2
1 9
105 0
end_mutex_group
begin_mutex_group
bw
2
1 9
107 0
end_mutex_group
begin_mutex_group
bw
2
1 9
109 0
end_mutex_group
begin_mutex_group
bw
2
1 9
111 0
end_mutex_group
begin_mutex_group
bw
2
1 9
113 0
end_mutex_group
begin_mutex_group
bw
2
1 9
115 0
end_mutex_group
begin_mutex_group
bw
2
1 9
117 0
end_mutex_group
begin_mutex_group
bw
2
1 9
119 0
end_mutex_group
begin_mutex_group
bw
2
1 9
121 0
end_mutex_group
begin_mutex_group
bw
2
1 9
123 0
end_mutex_group
begin_mutex_group
bw
2
1 9
125 0
end_mutex_group
begin_mutex_group
bw
2
1 9
127 0
end_mutex_group
begin_mutex_group
bw
2
1 9
129 0
end_mutex_group
begin_mutex_group
bw
2
1 9
131 0
end_mutex_group
begin_mutex_group
bw
2
1 9
133 0
end_mutex_group
begin_mutex_group
bw
2
1 9
135 0
end_mutex_group
begin_mutex_group
bw
2
1 9
137 0
end_mutex_group
begin_mutex_group
bw
2
1 9
139 0
end_mutex_group
begin_mutex_group
bw
2
1 9
141 0
end_mutex_group
begin_mutex_group
bw
2
1 9
143 0
end_mutex_group
begin_mutex_group
bw
2
1 9
145 0
end_mutex_group
begin_mutex_group
bw
2
1 9
147 0
end_mutex_group
begin_mutex_group
bw
2
1 9
149 0
end_mutex_group
begin_mutex_group
bw
2
1 9
151 0
end_mutex_group
begin_mutex_group
bw
2
1 9
153 0
end_mutex_group
begin_mutex_group
bw
2
1 9
155 0
end_mutex_group
begin_mutex_group
bw
2
1 9
157 0
end_mutex_group
begin_mutex_group
bw
2
1 9
159 0
end_mutex_group
begin_mutex_group
bw
2
1 9
161 0
end_mutex_group
begin_mutex_group
bw
2
1 9
163 0
end_mutex_group
begin_mutex_group
bw
2
1 9
165 0
end_mutex_group
begin_mutex_group
bw
2
1 9
167 0
end_mutex_group
begin_mutex_group
bw
2
1 9
169 0
end_mutex_group
begin_mutex_group
bw
2
1 9
171 0
end_mutex_group
begin_mutex_group
bw
2
1 9
173 0
end_mutex_group
begin_mutex_group
bw
2
1 9
175 0
end_mutex_group
begin_mutex_group
bw
2
1 9
177 0
end_mutex_group
begin_mutex_group
bw
2
1 9
179 0
end_mutex_group
begin_mutex_group
bw
2
1 9
181 0
end_mutex_group
begin_mutex_group
bw
2
1 9
183 0
end_mutex_group
begin_mutex_group
bw
2
1 9
185 0
end_mutex_group
begin_mutex_group
bw
2
1 9
187 0
end_mutex_group
begin_mutex_group
bw
2
1 9
189 0
end_mutex_group
begin_mutex_group
bw
2
1 9
191 0
end_mutex_group
begin_mutex_group
bw
2
1 9
193 0
end_mutex_group
begin_mutex_group
bw
2
1 9
195 0
end_mutex_group
begin_mutex_group
bw
2
1 9
197 0
end_mutex_group
begin_mutex_group
bw
2
1 9
199 0
end_mutex_group
begin_mutex_group
bw
2
1 9
201 0
end_mutex_group
begin_mutex_group
bw
2
1 9
203 0
end_mutex_group
begin_mutex_group
bw
2
1 9
205 0
end_mutex_group
begin_mutex_group
bw
2
1 9
207 0
end_mutex_group
begin_mutex_group
bw
2
1 9
209 0
end_mutex_group
begin_mutex_group
bw
2
1 9
211 0
end_mutex_group
begin_mutex_group
bw
2
1 9
213 0
end_mutex_group
begin_mutex_group
bw
2
1 9
215 0
end_mutex_group
begin_mutex_group
bw
2
1 9
217 0
end_mutex_group
begin_mutex_group
bw
2
1 9
219 0
end_mutex_group
begin_mutex_group
bw
2
1 9
221 0
end_mutex_group
begin_mutex_group
bw
2
1 9
223 0
end_mutex_group
begin_mutex_group
bw
2
1 9
225 0
end_mutex_group
begin_mutex_group
bw
2
1 9
227 0
end_mutex_group
begin_mutex_group
bw
2
1 9
229 0
end_mutex_group
begin_mutex_group
bw
2
1 9
231 0
end_mutex_group
begin_mutex_group
bw
2
1 9
233 0
end_mutex_group
begin_mutex_group
bw
2
1 9
235 0
end_mutex_group
begin_mutex_group
bw
2
1 9
237 0
end_mutex_group
begin_mutex_group
bw
2
1 9
239 0
end_mutex_group
begin_mutex_group
bw
2
1 9
241 0
end_mutex_group
begin_mutex_group
bw
2
1 9
243 0
end_mutex_group
begin_mutex_group
bw
2
1 9
245 0
end_mutex_group
begin_mutex_group
bw
2
1 9
247 0
end_mutex_group
begin_mutex_group
bw
2
1 9
249 0
end_mutex_group
begin_mutex_group
bw
2
1 9
251 0
end_mutex_group
begin_mutex_group
bw
2
1 9
253 0
end_mutex_group
begin_mutex_group
bw
2
1 9
255 0
end_mutex_group
begin_mutex_group
bw
2
1 9
257 0
end_mutex_group
begin_mutex_group
bw
2
1 9
259 0
end_mutex_group
begin_mutex_group
bw
2
1 10
3 0
end_mutex_group
begin_mutex_group
bw
2
1 10
5 0
end_mutex_group
begin_mutex_group
bw
2
1 10
7 0
end_mutex_group
begin_mutex_group
bw
2
1 10
9 0
end_mutex_group
begin_mutex_group
bw
2
1 10
11 0
end_mutex_group
begin_mutex_group
bw
2
1 10
13 0
end_mutex_group
begin_mutex_group
bw
2
1 10
15 0
end_mutex_group
begin_mutex_group
bw
2
1 10
17 0
end_mutex_group
begin_mutex_group
bw
2
1 10
19 0
end_mutex_group
begin_mutex_group
bw
2
1 10
21 0
end_mutex_group
begin_mutex_group
bw
2
1 10
23 0
end_mutex_group
begin_mutex_group
bw
2
1 10
25 0
end_mutex_group
begin_mutex_group
bw
2
1 10
27 0
end_mutex_group
begin_mutex_group
bw
2
1 10
29 0
end_mutex_group
begin_mutex_group
bw
2
1 10
31 0
end_mutex_group
begin_mutex_group
bw
2
1 10
33 0
end_mutex_group
begin_mutex_group
bw
2
1 10
35 0
end_mutex_group
begin_mutex_group
bw
2
1 10
37 0
end_mutex_group
begin_mutex_group
bw
2
1 10
39 0
end_mutex_group
begin_mutex_group
bw
2
1 10
41 0
end_mutex_group
begin_mutex_group
bw
2
1 10
43 0
end_mutex_group
begin_mutex_group
bw
2
1 10
45 0
end_mutex_group
begin_mutex_group
bw
2
1 10
47 0
end_mutex_group
begin_mutex_group
bw
2
1 10
49 0
end_mutex_group
begin_mutex_group
bw
2
1 10
51 0
end_mutex_group
begin_mutex_group
bw
2
1 10
53 0
end_mutex_group
begin_mutex_group
bw
2
1 10
55 0
end_mutex_group
begin_mutex_group
bw
2
1 10
57 0
end_mutex_group
begin_mutex_group
bw
2
1 10
59 0
end_mutex_group
begin_mutex_group
bw
2
1 10
61 0
end_mutex_group
begin_mutex_group
bw
2
1 10
63 0
end_mutex_group
begin_mutex_group
bw
2
1 10
65 0
end_mutex_group
begin_mutex_group
bw
2
1 10
67 0
end_mutex_group
begin_mutex_group
bw
2
1 10
69 0
end_mutex_group
begin_mutex_group
bw
2
1 10
71 0
end_mutex_group
begin_mutex_group
bw
2
1 10
73 0
end_mutex_group
begin_mutex_group
bw
2
1 10
75 0
end_mutex_group
begin_mutex_group
bw
2
1 10
77 0
end_mutex_group
begin_mutex_group
bw
2
1 10
79 0
end_mutex_group
begin_mutex_group
bw
2
1 10
81 0
end_mutex_group
begin_mutex_group
bw
2
1 10
83 0
end_mutex_group
begin_mutex_group
bw
2
1 10
85 0
end_mutex_group
begin_mutex_group
bw
2
1 10
87 0
end_mutex_group
begin_mutex_group
bw
2
1 10
89 0
end_mutex_group
begin_mutex_group
bw
2
1 10
91 0
end_mutex_group
begin_mutex_group
bw
2
1 10
93 0
end_mutex_group
begin_mutex_group
bw
2
1 10
95 0
end_mutex_group
begin_mutex_group
bw
2
1 10
97 0
end_mutex_group
begin_mutex_group
bw
2
1 10
99 0
end_mutex_group
begin_mutex_group
bw
2
1 10
101 0
end_mutex_group
begin_mutex_group
bw
2
1 10
103 0
end_mutex_group
begin_mutex_group
bw
2
1 10
105 0
end_mutex_group
begin_mutex_group
bw
2
1 10
107 0
end_mutex_group
begin_mutex_group
bw
2
1 10
109 0
end_mutex_group
begin_mutex_group
bw
2
1 10
111 0
end_mutex_group
begin_mutex_group
bw
2
1 10
113 0
end_mutex_group
begin_mutex_group
bw
2
1 10
115 0
end_mutex_group
begin_mutex_group
bw
2
1 10
117 0
end_mutex_group
begin_mutex_group
bw
2
1 10
119 0
end_mutex_group
begin_mutex_group
bw
2
1 10
121 0
end_mutex_group
begin_mutex_group
bw
2
1 10
123 0
end_mutex_group
begin_mutex_group
bw
2
1 10
125 0
end_mutex_group
begin_mutex_group
bw
2
1 10
127 0
end_mutex_group
begin_mutex_group
bw
2
1 10
129 0
end_mutex_group
begin_mutex_group
bw
2
1 10
131 0
end_mutex_group
begin_mutex_group
bw
2
1 10
133 0
end_mutex_group
begin_mutex_group
bw
2
1 10
135 0
end_mutex_group
begin_mutex_group
bw
2
1 10
137 0
end_mutex_group
begin_mutex_group
bw
2
1 10
139 0
end_mutex_group
begin_mutex_group
bw
2
1 10
141 0
end_mutex_group
begin_mutex_group
bw
2
1 10
143 0
end_mutex_group
begin_mutex_group
bw
2
1 10
145 0
end_mutex_group
begin_mutex_group
bw
2
1 10
147 0
end_mutex_group
begin_mutex_group
bw
2
1 10
149 0
end_mutex_group
begin_mutex_group
bw
2
1 10
151 0
end_mutex_group
begin_mutex_group
bw
2
1 10
153 0
end_mutex_group
begin_mutex_group
bw
2
1 10
155 0
end_mutex_group
begin_mutex_group
bw
2
1 10
157 0
end_mutex_group
begin_mutex_group
bw
2
1 10
159 0
end_mutex_group
begin_mutex_group
bw
2
1 10
161 0
end_mutex_group
begin_mutex_group
bw
2
1 10
163 0
end_mutex_group
begin_mutex_group
bw
2
1 10
165 0
end_mutex_group
begin_mutex_group
bw
2
1 10
167 0
end_mutex_group
begin_mutex_group
bw
2
1 10
169 0
end_mutex_group
begin_mutex_group
bw
2
1 10
171 0
end_mutex_group
begin_mutex_group
bw
2
1 10
173 0
end_mutex_group
begin_mutex_group
bw
2
1 10
175 0
end_mutex_group
begin_mutex_group
bw
2
1 10
177 0
end_mutex_group
begin_mutex_group
bw
2
1 10
179 0
end_mutex_group
begin_mutex_group
bw
2
1 10
181 0
end_mutex_group
begin_mutex_group
bw
2
1 10
183 0
end_mutex_group
begin_mutex_group
bw
2
1 10
185 0
end_mutex_group
begin_mutex_group
bw
2
1 10
187 0
end_mutex_group
begin_mutex_group
bw
2
1 10
189 0
end_mutex_group
begin_mutex_group
bw
2
1 10
191 0
end_mutex_group
begin_mutex_group
bw
2
1 10
193 0
end_mutex_group
begin_mutex_group
bw
2
1 10
195 0
end_mutex_group
begin_mutex_group
bw
2
1 10
197 0
end_mutex_group
begin_mutex_group
bw
2
1 10
199 0
end_mutex_group
begin_mutex_group
bw
2
1 10
201 0
end_mutex_group
begin_mutex_group
bw
2
1 10
203 0
end_mutex_group
begin_mutex_group
bw
2
1 10
205 0
end_mutex_group
begin_mutex_group
bw
2
1 10
207 0
end_mutex_group
begin_mutex_group
bw
2
1 10
209 0
end_mutex_group
begin_mutex_group
bw
2
1 10
211 0
end_mutex_group
begin_mutex_group
bw
2
1 10
213 0
end_mutex_group
begin_mutex_group
bw
2
1 10
215 0
end_mutex_group
begin_mutex_group
bw
2
1 10
217 0
end_mutex_group
begin_mutex_group
bw
2
1 10
219 0
end_mutex_group
begin_mutex_group
bw
2
1 10
221 0
end_mutex_group
begin_mutex_group
bw
2
1 10
223 0
end_mutex_group
begin_mutex_group
bw
2
1 10
225 0
end_mutex_group
begin_mutex_group
bw
2
1 10
227 0
end_mutex_group
begin_mutex_group
bw
2
1 10
229 0
end_mutex_group
begin_mutex_group
bw
2
1 10
231 0
end_mutex_group
begin_mutex_group
bw
2
1 10
233 0
end_mutex_group
begin_mutex_group
bw
2
1 10
235 0
end_mutex_group
begin_mutex_group
bw
2
1 10
237 0
end_mutex_group
begin_mutex_group
bw
2
1 10
239 0
end_mutex_group
begin_mutex_group
bw
2
1 10
241 0
end_mutex_group
begin_mutex_group
bw
2
1 10
243 0
end_mutex_group
begin_mutex_group
bw
2
1 10
245 0
end_mutex_group
begin_mutex_group
bw
2
1 10
247 0
end_mutex_group
begin_mutex_group
bw
2
1 10
249 0
end_mutex_group
begin_mutex_group
bw
2
1 10
251 0
end_mutex_group
begin_mutex_group
bw
2
1 10
253 0
end_mutex_group
begin_mutex_group
bw
2
1 10
255 0
end_mutex_group
begin_mutex_group
bw
2
1 10
257 0
end_mutex_group
begin_mutex_group
bw
2
1 10
259 0
end_mutex_group
begin_mutex_group
bw
2
1 11
3 0
end_mutex_group
begin_mutex_group
bw
2
1 11
5 0
end_mutex_group
begin_mutex_group
bw
2
1 11
7 0
end_mutex_group
begin_mutex_group
bw
2
1 11
9 0
end_mutex_group
begin_mutex_group
bw
2
1 11
11 0
end_mutex_group
begin_mutex_group
bw
2
1 11
13 0
end_mutex_group
begin_mutex_group
bw
2
1 11
15 0
end_mutex_group
begin_mutex_group
bw
2
1 11
17 0
end_mutex_group
begin_mutex_group
bw
2
1 11
19 0
end_mutex_group
begin_mutex_group
bw
2
1 11
21 0
end_mutex_group
begin_mutex_group
bw
2
1 11
23 0
end_mutex_group
begin_mutex_group
bw
2
1 11
25 0
end_mutex_group
begin_mutex_group
bw
2
1 11
27 0
end_mutex_group
begin_mutex_group
bw
2
1 11
29 0
end_mutex_group
begin_mutex_group
bw
2
1 11
31 0
end_mutex_group
begin_mutex_group
bw
2
1 11
33 0
end_mutex_group
begin_mutex_group
bw
2
1 11
35 0
end_mutex_group
begin_mutex_group
bw
2
1 11
37 0
end_mutex_group
begin_mutex_group
bw
2
1 11
39 0
end_mutex_group
begin_mutex_group
bw
2
1 11
41 0
end_mutex_group
begin_mutex_group
bw
2
1 11
43 0
end_mutex_group
begin_mutex_group
bw
2
1 11
45 0
end_mutex_group
begin_mutex_group
bw
2
1 11
47 0
end_mutex_group
begin_mutex_group
bw
2
1 11
49 0
end_mutex_group
begin_mutex_group
bw
2
1 11
51 0
end_mutex_group
begin_mutex_group
bw
2
1 11
53 0
end_mutex_group
begin_mutex_group
bw
2
1 11
55 0
end_mutex_group
begin_mutex_group
bw
2
1 11
57 0
end_mutex_group
begin_mutex_group
bw
2
1 11
59 0
end_mutex_group
begin_mutex_group
bw
2
1 11
61 0
end_mutex_group
begin_mutex_group
bw
2
1 11
63 0
end_mutex_group
begin_mutex_group
bw
2
1 11
65 0
end_mutex_group
begin_mutex_group
bw
2
1 11
67 0
end_mutex_group
begin_mutex_group
bw
2
1 11
69 0
end_mutex_group
begin_mutex_group
bw
2
1 11
71 0
end_mutex_group
begin_mutex_group
bw
2
1 11
73 0
end_mutex_group
begin_mutex_group
bw
2
1 11
75 0
end_mutex_group
begin_mutex_group
bw
2
1 11
77 0
end_mutex_group
begin_mutex_group
bw
2
1 11
79 0
end_mutex_group
begin_mutex_group
bw
2
1 11
81 0
end_mutex_group
begin_mutex_group
bw
2
1 11
83 0
end_mutex_group
begin_mutex_group
bw
2
1 11
85 0
end_mutex_group
begin_mutex_group
bw
2
1 11
87 0
end_mutex_group
begin_mutex_group
bw
2
1 11
89 0
end_mutex_group
begin_mutex_group
bw
2
1 11
91 0
end_mutex_group
begin_mutex_group
bw
2
1 11
93 0
end_mutex_group
begin_mutex_group
bw
2
1 11
95 0
end_mutex_group
begin_mutex_group
bw
2
1 11
97 0
end_mutex_group
begin_mutex_group
bw
2
1 11
99 0
end_mutex_group
begin_mutex_group
bw
2
1 11
101 0
end_mutex_group
begin_mutex_group
bw
2
1 11
103 0
end_mutex_group
begin_mutex_group
bw
2
1 11
105 0
end_mutex_group
begin_mutex_group
bw
2
1 11
107 0
end_mutex_group
begin_mutex_group
bw
2
1 11
109 0
end_mutex_group
begin_mutex_group
bw
2
1 11
111 0
end_mutex_group
begin_mutex_group
bw
2
1 11
113 0
end_mutex_group
begin_mutex_group
bw
2
1 11
115 0
end_mutex_group
begin_mutex_group
bw
2
1 11
117 0
end_mutex_group
begin_mutex_group
bw
2
1 11
119 0
end_mutex_group
begin_mutex_group
bw
2
1 11
121 0
end_mutex_group
begin_mutex_group
bw
2
1 11
123 0
end_mutex_group
begin_mutex_group
bw
2
1 11
125 0
end_mutex_group
begin_mutex_group
bw
2
1 11
127 0
end_mutex_group
begin_mutex_group
bw
2
1 11
129 0
end_mutex_group
begin_mutex_group
bw
2
1 11
131 0
end_mutex_group
begin_mutex_group
bw
2
1 11
133 0
end_mutex_group
begin_mutex_group
bw
2
1 11
135 0
end_mutex_group
begin_mutex_group
bw
2
1 11
137 0
end_mutex_group
begin_mutex_group
bw
2
1 11
139 0
end_mutex_group
begin_mutex_group
bw
2
1 11
141 0
end_mutex_group
begin_mutex_group
bw
2
1 11
143 0
end_mutex_group
begin_mutex_group
bw
2
1 11
145 0
end_mutex_group
begin_mutex_group
bw
2
1 11
147 0
end_mutex_group
begin_mutex_group
bw
2
1 11
149 0
end_mutex_group
begin_mutex_group
bw
2
1 11
151 0
end_mutex_group
begin_mutex_group
bw
2
1 11
153 0
end_mutex_group
begin_mutex_group
bw
2
1 11
155 0
end_mutex_group
begin_mutex_group
bw
2
1 11
157 0
end_mutex_group
begin_mutex_group
bw
2
1 11
159 0
end_mutex_group
begin_mutex_group
bw
2
1 11
161 0
end_mutex_group
begin_mutex_group
bw
2
1 11
163 0
end_mutex_group
begin_mutex_group
bw
2
1 11
165 0
end_mutex_group
begin_mutex_group
bw
2
1 11
167 0
end_mutex_group
begin_mutex_group
bw
2
1 11
169 0
end_mutex_group
begin_mutex_group
bw
2
1 11
171 0
end_mutex_group
begin_mutex_group
bw
2
1 11
173 0
end_mutex_group
begin_mutex_group
bw
2
1 11
175 0
end_mutex_group
begin_mutex_group
bw
2
1 11
177 0
end_mutex_group
begin_mutex_group
bw
2
1 11
179 0
end_mutex_group
begin_mutex_group
bw
2
1 11
181 0
end_mutex_group
begin_mutex_group
bw
2
1 11
183 0
end_mutex_group
begin_mutex_group
bw
2
1 11
185 0
end_mutex_group
begin_mutex_group
bw
2
1 11
187 0
end_mutex_group
begin_mutex_group
bw
2
1 11
189 0
end_mutex_group
begin_mutex_group
bw
2
1 11
191 0
end_mutex_group
begin_mutex_group
bw
2
1 11
193 0
end_mutex_group
begin_mutex_group
bw
2
1 11
195 0
end_mutex_group
begin_mutex_group
bw
2
1 11
197 0
end_mutex_group
begin_mutex_group
bw
2
1 11
199 0
end_mutex_group
begin_mutex_group
bw
2
1 11
201 0
end_mutex_group
begin_mutex_group
bw
2
1 11
203 0
end_mutex_group
begin_mutex_group
bw
2
1 11
205 0
end_mutex_group
begin_mutex_group
bw
2
1 11
207 0
end_mutex_group
begin_mutex_group
bw
2
1 11
209 0
end_mutex_group
begin_mutex_group
bw
2
1 11
211 0
end_mutex_group
begin_mutex_group
bw
2
1 11
213 0
end_mutex_group
begin_mutex_group
bw
2
1 11
215 0
end_mutex_group
begin_mutex_group
bw
2
1 11
217 0
end_mutex_group
begin_mutex_group
bw
2
1 11
219 0
end_mutex_group
begin_mutex_group
bw
2
1 11
221 0
end_mutex_group
begin_mutex_group
bw
2
1 11
223 0
end_mutex_group
begin_mutex_group
bw
2
1 11
225 0
end_mutex_group
begin_mutex_group
bw
2
1 11
227 0
end_mutex_group
begin_mutex_group
bw
2
1 11
229 0
end_mutex_group
begin_mutex_group
bw
2
1 11
231 0
end_mutex_group
begin_mutex_group
bw
2
1 11
233 0
end_mutex_group
begin_mutex_group
bw
2
1 11
235 0
end_mutex_group
begin_mutex_group
bw
2
1 11
237 0
end_mutex_group
begin_mutex_group
bw
2
1 11
239 0
end_mutex_group
begin_mutex_group
bw
2
1 11
241 0
end_mutex_group
begin_mutex_group
bw
2
1 11
243 0
end_mutex_group
begin_mutex_group
bw
2
1 11
245 0
end_mutex_group
begin_mutex_group
bw
2
1 11
247 0
end_mutex_group
begin_mutex_group
bw
2
1 11
249 0
end_mutex_group
begin_mutex_group
bw
2
1 11
251 0
end_mutex_group
begin_mutex_group
bw
2
1 11
253 0
end_mutex_group
begin_mutex_group
bw
2
1 11
255 0
end_mutex_group
begin_mutex_group
bw
2
1 11
257 0
end_mutex_group
begin_mutex_group
bw
2
1 11
259 0
end_mutex_group
begin_mutex_group
bw
2
1 12
3 0
end_mutex_group
begin_mutex_group
bw
2
1 12
5 0
end_mutex_group
begin_mutex_group
bw
2
1 12
7 0
end_mutex_group
begin_mutex_group
bw
2
1 12
9 0
end_mutex_group
begin_mutex_group
bw
2
1 12
11 0
end_mutex_group
begin_mutex_group
bw
2
1 12
13 0
end_mutex_group
begin_mutex_group
bw
2
1 12
15 0
end_mutex_group
begin_mutex_group
bw
2
1 12
17 0
end_mutex_group
begin_mutex_group
bw
2
1 12
19 0
end_mutex_group
begin_mutex_group
bw
2
1 12
21 0
end_mutex_group
begin_mutex_group
bw
2
1 12
23 0
end_mutex_group
begin_mutex_group
bw
2
1 12
25 0
end_mutex_group
begin_mutex_group
bw
2
1 12
27 0
end_mutex_group
begin_mutex_group
bw
2
1 12
29 0
end_mutex_group
begin_mutex_group
bw
2
1 12
31 0
end_mutex_group
begin_mutex_group
bw
2
1 12
33 0
end_mutex_group
begin_mutex_group
bw
2
1 12
35 0
end_mutex_group
begin_mutex_group
bw
2
1 12
37 0
end_mutex_group
begin_mutex_group
bw
2
1 12
39 0
end_mutex_group
begin_mutex_group
bw
2
1 12
41 0
end_mutex_group
begin_mutex_group
bw
2
1 12
43 0
end_mutex_group
begin_mutex_group
bw
2
1 12
45 0
end_mutex_group
begin_mutex_group
bw
2
1 12
47 0
end_mutex_group
begin_mutex_group
bw
2
1 12
49 0
end_mutex_group
begin_mutex_group
bw
2
1 12
51 0
end_mutex_group
begin_mutex_group
bw
2
1 12
53 0
end_mutex_group
begin_mutex_group
bw
2
1 12
55 0
end_mutex_group
begin_mutex_group
bw
2
1 12
57 0
end_mutex_group
begin_mutex_group
bw
2
1 12
59 0
end_mutex_group
begin_mutex_group
bw
2
1 12
61 0
end_mutex_group
begin_mutex_group
bw
2
1 12
63 0
end_mutex_group
begin_mutex_group
bw
2
1 12
65 0
end_mutex_group
begin_mutex_group
bw
2
1 12
67 0
end_mutex_group
begin_mutex_group
bw
2
1 12
69 0
end_mutex_group
begin_mutex_group
bw
2
1 12
71 0
end_mutex_group
begin_mutex_group
bw
2
1 12
73 0
end_mutex_group
begin_mutex_group
bw
2
1 12
75 0
end_mutex_group
begin_mutex_group
bw
2
1 12
77 0
end_mutex_group
begin_mutex_group
bw
2
1 12
79 0
end_mutex_group
begin_mutex_group
bw
2
1 12
81 0
end_mutex_group
begin_mutex_group
bw
2
1 12
83 0
end_mutex_group
begin_mutex_group
bw
2
1 12
85 0
end_mutex_group
begin_mutex_group
bw
2
1 12
87 0
end_mutex_group
begin_mutex_group
bw
2
1 12
89 0
end_mutex_group
begin_mutex_group
bw
2
1 12
91 0
end_mutex_group
begin_mutex_group
bw
2
1 12
93 0
end_mutex_group
begin_mutex_group
bw
2
1 12
95 0
end_mutex_group
begin_mutex_group
bw
2
1 12
97 0
end_mutex_group
begin_mutex_group
bw
2
1 12
99 0
end_mutex_group
begin_mutex_group
bw
2
1 12
101 0
end_mutex_group
begin_mutex_group
bw
2
1 12
103 0
end_mutex_group
begin_mutex_group
bw
2
1 12
105 0
end_mutex_group
begin_mutex_group
bw
2
1 12
107 0
end_mutex_group
begin_mutex_group
bw
2
1 12
109 0
end_mutex_group
begin_mutex_group
bw
2
1 12
111 0
end_mutex_group
begin_mutex_group
bw
2
1 12
113 0
end_mutex_group
begin_mutex_group
bw
2
1 12
115 0
end_mutex_group
begin_mutex_group
bw
2
1 12
117 0
end_mutex_group
begin_mutex_group
bw
2
1 12
119 0
end_mutex_group
begin_mutex_group
bw
2
1 12
121 0
end_mutex_group
begin_mutex_group
bw
2
1 12
123 0
end_mutex_group
begin_mutex_group
bw
2
1 12
125 0
end_mutex_group
begin_mutex_group
bw
2
1 12
127 0
end_mutex_group
begin_mutex_group
bw
2
1 12
129 0
end_mutex_group
begin_mutex_group
bw
2
1 12
131 0
end_mutex_group
begin_mutex_group
bw
2
1 12
133 0
end_mutex_group
begin_mutex_group
bw
2
1 12
135 0
end_mutex_group
begin_mutex_group
bw
2
1 12
137 0
end_mutex_group
begin_mutex_group
bw
2
1 12
139 0
end_mutex_group
begin_mutex_group
bw
2
1 12
141 0
end_mutex_group
begin_mutex_group
bw
2
1 12
143 0
end_mutex_group
begin_mutex_group
bw
2
1 12
145 0
end_mutex_group
begin_mutex_group
bw
2
1 12
147 0
end_mutex_group
begin_mutex_group
bw
2
1 12
149 0
end_mutex_group
begin_mutex_group
bw
2
1 12
151 0
end_mutex_group
begin_mutex_group
bw
2
1 12
153 0
end_mutex_group
begin_mutex_group
bw
2
1 12
155 0
end_mutex_group
begin_mutex_group
bw
2
1 12
157 0
end_mutex_group
begin_mutex_group
bw
2
1 12
159 0
end_mutex_group
begin_mutex_group
bw
2
1 12
161 0
end_mutex_group
begin_mutex_group
bw
2
1 12
163 0
end_mutex_group
begin_mutex_group
bw
2
1 12
165 0
end_mutex_group
begin_mutex_group
bw
2
1 12
167 0
end_mutex_group
begin_mutex_group
bw
2
1 12
169 0
end_mutex_group
begin_mutex_group
bw
2
1 12
171 0
end_mutex_group
begin_mutex_group
bw
2
1 12
173 0
end_mutex_group
begin_mutex_group
bw
2
1 12
175 0
end_mutex_group
begin_mutex_group
bw
2
1 12
177 0
end_mutex_group
begin_mutex_group
bw
2
1 12
179 0
end_mutex_group
begin_mutex_group
bw
2
1 12
181 0
end_mutex_group
begin_mutex_group
bw
2
1 12
183 0
end_mutex_group
begin_mutex_group
bw
2
1 12
185 0
end_mutex_group
begin_mutex_group
bw
2
1 12
187 0
end_mutex_group
begin_mutex_group
bw
2
1 12
189 0
end_mutex_group
begin_mutex_group
bw
2
1 12
191 0
end_mutex_group
begin_mutex_group
bw
2
1 12
193 0
end_mutex_group
begin_mutex_group
bw
2
1 12
195 0
end_mutex_group
begin_mutex_group
bw
2
1 12
197 0
end_mutex_group
begin_mutex_group
bw
2
1 12
199 0
end_mutex_group
begin_mutex_group
bw
2
1 12
201 0
end_mutex_group
begin_mutex_group
bw
2
1 12
203 0
end_mutex_group
begin_mutex_group
bw
2
1 12
205 0
end_mutex_group
begin_mutex_group
bw
2
1 12
207 0
end_mutex_group
begin_mutex_group
bw
2
1 12
209 0
end_mutex_group
begin_mutex_group
bw
2
1 12
211 0
end_mutex_group
begin_mutex_group
bw
2
1 12
213 0
end_mutex_group
begin_mutex_group
bw
2
1 12
215 0
end_mutex_group
begin_mutex_group
bw
2
1 12
217 0
end_mutex_group
begin_mutex_group
bw
2
1 12
219 0
end_mutex_group
begin_mutex_group
bw
2
1 12
221 0
end_mutex_group
begin_mutex_group
bw
2
1 12
223 0
end_mutex_group
begin_mutex_group
bw
2
1 12
225 0
end_mutex_group
begin_mutex_group
bw
2
1 12
227 0
end_mutex_group
begin_mutex_group
bw
2
1 12
229 0
end_mutex_group
begin_mutex_group
bw
2
1 12
231 0
end_mutex_group
begin_mutex_group
bw
2
1 12
233 0
end_mutex_group
begin_mutex_group
bw
2
1 12
235 0
end_mutex_group
begin_mutex_group
bw
2
1 12
237 0
end_mutex_group
begin_mutex_group
bw
2
1 12
239 0
end_mutex_group
begin_mutex_group
bw
2
1 12
241 0
end_mutex_group
begin_mutex_group
bw
2
1 12
243 0
end_mutex_group
begin_mutex_group
bw
2
1 12
245 0
end_mutex_group
begin_mutex_group
bw
2
1 12
247 0
end_mutex_group
begin_mutex_group
bw
2
1 12
249 0
end_mutex_group
begin_mutex_group
bw
2
1 12
251 0
end_mutex_group
begin_mutex_group
bw
2
1 12
253 0
end_mutex_group
begin_mutex_group
bw
2
1 12
255 0
end_mutex_group
begin_mutex_group
bw
2
1 12
257 0
end_mutex_group
begin_mutex_group
bw
2
1 12
259 0
end_mutex_group
begin_mutex_group
bw
2
1 13
3 0
end_mutex_group
begin_mutex_group
bw
2
1 13
5 0
end_mutex_group
begin_mutex_group
bw
2
1 13
7 0
end_mutex_group
begin_mutex_group
bw
2
1 13
9 0
end_mutex_group
begin_mutex_group
bw
2
1 13
11 0
end_mutex_group
begin_mutex_group
bw
2
1 13
13 0
end_mutex_group
begin_mutex_group
bw
2
1 13
15 0
end_mutex_group
begin_mutex_group
bw
2
1 13
17 0
end_mutex_group
begin_mutex_group
bw
2
1 13
19 0
end_mutex_group
begin_mutex_group
bw
2
1 13
21 0
end_mutex_group
begin_mutex_group
bw
2
1 13
23 0
end_mutex_group
begin_mutex_group
bw
2
1 13
25 0
end_mutex_group
begin_mutex_group
bw
2
1 13
27 0
end_mutex_group
begin_mutex_group
bw
2
1 13
29 0
end_mutex_group
begin_mutex_group
bw
2
1 13
31 0
end_mutex_group
begin_mutex_group
bw
2
1 13
33 0
end_mutex_group
begin_mutex_group
bw
2
1 13
35 0
end_mutex_group
begin_mutex_group
bw
2
1 13
37 0
end_mutex_group
begin_mutex_group
bw
2
1 13
39 0
end_mutex_group
begin_mutex_group
bw
2
1 13
41 0
end_mutex_group
begin_mutex_group
bw
2
1 13
43 0
end_mutex_group
begin_mutex_group
bw
2
1 13
45 0
end_mutex_group
begin_mutex_group
bw
2
1 13
47 0
end_mutex_group
begin_mutex_group
bw
2
1 13
49 0
end_mutex_group
begin_mutex_group
bw
2
1 13
51 0
end_mutex_group
begin_mutex_group
bw
2
1 13
53 0
end_mutex_group
begin_mutex_group
bw
2
1 13
55 0
end_mutex_group
begin_mutex_group
bw
2
1 13
57 0
end_mutex_group
begin_mutex_group
bw
2
1 13
59 0
end_mutex_group
begin_mutex_group
bw
2
1 13
61 0
end_mutex_group
begin_mutex_group
bw
2
1 13
63 0
end_mutex_group
begin_mutex_group
bw
2
1 13
65 0
end_mutex_group
begin_mutex_group
bw
2
1 13
67 0
end_mutex_group
begin_mutex_group
bw
2
1 13
69 0
end_mutex_group
begin_mutex_group
bw
2
1 13
71 0
end_mutex_group
begin_mutex_group
bw
2
1 13
73 0
end_mutex_group
begin_mutex_group
bw
2
1 13
75 0
end_mutex_group
begin_mutex_group
bw
2
1 13
77 0
end_mutex_group
begin_mutex_group
bw
2
1 13
79 0
end_mutex_group
begin_mutex_group
bw
2
1 13
81 0
end_mutex_group
begin_mutex_group
bw
2
1 13
83 0
end_mutex_group
begin_mutex_group
bw
2
1 13
85 0
end_mutex_group
begin_mutex_group
bw
2
1 13
87 0
end_mutex_group
begin_mutex_group
bw
2
1 13
89 0
end_mutex_group
begin_mutex_group
bw
2
1 13
91 0
end_mutex_group
begin_mutex_group
bw
2
1 13
93 0
end_mutex_group
begin_mutex_group
bw
2
1 13
95 0
end_mutex_group
begin_mutex_group
bw
2
1 13
97 0
end_mutex_group
begin_mutex_group
bw
2
1 13
99 0
end_mutex_group
begin_mutex_group
bw
2
1 13
101 0
end_mutex_group
begin_mutex_group
bw
2
1 13
103 0
end_mutex_group
begin_mutex_group
bw
2
1 13
105 0
end_mutex_group
begin_mutex_group
bw
2
1 13
107 0
end_mutex_group
begin_mutex_group
bw
2
1 13
109 0
end_mutex_group
begin_mutex_group
bw
2
1 13
111 0
end_mutex_group
begin_mutex_group
bw
2
1 13
113 0
end_mutex_group
begin_mutex_group
bw
2
1 13
115 0
end_mutex_group
begin_mutex_group
bw
2
1 13
117 0
end_mutex_group
begin_mutex_group
bw
2
1 13
119 0
end_mutex_group
begin_mutex_group
bw
2
1 13
121 0
end_mutex_group
begin_mutex_group
bw
2
1 13
123 0
end_mutex_group
begin_mutex_group
bw
2
1 13
125 0
end_mutex_group
begin_mutex_group
bw
2
1 13
127 0
end_mutex_group
begin_mutex_group
bw
2
1 13
129 0
end_mutex_group
begin_mutex_group
bw
2
1 13
131 0
end_mutex_group
begin_mutex_group
bw
2
1 13
133 0
end_mutex_group
begin_mutex_group
bw
2
1 13
135 0
end_mutex_group
begin_mutex_group
bw
2
1 13
137 0
end_mutex_group
begin_mutex_group
bw
2
1 13
139 0
end_mutex_group
begin_mutex_group
bw
2
1 13
141 0
end_mutex_group
begin_mutex_group
bw
2
1 13
143 0
end_mutex_group
begin_mutex_group
bw
2
1 13
145 0
end_mutex_group
begin_mutex_group
bw
2
1 13
147 0
end_mutex_group
begin_mutex_group
bw
2
1 13
149 0
end_mutex_group
begin_mutex_group
bw
2
1 13
151 0
end_mutex_group
begin_mutex_group
bw
2
1 13
153 0
end_mutex_group
begin_mutex_group
bw
2
1 13
155 0
end_mutex_group
begin_mutex_group
bw
2
1 13
157 0
end_mutex_group
begin_mutex_group
bw
2
1 13
159 0
end_mutex_group
begin_mutex_group
bw
2
1 13
161 0
end_mutex_group
begin_mutex_group
bw
2
1 13
163 0
end_mutex_group
begin_mutex_group
bw
2
1 13
165 0
end_mutex_group
begin_mutex_group
bw
2
1 13
167 0
end_mutex_group
begin_mutex_group
bw
2
1 13
169 0
end_mutex_group
begin_mutex_group
bw
2
1 13
171 0
end_mutex_group
begin_mutex_group
bw
2
1 13
173 0
end_mutex_group
begin_mutex_group
bw
2
1 13
175 0
end_mutex_group
begin_mutex_group
bw
2
1 13
177 0
end_mutex_group
begin_mutex_group
bw
2
1 13
179 0
end_mutex_group
begin_mutex_group
bw
2
1 13
181 0
end_mutex_group
begin_mutex_group
bw
2
1 13
183 0
end_mutex_group
begin_mutex_group
bw
2
1 13
185 0
end_mutex_group
begin_mutex_group
bw
2
1 13
187 0
end_mutex_group
begin_mutex_group
bw
2
1 13
189 0
end_mutex_group
begin_mutex_group
bw
2
1 13
191 0
end_mutex_group
begin_mutex_group
bw
2
1 13
193 0
end_mutex_group
begin_mutex_group
bw
2
1 13
195 0
end_mutex_group
begin_mutex_group
bw
2
1 13
197 0
end_mutex_group
begin_mutex_group
bw
2
1 13
199 0
end_mutex_group
begin_mutex_group
bw
2
1 13
201 0
end_mutex_group
begin_mutex_group
bw
2
1 13
203 0
end_mutex_group
begin_mutex_group
bw
2
1 13
205 0
end_mutex_group
begin_mutex_group
bw
2
1 13
207 0
end_mutex_group
begin_mutex_group
bw
2
1 13
209 0
end_mutex_group
begin_mutex_group
bw
2
1 13
211 0
end_mutex_group
begin_mutex_group
bw
2
1 13
213 0
end_mutex_group
begin_mutex_group
bw
2
1 13
215 0
end_mutex_group
begin_mutex_group
bw
2
1 13
217 0
end_mutex_group
begin_mutex_group
bw
2
1 13
219 0
end_mutex_group
begin_mutex_group
bw
2
1 13
221 0
end_mutex_group
begin_mutex_group
bw
2
1 13
223 0
end_mutex_group
begin_mutex_group
bw
2
1 13
225 0
end_mutex_group
begin_mutex_group
bw
2
1 13
227 0
end_mutex_group
begin_mutex_group
bw
2
1 13
229 0
end_mutex_group
begin_mutex_group
bw
2
1 13
231 0
end_mutex_group
begin_mutex_group
bw
2
1 13
233 0
end_mutex_group
begin_mutex_group
bw
2
1 13
235 0
end_mutex_group
begin_mutex_group
bw
2
1 13
237 0
end_mutex_group
begin_mutex_group
bw
2
1 13
239 0
end_mutex_group
begin_mutex_group
bw
2
1 13
241 0
end_mutex_group
begin_mutex_group
bw
2
1 13
243 0
end_mutex_group
begin_mutex_group
bw
2
1 13
245 0
end_mutex_group
begin_mutex_group
bw
2
1 13
247 0
end_mutex_group
begin_mutex_group
bw
2
1 13
249 0
end_mutex_group
begin_mutex_group
bw
2
1 13
251 0
end_mutex_group
begin_mutex_group
bw
2
1 13
253 0
end_mutex_group
begin_mutex_group
bw
2
1 13
255 0
end_mutex_group
begin_mutex_group
bw
2
1 13
257 0
end_mutex_group
begin_mutex_group
bw
2
1 13
259 0
end_mutex_group
begin_mutex_group
bw
2
1 14
3 0
end_mutex_group
begin_mutex_group
bw
2
1 14
5 0
end_mutex_group
begin_mutex_group
bw
2
1 14
7 0
end_mutex_group
begin_mutex_group
bw
2
1 14
9 0
end_mutex_group
begin_mutex_group
bw
2
1 14
11 0
end_mutex_group
begin_mutex_group
bw
2
1 14
13 0
end_mutex_group
begin_mutex_group
bw
2
1 14
15 0
end_mutex_group
begin_mutex_group
bw
2
1 14
17 0
end_mutex_group
begin_mutex_group
bw
2
1 14
19 0
end_mutex_group
begin_mutex_group
bw
2
1 14
21 0
end_mutex_group
begin_mutex_group
bw
2
1 14
23 0
end_mutex_group
begin_mutex_group
bw
2
1 14
25 0
end_mutex_group
begin_mutex_group
bw
2
1 14
27 0
end_mutex_group
begin_mutex_group
bw
2
1 14
29 0
end_mutex_group
begin_mutex_group
bw
2
1 14
31 0
end_mutex_group
begin_mutex_group
bw
2
1 14
33 0
end_mutex_group
begin_mutex_group
bw
2
1 14
35 0
end_mutex_group
begin_mutex_group
bw
2
1 14
37 0
end_mutex_group
begin_mutex_group
bw
2
1 14
39 0
end_mutex_group
begin_mutex_group
bw
2
1 14
41 0
end_mutex_group
begin_mutex_group
bw
2
1 14
43 0
end_mutex_group
begin_mutex_group
bw
2
1 14
45 0
end_mutex_group
begin_mutex_group
bw
2
1 14
47 0
end_mutex_group
begin_mutex_group
bw
2
1 14
49 0
end_mutex_group
begin_mutex_group
bw
2
1 14
51 0
end_mutex_group
begin_mutex_group
bw
2
1 14
53 0
end_mutex_group
begin_mutex_group
bw
2
1 14
55 0
end_mutex_group
begin_mutex_group
bw
2
1 14
57 0
end_mutex_group
begin_mutex_group
bw
2
1 14
59 0
end_mutex_group
begin_mutex_group
bw
2
1 14
61 0
end_mutex_group
begin_mutex_group
bw
2
1 14
63 0
end_mutex_group
begin_mutex_group
bw
2
1 14
65 0
end_mutex_group
begin_mutex_group
bw
2
1 14
67 0
end_mutex_group
begin_mutex_group
bw
2
1 14
69 0
end_mutex_group
begin_mutex_group
bw
2
1 14
71 0
end_mutex_group
begin_mutex_group
bw
2
1 14
73 0
end_mutex_group
begin_mutex_group
bw
2
1 14
75 0
end_mutex_group
begin_mutex_group
bw
2
1 14
77 0
end_mutex_group
begin_mutex_group
bw
2
1 14
79 0
end_mutex_group
begin_mutex_group
bw
2
1 14
81 0
end_mutex_group
begin_mutex_group
bw
2
1 14
83 0
end_mutex_group
begin_mutex_group
bw
2
1 14
85 0
end_mutex_group
begin_mutex_group
bw
2
1 14
87 0
end_mutex_group
begin_mutex_group
bw
2
1 14
89 0
end_mutex_group
begin_mutex_group
bw
2
1 14
91 0
end_mutex_group
begin_mutex_group
bw
2
1 14
93 0
end_mutex_group
begin_mutex_group
bw
2
1 14
95 0
end_mutex_group
begin_mutex_group
bw
2
1 14
97 0
end_mutex_group
begin_mutex_group
bw
2
1 14
99 0
end_mutex_group
begin_mutex_group
bw
2
1 14
101 0
end_mutex_group
begin_mutex_group
bw
2
1 14
103 0
end_mutex_group
begin_mutex_group
bw
2
1 14
105 0
end_mutex_group
begin_mutex_group
bw
2
1 14
107 0
end_mutex_group
begin_mutex_group
bw
2
1 14
109 0
end_mutex_group
begin_mutex_group
bw
2
1 14
111 0
end_mutex_group
begin_mutex_group
bw
2
1 14
113 0
end_mutex_group
begin_mutex_group
bw
2
1 14
115 0
end_mutex_group
begin_mutex_group
bw
2
1 14
117 0
end_mutex_group
begin_mutex_group
bw
2
1 14
119 0
end_mutex_group
begin_mutex_group
bw
2
1 14
121 0
end_mutex_group
begin_mutex_group
bw
2
1 14
123 0
end_mutex_group
begin_mutex_group
bw
2
1 14
125 0
end_mutex_group
begin_mutex_group
bw
2
1 14
127 0
end_mutex_group
begin_mutex_group
bw
2
1 14
129 0
end_mutex_group
begin_mutex_group
bw
2
1 14
131 0
end_mutex_group
begin_mutex_group
bw
2
1 14
133 0
end_mutex_group
begin_mutex_group
bw
2
1 14
135 0
end_mutex_group
begin_mutex_group
bw
2
1 14
137 0
end_mutex_group
begin_mutex_group
bw
2
1 14
139 0
end_mutex_group
begin_mutex_group
bw
2
1 14
141 0
end_mutex_group
begin_mutex_group
bw
2
1 14
143 0
end_mutex_group
begin_mutex_group
bw
2
1 14
145 0
end_mutex_group
begin_mutex_group
bw
2
1 14
147 0
end_mutex_group
begin_mutex_group
bw
2
1 14
149 0
end_mutex_group
begin_mutex_group
bw
2
1 14
151 0
end_mutex_group
begin_mutex_group
bw
2
1 14
153 0
end_mutex_group
begin_mutex_group
bw
2
1 14
155 0
end_mutex_group
begin_mutex_group
bw
2
1 14
157 0
end_mutex_group
begin_mutex_group
bw
2
1 14
159 0
end_mutex_group
begin_mutex_group
bw
2
1 14
161 0
end_mutex_group
begin_mutex_group
bw
2
1 14
163 0
end_mutex_group
begin_mutex_group
bw
2
1 14
165 0
end_mutex_group
begin_mutex_group
bw
2
1 14
167 0
end_mutex_group
begin_mutex_group
bw
2
1 14
169 0
end_mutex_group
begin_mutex_group
bw
2
1 14
171 0
end_mutex_group
begin_mutex_group
bw
2
1 14
173 0
end_mutex_group
begin_mutex_group
bw
2
1 14
175 0
end_mutex_group
begin_mutex_group
bw
2
1 14
177 0
end_mutex_group
begin_mutex_group
bw
2
1 14
179 0
end_mutex_group
begin_mutex_group
bw
2
1 14
181 0
end_mutex_group
begin_mutex_group
bw
2
1 14
183 0
end_mutex_group
begin_mutex_group
bw
2
1 14
185 0
end_mutex_group
begin_mutex_group
bw
2
1 14
187 0
end_mutex_group
begin_mutex_group
bw
2
1 14
189 0
end_mutex_group
begin_mutex_group
bw
2
1 14
191 0
end_mutex_group
begin_mutex_group
bw
2
1 14
193 0
end_mutex_group
begin_mutex_group
bw
2
1 14
195 0
end_mutex_group
begin_mutex_group
bw
2
1 14
197 0
end_mutex_group
begin_mutex_group
bw
2
1 14
199 0
end_mutex_group
begin_mutex_group
bw
2
1 14
201 0
end_mutex_group
begin_mutex_group
bw
2
1 14
203 0
end_mutex_group
begin_mutex_group
bw
2
1 14
205 0
end_mutex_group
begin_mutex_group
bw
2
1 14
207 0
end_mutex_group
begin_mutex_group
bw
2
1 14
209 0
end_mutex_group
begin_mutex_group
bw
2
1 14
211 0
end_mutex_group
begin_mutex_group
bw
2
1 14
213 0
end_mutex_group
begin_mutex_group
bw
2
1 14
215 0
end_mutex_group
begin_mutex_group
bw
2
1 14
217 0
end_mutex_group
begin_mutex_group
bw
2
1 14
219 0
end_mutex_group
begin_mutex_group
bw
2
1 14
221 0
end_mutex_group
begin_mutex_group
bw
2
1 14
223 0
end_mutex_group
begin_mutex_group
bw
2
1 14
225 0
end_mutex_group
begin_mutex_group
bw
2
1 14
227 0
end_mutex_group
begin_mutex_group
bw
2
1 14
229 0
end_mutex_group
begin_mutex_group
bw
2
1 14
231 0
end_mutex_group
begin_mutex_group
bw
2
1 14
233 0
end_mutex_group
begin_mutex_group
bw
2
1 14
235 0
end_mutex_group
begin_mutex_group
bw
2
1 14
237 0
end_mutex_group
begin_mutex_group
bw
2
1 14
239 0
end_mutex_group
begin_mutex_group
bw
2
1 14
241 0
end_mutex_group
begin_mutex_group
bw
2
1 14
243 0
end_mutex_group
begin_mutex_group
bw
2
1 14
245 0
end_mutex_group
begin_mutex_group
bw
2
1 14
247 0
end_mutex_group
begin_mutex_group
bw
2
1 14
249 0
end_mutex_group
begin_mutex_group
bw
2
1 14
251 0
end_mutex_group
begin_mutex_group
bw
2
1 14
253 0
end_mutex_group
begin_mutex_group
bw
2
1 14
255 0
end_mutex_group
begin_mutex_group
bw
2
1 14
257 0
end_mutex_group
begin_mutex_group
bw
2
1 14
259 0
end_mutex_group
begin_mutex_group
bw
2
1 15
3 0
end_mutex_group
begin_mutex_group
bw
2
1 15
5 0
end_mutex_group
begin_mutex_group
bw
2
1 15
7 0
end_mutex_group
begin_mutex_group
bw
2
1 15
9 0
end_mutex_group
begin_mutex_group
bw
2
1 15
11 0
end_mutex_group
begin_mutex_group
bw
2
1 15
13 0
end_mutex_group
begin_mutex_group
bw
2
1 15
15 0
end_mutex_group
begin_mutex_group
bw
2
1 15
17 0
end_mutex_group
begin_mutex_group
bw
2
1 15
19 0
end_mutex_group
begin_mutex_group
bw
2
1 15
21 0
end_mutex_group
begin_mutex_group
bw
2
1 15
23 0
end_mutex_group
begin_mutex_group
bw
2
1 15
25 0
end_mutex_group
begin_mutex_group
bw
2
1 15
27 0
end_mutex_group
begin_mutex_group
bw
2
1 15
29 0
end_mutex_group
begin_mutex_group
bw
2
1 15
31 0
end_mutex_group
begin_mutex_group
bw
2
1 15
33 0
end_mutex_group
begin_mutex_group
bw
2
1 15
35 0
end_mutex_group
begin_mutex_group
bw
2
1 15
37 0
end_mutex_group
begin_mutex_group
bw
2
1 15
39 0
end_mutex_group
begin_mutex_group
bw
2
1 15
41 0
end_mutex_group
begin_mutex_group
bw
2
1 15
43 0
end_mutex_group
begin_mutex_group
bw
2
1 15
45 0
end_mutex_group
begin_mutex_group
bw
2
1 15
47 0
end_mutex_group
begin_mutex_group
bw
2
1 15
49 0
end_mutex_group
begin_mutex_group
bw
2
1 15
51 0
end_mutex_group
begin_mutex_group
bw
2
1 15
53 0
end_mutex_group
begin_mutex_group
bw
2
1 15
55 0
end_mutex_group
begin_mutex_group
bw
2
1 15
57 0
end_mutex_group
begin_mutex_group
bw
2
1 15
59 0
end_mutex_group
begin_mutex_group
bw
2
1 15
61 0
end_mutex_group
begin_mutex_group
bw
2
1 15
63 0
end_mutex_group
begin_mutex_group
bw
2
1 15
65 0
end_mutex_group
begin_mutex_group
bw
2
1 15
67 0
end_mutex_group
begin_mutex_group
bw
2
1 15
69 0
end_mutex_group
begin_mutex_group
bw
2
1 15
71 0
end_mutex_group
begin_mutex_group
bw
2
1 15
73 0
end_mutex_group
begin_mutex_group
bw
2
1 15
75 0
end_mutex_group
begin_mutex_group
bw
2
1 15
77 0
end_mutex_group
begin_mutex_group
bw
2
1 15
79 0
end_mutex_group
begin_mutex_group
bw
2
1 15
81 0
end_mutex_group
begin_mutex_group
bw
2
1 15
83 0
end_mutex_group
begin_mutex_group
bw
2
1 15
85 0
end_mutex_group
begin_mutex_group
bw
2
1 15
87 0
end_mutex_group
begin_mutex_group
bw
2
1 15
89 0
end_mutex_group
begin_mutex_group
bw
2
1 15
91 0
end_mutex_group
begin_mutex_group
bw
2
1 15
93 0
end_mutex_group
begin_mutex_group
bw
2
1 15
95 0
end_mutex_group
begin_mutex_group
bw
2
1 15
97 0
end_mutex_group
begin_mutex_group
bw
2
1 15
99 0
end_mutex_group
begin_mutex_group
bw
2
1 15
101 0
end_mutex_group
begin_mutex_group
bw
2
1 15
103 0
end_mutex_group
begin_mutex_group
bw
2
1 15
105 0
end_mutex_group
begin_mutex_group
bw
2
1 15
107 0
end_mutex_group
begin_mutex_group
bw
2
1 15
109 0
end_mutex_group
begin_mutex_group
bw
2
1 15
111 0
end_mutex_group
begin_mutex_group
bw
2
1 15
113 0
end_mutex_group
begin_mutex_group
bw
2
1 15
115 0
end_mutex_group
begin_mutex_group
bw
2
1 15
117 0
end_mutex_group
begin_mutex_group
bw
2
1 15
119 0
end_mutex_group
begin_mutex_group
bw
2
1 15
121 0
end_mutex_group
begin_mutex_group
bw
2
1 15
123 0
end_mutex_group
begin_mutex_group
bw
2
1 15
125 0
end_mutex_group
begin_mutex_group
bw
2
1 15
127 0
end_mutex_group
begin_mutex_group
bw
2
1 15
129 0
end_mutex_group
begin_mutex_group
bw
2
1 15
131 0
end_mutex_group
begin_mutex_group
bw
2
1 15
133 0
end_mutex_group
begin_mutex_group
bw
2
1 15
135 0
end_mutex_group
begin_mutex_group
bw
2
1 15
137 0
end_mutex_group
begin_mutex_group
bw
2
1 15
139 0
end_mutex_group
begin_mutex_group
bw
2
1 15
141 0
end_mutex_group
begin_mutex_group
bw
2
1 15
143 0
end_mutex_group
begin_mutex_group
bw
2
1 15
145 0
end_mutex_group
begin_mutex_group
bw
2
1 15
147 0
end_mutex_group
begin_mutex_group
bw
2
1 15
149 0
end_mutex_group
begin_mutex_group
bw
2
1 15
151 0
end_mutex_group
begin_mutex_group
bw
2
1 15
153 0
end_mutex_group
begin_mutex_group
bw
2
1 15
155 0
end_mutex_group
begin_mutex_group
bw
2
1 15
157 0
end_mutex_group
begin_mutex_group
bw
2
1 15
159 0
end_mutex_group
begin_mutex_group
bw
2
1 15
161 0
end_mutex_group
begin_mutex_group
bw
2
1 15
163 0
end_mutex_group
begin_mutex_group
bw
2
1 15
165 0
end_mutex_group
begin_mutex_group
bw
2
1 15
167 0
end_mutex_group
begin_mutex_group
bw
2
1 15
169 0
end_mutex_group
begin_mutex_group
bw
2
1 15
171 0
end_mutex_group
begin_mutex_group
bw
2
1 15
173 0
end_mutex_group
begin_mutex_group
bw
2
1 15
175 0
end_mutex_group
begin_mutex_group
bw
2
1 15
177 0
end_mutex_group
begin_mutex_group
bw
2
1 15
179 0
end_mutex_group
begin_mutex_group
bw
2
1 15
181 0
end_mutex_group
begin_mutex_group
bw
2
1 15
183 0
end_mutex_group
begin_mutex_group
bw
2
1 15
185 0
end_mutex_group
begin_mutex_group
bw
2
1 15
187 0
end_mutex_group
begin_mutex_group
bw
2
1 15
189 0
end_mutex_group
begin_mutex_group
bw
2
1 15
191 0
end_mutex_group
begin_mutex_group
bw
2
1 15
193 0
end_mutex_group
begin_mutex_group
bw
2
1 15
195 0
end_mutex_group
begin_mutex_group
bw
2
1 15
197 0
end_mutex_group
begin_mutex_group
bw
2
1 15
199 0
end_mutex_group
begin_mutex_group
bw
2
1 15
201 0
end_mutex_group
begin_mutex_group
bw
2
1 15
203 0
end_mutex_group
begin_mutex_group
bw
2
1 15
205 0
end_mutex_group
begin_mutex_group
bw
2
1 15
207 0
end_mutex_group
begin_mutex_group
bw
2
1 15
209 0
end_mutex_group
begin_mutex_group
bw
2
1 15
211 0
end_mutex_group
begin_mutex_group
bw
2
1 15
213 0
end_mutex_group
begin_mutex_group
bw
2
1 15
215 0
end_mutex_group
begin_mutex_group
bw
2
1 15
217 0
end_mutex_group
begin_mutex_group
bw
2
1 15
219 0
end_mutex_group
begin_mutex_group
bw
2
1 15
221 0
end_mutex_group
begin_mutex_group
bw
2
1 15
223 0
end_mutex_group
begin_mutex_group
bw
2
1 15
225 0
end_mutex_group
begin_mutex_group
bw
2
1 15
227 0
end_mutex_group
begin_mutex_group
bw
2
1 15
229 0
end_mutex_group
begin_mutex_group
bw
2
1 15
231 0
end_mutex_group
begin_mutex_group
bw
2
1 15
233 0
end_mutex_group
begin_mutex_group
bw
2
1 15
235 0
end_mutex_group
begin_mutex_group
bw
2
1 15
237 0
end_mutex_group
begin_mutex_group
bw
2
1 15
239 0
end_mutex_group
begin_mutex_group
bw
2
1 15
241 0
end_mutex_group
begin_mutex_group
bw
2
1 15
243 0
end_mutex_group
begin_mutex_group
bw
2
1 15
245 0
end_mutex_group
begin_mutex_group
bw
2
1 15
247 0
end_mutex_group
begin_mutex_group
bw
2
1 15
249 0
end_mutex_group
begin_mutex_group
bw
2
1 15
251 0
end_mutex_group
begin_mutex_group
bw
2
1 15
253 0
end_mutex_group
begin_mutex_group
bw
2
1 15
255 0
end_mutex_group
begin_mutex_group
bw
2
1 15
257 0
end_mutex_group
begin_mutex_group
bw
2
1 15
259 0
end_mutex_group
begin_mutex_group
bw
2
1 16
3 0
end_mutex_group
begin_mutex_group
bw
2
1 16
5 0
end_mutex_group
begin_mutex_group
bw
2
1 16
7 0
end_mutex_group
begin_mutex_group
bw
2
1 16
9 0
end_mutex_group
begin_mutex_group
bw
2
1 16
11 0
end_mutex_group
begin_mutex_group
bw
2
1 16
13 0
end_mutex_group
begin_mutex_group
bw
2
1 16
15 0
end_mutex_group
begin_mutex_group
bw
2
1 16
17 0
end_mutex_group
begin_mutex_group
bw
2
1 16
19 0
end_mutex_group
begin_mutex_group
bw
2
1 16
21 0
end_mutex_group
begin_mutex_group
bw
2
1 16
23 0
end_mutex_group
begin_mutex_group
bw
2
1 16
25 0
end_mutex_group
begin_mutex_group
bw
2
1 16
27 0
end_mutex_group
begin_mutex_group
bw
2
1 16
29 0
end_mutex_group
begin_mutex_group
bw
2
1 16
31 0
end_mutex_group
begin_mutex_group
bw
2
1 16
33 0
end_mutex_group
begin_mutex_group
bw
2
1 16
35 0
end_mutex_group
begin_mutex_group
bw
2
1 16
37 0
end_mutex_group
begin_mutex_group
bw
2
1 16
39 0
end_mutex_group
begin_mutex_group
bw
2
1 16
41 0
end_mutex_group
begin_mutex_group
bw
2
1 16
43 0
end_mutex_group
begin_mutex_group
bw
2
1 16
45 0
end_mutex_group
begin_mutex_group
bw
2
1 16
47 0
end_mutex_group
begin_mutex_group
bw
2
1 16
49 0
end_mutex_group
begin_mutex_group
bw
2
1 16
51 0
end_mutex_group
begin_mutex_group
bw
2
1 16
53 0
end_mutex_group
begin_mutex_group
bw
2
1 16
55 0
end_mutex_group
begin_mutex_group
bw
2
1 16
57 0
end_mutex_group
begin_mutex_group
bw
2
1 16
59 0
end_mutex_group
begin_mutex_group
bw
2
1 16
61 0
end_mutex_group
begin_mutex_group
bw
2
1 16
63 0
end_mutex_group
begin_mutex_group
bw
2
1 16
65 0
end_mutex_group
begin_mutex_group
bw
2
1 16
67 0
end_mutex_group
begin_mutex_group
bw
2
1 16
69 0
end_mutex_group
begin_mutex_group
bw
2
1 16
71 0
end_mutex_group
begin_mutex_group
bw
2
1 16
73 0
end_mutex_group
begin_mutex_group
bw
2
1 16
75 0
end_mutex_group
begin_mutex_group
bw
2
1 16
77 0
end_mutex_group
begin_mutex_group
bw
2
1 16
79 0
end_mutex_group
begin_mutex_group
bw
2
1 16
81 0
end_mutex_group
begin_mutex_group
bw
2
1 16
83 0
end_mutex_group
begin_mutex_group
bw
2
1 16
85 0
end_mutex_group
begin_mutex_group
bw
2
1 16
87 0
end_mutex_group
begin_mutex_group
bw
2
1 16
89 0
end_mutex_group
begin_mutex_group
bw
2
1 16
91 0
end_mutex_group
begin_mutex_group
bw
2
1 16
93 0
end_mutex_group
begin_mutex_group
bw
2
1 16
95 0
end_mutex_group
begin_mutex_group
bw
2
1 16
97 0
end_mutex_group
begin_mutex_group
bw
2
1 16
99 0
end_mutex_group
begin_mutex_group
bw
2
1 16
101 0
end_mutex_group
begin_mutex_group
bw
2
1 16
103 0
end_mutex_group
begin_mutex_group
bw
2
1 16
105 0
end_mutex_group
begin_mutex_group
bw
2
1 16
107 0
end_mutex_group
begin_mutex_group
bw
2
1 16
109 0
end_mutex_group
begin_mutex_group
bw
2
1 16
111 0
end_mutex_group
begin_mutex_group
bw
2
1 16
113 0
end_mutex_group
begin_mutex_group
bw
2
1 16
115 0
end_mutex_group
begin_mutex_group
bw
2
1 16
117 0
end_mutex_group
begin_mutex_group
bw
2
1 16
119 0
end_mutex_group
begin_mutex_group
bw
2
1 16
121 0
end_mutex_group
begin_mutex_group
bw
2
1 16
123 0
end_mutex_group
begin_mutex_group
bw
2
1 16
125 0
end_mutex_group
begin_mutex_group
bw
2
1 16
127 0
end_mutex_group
begin_mutex_group
bw
2
1 16
129 0
end_mutex_group
begin_mutex_group
bw
2
1 16
131 0
end_mutex_group
begin_mutex_group
bw
2
1 16
133 0
end_mutex_group
begin_mutex_group
bw
2
1 16
135 0
end_mutex_group
begin_mutex_group
bw
2
1 16
137 0
end_mutex_group
begin_mutex_group
bw
2
1 16
139 0
end_mutex_group
begin_mutex_group
bw
2
1 16
141 0
end_mutex_group
begin_mutex_group
bw
2
1 16
143 0
end_mutex_group
begin_mutex_group
bw
2
1 16
145 0
end_mutex_group
begin_mutex_group
bw
2
1 16
147 0
end_mutex_group
begin_mutex_group
bw
2
1 16
149 0
end_mutex_group
begin_mutex_group
bw
2
1 16
151 0
end_mutex_group
begin_mutex_group
bw
2
1 16
153 0
end_mutex_group
begin_mutex_group
bw
2
1 16
155 0
end_mutex_group
begin_mutex_group
bw
2
1 16
157 0
end_mutex_group
begin_mutex_group
bw
2
1 16
159 0
end_mutex_group
begin_mutex_group
bw
2
1 16
161 0
end_mutex_group
begin_mutex_group
bw
2
1 16
163 0
end_mutex_group
begin_mutex_group
bw
2
1 16
165 0
end_mutex_group
begin_mutex_group
bw
2
1 16
167 0
end_mutex_group
begin_mutex_group
bw
2
1 16
169 0
end_mutex_group
begin_mutex_group
bw
2
1 16
171 0
end_mutex_group
begin_mutex_group
bw
2
1 16
173 0
end_mutex_group
begin_mutex_group
bw
2
1 16
175 0
end_mutex_group
begin_mutex_group
bw
2
1 16
177 0
end_mutex_group
begin_mutex_group
bw
2
1 16
179 0
end_mutex_group
begin_mutex_group
bw
2
1 16
181 0
end_mutex_group
begin_mutex_group
bw
2
1 16
183 0
end_mutex_group
begin_mutex_group
bw
2
1 16
185 0
end_mutex_group
begin_mutex_group
bw
2
1 16
187 0
end_mutex_group
begin_mutex_group
bw
2
1 16
189 0
end_mutex_group
begin_mutex_group
bw
2
1 16
191 0
end_mutex_group
begin_mutex_group
bw
2
1 16
193 0
end_mutex_group
begin_mutex_group
bw
2
1 16
195 0
end_mutex_group
begin_mutex_group
bw
2
1 16
197 0
end_mutex_group
begin_mutex_group
bw
2
1 16
199 0
end_mutex_group
begin_mutex_group
bw
2
1 16
201 0
end_mutex_group
begin_mutex_group
bw
2
1 16
203 0
end_mutex_group
begin_mutex_group
bw
2
1 16
205 0
end_mutex_group
begin_mutex_group
bw
2
1 16
207 0
end_mutex_group
begin_mutex_group
bw
2
1 16
209 0
end_mutex_group
begin_mutex_group
bw
2
1 16
211 0
end_mutex_group
begin_mutex_group
bw
2
1 16
213 0
end_mutex_group
begin_mutex_group
bw
2
1 16
215 0
end_mutex_group
begin_mutex_group
bw
2
1 16
217 0
end_mutex_group
begin_mutex_group
bw
2
1 16
219 0
end_mutex_group
begin_mutex_group
bw
2
1 16
221 0
end_mutex_group
begin_mutex_group
bw
2
1 16
223 0
end_mutex_group
begin_mutex_group
bw
2
1 16
225 0
end_mutex_group
begin_mutex_group
bw
2
1 16
227 0
end_mutex_group
begin_mutex_group
bw
2
1 16
229 0
end_mutex_group
begin_mutex_group
bw
2
1 16
231 0
end_mutex_group
begin_mutex_group
bw
2
1 16
233 0
end_mutex_group
begin_mutex_group
bw
2
1 16
235 0
end_mutex_group
begin_mutex_group
bw
2
1 16
237 0
end_mutex_group
begin_mutex_group
bw
2
1 16
239 0
end_mutex_group
begin_mutex_group
bw
2
1 16
241 0
end_mutex_group
begin_mutex_group
bw
2
1 16
243 0
end_mutex_group
begin_mutex_group
bw
2
1 16
245 0
end_mutex_group
begin_mutex_group
bw
2
1 16
247 0
end_mutex_group
begin_mutex_group
bw
2
1 16
249 0
end_mutex_group
begin_mutex_group
bw
2
1 16
251 0
end_mutex_group
begin_mutex_group
bw
2
1 16
253 0
end_mutex_group
begin_mutex_group
bw
2
1 16
255 0
end_mutex_group
begin_mutex_group
bw
2
1 16
257 0
end_mutex_group
begin_mutex_group
bw
2
1 16
259 0
end_mutex_group
begin_mutex_group
bw
2
1 17
3 0
end_mutex_group
begin_mutex_group
bw
2
1 17
5 0
end_mutex_group
begin_mutex_group
bw
2
1 17
7 0
end_mutex_group
begin_mutex_group
bw
2
1 17
9 0
end_mutex_group
begin_mutex_group
bw
2
1 17
11 0
end_mutex_group
begin_mutex_group
bw
2
1 17
13 0
end_mutex_group
begin_mutex_group
bw
2
1 17
15 0
end_mutex_group
begin_mutex_group
bw
2
1 17
17 0
end_mutex_group
begin_mutex_group
bw
2
1 17
19 0
end_mutex_group
begin_mutex_group
bw
2
1 17
21 0
end_mutex_group
begin_mutex_group
bw
2
1 17
23 0
end_mutex_group
begin_mutex_group
bw
2
1 17
25 0
end_mutex_group
begin_mutex_group
bw
2
1 17
27 0
end_mutex_group
begin_mutex_group
bw
2
1 17
29 0
end_mutex_group
begin_mutex_group
bw
2
1 17
31 0
end_mutex_group
begin_mutex_group
bw
2
1 17
33 0
end_mutex_group
begin_mutex_group
bw
2
1 17
35 0
end_mutex_group
begin_mutex_group
bw
2
1 17
37 0
end_mutex_group
begin_mutex_group
bw
2
1 17
39 0
end_mutex_group
begin_mutex_group
bw
2
1 17
41 0
end_mutex_group
begin_mutex_group
bw
2
1 17
43 0
end_mutex_group
begin_mutex_group
bw
2
1 17
45 0
end_mutex_group
begin_mutex_group
bw
2
1 17
47 0
end_mutex_group
begin_mutex_group
bw
2
1 17
49 0
end_mutex_group
begin_mutex_group
bw
2
1 17
51 0
end_mutex_group
begin_mutex_group
bw
2
1 17
53 0
end_mutex_group
begin_mutex_group
bw
2
1 17
55 0
end_mutex_group
begin_mutex_group
bw
2
1 17
57 0
end_mutex_group
begin_mutex_group
bw
2
1 17
59 0
end_mutex_group
begin_mutex_group
bw
2
1 17
61 0
end_mutex_group
begin_mutex_group
bw
2
1 17
63 0
end_mutex_group
begin_mutex_group
bw
2
1 17
65 0
end_mutex_group
begin_mutex_group
bw
2
1 17
67 0
end_mutex_group
begin_mutex_group
bw
2
1 17
69 0
end_mutex_group
begin_mutex_group
bw
2
1 17
71 0
end_mutex_group
begin_mutex_group
bw
2
1 17
73 0
end_mutex_group
begin_mutex_group
bw
2
1 17
75 0
end_mutex_group
begin_mutex_group
bw
2
1 17
77 0
end_mutex_group
begin_mutex_group
bw
2
1 17
79 0
end_mutex_group
begin_mutex_group
bw
2
1 17
81 0
end_mutex_group
begin_mutex_group
bw
2
1 17
83 0
end_mutex_group
begin_mutex_group
bw
2
1 17
85 0
end_mutex_group
begin_mutex_group
bw
2
1 17
87 0
end_mutex_group
begin_mutex_group
bw
2
1 17
89 0
end_mutex_group
begin_mutex_group
bw
2
1 17
91 0
end_mutex_group
begin_mutex_group
bw
2
1 17
93 0
end_mutex_group
begin_mutex_group
bw
2
1 17
95 0
end_mutex_group
begin_mutex_group
bw
2
1 17
97 0
end_mutex_group
begin_mutex_group
bw
2
1 17
99 0
end_mutex_group
begin_mutex_group
bw
2
1 17
101 0
end_mutex_group
begin_mutex_group
bw
2
1 17
103 0
end_mutex_group
begin_mutex_group
bw
2
1 17
105 0
end_mutex_group
begin_mutex_group
bw
2
1 17
107 0
end_mutex_group
begin_mutex_group
bw
2
1 17
109 0
end_mutex_group
begin_mutex_group
bw
2
1 17
111 0
end_mutex_group
begin_mutex_group
bw
2
1 17
113 0
end_mutex_group
begin_mutex_group
bw
2
1 17
115 0
end_mutex_group
begin_mutex_group
bw
2
1 17
117 0
end_mutex_group
begin_mutex_group
bw
2
1 17
119 0
end_mutex_group
begin_mutex_group
bw
2
1 17
121 0
end_mutex_group
begin_mutex_group
bw
2
1 17
123 0
end_mutex_group
begin_mutex_group
bw
2
1 17
125 0
end_mutex_group
begin_mutex_group
bw
2
1 17
127 0
end_mutex_group
begin_mutex_group
bw
2
1 17
129 0
end_mutex_group
begin_mutex_group
bw
2
1 17
131 0
end_mutex_group
begin_mutex_group
bw
2
1 17
133 0
end_mutex_group
begin_mutex_group
bw
2
1 17
135 0
end_mutex_group
begin_mutex_group
bw
2
1 17
137 0
end_mutex_group
begin_mutex_group
bw
2
1 17
139 0
end_mutex_group
begin_mutex_group
bw
2
1 17
141 0
end_mutex_group
begin_mutex_group
bw
2
1 17
143 0
end_mutex_group
begin_mutex_group
bw
2
1 17
145 0
end_mutex_group
begin_mutex_group
bw
2
1 17
147 0
end_mutex_group
begin_mutex_group
bw
2
1 17
149 0
end_mutex_group
begin_mutex_group
bw
2
1 17
151 0
end_mutex_group
begin_mutex_group
bw
2
1 17
153 0
end_mutex_group
begin_mutex_group
bw
2
1 17
155 0
end_mutex_group
begin_mutex_group
bw
2
1 17
157 0
end_mutex_group
begin_mutex_group
bw
2
1 17
159 0
end_mutex_group
begin_mutex_group
bw
2
1 17
161 0
end_mutex_group
begin_mutex_group
bw
2
1 17
163 0
end_mutex_group
begin_mutex_group
bw
2
1 17
165 0
end_mutex_group
begin_mutex_group
bw
2
1 17
167 0
end_mutex_group
begin_mutex_group
bw
2
1 17
169 0
end_mutex_group
begin_mutex_group
bw
2
1 17
171 0
end_mutex_group
begin_mutex_group
bw
2
1 17
173 0
end_mutex_group
begin_mutex_group
bw
2
1 17
175 0
end_mutex_group
begin_mutex_group
bw
2
1 17
177 0
end_mutex_group
begin_mutex_group
bw
2
1 17
179 0
end_mutex_group
begin_mutex_group
bw
2
1 17
181 0
end_mutex_group
begin_mutex_group
bw
2
1 17
183 0
end_mutex_group
begin_mutex_group
bw
2
1 17
185 0
end_mutex_group
begin_mutex_group
bw
2
1 17
187 0
end_mutex_group
begin_mutex_group
bw
2
1 17
189 0
end_mutex_group
begin_mutex_group
bw
2
1 17
191 0
end_mutex_group
begin_mutex_group
bw
2
1 17
193 0
end_mutex_group
begin_mutex_group
bw
2
1 17
195 0
end_mutex_group
begin_mutex_group
bw
2
1 17
197 0
end_mutex_group
begin_mutex_group
bw
2
1 17
199 0
end_mutex_group
begin_mutex_group
bw
2
1 17
201 0
end_mutex_group
begin_mutex_group
bw
2
1 17
203 0
end_mutex_group
begin_mutex_group
bw
2
1 17
205 0
end_mutex_group
begin_mutex_group
bw
2
1 17
207 0
end_mutex_group
begin_mutex_group
bw
2
1 17
209 0
end_mutex_group
begin_mutex_group
bw
2
1 17
211 0
end_mutex_group
begin_mutex_group
bw
2
1 17
213 0
end_mutex_group
begin_mutex_group
bw
2
1 17
215 0
end_mutex_group
begin_mutex_group
bw
2
1 17
217 0
end_mutex_group
begin_mutex_group
bw
2
1 17
219 0
end_mutex_group
begin_mutex_group
bw
2
1 17
221 0
end_mutex_group
begin_mutex_group
bw
2
1 17
223 0
end_mutex_group
begin_mutex_group
bw
2
1 17
225 0
end_mutex_group
begin_mutex_group
bw
2
1 17
227 0
end_mutex_group
begin_mutex_group
bw
2
1 17
229 0
end_mutex_group
begin_mutex_group
bw
2
1 17
231 0
end_mutex_group
begin_mutex_group
bw
2
1 17
233 0
end_mutex_group
begin_mutex_group
bw
2
1 17
235 0
end_mutex_group
begin_mutex_group
bw
2
1 17
237 0
end_mutex_group
begin_mutex_group
bw
2
1 17
239 0
end_mutex_group
begin_mutex_group
bw
2
1 17
241 0
end_mutex_group
begin_mutex_group
bw
2
1 17
243 0
end_mutex_group
begin_mutex_group
bw
2
1 17
245 0
end_mutex_group
begin_mutex_group
bw
2
1 17
247 0
end_mutex_group
begin_mutex_group
bw
2
1 17
249 0
end_mutex_group
begin_mutex_group
bw
2
1 17
251 0
end_mutex_group
begin_mutex_group
bw
2
1 17
253 0
end_mutex_group
begin_mutex_group
bw
2
1 17
255 0
end_mutex_group
begin_mutex_group
bw
2
1 17
257 0
end_mutex_group
begin_mutex_group
bw
2
1 17
259 0
end_mutex_group
begin_mutex_group
bw
2
1 18
3 0
end_mutex_group
begin_mutex_group
bw
2
1 18
5 0
end_mutex_group
begin_mutex_group
bw
2
1 18
7 0
end_mutex_group
begin_mutex_group
bw
2
1 18
9 0
end_mutex_group
begin_mutex_group
bw
2
1 18
11 0
end_mutex_group
begin_mutex_group
bw
2
1 18
13 0
end_mutex_group
begin_mutex_group
bw
2
1 18
15 0
end_mutex_group
begin_mutex_group
bw
2
1 18
17 0
end_mutex_group
begin_mutex_group
bw
2
1 18
19 0
end_mutex_group
begin_mutex_group
bw
2
1 18
21 0
end_mutex_group
begin_mutex_group
bw
2
1 18
23 0
end_mutex_group
begin_mutex_group
bw
2
1 18
25 0
end_mutex_group
begin_mutex_group
bw
2
1 18
27 0
end_mutex_group
begin_mutex_group
bw
2
1 18
29 0
end_mutex_group
begin_mutex_group
bw
2
1 18
31 0
end_mutex_group
begin_mutex_group
bw
2
1 18
33 0
end_mutex_group
begin_mutex_group
bw
2
1 18
35 0
end_mutex_group
begin_mutex_group
bw
2
1 18
37 0
end_mutex_group
begin_mutex_group
bw
2
1 18
39 0
end_mutex_group
begin_mutex_group
bw
2
1 18
41 0
end_mutex_group
begin_mutex_group
bw
2
1 18
43 0
end_mutex_group
begin_mutex_group
bw
2
1 18
45 0
end_mutex_group
begin_mutex_group
bw
2
1 18
47 0
end_mutex_group
begin_mutex_group
bw
2
1 18
49 0
end_mutex_group
begin_mutex_group
bw
2
1 18
51 0
end_mutex_group
begin_mutex_group
bw
2
1 18
53 0
end_mutex_group
begin_mutex_group
bw
2
1 18
55 0
end_mutex_group
begin_mutex_group
bw
2
1 18
57 0
end_mutex_group
begin_mutex_group
bw
2
1 18
59 0
end_mutex_group
begin_mutex_group
bw
2
1 18
61 0
end_mutex_group
begin_mutex_group
bw
2
1 18
63 0
end_mutex_group
begin_mutex_group
bw
2
1 18
65 0
end_mutex_group
begin_mutex_group
bw
2
1 18
67 0
end_mutex_group
begin_mutex_group
bw
2
1 18
69 0
end_mutex_group
begin_mutex_group
bw
2
1 18
71 0
end_mutex_group
begin_mutex_group
bw
2
1 18
73 0
end_mutex_group
begin_mutex_group
bw
2
1 18
75 0
end_mutex_group
begin_mutex_group
bw
2
1 18
77 0
end_mutex_group
begin_mutex_group
bw
2
1 18
79 0
end_mutex_group
begin_mutex_group
bw
2
1 18
81 0
end_mutex_group
begin_mutex_group
bw
2
1 18
83 0
end_mutex_group
begin_mutex_group
bw
2
1 18
85 0
end_mutex_group
begin_mutex_group
bw
2
1 18
87 0
end_mutex_group
begin_mutex_group
bw
2
1 18
89 0
end_mutex_group
begin_mutex_group
bw
2
1 18
91 0
end_mutex_group
begin_mutex_group
bw
2
1 18
93 0
end_mutex_group
begin_mutex_group
bw
2
1 18
95 0
end_mutex_group
begin_mutex_group
bw
2
1 18
97 0
end_mutex_group
begin_mutex_group
bw
2
1 18
99 0
end_mutex_group
begin_mutex_group
bw
2
1 18
101 0
end_mutex_group
begin_mutex_group
bw
2
1 18
103 0
end_mutex_group
begin_mutex_group
bw
2
1 18
105 0
end_mutex_group
begin_mutex_group
bw
2
1 18
107 0
end_mutex_group
begin_mutex_group
bw
2
1 18
109 0
end_mutex_group
begin_mutex_group
bw
2
1 18
111 0
end_mutex_group
begin_mutex_group
bw
2
1 18
113 0
end_mutex_group
begin_mutex_group
bw
2
1 18
115 0
end_mutex_group
begin_mutex_group
bw
2
1 18
117 0
end_mutex_group
begin_mutex_group
bw
2
1 18
119 0
end_mutex_group
begin_mutex_group
bw
2
1 18
121 0
end_mutex_group
begin_mutex_group
bw
2
1 18
123 0
end_mutex_group
begin_mutex_group
bw
2
1 18
125 0
end_mutex_group
begin_mutex_group
bw
2
1 18
127 0
end_mutex_group
begin_mutex_group
bw
2
1 18
129 0
end_mutex_group
begin_mutex_group
bw
2
1 18
131 0
end_mutex_group
begin_mutex_group
bw
2
1 18
133 0
end_mutex_group
begin_mutex_group
bw
2
1 18
135 0
end_mutex_group
begin_mutex_group
bw
2
1 18
137 0
end_mutex_group
begin_mutex_group
bw
2
1 18
139 0
end_mutex_group
begin_mutex_group
bw
2
1 18
141 0
end_mutex_group
begin_mutex_group
bw
2
1 18
143 0
end_mutex_group
begin_mutex_group
bw
2
1 18
145 0
end_mutex_group
begin_mutex_group
bw
2
1 18
147 0
end_mutex_group
begin_mutex_group
bw
2
1 18
149 0
end_mutex_group
begin_mutex_group
bw
2
1 18
151 0
end_mutex_group
begin_mutex_group
bw
2
1 18
153 0
end_mutex_group
begin_mutex_group
bw
2
1 18
155 0
end_mutex_group
begin_mutex_group
bw
2
1 18
157 0
end_mutex_group
begin_mutex_group
bw
2
1 18
159 0
end_mutex_group
begin_mutex_group
bw
2
1 18
161 0
end_mutex_group
begin_mutex_group
bw
2
1 18
163 0
end_mutex_group
begin_mutex_group
bw
2
1 18
165 0
end_mutex_group
begin_mutex_group
bw
2
1 18
167 0
end_mutex_group
begin_mutex_group
bw
2
1 18
169 0
end_mutex_group
begin_mutex_group
bw
2
1 18
171 0
end_mutex_group
begin_mutex_group
bw
2
1 18
173 0
end_mutex_group
begin_mutex_group
bw
2
1 18
175 0
end_mutex_group
begin_mutex_group
bw
2
1 18
177 0
end_mutex_group
begin_mutex_group
bw
2
1 18
179 0
end_mutex_group
begin_mutex_group
bw
2
1 18
181 0
end_mutex_group
begin_mutex_group
bw
2
1 18
183 0
end_mutex_group
begin_mutex_group
bw
2
1 18
185 0
end_mutex_group
begin_mutex_group
bw
2
1 18
187 0
end_mutex_group
begin_mutex_group
bw
2
1 18
189 0
end_mutex_group
begin_mutex_group
bw
2
1 18
191 0
end_mutex_group
begin_mutex_group
bw
2
1 18
193 0
end_mutex_group
begin_mutex_group
bw
2
1 18
195 0
end_mutex_group
begin_mutex_group
bw
2
1 18
197 0
end_mutex_group
begin_mutex_group
bw
2
1 18
199 0
end_mutex_group
begin_mutex_group
bw
2
1 18
201 0
end_mutex_group
begin_mutex_group
bw
2
1 18
203 0
end_mutex_group
begin_mutex_group
bw
2
1 18
205 0
end_mutex_group
begin_mutex_group
bw
2
1 18
207 0
end_mutex_group
begin_mutex_group
bw
2
1 18
209 0
end_mutex_group
begin_mutex_group
bw
2
1 18
211 0
end_mutex_group
begin_mutex_group
bw
2
1 18
213 0
end_mutex_group
begin_mutex_group
bw
2
1 18
215 0
end_mutex_group
begin_mutex_group
bw
2
1 18
217 0
end_mutex_group
begin_mutex_group
bw
2
1 18
219 0
end_mutex_group
begin_mutex_group
bw
2
1 18
221 0
end_mutex_group
begin_mutex_group
bw
2
1 18
223 0
end_mutex_group
begin_mutex_group
bw
2
1 18
225 0
end_mutex_group
begin_mutex_group
bw
2
1 18
227 0
end_mutex_group
begin_mutex_group
bw
2
1 18
229 0
end_mutex_group
begin_mutex_group
bw
2
1 18
231 0
end_mutex_group
begin_mutex_group
bw
2
1 18
233 0
end_mutex_group
begin_mutex_group
bw
2
1 18
235 0
end_mutex_group
begin_mutex_group
bw
2
1 18
237 0
end_mutex_group
begin_mutex_group
bw
2
1 18
239 0
end_mutex_group
begin_mutex_group
bw
2
1 18
241 0
end_mutex_group
begin_mutex_group
bw
2
1 18
243 0
end_mutex_group
begin_mutex_group
bw
2
1 18
245 0
end_mutex_group
begin_mutex_group
bw
2
1 18
247 0
end_mutex_group
begin_mutex_group
bw
2
1 18
249 0
end_mutex_group
begin_mutex_group
bw
2
1 18
251 0
end_mutex_group
begin_mutex_group
bw
2
1 18
253 0
end_mutex_group
begin_mutex_group
bw
2
1 18
255 0
end_mutex_group
begin_mutex_group
bw
2
1 18
257 0
end_mutex_group
begin_mutex_group
bw
2
1 18
259 0
end_mutex_group
begin_mutex_group
bw
2
1 19
3 0
end_mutex_group
begin_mutex_group
bw
2
1 19
5 0
end_mutex_group
begin_mutex_group
bw
2
1 19
7 0
end_mutex_group
begin_mutex_group
bw
2
1 19
9 0
end_mutex_group
begin_mutex_group
bw
2
1 19
11 0
end_mutex_group
begin_mutex_group
bw
2
1 19
13 0
end_mutex_group
begin_mutex_group
bw
2
1 19
15 0
end_mutex_group
begin_mutex_group
bw
2
1 19
17 0
end_mutex_group
begin_mutex_group
bw
2
1 19
19 0
end_mutex_group
begin_mutex_group
bw
2
1 19
21 0
end_mutex_group
begin_mutex_group
bw
2
1 19
23 0
end_mutex_group
begin_mutex_group
bw
2
1 19
25 0
end_mutex_group
begin_mutex_group
bw
2
1 19
27 0
end_mutex_group
begin_mutex_group
bw
2
1 19
29 0
end_mutex_group
begin_mutex_group
bw
2
1 19
31 0
end_mutex_group
begin_mutex_group
bw
2
1 19
33 0
end_mutex_group
begin_mutex_group
bw
2
1 19
35 0
end_mutex_group
begin_mutex_group
bw
2
1 19
37 0
end_mutex_group
begin_mutex_group
bw
2
1 19
39 0
end_mutex_group
begin_mutex_group
bw
2
1 19
41 0
end_mutex_group
begin_mutex_group
bw
2
1 19
43 0
end_mutex_group
begin_mutex_group
bw
2
1 19
45 0
end_mutex_group
begin_mutex_group
bw
2
1 19
47 0
end_mutex_group
begin_mutex_group
bw
2
1 19
49 0
end_mutex_group
begin_mutex_group
bw
2
1 19
51 0
end_mutex_group
begin_mutex_group
bw
2
1 19
53 0
end_mutex_group
begin_mutex_group
bw
2
1 19
55 0
end_mutex_group
begin_mutex_group
bw
2
1 19
57 0
end_mutex_group
begin_mutex_group
bw
2
1 19
59 0
end_mutex_group
begin_mutex_group
bw
2
1 19
61 0
end_mutex_group
begin_mutex_group
bw
2
1 19
63 0
end_mutex_group
begin_mutex_group
bw
2
1 19
65 0
end_mutex_group
begin_mutex_group
bw
2
1 19
67 0
end_mutex_group
begin_mutex_group
bw
2
1 19
69 0
end_mutex_group
begin_mutex_group
bw
2
1 19
71 0
end_mutex_group
begin_mutex_group
bw
2
1 19
73 0
end_mutex_group
begin_mutex_group
bw
2
1 19
75 0
end_mutex_group
begin_mutex_group
bw
2
1 19
77 0
end_mutex_group
begin_mutex_group
bw
2
1 19
79 0
end_mutex_group
begin_mutex_group
bw
2
1 19
81 0
end_mutex_group
begin_mutex_group
bw
2
1 19
83 0
end_mutex_group
begin_mutex_group
bw
2
1 19
85 0
end_mutex_group
begin_mutex_group
bw
2
1 19
87 0
end_mutex_group
begin_mutex_group
bw
2
1 19
89 0
end_mutex_group
begin_mutex_group
bw
2
1 19
91 0
end_mutex_group
begin_mutex_group
bw
2
1 19
93 0
end_mutex_group
begin_mutex_group
bw
2
1 19
95 0
end_mutex_group
begin_mutex_group
bw
2
1 19
97 0
end_mutex_group
begin_mutex_group
bw
2
1 19
99 0
end_mutex_group
begin_mutex_group
bw
2
1 19
101 0
end_mutex_group
begin_mutex_group
bw
2
1 19
103 0
end_mutex_group
begin_mutex_group
bw
2
1 19
105 0
end_mutex_group
begin_mutex_group
bw
2
1 19
107 0
end_mutex_group
begin_mutex_group
bw
2
1 19
109 0
end_mutex_group
begin_mutex_group
bw
2
1 19
111 0
end_mutex_group
begin_mutex_group
bw
2
1 19
113 0
end_mutex_group
begin_mutex_group
bw
2
1 19
115 0
end_mutex_group
begin_mutex_group
bw
2
1 19
117 0
end_mutex_group
begin_mutex_group
bw
2
1 19
119 0
end_mutex_group
begin_mutex_group
bw
2
1 19
121 0
end_mutex_group
begin_mutex_group
bw
2
1 19
123 0
end_mutex_group
begin_mutex_group
bw
2
1 19
125 0
end_mutex_group
begin_mutex_group
bw
2
1 19
127 0
end_mutex_group
begin_mutex_group
bw
2
1 19
129 0
end_mutex_group
begin_mutex_group
bw
2
1 19
131 0
end_mutex_group
begin_mutex_group
bw
2
1 19
133 0
end_mutex_group
begin_mutex_group
bw
2
1 19
135 0
end_mutex_group
begin_mutex_group
bw
2
1 19
137 0
end_mutex_group
begin_mutex_group
bw
2
1 19
139 0
end_mutex_group
begin_mutex_group
bw
2
1 19
141 0
end_mutex_group
begin_mutex_group
bw
2
1 19
143 0
end_mutex_group
begin_mutex_group
bw
2
1 19
145 0
end_mutex_group
begin_mutex_group
bw
2
1 19
147 0
end_mutex_group
begin_mutex_group
bw
2
1 19
149 0
end_mutex_group
begin_mutex_group
bw
2
1 19
151 0
end_mutex_group
begin_mutex_group
bw
2
1 19
153 0
end_mutex_group
begin_mutex_group
bw
2
1 19
155 0
end_mutex_group
begin_mutex_group
bw
2
1 19
157 0
end_mutex_group
begin_mutex_group
bw
2
1 19
159 0
end_mutex_group
begin_mutex_group
bw
2
1 19
161 0
end_mutex_group
begin_mutex_group
bw
2
1 19
163 0
end_mutex_group
begin_mutex_group
bw
2
1 19
165 0
end_mutex_group
begin_mutex_group
bw
2
1 19
167 0
end_mutex_group
begin_mutex_group
bw
2
1 19
169 0
end_mutex_group
begin_mutex_group
bw
2
1 19
171 0
end_mutex_group
begin_mutex_group
bw
2
1 19
173 0
end_mutex_group
begin_mutex_group
bw
2
1 19
175 0
end_mutex_group
begin_mutex_group
bw
2
1 19
177 0
end_mutex_group
begin_mutex_group
bw
2
1 19
179 0
end_mutex_group
begin_mutex_group
bw
2
1 19
181 0
end_mutex_group
begin_mutex_group
bw
2
1 19
183 0
end_mutex_group
begin_mutex_group
bw
2
1 19
185 0
end_mutex_group
begin_mutex_group
bw
2
1 19
187 0
end_mutex_group
begin_mutex_group
bw
2
1 19
189 0
end_mutex_group
begin_mutex_group
bw
2
1 19
191 0
end_mutex_group
begin_mutex_group
bw
2
1 19
193 0
end_mutex_group
begin_mutex_group
bw
2
1 19
195 0
end_mutex_group
begin_mutex_group
bw
2
1 19
197 0
end_mutex_group
begin_mutex_group
bw
2
1 19
199 0
end_mutex_group
begin_mutex_group
bw
2
1 19
201 0
end_mutex_group
begin_mutex_group
bw
2
1 19
203 0
end_mutex_group
begin_mutex_group
bw
2
1 19
205 0
end_mutex_group
begin_mutex_group
bw
2
1 19
207 0
end_mutex_group
begin_mutex_group
bw
2
1 19
209 0
end_mutex_group
begin_mutex_group
bw
2
1 19
211 0
end_mutex_group
begin_mutex_group
bw
2
1 19
213 0
end_mutex_group
begin_mutex_group
bw
2
1 19
215 0
end_mutex_group
begin_mutex_group
bw
2
1 19
217 0
end_mutex_group
begin_mutex_group
bw
2
1 19
219 0
end_mutex_group
begin_mutex_group
bw
2
1 19
221 0
end_mutex_group
begin_mutex_group
bw
2
1 19
223 0
end_mutex_group
begin_mutex_group
bw
2
1 19
225 0
end_mutex_group
begin_mutex_group
bw
2
1 19
227 0
end_mutex_group
begin_mutex_group
bw
2
1 19
229 0
end_mutex_group
begin_mutex_group
bw
2
1 19
231 0
end_mutex_group
begin_mutex_group
bw
2
1 19
233 0
end_mutex_group
begin_mutex_group
bw
2
1 19
235 0
end_mutex_group
begin_mutex_group
bw
2
1 19
237 0
end_mutex_group
begin_mutex_group
bw
2
1 19
239 0
end_mutex_group
begin_mutex_group
bw
2
1 19
241 0
end_mutex_group
begin_mutex_group
bw
2
1 19
243 0
end_mutex_group
begin_mutex_group
bw
2
1 19
245 0
end_mutex_group
begin_mutex_group
bw
2
1 19
247 0
end_mutex_group
begin_mutex_group
bw
2
1 19
249 0
end_mutex_group
begin_mutex_group
bw
2
1 19
251 0
end_mutex_group
begin_mutex_group
bw
2
1 19
253 0
end_mutex_group
begin_mutex_group
bw
2
1 19
255 0
end_mutex_group
begin_mutex_group
bw
2
1 19
257 0
end_mutex_group
begin_mutex_group
bw
2
1 19
259 0
end_mutex_group
begin_mutex_group
bw
2
1 20
3 0
end_mutex_group
begin_mutex_group
bw
2
1 20
5 0
end_mutex_group
begin_mutex_group
bw
2
1 20
7 0
end_mutex_group
begin_mutex_group
bw
2
1 20
9 0
end_mutex_group
begin_mutex_group
bw
2
1 20
11 0
end_mutex_group
begin_mutex_group
bw
2
1 20
13 0
end_mutex_group
begin_mutex_group
bw
2
1 20
15 0
end_mutex_group
begin_mutex_group
bw
2
1 20
17 0
end_mutex_group
begin_mutex_group
bw
2
1 20
19 0
end_mutex_group
begin_mutex_group
bw
2
1 20
21 0
end_mutex_group
begin_mutex_group
bw
2
1 20
23 0
end_mutex_group
begin_mutex_group
bw
2
1 20
25 0
end_mutex_group
begin_mutex_group
bw
2
1 20
27 0
end_mutex_group
begin_mutex_group
bw
2
1 20
29 0
end_mutex_group
begin_mutex_group
bw
2
1 20
31 0
end_mutex_group
begin_mutex_group
bw
2
1 20
33 0
end_mutex_group
begin_mutex_group
bw
2
1 20
35 0
end_mutex_group
begin_mutex_group
bw
2
1 20
37 0
end_mutex_group
begin_mutex_group
bw
2
1 20
39 0
end_mutex_group
begin_mutex_group
bw
2
1 20
41 0
end_mutex_group
begin_mutex_group
bw
2
1 20
43 0
end_mutex_group
begin_mutex_group
bw
2
1 20
45 0
end_mutex_group
begin_mutex_group
bw
2
1 20
47 0
end_mutex_group
begin_mutex_group
bw
2
1 20
49 0
end_mutex_group
begin_mutex_group
bw
2
1 20
51 0
end_mutex_group
begin_mutex_group
bw
2
1 20
53 0
end_mutex_group
begin_mutex_group
bw
2
1 20
55 0
end_mutex_group
begin_mutex_group
bw
2
1 20
57 0
end_mutex_group
begin_mutex_group
bw
2
1 20
59 0
end_mutex_group
begin_mutex_group
bw
2
1 20
61 0
end_mutex_group
begin_mutex_group
bw
2
1 20
63 0
end_mutex_group
begin_mutex_group
bw
2
1 20
65 0
end_mutex_group
begin_mutex_group
bw
2
1 20
67 0
end_mutex_group
begin_mutex_group
bw
2
1 20
69 0
end_mutex_group
begin_mutex_group
bw
2
1 20
71 0
end_mutex_group
begin_mutex_group
bw
2
1 20
73 0
end_mutex_group
begin_mutex_group
bw
2
1 20
75 0
end_mutex_group
begin_mutex_group
bw
2
1 20
77 0
end_mutex_group
begin_mutex_group
bw
2
1 20
79 0
end_mutex_group
begin_mutex_group
bw
2
1 20
81 0
end_mutex_group
begin_mutex_group
bw
2
1 20
83 0
end_mutex_group
begin_mutex_group
bw
2
1 20
85 0
end_mutex_group
begin_mutex_group
bw
2
1 20
87 0
end_mutex_group
begin_mutex_group
bw
2
1 20
89 0
end_mutex_group
begin_mutex_group
bw
2
1 20
91 0
end_mutex_group
begin_mutex_group
bw
2
1 20
93 0
end_mutex_group
begin_mutex_group
bw
2
1 20
95 0
end_mutex_group
begin_mutex_group
bw
2
1 20
97 0
end_mutex_group
begin_mutex_group
bw
2
1 20
99 0
end_mutex_group
begin_mutex_group
bw
2
1 20
101 0
end_mutex_group
begin_mutex_group
bw
2
1 20
103 0
end_mutex_group
begin_mutex_group
bw
2
1 20
105 0
end_mutex_group
begin_mutex_group
bw
2
1 20
107 0
end_mutex_group
begin_mutex_group
bw
2
1 20
109 0
end_mutex_group
begin_mutex_group
bw
2
1 20
111 0
end_mutex_group
begin_mutex_group
bw
2
1 20
113 0
end_mutex_group
begin_mutex_group
bw
2
1 20
115 0
end_mutex_group
begin_mutex_group
bw
2
1 20
117 0
end_mutex_group
begin_mutex_group
bw
2
1 20
119 0
end_mutex_group
begin_mutex_group
bw
2
1 20
121 0
end_mutex_group
begin_mutex_group
bw
2
1 20
123 0
end_mutex_group
begin_mutex_group
bw
2
1 20
125 0
end_mutex_group
begin_mutex_group
bw
2
1 20
127 0
end_mutex_group
begin_mutex_group
bw
2
1 20
129 0
end_mutex_group
begin_mutex_group
bw
2
1 20
131 0
end_mutex_group
begin_mutex_group
bw
2
1 20
133 0
end_mutex_group
begin_mutex_group
bw
2
1 20
135 0
end_mutex_group
begin_mutex_group
bw
2
1 20
137 0
end_mutex_group
begin_mutex_group
bw
2
1 20
139 0
end_mutex_group
begin_mutex_group
bw
2
1 20
141 0
end_mutex_group
begin_mutex_group
bw
2
1 20
143 0
end_mutex_group
begin_mutex_group
bw
2
1 20
145 0
end_mutex_group
begin_mutex_group
bw
2
1 20
147 0
end_mutex_group
begin_mutex_group
bw
2
1 20
149 0
end_mutex_group
begin_mutex_group
bw
2
1 20
151 0
end_mutex_group
begin_mutex_group
bw
2
1 20
153 0
end_mutex_group
begin_mutex_group
bw
2
1 20
155 0
end_mutex_group
begin_mutex_group
bw
2
1 20
157 0
end_mutex_group
begin_mutex_group
bw
2
1 20
159 0
end_mutex_group
begin_mutex_group
bw
2
1 20
161 0
end_mutex_group
begin_mutex_group
bw
2
1 20
163 0
end_mutex_group
begin_mutex_group
bw
2
1 20
165 0
end_mutex_group
begin_mutex_group
bw
2
1 20
167 0
end_mutex_group
begin_mutex_group
bw
2
1 20
169 0
end_mutex_group
begin_mutex_group
bw
2
1 20
171 0
end_mutex_group
begin_mutex_group
bw
2
1 20
173 0
end_mutex_group
begin_mutex_group
bw
2
1 20
175 0
end_mutex_group
begin_mutex_group
bw
2
1 20
177 0
end_mutex_group
begin_mutex_group
bw
2
1 20
179 0
end_mutex_group
begin_mutex_group
bw
2
1 20
181 0
end_mutex_group
begin_mutex_group
bw
2
1 20
183 0
end_mutex_group
begin_mutex_group
bw
2
1 20
185 0
end_mutex_group
begin_mutex_group
bw
2
1 20
187 0
end_mutex_group
begin_mutex_group
bw
2
1 20
189 0
end_mutex_group
begin_mutex_group
bw
2
1 20
191 0
end_mutex_group
begin_mutex_group
bw
2
1 20
193 0
end_mutex_group
begin_mutex_group
bw
2
1 20
195 0
end_mutex_group
begin_mutex_group
bw
2
1 20
197 0
end_mutex_group
begin_mutex_group
bw
2
1 20
199 0
end_mutex_group
begin_mutex_group
bw
2
1 20
201 0
end_mutex_group
begin_mutex_group
bw
2
1 20
203 0
end_mutex_group
begin_mutex_group
bw
2
1 20
205 0
end_mutex_group
begin_mutex_group
bw
2
1 20
207 0
end_mutex_group
begin_mutex_group
bw
2
1 20
209 0
end_mutex_group
begin_mutex_group
bw
2
1 20
211 0
end_mutex_group
begin_mutex_group
bw
2
1 20
213 0
end_mutex_group
begin_mutex_group
bw
2
1 20
215 0
end_mutex_group
begin_mutex_group
bw
2
1 20
217 0
end_mutex_group
begin_mutex_group
bw
2
1 20
219 0
end_mutex_group
begin_mutex_group
bw
2
1 20
221 0
end_mutex_group
begin_mutex_group
bw
2
1 20
223 0
end_mutex_group
begin_mutex_group
bw
2
1 20
225 0
end_mutex_group
begin_mutex_group
bw
2
1 20
227 0
end_mutex_group
begin_mutex_group
bw
2
1 20
229 0
end_mutex_group
begin_mutex_group
bw
2
1 20
231 0
end_mutex_group
begin_mutex_group
bw
2
1 20
233 0
end_mutex_group
begin_mutex_group
bw
2
1 20
235 0
end_mutex_group
begin_mutex_group
bw
2
1 20
237 0
end_mutex_group
begin_mutex_group
bw
2
1 20
239 0
end_mutex_group
begin_mutex_group
bw
2
1 20
241 0
end_mutex_group
begin_mutex_group
bw
2
1 20
243 0
end_mutex_group
begin_mutex_group
bw
2
1 20
245 0
end_mutex_group
begin_mutex_group
bw
2
1 20
247 0
end_mutex_group
begin_mutex_group
bw
2
1 20
249 0
end_mutex_group
begin_mutex_group
bw
2
1 20
251 0
end_mutex_group
begin_mutex_group
bw
2
1 20
253 0
end_mutex_group
begin_mutex_group
bw
2
1 20
255 0
end_mutex_group
begin_mutex_group
bw
2
1 20
257 0
end_mutex_group
begin_mutex_group
bw
2
1 20
259 0
end_mutex_group
begin_mutex_group
bw
2
1 21
3 0
end_mutex_group
begin_mutex_group
bw
2
1 21
5 0
end_mutex_group
begin_mutex_group
bw
2
1 21
7 0
end_mutex_group
begin_mutex_group
bw
2
1 21
9 0
end_mutex_group
begin_mutex_group
bw
2
1 21
11 0
end_mutex_group
begin_mutex_group
bw
2
1 21
13 0
end_mutex_group
begin_mutex_group
bw
2
1 21
15 0
end_mutex_group
begin_mutex_group
bw
2
1 21
17 0
end_mutex_group
begin_mutex_group
bw
2
1 21
19 0
end_mutex_group
begin_mutex_group
bw
2
1 21
21 0
end_mutex_group
begin_mutex_group
bw
2
1 21
23 0
end_mutex_group
begin_mutex_group
bw
2
1 21
25 0
end_mutex_group
begin_mutex_group
bw
2
1 21
27 0
end_mutex_group
begin_mutex_group
bw
2
1 21
29 0
end_mutex_group
begin_mutex_group
bw
2
1 21
31 0
end_mutex_group
begin_mutex_group
bw
2
1 21
33 0
end_mutex_group
begin_mutex_group
bw
2
1 21
35 0
end_mutex_group
begin_mutex_group
bw
2
1 21
37 0
end_mutex_group
begin_mutex_group
bw
2
1 21
39 0
end_mutex_group
begin_mutex_group
bw
2
1 21
41 0
end_mutex_group
begin_mutex_group
bw
2
1 21
43 0
end_mutex_group
begin_mutex_group
bw
2
1 21
45 0
end_mutex_group
begin_mutex_group
bw
2
1 21
47 0
end_mutex_group
begin_mutex_group
bw
2
1 21
49 0
end_mutex_group
begin_mutex_group
bw
2
1 21
51 0
end_mutex_group
begin_mutex_group
bw
2
1 21
53 0
end_mutex_group
begin_mutex_group
bw
2
1 21
55 0
end_mutex_group
begin_mutex_group
bw
2
1 21
57 0
end_mutex_group
begin_mutex_group
bw
2
1 21
59 0
end_mutex_group
begin_mutex_group
bw
2
1 21
61 0
end_mutex_group
begin_mutex_group
bw
2
1 21
63 0
end_mutex_group
begin_mutex_group
bw
2
1 21
65 0
end_mutex_group
begin_mutex_group
bw
2
1 21
67 0
end_mutex_group
begin_mutex_group
bw
2
1 21
69 0
end_mutex_group
begin_mutex_group
bw
2
1 21
71 0
end_mutex_group
begin_mutex_group
bw
2
1 21
73 0
end_mutex_group
begin_mutex_group
bw
2
1 21
75 0
end_mutex_group
begin_mutex_group
bw
2
1 21
77 0
end_mutex_group
begin_mutex_group
bw
2
1 21
79 0
end_mutex_group
begin_mutex_group
bw
2
1 21
81 0
end_mutex_group
begin_mutex_group
bw
2
1 21
83 0
end_mutex_group
begin_mutex_group
bw
2
1 21
85 0
end_mutex_group
begin_mutex_group
bw
2
1 21
87 0
end_mutex_group
begin_mutex_group
bw
2
1 21
89 0
end_mutex_group
begin_mutex_group
bw
2
1 21
91 0
end_mutex_group
begin_mutex_group
bw
2
1 21
93 0
end_mutex_group
begin_mutex_group
bw
2
1 21
95 0
end_mutex_group
begin_mutex_group
bw
2
1 21
97 0
end_mutex_group
begin_mutex_group
bw
2
1 21
99 0
end_mutex_group
begin_mutex_group
bw
2
1 21
101 0
end_mutex_group
begin_mutex_group
bw
2
1 21
103 0
end_mutex_group
begin_mutex_group
bw
2
1 21
105 0
end_mutex_group
begin_mutex_group
bw
2
1 21
107 0
end_mutex_group
begin_mutex_group
bw
2
1 21
109 0
end_mutex_group
begin_mutex_group
bw
2
1 21
111 0
end_mutex_group
begin_mutex_group
bw
2
1 21
113 0
end_mutex_group
begin_mutex_group
bw
2
1 21
115 0
end_mutex_group
begin_mutex_group
bw
2
1 21
117 0
end_mutex_group
begin_mutex_group
bw
2
1 21
119 0
end_mutex_group
begin_mutex_group
bw
2
1 21
121 0
end_mutex_group
begin_mutex_group
bw
2
1 21
123 0
end_mutex_group
begin_mutex_group
bw
2
1 21
125 0
end_mutex_group
begin_mutex_group
bw
2
1 21
127 0
end_mutex_group
begin_mutex_group
bw
2
1 21
129 0
end_mutex_group
begin_mutex_group
bw
2
1 21
131 0
end_mutex_group
begin_mutex_group
bw
2
1 21
133 0
end_mutex_group
begin_mutex_group
bw
2
1 21
135 0
end_mutex_group
begin_mutex_group
bw
2
1 21
137 0
end_mutex_group
begin_mutex_group
bw
2
1 21
139 0
end_mutex_group
begin_mutex_group
bw
2
1 21
141 0
end_mutex_group
begin_mutex_group
bw
2
1 21
143 0
end_mutex_group
begin_mutex_group
bw
2
1 21
145 0
end_mutex_group
begin_mutex_group
bw
2
1 21
147 0
end_mutex_group
begin_mutex_group
bw
2
1 21
149 0
end_mutex_group
begin_mutex_group
bw
2
1 21
151 0
end_mutex_group
begin_mutex_group
bw
2
1 21
153 0
end_mutex_group
begin_mutex_group
bw
2
1 21
155 0
end_mutex_group
begin_mutex_group
bw
2
1 21
157 0
end_mutex_group
begin_mutex_group
bw
2
1 21
159 0
end_mutex_group
begin_mutex_group
bw
2
1 21
161 0
end_mutex_group
begin_mutex_group
bw
2
1 21
163 0
end_mutex_group
begin_mutex_group
bw
2
1 21
165 0
end_mutex_group
begin_mutex_group
bw
2
1 21
167 0
end_mutex_group
begin_mutex_group
bw
2
1 21
169 0
end_mutex_group
begin_mutex_group
bw
2
1 21
171 0
end_mutex_group
begin_mutex_group
bw
2
1 21
173 0
end_mutex_group
begin_mutex_group
bw
2
1 21
175 0
end_mutex_group
begin_mutex_group
bw
2
1 21
177 0
end_mutex_group
begin_mutex_group
bw
2
1 21
179 0
end_mutex_group
begin_mutex_group
bw
2
1 21
181 0
end_mutex_group
begin_mutex_group
bw
2
1 21
183 0
end_mutex_group
begin_mutex_group
bw
2
1 21
185 0
end_mutex_group
begin_mutex_group
bw
2
1 21
187 0
end_mutex_group
begin_mutex_group
bw
2
1 21
189 0
end_mutex_group
begin_mutex_group
bw
2
1 21
191 0
end_mutex_group
begin_mutex_group
bw
2
1 21
193 0
end_mutex_group
begin_mutex_group
bw
2
1 21
195 0
end_mutex_group
begin_mutex_group
bw
2
1 21
197 0
end_mutex_group
begin_mutex_group
bw
2
1 21
199 0
end_mutex_group
begin_mutex_group
bw
2
1 21
201 0
end_mutex_group
begin_mutex_group
bw
2
1 21
203 0
end_mutex_group
begin_mutex_group
bw
2
1 21
205 0
end_mutex_group
begin_mutex_group
bw
2
1 21
207 0
end_mutex_group
begin_mutex_group
bw
2
1 21
209 0
end_mutex_group
begin_mutex_group
bw
2
1 21
211 0
end_mutex_group
begin_mutex_group
bw
2
1 21
213 0
end_mutex_group
begin_mutex_group
bw
2
1 21
215 0
end_mutex_group
begin_mutex_group
bw
2
1 21
217 0
end_mutex_group
begin_mutex_group
bw
2
1 21
219 0
end_mutex_group
begin_mutex_group
bw
2
1 21
221 0
end_mutex_group
begin_mutex_group
bw
2
1 21
223 0
end_mutex_group
begin_mutex_group
bw
2
1 21
225 0
end_mutex_group
begin_mutex_group
bw
2
1 21
227 0
end_mutex_group
begin_mutex_group
bw
2
1 21
229 0
end_mutex_group
begin_mutex_group
bw
2
1 21
231 0
end_mutex_group
begin_mutex_group
bw
2
1 21
233 0
end_mutex_group
begin_mutex_group
bw
2
1 21
235 0
end_mutex_group
begin_mutex_group
bw
2
1 21
237 0
end_mutex_group
begin_mutex_group
bw
2
1 21
239 0
end_mutex_group
begin_mutex_group
bw
2
1 21
241 0
end_mutex_group
begin_mutex_group
bw
2
1 21
243 0
end_mutex_group
begin_mutex_group
bw
2
1 21
245 0
end_mutex_group
begin_mutex_group
bw
2
1 21
247 0
end_mutex_group
begin_mutex_group
bw
2
1 21
249 0
end_mutex_group
begin_mutex_group
bw
2
1 21
251 0
end_mutex_group
begin_mutex_group
bw
2
1 21
253 0
end_mutex_group
begin_mutex_group
bw
2
1 21
255 0
end_mutex_group
begin_mutex_group
bw
2
1 21
257 0
end_mutex_group
begin_mutex_group
bw
2
1 21
259 0
end_mutex_group
begin_mutex_group
bw
2
1 22
3 0
end_mutex_group
begin_mutex_group
bw
2
1 22
5 0
end_mutex_group
begin_mutex_group
bw
2
1 22
7 0
end_mutex_group
begin_mutex_group
bw
2
1 22
9 0
end_mutex_group
begin_mutex_group
bw
2
1 22
11 0
end_mutex_group
begin_mutex_group
bw
2
1 22
13 0
end_mutex_group
begin_mutex_group
bw
2
1 22
15 0
end_mutex_group
begin_mutex_group
bw
2
1 22
17 0
end_mutex_group
begin_mutex_group
bw
2
1 22
19 0
end_mutex_group
begin_mutex_group
bw
2
1 22
21 0
end_mutex_group
begin_mutex_group
bw
2
1 22
23 0
end_mutex_group
begin_mutex_group
bw
2
1 22
25 0
end_mutex_group
begin_mutex_group
bw
2
1 22
27 0
end_mutex_group
begin_mutex_group
bw
2
1 22
29 0
end_mutex_group
begin_mutex_group
bw
2
1 22
31 0
end_mutex_group
begin_mutex_group
bw
2
1 22
33 0
end_mutex_group
begin_mutex_group
bw
2
1 22
35 0
end_mutex_group
begin_mutex_group
bw
2
1 22
37 0
end_mutex_group
begin_mutex_group
bw
2
1 22
39 0
end_mutex_group
begin_mutex_group
bw
2
1 22
41 0
end_mutex_group
begin_mutex_group
bw
2
1 22
43 0
end_mutex_group
begin_mutex_group
bw
2
1 22
45 0
end_mutex_group
begin_mutex_group
bw
2
1 22
47 0
end_mutex_group
begin_mutex_group
bw
2
1 22
49 0
end_mutex_group
begin_mutex_group
bw
2
1 22
51 0
end_mutex_group
begin_mutex_group
bw
2
1 22
53 0
end_mutex_group
begin_mutex_group
bw
2
1 22
55 0
end_mutex_group
begin_mutex_group
bw
2
1 22
57 0
end_mutex_group
begin_mutex_group
bw
2
1 22
59 0
end_mutex_group
begin_mutex_group
bw
2
1 22
61 0
end_mutex_group
begin_mutex_group
bw
2
1 22
63 0
end_mutex_group
begin_mutex_group
bw
2
1 22
65 0
end_mutex_group
begin_mutex_group
bw
2
1 22
67 0
end_mutex_group
begin_mutex_group
bw
2
1 22
69 0
end_mutex_group
begin_mutex_group
bw
2
1 22
71 0
end_mutex_group
begin_mutex_group
bw
2
1 22
73 0
end_mutex_group
begin_mutex_group
bw
2
1 22
75 0
end_mutex_group
begin_mutex_group
bw
2
1 22
77 0
end_mutex_group
begin_mutex_group
bw
2
1 22
79 0
end_mutex_group
begin_mutex_group
bw
2
1 22
81 0
end_mutex_group
begin_mutex_group
bw
2
1 22
83 0
end_mutex_group
begin_mutex_group
bw
2
1 22
85 0
end_mutex_group
begin_mutex_group
bw
2
1 22
87 0
end_mutex_group
begin_mutex_group
bw
2
1 22
89 0
end_mutex_group
begin_mutex_group
bw
2
1 22
91 0
end_mutex_group
begin_mutex_group
bw
2
1 22
93 0
end_mutex_group
begin_mutex_group
bw
2
1 22
95 0
end_mutex_group
begin_mutex_group
bw
2
1 22
97 0
end_mutex_group
begin_mutex_group
bw
2
1 22
99 0
end_mutex_group
begin_mutex_group
bw
2
1 22
101 0
end_mutex_group
begin_mutex_group
bw
2
1 22
103 0
end_mutex_group
begin_mutex_group
bw
2
1 22
105 0
end_mutex_group
begin_mutex_group
bw
2
1 22
107 0
end_mutex_group
begin_mutex_group
bw
2
1 22
109 0
end_mutex_group
begin_mutex_group
bw
2
1 22
111 0
end_mutex_group
begin_mutex_group
bw
2
1 22
113 0
end_mutex_group
begin_mutex_group
bw
2
1 22
115 0
end_mutex_group
begin_mutex_group
bw
2
1 22
117 0
end_mutex_group
begin_mutex_group
bw
2
1 22
119 0
end_mutex_group
begin_mutex_group
bw
2
1 22
121 0
end_mutex_group
begin_mutex_group
bw
2
1 22
123 0
end_mutex_group
begin_mutex_group
bw
2
1 22
125 0
end_mutex_group
begin_mutex_group
bw
2
1 22
127 0
end_mutex_group
begin_mutex_group
bw
2
1 22
129 0
end_mutex_group
begin_mutex_group
bw
2
1 22
131 0
end_mutex_group
begin_mutex_group
bw
2
1 22
133 0
end_mutex_group
begin_mutex_group
bw
2
1 22
135 0
end_mutex_group
begin_mutex_group
bw
2
1 22
137 0
end_mutex_group
begin_mutex_group
bw
2
1 22
139 0
end_mutex_group
begin_mutex_group
bw
2
1 22
141 0
end_mutex_group
begin_mutex_group
bw
2
1 22
143 0
end_mutex_group
begin_mutex_group
bw
2
1 22
145 0
end_mutex_group
begin_mutex_group
bw
2
1 22
147 0
end_mutex_group
begin_mutex_group
bw
2
1 22
149 0
end_mutex_group
begin_mutex_group
bw
2
1 22
151 0
end_mutex_group
begin_mutex_group
bw
2
1 22
153 0
end_mutex_group
begin_mutex_group
bw
2
1 22
155 0
end_mutex_group
begin_mutex_group
bw
2
1 22
157 0
end_mutex_group
begin_mutex_group
bw
2
1 22
159 0
end_mutex_group
begin_mutex_group
bw
2
1 22
161 0
end_mutex_group
begin_mutex_group
bw
2
1 22
163 0
end_mutex_group
begin_mutex_group
bw
2
1 22
165 0
end_mutex_group
begin_mutex_group
bw
2
1 22
167 0
end_mutex_group
begin_mutex_group
bw
2
1 22
169 0
end_mutex_group
begin_mutex_group
bw
2
1 22
171 0
end_mutex_group
begin_mutex_group
bw
2
1 22
173 0
end_mutex_group
begin_mutex_group
bw
2
1 22
175 0
end_mutex_group
begin_mutex_group
bw
2
1 22
177 0
end_mutex_group
begin_mutex_group
bw
2
1 22
179 0
end_mutex_group
begin_mutex_group
bw
2
1 22
181 0
end_mutex_group
begin_mutex_group
bw
2
1 22
183 0
end_mutex_group
begin_mutex_group
bw
2
1 22
185 0
end_mutex_group
begin_mutex_group
bw
2
1 22
187 0
end_mutex_group
begin_mutex_group
bw
2
1 22
189 0
end_mutex_group
begin_mutex_group
bw
2
1 22
191 0
end_mutex_group
begin_mutex_group
bw
2
1 22
193 0
end_mutex_group
begin_mutex_group
bw
2
1 22
195 0
end_mutex_group
begin_mutex_group
bw
2
1 22
197 0
end_mutex_group
begin_mutex_group
bw
2
1 22
199 0
end_mutex_group
begin_mutex_group
bw
2
1 22
201 0
end_mutex_group
begin_mutex_group
bw
2
1 22
203 0
end_mutex_group
begin_mutex_group
bw
2
1 22
205 0
end_mutex_group
begin_mutex_group
bw
2
1 22
207 0
end_mutex_group
begin_mutex_group
bw
2
1 22
209 0
end_mutex_group
begin_mutex_group
bw
2
1 22
211 0
end_mutex_group
begin_mutex_group
bw
2
1 22
213 0
end_mutex_group
begin_mutex_group
bw
2
1 22
215 0
end_mutex_group
begin_mutex_group
bw
2
1 22
217 0
end_mutex_group
begin_mutex_group
bw
2
1 22
219 0
end_mutex_group
begin_mutex_group
bw
2
1 22
221 0
end_mutex_group
begin_mutex_group
bw
2
1 22
223 0
end_mutex_group
begin_mutex_group
bw
2
1 22
225 0
end_mutex_group
begin_mutex_group
bw
2
1 22
227 0
end_mutex_group
begin_mutex_group
bw
2
1 22
229 0
end_mutex_group
begin_mutex_group
bw
2
1 22
231 0
end_mutex_group
begin_mutex_group
bw
2
1 22
233 0
end_mutex_group
begin_mutex_group
bw
2
1 22
235 0
end_mutex_group
begin_mutex_group
bw
2
1 22
237 0
end_mutex_group
begin_mutex_group
bw
2
1 22
239 0
end_mutex_group
begin_mutex_group
bw
2
1 22
241 0
end_mutex_group
begin_mutex_group
bw
2
1 22
243 0
end_mutex_group
begin_mutex_group
bw
2
1 22
245 0
end_mutex_group
begin_mutex_group
bw
2
1 22
247 0
end_mutex_group
begin_mutex_group
bw
2
1 22
249 0
end_mutex_group
begin_mutex_group
bw
2
1 22
251 0
end_mutex_group
begin_mutex_group
bw
2
1 22
253 0
end_mutex_group
begin_mutex_group
bw
2
1 22
255 0
end_mutex_group
begin_mutex_group
bw
2
1 22
257 0
end_mutex_group
begin_mutex_group
bw
2
1 22
259 0
end_mutex_group
begin_mutex_group
bw
2
1 23
3 0
end_mutex_group
begin_mutex_group
bw
2
1 23
5 0
end_mutex_group
begin_mutex_group
bw
2
1 23
7 0
end_mutex_group
begin_mutex_group
bw
2
1 23
9 0
end_mutex_group
begin_mutex_group
bw
2
1 23
11 0
end_mutex_group
begin_mutex_group
bw
2
1 23
13 0
end_mutex_group
begin_mutex_group
bw
2
1 23
15 0
end_mutex_group
begin_mutex_group
bw
2
1 23
17 0
end_mutex_group
begin_mutex_group
bw
2
1 23
19 0
end_mutex_group
begin_mutex_group
bw
2
1 23
21 0
end_mutex_group
begin_mutex_group
bw
2
1 23
23 0
end_mutex_group
begin_mutex_group
bw
2
1 23
25 0
end_mutex_group
begin_mutex_group
bw
2
1 23
27 0
end_mutex_group
begin_mutex_group
bw
2
1 23
29 0
end_mutex_group
begin_mutex_group
bw
2
1 23
31 0
end_mutex_group
begin_mutex_group
bw
2
1 23
33 0
end_mutex_group
begin_mutex_group
bw
2
1 23
35 0
end_mutex_group
begin_mutex_group
bw
2
1 23
37 0
end_mutex_group
begin_mutex_group
bw
2
1 23
39 0
end_mutex_group
begin_mutex_group
bw
2
1 23
41 0
end_mutex_group
begin_mutex_group
bw
2
1 23
43 0
end_mutex_group
begin_mutex_group
bw
2
1 23
45 0
end_mutex_group
begin_mutex_group
bw
2
1 23
47 0
end_mutex_group
begin_mutex_group
bw
2
1 23
49 0
end_mutex_group
begin_mutex_group
bw
2
1 23
51 0
end_mutex_group
begin_mutex_group
bw
2
1 23
53 0
end_mutex_group
begin_mutex_group
bw
2
1 23
55 0
end_mutex_group
begin_mutex_group
bw
2
1 23
57 0
end_mutex_group
begin_mutex_group
bw
2
1 23
59 0
end_mutex_group
begin_mutex_group
bw
2
1 23
61 0
end_mutex_group
begin_mutex_group
bw
2
1 23
63 0
end_mutex_group
begin_mutex_group
bw
2
1 23
65 0
end_mutex_group
begin_mutex_group
bw
2
1 23
67 0
end_mutex_group
begin_mutex_group
bw
2
1 23
69 0
end_mutex_group
begin_mutex_group
bw
2
1 23
71 0
end_mutex_group
begin_mutex_group
bw
2
1 23
73 0
end_mutex_group
begin_mutex_group
bw
2
1 23
75 0
end_mutex_group
begin_mutex_group
bw
2
1 23
77 0
end_mutex_group
begin_mutex_group
bw
2
1 23
79 0
end_mutex_group
begin_mutex_group
bw
2
1 23
81 0
end_mutex_group
begin_mutex_group
bw
2
1 23
83 0
end_mutex_group
begin_mutex_group
bw
2
1 23
85 0
end_mutex_group
begin_mutex_group
bw
2
1 23
87 0
end_mutex_group
begin_mutex_group
bw
2
1 23
89 0
end_mutex_group
begin_mutex_group
bw
2
1 23
91 0
end_mutex_group
begin_mutex_group
bw
2
1 23
93 0
end_mutex_group
begin_mutex_group
bw
2
1 23
95 0
end_mutex_group
begin_mutex_group
bw
2
1 23
97 0
end_mutex_group
begin_mutex_group
bw
2
1 23
99 0
end_mutex_group
begin_mutex_group
bw
2
1 23
101 0
end_mutex_group
begin_mutex_group
bw
2
1 23
103 0
end_mutex_group
begin_mutex_group
bw
2
1 23
105 0
end_mutex_group
begin_mutex_group
bw
2
1 23
107 0
end_mutex_group
begin_mutex_group
bw
2
1 23
109 0
end_mutex_group
begin_mutex_group
bw
2
1 23
111 0
end_mutex_group
begin_mutex_group
bw
2
1 23
113 0
end_mutex_group
begin_mutex_group
bw
2
1 23
115 0
end_mutex_group
begin_mutex_group
bw
2
1 23
117 0
end_mutex_group
begin_mutex_group
bw
2
1 23
119 0
end_mutex_group
begin_mutex_group
bw
2
1 23
121 0
end_mutex_group
begin_mutex_group
bw
2
1 23
123 0
end_mutex_group
begin_mutex_group
bw
2
1 23
125 0
end_mutex_group
begin_mutex_group
bw
2
1 23
127 0
end_mutex_group
begin_mutex_group
bw
2
1 23
129 0
end_mutex_group
begin_mutex_group
bw
2
1 23
131 0
end_mutex_group
begin_mutex_group
bw
2
1 23
133 0
end_mutex_group
begin_mutex_group
bw
2
1 23
135 0
end_mutex_group
begin_mutex_group
bw
2
1 23
137 0
end_mutex_group
begin_mutex_group
bw
2
1 23
139 0
end_mutex_group
begin_mutex_group
bw
2
1 23
141 0
end_mutex_group
begin_mutex_group
bw
2
1 23
143 0
end_mutex_group
begin_mutex_group
bw
2
1 23
145 0
end_mutex_group
begin_mutex_group
bw
2
1 23
147 0
end_mutex_group
begin_mutex_group
bw
2
1 23
149 0
end_mutex_group
begin_mutex_group
bw
2
1 23
151 0
end_mutex_group
begin_mutex_group
bw
2
1 23
153 0
end_mutex_group
begin_mutex_group
bw
2
1 23
155 0
end_mutex_group
begin_mutex_group
bw
2
1 23
157 0
end_mutex_group
begin_mutex_group
bw
2
1 23
159 0
end_mutex_group
begin_mutex_group
bw
2
1 23
161 0
end_mutex_group
begin_mutex_group
bw
2
1 23
163 0
end_mutex_group
begin_mutex_group
bw
2
1 23
165 0
end_mutex_group
begin_mutex_group
bw
2
1 23
167 0
end_mutex_group
begin_mutex_group
bw
2
1 23
169 0
end_mutex_group
begin_mutex_group
bw
2
1 23
171 0
end_mutex_group
begin_mutex_group
bw
2
1 23
173 0
end_mutex_group
begin_mutex_group
bw
2
1 23
175 0
end_mutex_group
begin_mutex_group
bw
2
1 23
177 0
end_mutex_group
begin_mutex_group
bw
2
1 23
179 0
end_mutex_group
begin_mutex_group
bw
2
1 23
181 0
end_mutex_group
begin_mutex_group
bw
2
1 23
183 0
end_mutex_group
begin_mutex_group
bw
2
1 23
185 0
end_mutex_group
begin_mutex_group
bw
2
1 23
187 0
end_mutex_group
begin_mutex_group
bw
2
1 23
189 0
end_mutex_group
begin_mutex_group
bw
2
1 23
191 0
end_mutex_group
begin_mutex_group
bw
2
1 23
193 0
end_mutex_group
begin_mutex_group
bw
2
1 23
195 0
end_mutex_group
begin_mutex_group
bw
2
1 23
197 0
end_mutex_group
begin_mutex_group
bw
2
1 23
199 0
end_mutex_group
begin_mutex_group
bw
2
1 23
201 0
end_mutex_group
begin_mutex_group
bw
2
1 23
203 0
end_mutex_group
begin_mutex_group
bw
2
1 23
205 0
end_mutex_group
begin_mutex_group
bw
2
1 23
207 0
end_mutex_group
begin_mutex_group
bw
2
1 23
209 0
end_mutex_group
begin_mutex_group
bw
2
1 23
211 0
end_mutex_group
begin_mutex_group
bw
2
1 23
213 0
end_mutex_group
begin_mutex_group
bw
2
1 23
215 0
end_mutex_group
begin_mutex_group
bw
2
1 23
217 0
end_mutex_group
begin_mutex_group
bw
2
1 23
219 0
end_mutex_group
begin_mutex_group
bw
2
1 23
221 0
end_mutex_group
begin_mutex_group
bw
2
1 23
223 0
end_mutex_group
begin_mutex_group
bw
2
1 23
225 0
end_mutex_group
begin_mutex_group
bw
2
1 23
227 0
end_mutex_group
begin_mutex_group
bw
2
1 23
229 0
end_mutex_group
begin_mutex_group
bw
2
1 23
231 0
end_mutex_group
begin_mutex_group
bw
2
1 23
233 0
end_mutex_group
begin_mutex_group
bw
2
1 23
235 0
end_mutex_group
begin_mutex_group
bw
2
1 23
237 0
end_mutex_group
begin_mutex_group
bw
2
1 23
239 0
end_mutex_group
begin_mutex_group
bw
2
1 23
241 0
end_mutex_group
begin_mutex_group
bw
2
1 23
243 0
end_mutex_group
begin_mutex_group
bw
2
1 23
245 0
end_mutex_group
begin_mutex_group
bw
2
1 23
247 0
end_mutex_group
begin_mutex_group
bw
2
1 23
249 0
end_mutex_group
begin_mutex_group
bw
2
1 23
251 0
end_mutex_group
begin_mutex_group
bw
2
1 23
253 0
end_mutex_group
begin_mutex_group
bw
2
1 23
255 0
end_mutex_group
begin_mutex_group
bw
2
1 23
257 0
end_mutex_group
begin_mutex_group
bw
2
1 23
259 0
end_mutex_group
begin_mutex_group
bw
2
1 24
3 0
end_mutex_group
begin_mutex_group
bw
2
1 24
5 0
end_mutex_group
begin_mutex_group
bw
2
1 24
7 0
end_mutex_group
begin_mutex_group
bw
2
1 24
9 0
end_mutex_group
begin_mutex_group
bw
2
1 24
11 0
end_mutex_group
begin_mutex_group
bw
2
1 24
13 0
end_mutex_group
begin_mutex_group
bw
2
1 24
15 0
end_mutex_group
begin_mutex_group
bw
2
1 24
17 0
end_mutex_group
begin_mutex_group
bw
2
1 24
19 0
end_mutex_group
begin_mutex_group
bw
2
1 24
21 0
end_mutex_group
begin_mutex_group
bw
2
1 24
23 0
end_mutex_group
begin_mutex_group
bw
2
1 24
25 0
end_mutex_group
begin_mutex_group
bw
2
1 24
27 0
end_mutex_group
begin_mutex_group
bw
2
1 24
29 0
end_mutex_group
begin_mutex_group
bw
2
1 24
31 0
end_mutex_group
begin_mutex_group
bw
2
1 24
33 0
end_mutex_group
begin_mutex_group
bw
2
1 24
35 0
end_mutex_group
begin_mutex_group
bw
2
1 24
37 0
end_mutex_group
begin_mutex_group
bw
2
1 24
39 0
end_mutex_group
begin_mutex_group
bw
2
1 24
41 0
end_mutex_group
begin_mutex_group
bw
2
1 24
43 0
end_mutex_group
begin_mutex_group
bw
2
1 24
45 0
end_mutex_group
begin_mutex_group
bw
2
1 24
47 0
end_mutex_group
begin_mutex_group
bw
2
1 24
49 0
end_mutex_group
begin_mutex_group
bw
2
1 24
51 0
end_mutex_group
begin_mutex_group
bw
2
1 24
53 0
end_mutex_group
begin_mutex_group
bw
2
1 24
55 0
end_mutex_group
begin_mutex_group
bw
2
1 24
57 0
end_mutex_group
begin_mutex_group
bw
2
1 24
59 0
end_mutex_group
begin_mutex_group
bw
2
1 24
61 0
end_mutex_group
begin_mutex_group
bw
2
1 24
63 0
end_mutex_group
begin_mutex_group
bw
2
1 24
65 0
end_mutex_group
begin_mutex_group
bw
2
1 24
67 0
end_mutex_group
begin_mutex_group
bw
2
1 24
69 0
end_mutex_group
begin_mutex_group
bw
2
1 24
71 0
end_mutex_group
begin_mutex_group
bw
2
1 24
73 0
end_mutex_group
begin_mutex_group
bw
2
1 24
75 0
end_mutex_group
begin_mutex_group
bw
2
1 24
77 0
end_mutex_group
begin_mutex_group
bw
2
1 24
79 0
end_mutex_group
begin_mutex_group
bw
2
1 24
81 0
end_mutex_group
begin_mutex_group
bw
2
1 24
83 0
end_mutex_group
begin_mutex_group
bw
2
1 24
85 0
end_mutex_group
begin_mutex_group
bw
2
1 24
87 0
end_mutex_group
begin_mutex_group
bw
2
1 24
89 0
end_mutex_group
begin_mutex_group
bw
2
1 24
91 0
end_mutex_group
begin_mutex_group
bw
2
1 24
93 0
end_mutex_group
begin_mutex_group
bw
2
1 24
95 0
end_mutex_group
begin_mutex_group
bw
2
1 24
97 0
end_mutex_group
begin_mutex_group
bw
2
1 24
99 0
end_mutex_group
begin_mutex_group
bw
2
1 24
101 0
end_mutex_group
begin_mutex_group
bw
2
1 24
103 0
end_mutex_group
begin_mutex_group
bw
2
1 24
105 0
end_mutex_group
begin_mutex_group
bw
2
1 24
107 0
end_mutex_group
begin_mutex_group
bw
2
1 24
109 0
end_mutex_group
begin_mutex_group
bw
2
1 24
111 0
end_mutex_group
begin_mutex_group
bw
2
1 24
113 0
end_mutex_group
begin_mutex_group
bw
2
1 24
115 0
end_mutex_group
begin_mutex_group
bw
2
1 24
117 0
end_mutex_group
begin_mutex_group
bw
2
1 24
119 0
end_mutex_group
begin_mutex_group
bw
2
1 24
121 0
end_mutex_group
begin_mutex_group
bw
2
1 24
123 0
end_mutex_group
begin_mutex_group
bw
2
1 24
125 0
end_mutex_group
begin_mutex_group
bw
2
1 24
127 0
end_mutex_group
begin_mutex_group
bw
2
1 24
129 0
end_mutex_group
begin_mutex_group
bw
2
1 24
131 0
end_mutex_group
begin_mutex_group
bw
2
1 24
133 0
end_mutex_group
begin_mutex_group
bw
2
1 24
135 0
end_mutex_group
begin_mutex_group
bw
2
1 24
137 0
end_mutex_group
begin_mutex_group
bw
2
1 24
139 0
end_mutex_group
begin_mutex_group
bw
2
1 24
141 0
end_mutex_group
begin_mutex_group
bw
2
1 24
143 0
end_mutex_group
begin_mutex_group
bw
2
1 24
145 0
end_mutex_group
begin_mutex_group
bw
2
1 24
147 0
end_mutex_group
begin_mutex_group
bw
2
1 24
149 0
end_mutex_group
begin_mutex_group
bw
2
1 24
151 0
end_mutex_group
begin_mutex_group
bw
2
1 24
153 0
end_mutex_group
begin_mutex_group
bw
2
1 24
155 0
end_mutex_group
begin_mutex_group
bw
2
1 24
157 0
end_mutex_group
begin_mutex_group
bw
2
1 24
159 0
end_mutex_group
begin_mutex_group
bw
2
1 24
161 0
end_mutex_group
begin_mutex_group
bw
2
1 24
163 0
end_mutex_group
begin_mutex_group
bw
2
1 24
165 0
end_mutex_group
begin_mutex_group
bw
2
1 24
167 0
end_mutex_group
begin_mutex_group
bw
2
1 24
169 0
end_mutex_group
begin_mutex_group
bw
2
1 24
171 0
end_mutex_group
begin_mutex_group
bw
2
1 24
173 0
end_mutex_group
begin_mutex_group
bw
2
1 24
175 0
end_mutex_group
begin_mutex_group
bw
2
1 24
177 0
end_mutex_group
begin_mutex_group
bw
2
1 24
179 0
end_mutex_group
begin_mutex_group
bw
2
1 24
181 0
end_mutex_group
begin_mutex_group
bw
2
1 24
183 0
end_mutex_group
begin_mutex_group
bw
2
1 24
185 0
end_mutex_group
begin_mutex_group
bw
2
1 24
187 0
end_mutex_group
begin_mutex_group
bw
2
1 24
189 0
end_mutex_group
begin_mutex_group
bw
2
1 24
191 0
end_mutex_group
begin_mutex_group
bw
2
1 24
193 0
end_mutex_group
begin_mutex_group
bw
2
1 24
195 0
end_mutex_group
begin_mutex_group
bw
2
1 24
197 0
end_mutex_group
begin_mutex_group
bw
2
1 24
199 0
end_mutex_group
begin_mutex_group
bw
2
1 24
201 0
end_mutex_group
begin_mutex_group
bw
2
1 24
203 0
end_mutex_group
begin_mutex_group
bw
2
1 24
205 0
end_mutex_group
begin_mutex_group
bw
2
1 24
207 0
end_mutex_group
begin_mutex_group
bw
2
1 24
209 0
end_mutex_group
begin_mutex_group
bw
2
1 24
211 0
end_mutex_group
begin_mutex_group
bw
2
1 24
213 0
end_mutex_group
begin_mutex_group
bw
2
1 24
215 0
end_mutex_group
begin_mutex_group
bw
2
1 24
217 0
end_mutex_group
begin_mutex_group
bw
2
1 24
219 0
end_mutex_group
begin_mutex_group
bw
2
1 24
221 0
end_mutex_group
begin_mutex_group
bw
2
1 24
223 0
end_mutex_group
begin_mutex_group
bw
2
1 24
225 0
end_mutex_group
begin_mutex_group
bw
2
1 24
227 0
end_mutex_group
begin_mutex_group
bw
2
1 24
229 0
end_mutex_group
begin_mutex_group
bw
2
1 24
231 0
end_mutex_group
begin_mutex_group
bw
2
1 24
233 0
end_mutex_group
begin_mutex_group
bw
2
1 24
235 0
end_mutex_group
begin_mutex_group
bw
2
1 24
237 0
end_mutex_group
begin_mutex_group
bw
2
1 24
239 0
end_mutex_group
begin_mutex_group
bw
2
1 24
241 0
end_mutex_group
begin_mutex_group
bw
2
1 24
243 0
end_mutex_group
begin_mutex_group
bw
2
1 24
245 0
end_mutex_group
begin_mutex_group
bw
2
1 24
247 0
end_mutex_group
begin_mutex_group
bw
2
1 24
249 0
end_mutex_group
begin_mutex_group
bw
2
1 24
251 0
end_mutex_group
begin_mutex_group
bw
2
1 24
253 0
end_mutex_group
begin_mutex_group
bw
2
1 24
255 0
end_mutex_group
begin_mutex_group
bw
2
1 24
257 0
end_mutex_group
begin_mutex_group
bw
2
1 24
259 0
end_mutex_group
begin_mutex_group
bw
2
1 25
3 0
end_mutex_group
begin_mutex_group
bw
2
1 25
5 0
end_mutex_group
begin_mutex_group
bw
2
1 25
7 0
end_mutex_group
begin_mutex_group
bw
2
1 25
9 0
end_mutex_group
begin_mutex_group
bw
2
1 25
11 0
end_mutex_group
begin_mutex_group
bw
2
1 25
13 0
end_mutex_group
begin_mutex_group
bw
2
1 25
15 0
end_mutex_group
begin_mutex_group
bw
2
1 25
17 0
end_mutex_group
begin_mutex_group
bw
2
1 25
19 0
end_mutex_group
begin_mutex_group
bw
2
1 25
21 0
end_mutex_group
begin_mutex_group
bw
2
1 25
23 0
end_mutex_group
begin_mutex_group
bw
2
1 25
25 0
end_mutex_group
begin_mutex_group
bw
2
1 25
27 0
end_mutex_group
begin_mutex_group
bw
2
1 25
29 0
end_mutex_group
begin_mutex_group
bw
2
1 25
31 0
end_mutex_group
begin_mutex_group
bw
2
1 25
33 0
end_mutex_group
begin_mutex_group
bw
2
1 25
35 0
end_mutex_group
begin_mutex_group
bw
2
1 25
37 0
end_mutex_group
begin_mutex_group
bw
2
1 25
39 0
end_mutex_group
begin_mutex_group
bw
2
1 25
41 0
end_mutex_group
begin_mutex_group
bw
2
1 25
43 0
end_mutex_group
begin_mutex_group
bw
2
1 25
45 0
end_mutex_group
begin_mutex_group
bw
2
1 25
47 0
end_mutex_group
begin_mutex_group
bw
2
1 25
49 0
end_mutex_group
begin_mutex_group
bw
2
1 25
51 0
end_mutex_group
begin_mutex_group
bw
2
1 25
53 0
end_mutex_group
begin_mutex_group
bw
2
1 25
55 0
end_mutex_group
begin_mutex_group
bw
2
1 25
57 0
end_mutex_group
begin_mutex_group
bw
2
1 25
59 0
end_mutex_group
begin_mutex_group
bw
2
1 25
61 0
end_mutex_group
begin_mutex_group
bw
2
1 25
63 0
end_mutex_group
begin_mutex_group
bw
2
1 25
65 0
end_mutex_group
begin_mutex_group
bw
2
1 25
67 0
end_mutex_group
begin_mutex_group
bw
2
1 25
69 0
end_mutex_group
begin_mutex_group
bw
2
1 25
71 0
end_mutex_group
begin_mutex_group
bw
2
1 25
73 0
end_mutex_group
begin_mutex_group
bw
2
1 25
75 0
end_mutex_group
begin_mutex_group
bw
2
1 25
77 0
end_mutex_group
begin_mutex_group
bw
2
1 25
79 0
end_mutex_group
begin_mutex_group
bw
2
1 25
81 0
end_mutex_group
begin_mutex_group
bw
2
1 25
83 0
end_mutex_group
begin_mutex_group
bw
2
1 25
85 0
end_mutex_group
begin_mutex_group
bw
2
1 25
87 0
end_mutex_group
begin_mutex_group
bw
2
1 25
89 0
end_mutex_group
begin_mutex_group
bw
2
1 25
91 0
end_mutex_group
begin_mutex_group
bw
2
1 25
93 0
end_mutex_group
begin_mutex_group
bw
2
1 25
95 0
end_mutex_group
begin_mutex_group
bw
2
1 25
97 0
end_mutex_group
begin_mutex_group
bw
2
1 25
99 0
end_mutex_group
begin_mutex_group
bw
2
1 25
101 0
end_mutex_group
begin_mutex_group
bw
2
1 25
103 0
end_mutex_group
begin_mutex_group
bw
2
1 25
105 0
end_mutex_group
begin_mutex_group
bw
2
1 25
107 0
end_mutex_group
begin_mutex_group
bw
2
1 25
109 0
end_mutex_group
begin_mutex_group
bw
2
1 25
111 0
end_mutex_group
begin_mutex_group
bw
2
1 25
113 0
end_mutex_group
begin_mutex_group
bw
2
1 25
115 0
end_mutex_group
begin_mutex_group
bw
2
1 25
117 0
end_mutex_group
begin_mutex_group
bw
2
1 25
119 0
end_mutex_group
begin_mutex_group
bw
2
1 25
121 0
end_mutex_group
begin_mutex_group
bw
2
1 25
123 0
end_mutex_group
begin_mutex_group
bw
2
1 25
125 0
end_mutex_group
begin_mutex_group
bw
2
1 25
127 0
end_mutex_group
begin_mutex_group
bw
2
1 25
129 0
end_mutex_group
begin_mutex_group
bw
2
1 25
131 0
end_mutex_group
begin_mutex_group
bw
2
1 25
133 0
end_mutex_group
begin_mutex_group
bw
2
1 25
135 0
end_mutex_group
begin_mutex_group
bw
2
1 25
137 0
end_mutex_group
begin_mutex_group
bw
2
1 25
139 0
end_mutex_group
begin_mutex_group
bw
2
1 25
141 0
end_mutex_group
begin_mutex_group
bw
2
1 25
143 0
end_mutex_group
begin_mutex_group
bw
2
1 25
145 0
end_mutex_group
begin_mutex_group
bw
2
1 25
147 0
end_mutex_group
begin_mutex_group
bw
2
1 25
149 0
end_mutex_group
begin_mutex_group
bw
2
1 25
151 0
end_mutex_group
begin_mutex_group
bw
2
1 25
153 0
end_mutex_group
begin_mutex_group
bw
2
1 25
155 0
end_mutex_group
begin_mutex_group
bw
2
1 25
157 0
end_mutex_group
begin_mutex_group
bw
2
1 25
159 0
end_mutex_group
begin_mutex_group
bw
2
1 25
161 0
end_mutex_group
begin_mutex_group
bw
2
1 25
163 0
end_mutex_group
begin_mutex_group
bw
2
1 25
165 0
end_mutex_group
begin_mutex_group
bw
2
1 25
167 0
end_mutex_group
begin_mutex_group
bw
2
1 25
169 0
end_mutex_group
begin_mutex_group
bw
2
1 25
171 0
end_mutex_group
begin_mutex_group
bw
2
1 25
173 0
end_mutex_group
begin_mutex_group
bw
2
1 25
175 0
end_mutex_group
begin_mutex_group
bw
2
1 25
177 0
end_mutex_group
begin_mutex_group
bw
2
1 25
179 0
end_mutex_group
begin_mutex_group
bw
2
1 25
181 0
end_mutex_group
begin_mutex_group
bw
2
1 25
183 0
end_mutex_group
begin_mutex_group
bw
2
1 25
185 0
end_mutex_group
begin_mutex_group
bw
2
1 25
187 0
end_mutex_group
begin_mutex_group
bw
2
1 25
189 0
end_mutex_group
begin_mutex_group
bw
2
1 25
191 0
end_mutex_group
begin_mutex_group
bw
2
1 25
193 0
end_mutex_group
begin_mutex_group
bw
2
1 25
195 0
end_mutex_group
begin_mutex_group
bw
2
1 25
197 0
end_mutex_group
begin_mutex_group
bw
2
1 25
199 0
end_mutex_group
begin_mutex_group
bw
2
1 25
201 0
end_mutex_group
begin_mutex_group
bw
2
1 25
203 0
end_mutex_group
begin_mutex_group
bw
2
1 25
205 0
end_mutex_group
begin_mutex_group
bw
2
1 25
207 0
end_mutex_group
begin_mutex_group
bw
2
1 25
209 0
end_mutex_group
begin_mutex_group
bw
2
1 25
211 0
end_mutex_group
begin_mutex_group
bw
2
1 25
213 0
end_mutex_group
begin_mutex_group
bw
2
1 25
215 0
end_mutex_group
begin_mutex_group
bw
2
1 25
217 0
end_mutex_group
begin_mutex_group
bw
2
1 25
219 0
end_mutex_group
begin_mutex_group
bw
2
1 25
221 0
end_mutex_group
begin_mutex_group
bw
2
1 25
223 0
end_mutex_group
begin_mutex_group
bw
2
1 25
225 0
end_mutex_group
begin_mutex_group
bw
2
1 25
227 0
end_mutex_group
begin_mutex_group
bw
2
1 25
229 0
end_mutex_group
begin_mutex_group
bw
2
1 25
231 0
end_mutex_group
begin_mutex_group
bw
2
1 25
233 0
end_mutex_group
begin_mutex_group
bw
2
1 25
235 0
end_mutex_group
begin_mutex_group
bw
2
1 25
237 0
end_mutex_group
begin_mutex_group
bw
2
1 25
239 0
end_mutex_group
begin_mutex_group
bw
2
1 25
241 0
end_mutex_group
begin_mutex_group
bw
2
1 25
243 0
end_mutex_group
begin_mutex_group
bw
2
1 25
245 0
end_mutex_group
begin_mutex_group
bw
2
1 25
247 0
end_mutex_group
begin_mutex_group
bw
2
1 25
249 0
end_mutex_group
begin_mutex_group
bw
2
1 25
251 0
end_mutex_group
begin_mutex_group
bw
2
1 25
253 0
end_mutex_group
begin_mutex_group
bw
2
1 25
255 0
end_mutex_group
begin_mutex_group
bw
2
1 25
257 0
end_mutex_group
begin_mutex_group
bw
2
1 25
259 0
end_mutex_group
begin_mutex_group
bw
2
1 26
3 0
end_mutex_group
begin_mutex_group
bw
2
1 26
5 0
end_mutex_group
begin_mutex_group
bw
2
1 26
7 0
end_mutex_group
begin_mutex_group
bw
2
1 26
9 0
end_mutex_group
begin_mutex_group
bw
2
1 26
11 0
end_mutex_group
begin_mutex_group
bw
2
1 26
13 0
end_mutex_group
begin_mutex_group
bw
2
1 26
15 0
end_mutex_group
begin_mutex_group
bw
2
1 26
17 0
end_mutex_group
begin_mutex_group
bw
2
1 26
19 0
end_mutex_group
begin_mutex_group
bw
2
1 26
21 0
end_mutex_group
begin_mutex_group
bw
2
1 26
23 0
end_mutex_group
begin_mutex_group
bw
2
1 26
25 0
end_mutex_group
begin_mutex_group
bw
2
1 26
27 0
end_mutex_group
begin_mutex_group
bw
2
1 26
29 0
end_mutex_group
begin_mutex_group
bw
2
1 26
31 0
end_mutex_group
begin_mutex_group
bw
2
1 26
33 0
end_mutex_group
begin_mutex_group
bw
2
1 26
35 0
end_mutex_group
begin_mutex_group
bw
2
1 26
37 0
end_mutex_group
begin_mutex_group
bw
2
1 26
39 0
end_mutex_group
begin_mutex_group
bw
2
1 26
41 0
end_mutex_group
begin_mutex_group
bw
2
1 26
43 0
end_mutex_group
begin_mutex_group
bw
2
1 26
45 0
end_mutex_group
begin_mutex_group
bw
2
1 26
47 0
end_mutex_group
begin_mutex_group
bw
2
1 26
49 0
end_mutex_group
begin_mutex_group
bw
2
1 26
51 0
end_mutex_group
begin_mutex_group
bw
2
1 26
53 0
end_mutex_group
begin_mutex_group
bw
2
1 26
55 0
end_mutex_group
begin_mutex_group
bw
2
1 26
57 0
end_mutex_group
begin_mutex_group
bw
2
1 26
59 0
end_mutex_group
begin_mutex_group
bw
2
1 26
61 0
end_mutex_group
begin_mutex_group
bw
2
1 26
63 0
end_mutex_group
begin_mutex_group
bw
2
1 26
65 0
end_mutex_group
begin_mutex_group
bw
2
1 26
67 0
end_mutex_group
begin_mutex_group
bw
2
1 26
69 0
end_mutex_group
begin_mutex_group
bw
2
1 26
71 0
end_mutex_group
begin_mutex_group
bw
2
1 26
73 0
end_mutex_group
begin_mutex_group
bw
2
1 26
75 0
end_mutex_group
begin_mutex_group
bw
2
1 26
77 0
end_mutex_group
begin_mutex_group
bw
2
1 26
79 0
end_mutex_group
begin_mutex_group
bw
2
1 26
81 0
end_mutex_group
begin_mutex_group
bw
2
1 26
83 0
end_mutex_group
begin_mutex_group
bw
2
1 26
85 0
end_mutex_group
begin_mutex_group
bw
2
1 26
87 0
end_mutex_group
begin_mutex_group
bw
2
1 26
89 0
end_mutex_group
begin_mutex_group
bw
2
1 26
91 0
end_mutex_group
begin_mutex_group
bw
2
1 26
93 0
end_mutex_group
begin_mutex_group
bw
2
1 26
95 0
end_mutex_group
begin_mutex_group
bw
2
1 26
97 0
end_mutex_group
begin_mutex_group
bw
2
1 26
99 0
end_mutex_group
begin_mutex_group
bw
2
1 26
101 0
end_mutex_group
begin_mutex_group
bw
2
1 26
103 0
end_mutex_group
begin_mutex_group
bw
2
1 26
105 0
end_mutex_group
begin_mutex_group
bw
2
1 26
107 0
end_mutex_group
begin_mutex_group
bw
2
1 26
109 0
end_mutex_group
begin_mutex_group
bw
2
1 26
111 0
end_mutex_group
begin_mutex_group
bw
2
1 26
113 0
end_mutex_group
begin_mutex_group
bw
2
1 26
115 0
end_mutex_group
begin_mutex_group
bw
2
1 26
117 0
end_mutex_group
begin_mutex_group
bw
2
1 26
119 0
end_mutex_group
begin_mutex_group
bw
2
1 26
121 0
end_mutex_group
begin_mutex_group
bw
2
1 26
123 0
end_mutex_group
begin_mutex_group
bw
2
1 26
125 0
end_mutex_group
begin_mutex_group
bw
2
1 26
127 0
end_mutex_group
begin_mutex_group
bw
2
1 26
129 0
end_mutex_group
begin_mutex_group
bw
2
1 26
131 0
end_mutex_group
begin_mutex_group
bw
2
1 26
133 0
end_mutex_group
begin_mutex_group
bw
2
1 26
135 0
end_mutex_group
begin_mutex_group
bw
2
1 26
137 0
end_mutex_group
begin_mutex_group
bw
2
1 26
139 0
end_mutex_group
begin_mutex_group
bw
2
1 26
141 0
end_mutex_group
begin_mutex_group
bw
2
1 26
143 0
end_mutex_group
begin_mutex_group
bw
2
1 26
145 0
end_mutex_group
begin_mutex_group
bw
2
1 26
147 0
end_mutex_group
begin_mutex_group
bw
2
1 26
149 0
end_mutex_group
begin_mutex_group
bw
2
1 26
151 0
end_mutex_group
begin_mutex_group
bw
2
1 26
153 0
end_mutex_group
begin_mutex_group
bw
2
1 26
155 0
end_mutex_group
begin_mutex_group
bw
2
1 26
157 0
end_mutex_group
begin_mutex_group
bw
2
1 26
159 0
end_mutex_group
begin_mutex_group
bw
2
1 26
161 0
end_mutex_group
begin_mutex_group
bw
2
1 26
163 0
end_mutex_group
begin_mutex_group
bw
2
1 26
165 0
end_mutex_group
begin_mutex_group
bw
2
1 26
167 0
end_mutex_group
begin_mutex_group
bw
2
1 26
169 0
end_mutex_group
begin_mutex_group
bw
2
1 26
171 0
end_mutex_group
begin_mutex_group
bw
2
1 26
173 0
end_mutex_group
begin_mutex_group
bw
2
1 26
175 0
end_mutex_group
begin_mutex_group
bw
2
1 26
177 0
end_mutex_group
begin_mutex_group
bw
2
1 26
179 0
end_mutex_group
begin_mutex_group
bw
2
1 26
181 0
end_mutex_group
begin_mutex_group
bw
2
1 26
183 0
end_mutex_group
begin_mutex_group
bw
2
1 26
185 0
end_mutex_group
begin_mutex_group
bw
2
1 26
187 0
end_mutex_group
begin_mutex_group
bw
2
1 26
189 0
end_mutex_group
begin_mutex_group
bw
2
1 26
191 0
end_mutex_group
begin_mutex_group
bw
2
1 26
193 0
end_mutex_group
begin_mutex_group
bw
2
1 26
195 0
end_mutex_group
begin_mutex_group
bw
2
1 26
197 0
end_mutex_group
begin_mutex_group
bw
2
1 26
199 0
end_mutex_group
begin_mutex_group
bw
2
1 26
201 0
end_mutex_group
begin_mutex_group
bw
2
1 26
203 0
end_mutex_group
begin_mutex_group
bw
2
1 26
205 0
end_mutex_group
begin_mutex_group
bw
2
1 26
207 0
end_mutex_group
begin_mutex_group
bw
2
1 26
209 0
end_mutex_group
begin_mutex_group
bw
2
1 26
211 0
end_mutex_group
begin_mutex_group
bw
2
1 26
213 0
end_mutex_group
begin_mutex_group
bw
2
1 26
215 0
end_mutex_group
begin_mutex_group
bw
2
1 26
217 0
end_mutex_group
begin_mutex_group
bw
2
1 26
219 0
end_mutex_group
begin_mutex_group
bw
2
1 26
221 0
end_mutex_group
begin_mutex_group
bw
2
1 26
223 0
end_mutex_group
begin_mutex_group
bw
2
1 26
225 0
end_mutex_group
begin_mutex_group
bw
2
1 26
227 0
end_mutex_group
begin_mutex_group
bw
2
1 26
229 0
end_mutex_group
begin_mutex_group
bw
2
1 26
231 0
end_mutex_group
begin_mutex_group
bw
2
1 26
233 0
end_mutex_group
begin_mutex_group
bw
2
1 26
235 0
end_mutex_group
begin_mutex_group
bw
2
1 26
237 0
end_mutex_group
begin_mutex_group
bw
2
1 26
239 0
end_mutex_group
begin_mutex_group
bw
2
1 26
241 0
end_mutex_group
begin_mutex_group
bw
2
1 26
243 0
end_mutex_group
begin_mutex_group
bw
2
1 26
245 0
end_mutex_group
begin_mutex_group
bw
2
1 26
247 0
end_mutex_group
begin_mutex_group
bw
2
1 26
249 0
end_mutex_group
begin_mutex_group
bw
2
1 26
251 0
end_mutex_group
begin_mutex_group
bw
2
1 26
253 0
end_mutex_group
begin_mutex_group
bw
2
1 26
255 0
end_mutex_group
begin_mutex_group
bw
2
1 26
257 0
end_mutex_group
begin_mutex_group
bw
2
1 26
259 0
end_mutex_group
begin_mutex_group
bw
2
1 27
3 0
end_mutex_group
begin_mutex_group
bw
2
1 27
5 0
end_mutex_group
begin_mutex_group
bw
2
1 27
7 0
end_mutex_group
begin_mutex_group
bw
2
1 27
9 0
end_mutex_group
begin_mutex_group
bw
2
1 27
11 0
end_mutex_group
begin_mutex_group
bw
2
1 27
13 0
end_mutex_group
begin_mutex_group
bw
2
1 27
15 0
end_mutex_group
begin_mutex_group
bw
2
1 27
17 0
end_mutex_group
begin_mutex_group
bw
2
1 27
19 0
end_mutex_group
begin_mutex_group
bw
2
1 27
21 0
end_mutex_group
begin_mutex_group
bw
2
1 27
23 0
end_mutex_group
begin_mutex_group
bw
2
1 27
25 0
end_mutex_group
begin_mutex_group
bw
2
1 27
27 0
end_mutex_group
begin_mutex_group
bw
2
1 27
29 0
end_mutex_group
begin_mutex_group
bw
2
1 27
31 0
end_mutex_group
begin_mutex_group
bw
2
1 27
33 0
end_mutex_group
begin_mutex_group
bw
2
1 27
35 0
end_mutex_group
begin_mutex_group
bw
2
1 27
37 0
end_mutex_group
begin_mutex_group
bw
2
1 27
39 0
end_mutex_group
begin_mutex_group
bw
2
1 27
41 0
end_mutex_group
begin_mutex_group
bw
2
1 27
43 0
end_mutex_group
begin_mutex_group
bw
2
1 27
45 0
end_mutex_group
begin_mutex_group
bw
2
1 27
47 0
end_mutex_group
begin_mutex_group
bw
2
1 27
49 0
end_mutex_group
begin_mutex_group
bw
2
1 27
51 0
end_mutex_group
begin_mutex_group
bw
2
1 27
53 0
end_mutex_group
begin_mutex_group
bw
2
1 27
55 0
end_mutex_group
begin_mutex_group
bw
2
1 27
57 0
end_mutex_group
begin_mutex_group
bw
2
1 27
59 0
end_mutex_group
begin_mutex_group
bw
2
1 27
61 0
end_mutex_group
begin_mutex_group
bw
2
1 27
63 0
end_mutex_group
begin_mutex_group
bw
2
1 27
65 0
end_mutex_group
begin_mutex_group
bw
2
1 27
67 0
end_mutex_group
begin_mutex_group
bw
2
1 27
69 0
end_mutex_group
begin_mutex_group
bw
2
1 27
71 0
end_mutex_group
begin_mutex_group
bw
2
1 27
73 0
end_mutex_group
begin_mutex_group
bw
2
1 27
75 0
end_mutex_group
begin_mutex_group
bw
2
1 27
77 0
end_mutex_group
begin_mutex_group
bw
2
1 27
79 0
end_mutex_group
begin_mutex_group
bw
2
1 27
81 0
end_mutex_group
begin_mutex_group
bw
2
1 27
83 0
end_mutex_group
begin_mutex_group
bw
2
1 27
85 0
end_mutex_group
begin_mutex_group
bw
2
1 27
87 0
end_mutex_group
begin_mutex_group
bw
2
1 27
89 0
end_mutex_group
begin_mutex_group
bw
2
1 27
91 0
end_mutex_group
begin_mutex_group
bw
2
1 27
93 0
end_mutex_group
begin_mutex_group
bw
2
1 27
95 0
end_mutex_group
begin_mutex_group
bw
2
1 27
97 0
end_mutex_group
begin_mutex_group
bw
2
1 27
99 0
end_mutex_group
begin_mutex_group
bw
2
1 27
101 0
end_mutex_group
begin_mutex_group
bw
2
1 27
103 0
end_mutex_group
begin_mutex_group
bw
2
1 27
105 0
end_mutex_group
begin_mutex_group
bw
2
1 27
107 0
end_mutex_group
begin_mutex_group
bw
2
1 27
109 0
end_mutex_group
begin_mutex_group
bw
2
1 27
111 0
end_mutex_group
begin_mutex_group
bw
2
1 27
113 0
end_mutex_group
begin_mutex_group
bw
2
1 27
115 0
end_mutex_group
begin_mutex_group
bw
2
1 27
117 0
end_mutex_group
begin_mutex_group
bw
2
1 27
119 0
end_mutex_group
begin_mutex_group
bw
2
1 27
121 0
end_mutex_group
begin_mutex_group
bw
2
1 27
123 0
end_mutex_group
begin_mutex_group
bw
2
1 27
125 0
end_mutex_group
begin_mutex_group
bw
2
1 27
127 0
end_mutex_group
begin_mutex_group
bw
2
1 27
129 0
end_mutex_group
begin_mutex_group
bw
2
1 27
131 0
end_mutex_group
begin_mutex_group
bw
2
1 27
133 0
end_mutex_group
begin_mutex_group
bw
2
1 27
135 0
end_mutex_group
begin_mutex_group
bw
2
1 27
137 0
end_mutex_group
begin_mutex_group
bw
2
1 27
139 0
end_mutex_group
begin_mutex_group
bw
2
1 27
141 0
end_mutex_group
begin_mutex_group
bw
2
1 27
143 0
end_mutex_group
begin_mutex_group
bw
2
1 27
145 0
end_mutex_group
begin_mutex_group
bw
2
1 27
147 0
end_mutex_group
begin_mutex_group
bw
2
1 27
149 0
end_mutex_group
begin_mutex_group
bw
2
1 27
151 0
end_mutex_group
begin_mutex_group
bw
2
1 27
153 0
end_mutex_group
begin_mutex_group
bw
2
1 27
155 0
end_mutex_group
begin_mutex_group
bw
2
1 27
157 0
end_mutex_group
begin_mutex_group
bw
2
1 27
159 0
end_mutex_group
begin_mutex_group
bw
2
1 27
161 0
end_mutex_group
begin_mutex_group
bw
2
1 27
163 0
end_mutex_group
begin_mutex_group
bw
2
1 27
165 0
end_mutex_group
begin_mutex_group
bw
2
1 27
167 0
end_mutex_group
begin_mutex_group
bw
2
1 27
169 0
end_mutex_group
begin_mutex_group
bw
2
1 27
171 0
end_mutex_group
begin_mutex_group
bw
2
1 27
173 0
end_mutex_group
begin_mutex_group
bw
2
1 27
175 0
end_mutex_group
begin_mutex_group
bw
2
1 27
177 0
end_mutex_group
begin_mutex_group
bw
2
1 27
179 0
end_mutex_group
begin_mutex_group
bw
2
1 27
181 0
end_mutex_group
begin_mutex_group
bw
2
1 27
183 0
end_mutex_group
begin_mutex_group
bw
2
1 27
185 0
end_mutex_group
begin_mutex_group
bw
2
1 27
187 0
end_mutex_group
begin_mutex_group
bw
2
1 27
189 0
end_mutex_group
begin_mutex_group
bw
2
1 27
191 0
end_mutex_group
begin_mutex_group
bw
2
1 27
193 0
end_mutex_group
begin_mutex_group
bw
2
1 27
195 0
end_mutex_group
begin_mutex_group
bw
2
1 27
197 0
end_mutex_group
begin_mutex_group
bw
2
1 27
199 0
end_mutex_group
begin_mutex_group
bw
2
1 27
201 0
end_mutex_group
begin_mutex_group
bw
2
1 27
203 0
end_mutex_group
begin_mutex_group
bw
2
1 27
205 0
end_mutex_group
begin_mutex_group
bw
2
1 27
207 0
end_mutex_group
begin_mutex_group
bw
2
1 27
209 0
end_mutex_group
begin_mutex_group
bw
2
1 27
211 0
end_mutex_group
begin_mutex_group
bw
2
1 27
213 0
end_mutex_group
begin_mutex_group
bw
2
1 27
215 0
end_mutex_group
begin_mutex_group
bw
2
1 27
217 0
end_mutex_group
begin_mutex_group
bw
2
1 27
219 0
end_mutex_group
begin_mutex_group
bw
2
1 27
221 0
end_mutex_group
begin_mutex_group
bw
2
1 27
223 0
end_mutex_group
begin_mutex_group
bw
2
1 27
225 0
end_mutex_group
begin_mutex_group
bw
2
1 27
227 0
end_mutex_group
begin_mutex_group
bw
2
1 27
229 0
end_mutex_group
begin_mutex_group
bw
2
1 27
231 0
end_mutex_group
begin_mutex_group
bw
2
1 27
233 0
end_mutex_group
begin_mutex_group
bw
2
1 27
235 0
end_mutex_group
begin_mutex_group
bw
2
1 27
237 0
end_mutex_group
begin_mutex_group
bw
2
1 27
239 0
end_mutex_group
begin_mutex_group
bw
2
1 27
241 0
end_mutex_group
begin_mutex_group
bw
2
1 27
243 0
end_mutex_group
begin_mutex_group
bw
2
1 27
245 0
end_mutex_group
begin_mutex_group
bw
2
1 27
247 0
end_mutex_group
begin_mutex_group
bw
2
1 27
249 0
end_mutex_group
begin_mutex_group
bw
2
1 27
251 0
end_mutex_group
begin_mutex_group
bw
2
1 27
253 0
end_mutex_group
begin_mutex_group
bw
2
1 27
255 0
end_mutex_group
begin_mutex_group
bw
2
1 27
257 0
end_mutex_group
begin_mutex_group
bw
2
1 27
259 0
end_mutex_group
begin_mutex_group
bw
2
1 28
3 0
end_mutex_group
begin_mutex_group
bw
2
1 28
5 0
end_mutex_group
begin_mutex_group
bw
2
1 28
7 0
end_mutex_group
begin_mutex_group
bw
2
1 28
9 0
end_mutex_group
begin_mutex_group
bw
2
1 28
11 0
end_mutex_group
begin_mutex_group
bw
2
1 28
13 0
end_mutex_group
begin_mutex_group
bw
2
1 28
15 0
end_mutex_group
begin_mutex_group
bw
2
1 28
17 0
end_mutex_group
begin_mutex_group
bw
2
1 28
19 0
end_mutex_group
begin_mutex_group
bw
2
1 28
21 0
end_mutex_group
begin_mutex_group
bw
2
1 28
23 0
end_mutex_group
begin_mutex_group
bw
2
1 28
25 0
end_mutex_group
begin_mutex_group
bw
2
1 28
27 0
end_mutex_group
begin_mutex_group
bw
2
1 28
29 0
end_mutex_group
begin_mutex_group
bw
2
1 28
31 0
end_mutex_group
begin_mutex_group
bw
2
1 28
33 0
end_mutex_group
begin_mutex_group
bw
2
1 28
35 0
end_mutex_group
begin_mutex_group
bw
2
1 28
37 0
end_mutex_group
begin_mutex_group
bw
2
1 28
39 0
end_mutex_group
begin_mutex_group
bw
2
1 28
41 0
end_mutex_group
begin_mutex_group
bw
2
1 28
43 0
end_mutex_group
begin_mutex_group
bw
2
1 28
45 0
end_mutex_group
begin_mutex_group
bw
2
1 28
47 0
end_mutex_group
begin_mutex_group
bw
2
1 28
49 0
end_mutex_group
begin_mutex_group
bw
2
1 28
51 0
end_mutex_group
begin_mutex_group
bw
2
1 28
53 0
end_mutex_group
begin_mutex_group
bw
2
1 28
55 0
end_mutex_group
begin_mutex_group
bw
2
1 28
57 0
end_mutex_group
begin_mutex_group
bw
2
1 28
59 0
end_mutex_group
begin_mutex_group
bw
2
1 28
61 0
end_mutex_group
begin_mutex_group
bw
2
1 28
63 0
end_mutex_group
begin_mutex_group
bw
2
1 28
65 0
end_mutex_group
begin_mutex_group
bw
2
1 28
67 0
end_mutex_group
begin_mutex_group
bw
2
1 28
69 0
end_mutex_group
begin_mutex_group
bw
2
1 28
71 0
end_mutex_group
begin_mutex_group
bw
2
1 28
73 0
end_mutex_group
begin_mutex_group
bw
2
1 28
75 0
end_mutex_group
begin_mutex_group
bw
2
1 28
77 0
end_mutex_group
begin_mutex_group
bw
2
1 28
79 0
end_mutex_group
begin_mutex_group
bw
2
1 28
81 0
end_mutex_group
begin_mutex_group
bw
2
1 28
83 0
end_mutex_group
begin_mutex_group
bw
2
1 28
85 0
end_mutex_group
begin_mutex_group
bw
2
1 28
87 0
end_mutex_group
begin_mutex_group
bw
2
1 28
89 0
end_mutex_group
begin_mutex_group
bw
2
1 28
91 0
end_mutex_group
begin_mutex_group
bw
2
1 28
93 0
end_mutex_group
begin_mutex_group
bw
2
1 28
95 0
end_mutex_group
begin_mutex_group
bw
2
1 28
97 0
end_mutex_group
begin_mutex_group
bw
2
1 28
99 0
end_mutex_group
begin_mutex_group
bw
2
1 28
101 0
end_mutex_group
begin_mutex_group
bw
2
1 28
103 0
end_mutex_group
begin_mutex_group
bw
2
1 28
105 0
end_mutex_group
begin_mutex_group
bw
2
1 28
107 0
end_mutex_group
begin_mutex_group
bw
2
1 28
109 0
end_mutex_group
begin_mutex_group
bw
2
1 28
111 0
end_mutex_group
begin_mutex_group
bw
2
1 28
113 0
end_mutex_group
begin_mutex_group
bw
2
1 28
115 0
end_mutex_group
begin_mutex_group
bw
2
1 28
117 0
end_mutex_group
begin_mutex_group
bw
2
1 28
119 0
end_mutex_group
begin_mutex_group
bw
2
1 28
121 0
end_mutex_group
begin_mutex_group
bw
2
1 28
123 0
end_mutex_group
begin_mutex_group
bw
2
1 28
125 0
end_mutex_group
begin_mutex_group
bw
2
1 28
127 0
end_mutex_group
begin_mutex_group
bw
2
1 28
129 0
end_mutex_group
begin_mutex_group
bw
2
1 28
131 0
end_mutex_group
begin_mutex_group
bw
2
1 28
133 0
end_mutex_group
begin_mutex_group
bw
2
1 28
135 0
end_mutex_group
begin_mutex_group
bw
2
1 28
137 0
end_mutex_group
begin_mutex_group
bw
2
1 28
139 0
end_mutex_group
begin_mutex_group
bw
2
1 28
141 0
end_mutex_group
begin_mutex_group
bw
2
1 28
143 0
end_mutex_group
begin_mutex_group
bw
2
1 28
145 0
end_mutex_group
begin_mutex_group
bw
2
1 28
147 0
end_mutex_group
begin_mutex_group
bw
2
1 28
149 0
end_mutex_group
begin_mutex_group
bw
2
1 28
151 0
end_mutex_group
begin_mutex_group
bw
2
1 28
153 0
end_mutex_group
begin_mutex_group
bw
2
1 28
155 0
end_mutex_group
begin_mutex_group
bw
2
1 28
157 0
end_mutex_group
begin_mutex_group
bw
2
1 28
159 0
end_mutex_group
begin_mutex_group
bw
2
1 28
161 0
end_mutex_group
begin_mutex_group
bw
2
1 28
163 0
end_mutex_group
begin_mutex_group
bw
2
1 28
165 0
end_mutex_group
begin_mutex_group
bw
2
1 28
167 0
end_mutex_group
begin_mutex_group
bw
2
1 28
169 0
end_mutex_group
begin_mutex_group
bw
2
1 28
171 0
end_mutex_group
begin_mutex_group
bw
2
1 28
173 0
end_mutex_group
begin_mutex_group
bw
2
1 28
175 0
end_mutex_group
begin_mutex_group
bw
2
1 28
177 0
end_mutex_group
begin_mutex_group
bw
2
1 28
179 0
end_mutex_group
begin_mutex_group
bw
2
1 28
181 0
end_mutex_group
begin_mutex_group
bw
2
1 28
183 0
end_mutex_group
begin_mutex_group
bw
2
1 28
185 0
end_mutex_group
begin_mutex_group
bw
2
1 28
187 0
end_mutex_group
begin_mutex_group
bw
2
1 28
189 0
end_mutex_group
begin_mutex_group
bw
2
1 28
191 0
end_mutex_group
begin_mutex_group
bw
2
1 28
193 0
end_mutex_group
begin_mutex_group
bw
2
1 28
195 0
end_mutex_group
begin_mutex_group
bw
2
1 28
197 0
end_mutex_group
begin_mutex_group
bw
2
1 28
199 0
end_mutex_group
begin_mutex_group
bw
2
1 28
201 0
end_mutex_group
begin_mutex_group
bw
2
1 28
203 0
end_mutex_group
begin_mutex_group
bw
2
1 28
205 0
end_mutex_group
begin_mutex_group
bw
2
1 28
207 0
end_mutex_group
begin_mutex_group
bw
2
1 28
209 0
end_mutex_group
begin_mutex_group
bw
2
1 28
211 0
end_mutex_group
begin_mutex_group
bw
2
1 28
213 0
end_mutex_group
begin_mutex_group
bw
2
1 28
215 0
end_mutex_group
begin_mutex_group
bw
2
1 28
217 0
end_mutex_group
begin_mutex_group
bw
2
1 28
219 0
end_mutex_group
begin_mutex_group
bw
2
1 28
221 0
end_mutex_group
begin_mutex_group
bw
2
1 28
223 0
end_mutex_group
begin_mutex_group
bw
2
1 28
225 0
end_mutex_group
begin_mutex_group
bw
2
1 28
227 0
end_mutex_group
begin_mutex_group
bw
2
1 28
229 0
end_mutex_group
begin_mutex_group
bw
2
1 28
231 0
end_mutex_group
begin_mutex_group
bw
2
1 28
233 0
end_mutex_group
begin_mutex_group
bw
2
1 28
235 0
end_mutex_group
begin_mutex_group
bw
2
1 28
237 0
end_mutex_group
begin_mutex_group
bw
2
1 28
239 0
end_mutex_group
begin_mutex_group
bw
2
1 28
241 0
end_mutex_group
begin_mutex_group
bw
2
1 28
243 0
end_mutex_group
begin_mutex_group
bw
2
1 28
245 0
end_mutex_group
begin_mutex_group
bw
2
1 28
247 0
end_mutex_group
begin_mutex_group
bw
2
1 28
249 0
end_mutex_group
begin_mutex_group
bw
2
1 28
251 0
end_mutex_group
begin_mutex_group
bw
2
1 28
253 0
end_mutex_group
begin_mutex_group
bw
2
1 28
255 0
end_mutex_group
begin_mutex_group
bw
2
1 28
257 0
end_mutex_group
begin_mutex_group
bw
2
1 28
259 0
end_mutex_group
begin_mutex_group
bw
2
1 29
3 0
end_mutex_group
begin_mutex_group
bw
2
1 29
5 0
end_mutex_group
begin_mutex_group
bw
2
1 29
7 0
end_mutex_group
begin_mutex_group
bw
2
1 29
9 0
end_mutex_group
begin_mutex_group
bw
2
1 29
11 0
end_mutex_group
begin_mutex_group
bw
2
1 29
13 0
end_mutex_group
begin_mutex_group
bw
2
1 29
15 0
end_mutex_group
begin_mutex_group
bw
2
1 29
17 0
end_mutex_group
begin_mutex_group
bw
2
1 29
19 0
end_mutex_group
begin_mutex_group
bw
2
1 29
21 0
end_mutex_group
begin_mutex_group
bw
2
1 29
23 0
end_mutex_group
begin_mutex_group
bw
2
1 29
25 0
end_mutex_group
begin_mutex_group
bw
2
1 29
27 0
end_mutex_group
begin_mutex_group
bw
2
1 29
29 0
end_mutex_group
begin_mutex_group
bw
2
1 29
31 0
end_mutex_group
begin_mutex_group
bw
2
1 29
33 0
end_mutex_group
begin_mutex_group
bw
2
1 29
35 0
end_mutex_group
begin_mutex_group
bw
2
1 29
37 0
end_mutex_group
begin_mutex_group
bw
2
1 29
39 0
end_mutex_group
begin_mutex_group
bw
2
1 29
41 0
end_mutex_group
begin_mutex_group
bw
2
1 29
43 0
end_mutex_group
begin_mutex_group
bw
2
1 29
45 0
end_mutex_group
begin_mutex_group
bw
2
1 29
47 0
end_mutex_group
begin_mutex_group
bw
2
1 29
49 0
end_mutex_group
begin_mutex_group
bw
2
1 29
51 0
end_mutex_group
begin_mutex_group
bw
2
1 29
53 0
end_mutex_group
begin_mutex_group
bw
2
1 29
55 0
end_mutex_group
begin_mutex_group
bw
2
1 29
57 0
end_mutex_group
begin_mutex_group
bw
2
1 29
59 0
end_mutex_group
begin_mutex_group
bw
2
1 29
61 0
end_mutex_group
begin_mutex_group
bw
2
1 29
63 0
end_mutex_group
begin_mutex_group
bw
2
1 29
65 0
end_mutex_group
begin_mutex_group
bw
2
1 29
67 0
end_mutex_group
begin_mutex_group
bw
2
1 29
69 0
end_mutex_group
begin_mutex_group
bw
2
1 29
71 0
end_mutex_group
begin_mutex_group
bw
2
1 29
73 0
end_mutex_group
begin_mutex_group
bw
2
1 29
75 0
end_mutex_group
begin_mutex_group
bw
2
1 29
77 0
end_mutex_group
begin_mutex_group
bw
2
1 29
79 0
end_mutex_group
begin_mutex_group
bw
2
1 29
81 0
end_mutex_group
begin_mutex_group
bw
2
1 29
83 0
end_mutex_group
begin_mutex_group
bw
2
1 29
85 0
end_mutex_group
begin_mutex_group
bw
2
1 29
87 0
end_mutex_group
begin_mutex_group
bw
2
1 29
89 0
end_mutex_group
begin_mutex_group
bw
2
1 29
91 0
end_mutex_group
begin_mutex_group
bw
2
1 29
93 0
end_mutex_group
begin_mutex_group
bw
2
1 29
95 0
end_mutex_group
begin_mutex_group
bw
2
1 29
97 0
end_mutex_group
begin_mutex_group
bw
2
1 29
99 0
end_mutex_group
begin_mutex_group
bw
2
1 29
101 0
end_mutex_group
begin_mutex_group
bw
2
1 29
103 0
end_mutex_group
begin_mutex_group
bw
2
1 29
105 0
end_mutex_group
begin_mutex_group
bw
2
1 29
107 0
end_mutex_group
begin_mutex_group
bw
2
1 29
109 0
end_mutex_group
begin_mutex_group
bw
2
1 29
111 0
end_mutex_group
begin_mutex_group
bw
2
1 29
113 0
end_mutex_group
begin_mutex_group
bw
2
1 29
115 0
end_mutex_group
begin_mutex_group
bw
2
1 29
117 0
end_mutex_group
begin_mutex_group
bw
2
1 29
119 0
end_mutex_group
begin_mutex_group
bw
2
1 29
121 0
end_mutex_group
begin_mutex_group
bw
2
1 29
123 0
end_mutex_group
begin_mutex_group
bw
2
1 29
125 0
end_mutex_group
begin_mutex_group
bw
2
1 29
127 0
end_mutex_group
begin_mutex_group
bw
2
1 29
129 0
end_mutex_group
begin_mutex_group
bw
2
1 29
131 0
end_mutex_group
begin_mutex_group
bw
2
1 29
133 0
end_mutex_group
begin_mutex_group
bw
2
1 29
135 0
end_mutex_group
begin_mutex_group
bw
2
1 29
137 0
end_mutex_group
begin_mutex_group
bw
2
1 29
139 0
end_mutex_group
begin_mutex_group
bw
2
1 29
141 0
end_mutex_group
begin_mutex_group
bw
2
1 29
143 0
end_mutex_group
begin_mutex_group
bw
2
1 29
145 0
end_mutex_group
begin_mutex_group
bw
2
1 29
147 0
end_mutex_group
begin_mutex_group
bw
2
1 29
149 0
end_mutex_group
begin_mutex_group
bw
2
1 29
151 0
end_mutex_group
begin_mutex_group
bw
2
1 29
153 0
end_mutex_group
begin_mutex_group
bw
2
1 29
155 0
end_mutex_group
begin_mutex_group
bw
2
1 29
157 0
end_mutex_group
begin_mutex_group
bw
2
1 29
159 0
end_mutex_group
begin_mutex_group
bw
2
1 29
161 0
end_mutex_group
begin_mutex_group
bw
2
1 29
163 0
end_mutex_group
begin_mutex_group
bw
2
1 29
165 0
end_mutex_group
begin_mutex_group
bw
2
1 29
167 0
end_mutex_group
begin_mutex_group
bw
2
1 29
169 0
end_mutex_group
begin_mutex_group
bw
2
1 29
171 0
end_mutex_group
begin_mutex_group
bw
2
1 29
173 0
end_mutex_group
begin_mutex_group
bw
2
1 29
175 0
end_mutex_group
begin_mutex_group
bw
2
1 29
177 0
end_mutex_group
begin_mutex_group
bw
2
1 29
179 0
end_mutex_group
begin_mutex_group
bw
2
1 29
181 0
end_mutex_group
begin_mutex_group
bw
2
1 29
183 0
end_mutex_group
begin_mutex_group
bw
2
1 29
185 0
end_mutex_group
begin_mutex_group
bw
2
1 29
187 0
end_mutex_group
begin_mutex_group
bw
2
1 29
189 0
end_mutex_group
begin_mutex_group
bw
2
1 29
191 0
end_mutex_group
begin_mutex_group
bw
2
1 29
193 0
end_mutex_group
begin_mutex_group
bw
2
1 29
195 0
end_mutex_group
begin_mutex_group
bw
2
1 29
197 0
end_mutex_group
begin_mutex_group
bw
2
1 29
199 0
end_mutex_group
begin_mutex_group
bw
2
1 29
201 0
end_mutex_group
begin_mutex_group
bw
2
1 29
203 0
end_mutex_group
begin_mutex_group
bw
2
1 29
205 0
end_mutex_group
begin_mutex_group
bw
2
1 29
207 0
end_mutex_group
begin_mutex_group
bw
2
1 29
209 0
end_mutex_group
begin_mutex_group
bw
2
1 29
211 0
end_mutex_group
begin_mutex_group
bw
2
1 29
213 0
end_mutex_group
begin_mutex_group
bw
2
1 29
215 0
end_mutex_group
begin_mutex_group
bw
2
1 29
217 0
end_mutex_group
begin_mutex_group
bw
2
1 29
219 0
end_mutex_group
begin_mutex_group
bw
2
1 29
221 0
end_mutex_group
begin_mutex_group
bw
2
1 29
223 0
end_mutex_group
begin_mutex_group
bw
2
1 29
225 0
end_mutex_group
begin_mutex_group
bw
2
1 29
227 0
end_mutex_group
begin_mutex_group
bw
2
1 29
229 0
end_mutex_group
begin_mutex_group
bw
2
1 29
231 0
end_mutex_group
begin_mutex_group
bw
2
1 29
233 0
end_mutex_group
begin_mutex_group
bw
2
1 29
235 0
end_mutex_group
begin_mutex_group
bw
2
1 29
237 0
end_mutex_group
begin_mutex_group
bw
2
1 29
239 0
end_mutex_group
begin_mutex_group
bw
2
1 29
241 0
end_mutex_group
begin_mutex_group
bw
2
1 29
243 0
end_mutex_group
begin_mutex_group
bw
2
1 29
245 0
end_mutex_group
begin_mutex_group
bw
2
1 29
247 0
end_mutex_group
begin_mutex_group
bw
2
1 29
249 0
end_mutex_group
begin_mutex_group
bw
2
1 29
251 0
end_mutex_group
begin_mutex_group
bw
2
1 29
253 0
end_mutex_group
begin_mutex_group
bw
2
1 29
255 0
end_mutex_group
begin_mutex_group
bw
2
1 29
257 0
end_mutex_group
begin_mutex_group
bw
2
1 29
259 0
end_mutex_group
begin_mutex_group
bw
2
1 30
3 0
end_mutex_group
begin_mutex_group
bw
2
1 30
5 0
end_mutex_group
begin_mutex_group
bw
2
1 30
7 0
end_mutex_group
begin_mutex_group
bw
2
1 30
9 0
end_mutex_group
begin_mutex_group
bw
2
1 30
11 0
end_mutex_group
begin_mutex_group
bw
2
1 30
13 0
end_mutex_group
begin_mutex_group
bw
2
1 30
15 0
end_mutex_group
begin_mutex_group
bw
2
1 30
17 0
end_mutex_group
begin_mutex_group
bw
2
1 30
19 0
end_mutex_group
begin_mutex_group
bw
2
1 30
21 0
end_mutex_group
begin_mutex_group
bw
2
1 30
23 0
end_mutex_group
begin_mutex_group
bw
2
1 30
25 0
end_mutex_group
begin_mutex_group
bw
2
1 30
27 0
end_mutex_group
begin_mutex_group
bw
2
1 30
29 0
end_mutex_group
begin_mutex_group
bw
2
1 30
31 0
end_mutex_group
begin_mutex_group
bw
2
1 30
33 0
end_mutex_group
begin_mutex_group
bw
2
1 30
35 0
end_mutex_group
begin_mutex_group
bw
2
1 30
37 0
end_mutex_group
begin_mutex_group
bw
2
1 30
39 0
end_mutex_group
begin_mutex_group
bw
2
1 30
41 0
end_mutex_group
begin_mutex_group
bw
2
1 30
43 0
end_mutex_group
begin_mutex_group
bw
2
1 30
45 0
end_mutex_group
begin_mutex_group
bw
2
1 30
47 0
end_mutex_group
begin_mutex_group
bw
2
1 30
49 0
end_mutex_group
begin_mutex_group
bw
2
1 30
51 0
end_mutex_group
begin_mutex_group
bw
2
1 30
53 0
end_mutex_group
begin_mutex_group
bw
2
1 30
55 0
end_mutex_group
begin_mutex_group
bw
2
1 30
57 0
end_mutex_group
begin_mutex_group
bw
2
1 30
59 0
end_mutex_group
begin_mutex_group
bw
2
1 30
61 0
end_mutex_group
begin_mutex_group
bw
2
1 30
63 0
end_mutex_group
begin_mutex_group
bw
2
1 30
65 0
end_mutex_group
begin_mutex_group
bw
2
1 30
67 0
end_mutex_group
begin_mutex_group
bw
2
1 30
69 0
end_mutex_group
begin_mutex_group
bw
2
1 30
71 0
end_mutex_group
begin_mutex_group
bw
2
1 30
73 0
end_mutex_group
begin_mutex_group
bw
2
1 30
75 0
end_mutex_group
begin_mutex_group
bw
2
1 30
77 0
end_mutex_group
begin_mutex_group
bw
2
1 30
79 0
end_mutex_group
begin_mutex_group
bw
2
1 30
81 0
end_mutex_group
begin_mutex_group
bw
2
1 30
83 0
end_mutex_group
begin_mutex_group
bw
2
1 30
85 0
end_mutex_group
begin_mutex_group
bw
2
1 30
87 0
end_mutex_group
begin_mutex_group
bw
2
1 30
89 0
end_mutex_group
begin_mutex_group
bw
2
1 30
91 0
end_mutex_group
begin_mutex_group
bw
2
1 30
93 0
end_mutex_group
begin_mutex_group
bw
2
1 30
95 0
end_mutex_group
begin_mutex_group
bw
2
1 30
97 0
end_mutex_group
begin_mutex_group
bw
2
1 30
99 0
end_mutex_group
begin_mutex_group
bw
2
1 30
101 0
end_mutex_group
begin_mutex_group
bw
2
1 30
103 0
end_mutex_group
begin_mutex_group
bw
2
1 30
105 0
end_mutex_group
begin_mutex_group
bw
2
1 30
107 0
end_mutex_group
begin_mutex_group
bw
2
1 30
109 0
end_mutex_group
begin_mutex_group
bw
2
1 30
111 0
end_mutex_group
begin_mutex_group
bw
2
1 30
113 0
end_mutex_group
begin_mutex_group
bw
2
1 30
115 0
end_mutex_group
begin_mutex_group
bw
2
1 30
117 0
end_mutex_group
begin_mutex_group
bw
2
1 30
119 0
end_mutex_group
begin_mutex_group
bw
2
1 30
121 0
end_mutex_group
begin_mutex_group
bw
2
1 30
123 0
end_mutex_group
begin_mutex_group
bw
2
1 30
125 0
end_mutex_group
begin_mutex_group
bw
2
1 30
127 0
end_mutex_group
begin_mutex_group
bw
2
1 30
129 0
end_mutex_group
begin_mutex_group
bw
2
1 30
131 0
end_mutex_group
begin_mutex_group
bw
2
1 30
133 0
end_mutex_group
begin_mutex_group
bw
2
1 30
135 0
end_mutex_group
begin_mutex_group
bw
2
1 30
137 0
end_mutex_group
begin_mutex_group
bw
2
1 30
139 0
end_mutex_group
begin_mutex_group
bw
2
1 30
141 0
end_mutex_group
begin_mutex_group
bw
2
1 30
143 0
end_mutex_group
begin_mutex_group
bw
2
1 30
145 0
end_mutex_group
begin_mutex_group
bw
2
1 30
147 0
end_mutex_group
begin_mutex_group
bw
2
1 30
149 0
end_mutex_group
begin_mutex_group
bw
2
1 30
151 0
end_mutex_group
begin_mutex_group
bw
2
1 30
153 0
end_mutex_group
begin_mutex_group
bw
2
1 30
155 0
end_mutex_group
begin_mutex_group
bw
2
1 30
157 0
end_mutex_group
begin_mutex_group
bw
2
1 30
159 0
end_mutex_group
begin_mutex_group
bw
2
1 30
161 0
end_mutex_group
begin_mutex_group
bw
2
1 30
163 0
end_mutex_group
begin_mutex_group
bw
2
1 30
165 0
end_mutex_group
begin_mutex_group
bw
2
1 30
167 0
end_mutex_group
begin_mutex_group
bw
2
1 30
169 0
end_mutex_group
begin_mutex_group
bw
2
1 30
171 0
end_mutex_group
begin_mutex_group
bw
2
1 30
173 0
end_mutex_group
begin_mutex_group
bw
2
1 30
175 0
end_mutex_group
begin_mutex_group
bw
2
1 30
177 0
end_mutex_group
begin_mutex_group
bw
2
1 30
179 0
end_mutex_group
begin_mutex_group
bw
2
1 30
181 0
end_mutex_group
begin_mutex_group
bw
2
1 30
183 0
end_mutex_group
begin_mutex_group
bw
2
1 30
185 0
end_mutex_group
begin_mutex_group
bw
2
1 30
187 0
end_mutex_group
begin_mutex_group
bw
2
1 30
189 0
end_mutex_group
begin_mutex_group
bw
2
1 30
191 0
end_mutex_group
begin_mutex_group
bw
2
1 30
193 0
end_mutex_group
begin_mutex_group
bw
2
1 30
195 0
end_mutex_group
begin_mutex_group
bw
2
1 30
197 0
end_mutex_group
begin_mutex_group
bw
2
1 30
199 0
end_mutex_group
begin_mutex_group
bw
2
1 30
201 0
end_mutex_group
begin_mutex_group
bw
2
1 30
203 0
end_mutex_group
begin_mutex_group
bw
2
1 30
205 0
end_mutex_group
begin_mutex_group
bw
2
1 30
207 0
end_mutex_group
begin_mutex_group
bw
2
1 30
209 0
end_mutex_group
begin_mutex_group
bw
2
1 30
211 0
end_mutex_group
begin_mutex_group
bw
2
1 30
213 0
end_mutex_group
begin_mutex_group
bw
2
1 30
215 0
end_mutex_group
begin_mutex_group
bw
2
1 30
217 0
end_mutex_group
begin_mutex_group
bw
2
1 30
219 0
end_mutex_group
begin_mutex_group
bw
2
1 30
221 0
end_mutex_group
begin_mutex_group
bw
2
1 30
223 0
end_mutex_group
begin_mutex_group
bw
2
1 30
225 0
end_mutex_group
begin_mutex_group
bw
2
1 30
227 0
end_mutex_group
begin_mutex_group
bw
2
1 30
229 0
end_mutex_group
begin_mutex_group
bw
2
1 30
231 0
end_mutex_group
begin_mutex_group
bw
2
1 30
233 0
end_mutex_group
begin_mutex_group
bw
2
1 30
235 0
end_mutex_group
begin_mutex_group
bw
2
1 30
237 0
end_mutex_group
begin_mutex_group
bw
2
1 30
239 0
end_mutex_group
begin_mutex_group
bw
2
1 30
241 0
end_mutex_group
begin_mutex_group
bw
2
1 30
243 0
end_mutex_group
begin_mutex_group
bw
2
1 30
245 0
end_mutex_group
begin_mutex_group
bw
2
1 30
247 0
end_mutex_group
begin_mutex_group
bw
2
1 30
249 0
end_mutex_group
begin_mutex_group
bw
2
1 30
251 0
end_mutex_group
begin_mutex_group
bw
2
1 30
253 0
end_mutex_group
begin_mutex_group
bw
2
1 30
255 0
end_mutex_group
begin_mutex_group
bw
2
1 30
257 0
end_mutex_group
begin_mutex_group
bw
2
1 30
259 0
end_mutex_group
begin_mutex_group
bw
2
1 31
3 0
end_mutex_group
begin_mutex_group
bw
2
1 31
5 0
end_mutex_group
begin_mutex_group
bw
2
1 31
7 0
end_mutex_group
begin_mutex_group
bw
2
1 31
9 0
end_mutex_group
begin_mutex_group
bw
2
1 31
11 0
end_mutex_group
begin_mutex_group
bw
2
1 31
13 0
end_mutex_group
begin_mutex_group
bw
2
1 31
15 0
end_mutex_group
begin_mutex_group
bw
2
1 31
17 0
end_mutex_group
begin_mutex_group
bw
2
1 31
19 0
end_mutex_group
begin_mutex_group
bw
2
1 31
21 0
end_mutex_group
begin_mutex_group
bw
2
1 31
23 0
end_mutex_group
begin_mutex_group
bw
2
1 31
25 0
end_mutex_group
begin_mutex_group
bw
2
1 31
27 0
end_mutex_group
begin_mutex_group
bw
2
1 31
29 0
end_mutex_group
begin_mutex_group
bw
2
1 31
31 0
end_mutex_group
begin_mutex_group
bw
2
1 31
33 0
end_mutex_group
begin_mutex_group
bw
2
1 31
35 0
end_mutex_group
begin_mutex_group
bw
2
1 31
37 0
end_mutex_group
begin_mutex_group
bw
2
1 31
39 0
end_mutex_group
begin_mutex_group
bw
2
1 31
41 0
end_mutex_group
begin_mutex_group
bw
2
1 31
43 0
end_mutex_group
begin_mutex_group
bw
2
1 31
45 0
end_mutex_group
begin_mutex_group
bw
2
1 31
47 0
end_mutex_group
begin_mutex_group
bw
2
1 31
49 0
end_mutex_group
begin_mutex_group
bw
2
1 31
51 0
end_mutex_group
begin_mutex_group
bw
2
1 31
53 0
end_mutex_group
begin_mutex_group
bw
2
1 31
55 0
end_mutex_group
begin_mutex_group
bw
2
1 31
57 0
end_mutex_group
begin_mutex_group
bw
2
1 31
59 0
end_mutex_group
begin_mutex_group
bw
2
1 31
61 0
end_mutex_group
begin_mutex_group
bw
2
1 31
63 0
end_mutex_group
begin_mutex_group
bw
2
1 31
65 0
end_mutex_group
begin_mutex_group
bw
2
1 31
67 0
end_mutex_group
begin_mutex_group
bw
2
1 31
69 0
end_mutex_group
begin_mutex_group
bw
2
1 31
71 0
end_mutex_group
begin_mutex_group
bw
2
1 31
73 0
end_mutex_group
begin_mutex_group
bw
2
1 31
75 0
end_mutex_group
begin_mutex_group
bw
2
1 31
77 0
end_mutex_group
begin_mutex_group
bw
2
1 31
79 0
end_mutex_group
begin_mutex_group
bw
2
1 31
81 0
end_mutex_group
begin_mutex_group
bw
2
1 31
83 0
end_mutex_group
begin_mutex_group
bw
2
1 31
85 0
end_mutex_group
begin_mutex_group
bw
2
1 31
87 0
end_mutex_group
begin_mutex_group
bw
2
1 31
89 0
end_mutex_group
begin_mutex_group
bw
2
1 31
91 0
end_mutex_group
begin_mutex_group
bw
2
1 31
93 0
end_mutex_group
begin_mutex_group
bw
2
1 31
95 0
end_mutex_group
begin_mutex_group
bw
2
1 31
97 0
end_mutex_group
begin_mutex_group
bw
2
1 31
99 0
end_mutex_group
begin_mutex_group
bw
2
1 31
101 0
end_mutex_group
begin_mutex_group
bw
2
1 31
103 0
end_mutex_group
begin_mutex_group
bw
2
1 31
105 0
end_mutex_group
begin_mutex_group
bw
2
1 31
107 0
end_mutex_group
begin_mutex_group
bw
2
1 31
109 0
end_mutex_group
begin_mutex_group
bw
2
1 31
111 0
end_mutex_group
begin_mutex_group
bw
2
1 31
113 0
end_mutex_group
begin_mutex_group
bw
2
1 31
115 0
end_mutex_group
begin_mutex_group
bw
2
1 31
117 0
end_mutex_group
begin_mutex_group
bw
2
1 31
119 0
end_mutex_group
begin_mutex_group
bw
2
1 31
121 0
end_mutex_group
begin_mutex_group
bw
2
1 31
123 0
end_mutex_group
begin_mutex_group
bw
2
1 31
125 0
end_mutex_group
begin_mutex_group
bw
2
1 31
127 0
end_mutex_group
begin_mutex_group
bw
2
1 31
129 0
end_mutex_group
begin_mutex_group
bw
2
1 31
131 0
end_mutex_group
begin_mutex_group
bw
2
1 31
133 0
end_mutex_group
begin_mutex_group
bw
2
1 31
135 0
end_mutex_group
begin_mutex_group
bw
2
1 31
137 0
end_mutex_group
begin_mutex_group
bw
2
1 31
139 0
end_mutex_group
begin_mutex_group
bw
2
1 31
141 0
end_mutex_group
begin_mutex_group
bw
2
1 31
143 0
end_mutex_group
begin_mutex_group
bw
2
1 31
145 0
end_mutex_group
begin_mutex_group
bw
2
1 31
147 0
end_mutex_group
begin_mutex_group
bw
2
1 31
149 0
end_mutex_group
begin_mutex_group
bw
2
1 31
151 0
end_mutex_group
begin_mutex_group
bw
2
1 31
153 0
end_mutex_group
begin_mutex_group
bw
2
1 31
155 0
end_mutex_group
begin_mutex_group
bw
2
1 31
157 0
end_mutex_group
begin_mutex_group
bw
2
1 31
159 0
end_mutex_group
begin_mutex_group
bw
2
1 31
161 0
end_mutex_group
begin_mutex_group
bw
2
1 31
163 0
end_mutex_group
begin_mutex_group
bw
2
1 31
165 0
end_mutex_group
begin_mutex_group
bw
2
1 31
167 0
end_mutex_group
begin_mutex_group
bw
2
1 31
169 0
end_mutex_group
begin_mutex_group
bw
2
1 31
171 0
end_mutex_group
begin_mutex_group
bw
2
1 31
173 0
end_mutex_group
begin_mutex_group
bw
2
1 31
175 0
end_mutex_group
begin_mutex_group
bw
2
1 31
177 0
end_mutex_group
begin_mutex_group
bw
2
1 31
179 0
end_mutex_group
begin_mutex_group
bw
2
1 31
181 0
end_mutex_group
begin_mutex_group
bw
2
1 31
183 0
end_mutex_group
begin_mutex_group
bw
2
1 31
185 0
end_mutex_group
begin_mutex_group
bw
2
1 31
187 0
end_mutex_group
begin_mutex_group
bw
2
1 31
189 0
end_mutex_group
begin_mutex_group
bw
2
1 31
191 0
end_mutex_group
begin_mutex_group
bw
2
1 31
193 0
end_mutex_group
begin_mutex_group
bw
2
1 31
195 0
end_mutex_group
begin_mutex_group
bw
2
1 31
197 0
end_mutex_group
begin_mutex_group
bw
2
1 31
199 0
end_mutex_group
begin_mutex_group
bw
2
1 31
201 0
end_mutex_group
begin_mutex_group
bw
2
1 31
203 0
end_mutex_group
begin_mutex_group
bw
2
1 31
205 0
end_mutex_group
begin_mutex_group
bw
2
1 31
207 0
end_mutex_group
begin_mutex_group
bw
2
1 31
209 0
end_mutex_group
begin_mutex_group
bw
2
1 31
211 0
end_mutex_group
begin_mutex_group
bw
2
1 31
213 0
end_mutex_group
begin_mutex_group
bw
2
1 31
215 0
end_mutex_group
begin_mutex_group
bw
2
1 31
217 0
end_mutex_group
begin_mutex_group
bw
2
1 31
219 0
end_mutex_group
begin_mutex_group
bw
2
1 31
221 0
end_mutex_group
begin_mutex_group
bw
2
1 31
223 0
end_mutex_group
begin_mutex_group
bw
2
1 31
225 0
end_mutex_group
begin_mutex_group
bw
2
1 31
227 0
end_mutex_group
begin_mutex_group
bw
2
1 31
229 0
end_mutex_group
begin_mutex_group
bw
2
1 31
231 0
end_mutex_group
begin_mutex_group
bw
2
1 31
233 0
end_mutex_group
begin_mutex_group
bw
2
1 31
235 0
end_mutex_group
begin_mutex_group
bw
2
1 31
237 0
end_mutex_group
begin_mutex_group
bw
2
1 31
239 0
end_mutex_group
begin_mutex_group
bw
2
1 31
241 0
end_mutex_group
begin_mutex_group
bw
2
1 31
243 0
end_mutex_group
begin_mutex_group
bw
2
1 31
245 0
end_mutex_group
begin_mutex_group
bw
2
1 31
247 0
end_mutex_group
begin_mutex_group
bw
2
1 31
249 0
end_mutex_group
begin_mutex_group
bw
2
1 31
251 0
end_mutex_group
begin_mutex_group
bw
2
1 31
253 0
end_mutex_group
begin_mutex_group
bw
2
1 31
255 0
end_mutex_group
begin_mutex_group
bw
2
1 31
257 0
end_mutex_group
begin_mutex_group
bw
2
1 31
259 0
end_mutex_group
begin_mutex_group
bw
2
1 32
3 0
end_mutex_group
begin_mutex_group
bw
2
1 32
5 0
end_mutex_group
begin_mutex_group
bw
2
1 32
7 0
end_mutex_group
begin_mutex_group
bw
2
1 32
9 0
end_mutex_group
begin_mutex_group
bw
2
1 32
11 0
end_mutex_group
begin_mutex_group
bw
2
1 32
13 0
end_mutex_group
begin_mutex_group
bw
2
1 32
15 0
end_mutex_group
begin_mutex_group
bw
2
1 32
17 0
end_mutex_group
begin_mutex_group
bw
2
1 32
19 0
end_mutex_group
begin_mutex_group
bw
2
1 32
21 0
end_mutex_group
begin_mutex_group
bw
2
1 32
23 0
end_mutex_group
begin_mutex_group
bw
2
1 32
25 0
end_mutex_group
begin_mutex_group
bw
2
1 32
27 0
end_mutex_group
begin_mutex_group
bw
2
1 32
29 0
end_mutex_group
begin_mutex_group
bw
2
1 32
31 0
end_mutex_group
begin_mutex_group
bw
2
1 32
33 0
end_mutex_group
begin_mutex_group
bw
2
1 32
35 0
end_mutex_group
begin_mutex_group
bw
2
1 32
37 0
end_mutex_group
begin_mutex_group
bw
2
1 32
39 0
end_mutex_group
begin_mutex_group
bw
2
1 32
41 0
end_mutex_group
begin_mutex_group
bw
2
1 32
43 0
end_mutex_group
begin_mutex_group
bw
2
1 32
45 0
end_mutex_group
begin_mutex_group
bw
2
1 32
47 0
end_mutex_group
begin_mutex_group
bw
2
1 32
49 0
end_mutex_group
begin_mutex_group
bw
2
1 32
51 0
end_mutex_group
begin_mutex_group
bw
2
1 32
53 0
end_mutex_group
begin_mutex_group
bw
2
1 32
55 0
end_mutex_group
begin_mutex_group
bw
2
1 32
57 0
end_mutex_group
begin_mutex_group
bw
2
1 32
59 0
end_mutex_group
begin_mutex_group
bw
2
1 32
61 0
end_mutex_group
begin_mutex_group
bw
2
1 32
63 0
end_mutex_group
begin_mutex_group
bw
2
1 32
65 0
end_mutex_group
begin_mutex_group
bw
2
1 32
67 0
end_mutex_group
begin_mutex_group
bw
2
1 32
69 0
end_mutex_group
begin_mutex_group
bw
2
1 32
71 0
end_mutex_group
begin_mutex_group
bw
2
1 32
73 0
end_mutex_group
begin_mutex_group
bw
2
1 32
75 0
end_mutex_group
begin_mutex_group
bw
2
1 32
77 0
end_mutex_group
begin_mutex_group
bw
2
1 32
79 0
end_mutex_group
begin_mutex_group
bw
2
1 32
81 0
end_mutex_group
begin_mutex_group
bw
2
1 32
83 0
end_mutex_group
begin_mutex_group
bw
2
1 32
85 0
end_mutex_group
begin_mutex_group
bw
2
1 32
87 0
end_mutex_group
begin_mutex_group
bw
2
1 32
89 0
end_mutex_group
begin_mutex_group
bw
2
1 32
91 0
end_mutex_group
begin_mutex_group
bw
2
1 32
93 0
end_mutex_group
begin_mutex_group
bw
2
1 32
95 0
end_mutex_group
begin_mutex_group
bw
2
1 32
97 0
end_mutex_group
begin_mutex_group
bw
2
1 32
99 0
end_mutex_group
begin_mutex_group
bw
2
1 32
101 0
end_mutex_group
begin_mutex_group
bw
2
1 32
103 0
end_mutex_group
begin_mutex_group
bw
2
1 32
105 0
end_mutex_group
begin_mutex_group
bw
2
1 32
107 0
end_mutex_group
begin_mutex_group
bw
2
1 32
109 0
end_mutex_group
begin_mutex_group
bw
2
1 32
111 0
end_mutex_group
begin_mutex_group
bw
2
1 32
113 0
end_mutex_group
begin_mutex_group
bw
2
1 32
115 0
end_mutex_group
begin_mutex_group
bw
2
1 32
117 0
end_mutex_group
begin_mutex_group
bw
2
1 32
119 0
end_mutex_group
begin_mutex_group
bw
2
1 32
121 0
end_mutex_group
begin_mutex_group
bw
2
1 32
123 0
end_mutex_group
begin_mutex_group
bw
2
1 32
125 0
end_mutex_group
begin_mutex_group
bw
2
1 32
127 0
end_mutex_group
begin_mutex_group
bw
2
1 32
129 0
end_mutex_group
begin_mutex_group
bw
2
1 32
131 0
end_mutex_group
begin_mutex_group
bw
2
1 32
133 0
end_mutex_group
begin_mutex_group
bw
2
1 32
135 0
end_mutex_group
begin_mutex_group
bw
2
1 32
137 0
end_mutex_group
begin_mutex_group
bw
2
1 32
139 0
end_mutex_group
begin_mutex_group
bw
2
1 32
141 0
end_mutex_group
begin_mutex_group
bw
2
1 32
143 0
end_mutex_group
begin_mutex_group
bw
2
1 32
145 0
end_mutex_group
begin_mutex_group
bw
2
1 32
147 0
end_mutex_group
begin_mutex_group
bw
2
1 32
149 0
end_mutex_group
begin_mutex_group
bw
2
1 32
151 0
end_mutex_group
begin_mutex_group
bw
2
1 32
153 0
end_mutex_group
begin_mutex_group
bw
2
1 32
155 0
end_mutex_group
begin_mutex_group
bw
2
1 32
157 0
end_mutex_group
begin_mutex_group
bw
2
1 32
159 0
end_mutex_group
begin_mutex_group
bw
2
1 32
161 0
end_mutex_group
begin_mutex_group
bw
2
1 32
163 0
end_mutex_group
begin_mutex_group
bw
2
1 32
165 0
end_mutex_group
begin_mutex_group
bw
2
1 32
167 0
end_mutex_group
begin_mutex_group
bw
2
1 32
169 0
end_mutex_group
begin_mutex_group
bw
2
1 32
171 0
end_mutex_group
begin_mutex_group
bw
2
1 32
173 0
end_mutex_group
begin_mutex_group
bw
2
1 32
175 0
end_mutex_group
begin_mutex_group
bw
2
1 32
177 0
end_mutex_group
begin_mutex_group
bw
2
1 32
179 0
end_mutex_group
begin_mutex_group
bw
2
1 32
181 0
end_mutex_group
begin_mutex_group
bw
2
1 32
183 0
end_mutex_group
begin_mutex_group
bw
2
1 32
185 0
end_mutex_group
begin_mutex_group
bw
2
1 32
187 0
end_mutex_group
begin_mutex_group
bw
2
1 32
189 0
end_mutex_group
begin_mutex_group
bw
2
1 32
191 0
end_mutex_group
begin_mutex_group
bw
2
1 32
193 0
end_mutex_group
begin_mutex_group
bw
2
1 32
195 0
end_mutex_group
begin_mutex_group
bw
2
1 32
197 0
end_mutex_group
begin_mutex_group
bw
2
1 32
199 0
end_mutex_group
begin_mutex_group
bw
2
1 32
201 0
end_mutex_group
begin_mutex_group
bw
2
1 32
203 0
end_mutex_group
begin_mutex_group
bw
2
1 32
205 0
end_mutex_group
begin_mutex_group
bw
2
1 32
207 0
end_mutex_group
begin_mutex_group
bw
2
1 32
209 0
end_mutex_group
begin_mutex_group
bw
2
1 32
211 0
end_mutex_group
begin_mutex_group
bw
2
1 32
213 0
end_mutex_group
begin_mutex_group
bw
2
1 32
215 0
end_mutex_group
begin_mutex_group
bw
2
1 32
217 0
end_mutex_group
begin_mutex_group
bw
2
1 32
219 0
end_mutex_group
begin_mutex_group
bw
2
1 32
221 0
end_mutex_group
begin_mutex_group
bw
2
1 32
223 0
end_mutex_group
begin_mutex_group
bw
2
1 32
225 0
end_mutex_group
begin_mutex_group
bw
2
1 32
227 0
end_mutex_group
begin_mutex_group
bw
2
1 32
229 0
end_mutex_group
begin_mutex_group
bw
2
1 32
231 0
end_mutex_group
begin_mutex_group
bw
2
1 32
233 0
end_mutex_group
begin_mutex_group
bw
2
1 32
235 0
end_mutex_group
begin_mutex_group
bw
2
1 32
237 0
end_mutex_group
begin_mutex_group
bw
2
1 32
239 0
end_mutex_group
begin_mutex_group
bw
2
1 32
241 0
end_mutex_group
begin_mutex_group
bw
2
1 32
243 0
end_mutex_group
begin_mutex_group
bw
2
1 32
245 0
end_mutex_group
begin_mutex_group
bw
2
1 32
247 0
end_mutex_group
begin_mutex_group
bw
2
1 32
249 0
end_mutex_group
begin_mutex_group
bw
2
1 32
251 0
end_mutex_group
begin_mutex_group
bw
2
1 32
253 0
end_mutex_group
begin_mutex_group
bw
2
1 32
255 0
end_mutex_group
begin_mutex_group
bw
2
1 32
257 0
end_mutex_group
begin_mutex_group
bw
2
1 32
259 0
end_mutex_group
begin_mutex_group
bw
2
1 33
3 0
end_mutex_group
begin_mutex_group
bw
2
1 33
5 0
end_mutex_group
begin_mutex_group
bw
2
1 33
7 0
end_mutex_group
begin_mutex_group
bw
2
1 33
9 0
end_mutex_group
begin_mutex_group
bw
2
1 33
11 0
end_mutex_group
begin_mutex_group
bw
2
1 33
13 0
end_mutex_group
begin_mutex_group
bw
2
1 33
15 0
end_mutex_group
begin_mutex_group
bw
2
1 33
17 0
end_mutex_group
begin_mutex_group
bw
2
1 33
19 0
end_mutex_group
begin_mutex_group
bw
2
1 33
21 0
end_mutex_group
begin_mutex_group
bw
2
1 33
23 0
end_mutex_group
begin_mutex_group
bw
2
1 33
25 0
end_mutex_group
begin_mutex_group
bw
2
1 33
27 0
end_mutex_group
begin_mutex_group
bw
2
1 33
29 0
end_mutex_group
begin_mutex_group
bw
2
1 33
31 0
end_mutex_group
begin_mutex_group
bw
2
1 33
33 0
end_mutex_group
begin_mutex_group
bw
2
1 33
35 0
end_mutex_group
begin_mutex_group
bw
2
1 33
37 0
end_mutex_group
begin_mutex_group
bw
2
1 33
39 0
end_mutex_group
begin_mutex_group
bw
2
1 33
41 0
end_mutex_group
begin_mutex_group
bw
2
1 33
43 0
end_mutex_group
begin_mutex_group
bw
2
1 33
45 0
end_mutex_group
begin_mutex_group
bw
2
1 33
47 0
end_mutex_group
begin_mutex_group
bw
2
1 33
49 0
end_mutex_group
begin_mutex_group
bw
2
1 33
51 0
end_mutex_group
begin_mutex_group
bw
2
1 33
53 0
end_mutex_group
begin_mutex_group
bw
2
1 33
55 0
end_mutex_group
begin_mutex_group
bw
2
1 33
57 0
end_mutex_group
begin_mutex_group
bw
2
1 33
59 0
end_mutex_group
begin_mutex_group
bw
2
1 33
61 0
end_mutex_group
begin_mutex_group
bw
2
1 33
63 0
end_mutex_group
begin_mutex_group
bw
2
1 33
65 0
end_mutex_group
begin_mutex_group
bw
2
1 33
67 0
end_mutex_group
begin_mutex_group
bw
2
1 33
69 0
end_mutex_group
begin_mutex_group
bw
2
1 33
71 0
end_mutex_group
begin_mutex_group
bw
2
1 33
73 0
end_mutex_group
begin_mutex_group
bw
2
1 33
75 0
end_mutex_group
begin_mutex_group
bw
2
1 33
77 0
end_mutex_group
begin_mutex_group
bw
2
1 33
79 0
end_mutex_group
begin_mutex_group
bw
2
1 33
81 0
end_mutex_group
begin_mutex_group
bw
2
1 33
83 0
end_mutex_group
begin_mutex_group
bw
2
1 33
85 0
end_mutex_group
begin_mutex_group
bw
2
1 33
87 0
end_mutex_group
begin_mutex_group
bw
2
1 33
89 0
end_mutex_group
begin_mutex_group
bw
2
1 33
91 0
end_mutex_group
begin_mutex_group
bw
2
1 33
93 0
end_mutex_group
begin_mutex_group
bw
2
1 33
95 0
end_mutex_group
begin_mutex_group
bw
2
1 33
97 0
end_mutex_group
begin_mutex_group
bw
2
1 33
99 0
end_mutex_group
begin_mutex_group
bw
2
1 33
101 0
end_mutex_group
begin_mutex_group
bw
2
1 33
103 0
end_mutex_group
begin_mutex_group
bw
2
1 33
105 0
end_mutex_group
begin_mutex_group
bw
2
1 33
107 0
end_mutex_group
begin_mutex_group
bw
2
1 33
109 0
end_mutex_group
begin_mutex_group
bw
2
1 33
111 0
end_mutex_group
begin_mutex_group
bw
2
1 33
113 0
end_mutex_group
begin_mutex_group
bw
2
1 33
115 0
end_mutex_group
begin_mutex_group
bw
2
1 33
117 0
end_mutex_group
begin_mutex_group
bw
2
1 33
119 0
end_mutex_group
begin_mutex_group
bw
2
1 33
121 0
end_mutex_group
begin_mutex_group
bw
2
1 33
123 0
end_mutex_group
begin_mutex_group
bw
2
1 33
125 0
end_mutex_group
begin_mutex_group
bw
2
1 33
127 0
end_mutex_group
begin_mutex_group
bw
2
1 33
129 0
end_mutex_group
begin_mutex_group
bw
2
1 33
131 0
end_mutex_group
begin_mutex_group
bw
2
1 33
133 0
end_mutex_group
begin_mutex_group
bw
2
1 33
135 0
end_mutex_group
begin_mutex_group
bw
2
1 33
137 0
end_mutex_group
begin_mutex_group
bw
2
1 33
139 0
end_mutex_group
begin_mutex_group
bw
2
1 33
141 0
end_mutex_group
begin_mutex_group
bw
2
1 33
143 0
end_mutex_group
begin_mutex_group
bw
2
1 33
145 0
end_mutex_group
begin_mutex_group
bw
2
1 33
147 0
end_mutex_group
begin_mutex_group
bw
2
1 33
149 0
end_mutex_group
begin_mutex_group
bw
2
1 33
151 0
end_mutex_group
begin_mutex_group
bw
2
1 33
153 0
end_mutex_group
begin_mutex_group
bw
2
1 33
155 0
end_mutex_group
begin_mutex_group
bw
2
1 33
157 0
end_mutex_group
begin_mutex_group
bw
2
1 33
159 0
end_mutex_group
begin_mutex_group
bw
2
1 33
161 0
end_mutex_group
begin_mutex_group
bw
2
1 33
163 0
end_mutex_group
begin_mutex_group
bw
2
1 33
165 0
end_mutex_group
begin_mutex_group
bw
2
1 33
167 0
end_mutex_group
begin_mutex_group
bw
2
1 33
169 0
end_mutex_group
begin_mutex_group
bw
2
1 33
171 0
end_mutex_group
begin_mutex_group
bw
2
1 33
173 0
end_mutex_group
begin_mutex_group
bw
2
1 33
175 0
end_mutex_group
begin_mutex_group
bw
2
1 33
177 0
end_mutex_group
begin_mutex_group
bw
2
1 33
179 0
end_mutex_group
begin_mutex_group
bw
2
1 33
181 0
end_mutex_group
begin_mutex_group
bw
2
1 33
183 0
end_mutex_group
begin_mutex_group
bw
2
1 33
185 0
end_mutex_group
begin_mutex_group
bw
2
1 33
187 0
end_mutex_group
begin_mutex_group
bw
2
1 33
189 0
end_mutex_group
begin_mutex_group
bw
2
1 33
191 0
end_mutex_group
begin_mutex_group
bw
2
1 33
193 0
end_mutex_group
begin_mutex_group
bw
2
1 33
195 0
end_mutex_group
begin_mutex_group
bw
2
1 33
197 0
end_mutex_group
begin_mutex_group
bw
2
1 33
199 0
end_mutex_group
begin_mutex_group
bw
2
1 33
201 0
end_mutex_group
begin_mutex_group
bw
2
1 33
203 0
end_mutex_group
begin_mutex_group
bw
2
1 33
205 0
end_mutex_group
begin_mutex_group
bw
2
1 33
207 0
end_mutex_group
begin_mutex_group
bw
2
1 33
209 0
end_mutex_group
begin_mutex_group
bw
2
1 33
211 0
end_mutex_group
begin_mutex_group
bw
2
1 33
213 0
end_mutex_group
begin_mutex_group
bw
2
1 33
215 0
end_mutex_group
begin_mutex_group
bw
2
1 33
217 0
end_mutex_group
begin_mutex_group
bw
2
1 33
219 0
end_mutex_group
begin_mutex_group
bw
2
1 33
221 0
end_mutex_group
begin_mutex_group
bw
2
1 33
223 0
end_mutex_group
begin_mutex_group
bw
2
1 33
225 0
end_mutex_group
begin_mutex_group
bw
2
1 33
227 0
end_mutex_group
begin_mutex_group
bw
2
1 33
229 0
end_mutex_group
begin_mutex_group
bw
2
1 33
231 0
end_mutex_group
begin_mutex_group
bw
2
1 33
233 0
end_mutex_group
begin_mutex_group
bw
2
1 33
235 0
end_mutex_group
begin_mutex_group
bw
2
1 33
237 0
end_mutex_group
begin_mutex_group
bw
2
1 33
239 0
end_mutex_group
begin_mutex_group
bw
2
1 33
241 0
end_mutex_group
begin_mutex_group
bw
2
1 33
243 0
end_mutex_group
begin_mutex_group
bw
2
1 33
245 0
end_mutex_group
begin_mutex_group
bw
2
1 33
247 0
end_mutex_group
begin_mutex_group
bw
2
1 33
249 0
end_mutex_group
begin_mutex_group
bw
2
1 33
251 0
end_mutex_group
begin_mutex_group
bw
2
1 33
253 0
end_mutex_group
begin_mutex_group
bw
2
1 33
255 0
end_mutex_group
begin_mutex_group
bw
2
1 33
257 0
end_mutex_group
begin_mutex_group
bw
2
1 33
259 0
end_mutex_group
begin_mutex_group
bw
2
1 34
3 0
end_mutex_group
begin_mutex_group
bw
2
1 34
5 0
end_mutex_group
begin_mutex_group
bw
2
1 34
7 0
end_mutex_group
begin_mutex_group
bw
2
1 34
9 0
end_mutex_group
begin_mutex_group
bw
2
1 34
11 0
end_mutex_group
begin_mutex_group
bw
2
1 34
13 0
end_mutex_group
begin_mutex_group
bw
2
1 34
15 0
end_mutex_group
begin_mutex_group
bw
2
1 34
17 0
end_mutex_group
begin_mutex_group
bw
2
1 34
19 0
end_mutex_group
begin_mutex_group
bw
2
1 34
21 0
end_mutex_group
begin_mutex_group
bw
2
1 34
23 0
end_mutex_group
begin_mutex_group
bw
2
1 34
25 0
end_mutex_group
begin_mutex_group
bw
2
1 34
27 0
end_mutex_group
begin_mutex_group
bw
2
1 34
29 0
end_mutex_group
begin_mutex_group
bw
2
1 34
31 0
end_mutex_group
begin_mutex_group
bw
2
1 34
33 0
end_mutex_group
begin_mutex_group
bw
2
1 34
35 0
end_mutex_group
begin_mutex_group
bw
2
1 34
37 0
end_mutex_group
begin_mutex_group
bw
2
1 34
39 0
end_mutex_group
begin_mutex_group
bw
2
1 34
41 0
end_mutex_group
begin_mutex_group
bw
2
1 34
43 0
end_mutex_group
begin_mutex_group
bw
2
1 34
45 0
end_mutex_group
begin_mutex_group
bw
2
1 34
47 0
end_mutex_group
begin_mutex_group
bw
2
1 34
49 0
end_mutex_group
begin_mutex_group
bw
2
1 34
51 0
end_mutex_group
begin_mutex_group
bw
2
1 34
53 0
end_mutex_group
begin_mutex_group
bw
2
1 34
55 0
end_mutex_group
begin_mutex_group
bw
2
1 34
57 0
end_mutex_group
begin_mutex_group
bw
2
1 34
59 0
end_mutex_group
begin_mutex_group
bw
2
1 34
61 0
end_mutex_group
begin_mutex_group
bw
2
1 34
63 0
end_mutex_group
begin_mutex_group
bw
2
1 34
65 0
end_mutex_group
begin_mutex_group
bw
2
1 34
67 0
end_mutex_group
begin_mutex_group
bw
2
1 34
69 0
end_mutex_group
begin_mutex_group
bw
2
1 34
71 0
end_mutex_group
begin_mutex_group
bw
2
1 34
73 0
end_mutex_group
begin_mutex_group
bw
2
1 34
75 0
end_mutex_group
begin_mutex_group
bw
2
1 34
77 0
end_mutex_group
begin_mutex_group
bw
2
1 34
79 0
end_mutex_group
begin_mutex_group
bw
2
1 34
81 0
end_mutex_group
begin_mutex_group
bw
2
1 34
83 0
end_mutex_group
begin_mutex_group
bw
2
1 34
85 0
end_mutex_group
begin_mutex_group
bw
2
1 34
87 0
end_mutex_group
begin_mutex_group
bw
2
1 34
89 0
end_mutex_group
begin_mutex_group
bw
2
1 34
91 0
end_mutex_group
begin_mutex_group
bw
2
1 34
93 0
end_mutex_group
begin_mutex_group
bw
2
1 34
95 0
end_mutex_group
begin_mutex_group
bw
2
1 34
97 0
end_mutex_group
begin_mutex_group
bw
2
1 34
99 0
end_mutex_group
begin_mutex_group
bw
2
1 34
101 0
end_mutex_group
begin_mutex_group
bw
2
1 34
103 0
end_mutex_group
begin_mutex_group
bw
2
1 34
105 0
end_mutex_group
begin_mutex_group
bw
2
1 34
107 0
end_mutex_group
begin_mutex_group
bw
2
1 34
109 0
end_mutex_group
begin_mutex_group
bw
2
1 34
111 0
end_mutex_group
begin_mutex_group
bw
2
1 34
113 0
end_mutex_group
begin_mutex_group
bw
2
1 34
115 0
end_mutex_group
begin_mutex_group
bw
2
1 34
117 0
end_mutex_group
begin_mutex_group
bw
2
1 34
119 0
end_mutex_group
begin_mutex_group
bw
2
1 34
121 0
end_mutex_group
begin_mutex_group
bw
2
1 34
123 0
end_mutex_group
begin_mutex_group
bw
2
1 34
125 0
end_mutex_group
begin_mutex_group
bw
2
1 34
127 0
end_mutex_group
begin_mutex_group
bw
2
1 34
129 0
end_mutex_group
begin_mutex_group
bw
2
1 34
131 0
end_mutex_group
begin_mutex_group
bw
2
1 34
133 0
end_mutex_group
begin_mutex_group
bw
2
1 34
135 0
end_mutex_group
begin_mutex_group
bw
2
1 34
137 0
end_mutex_group
begin_mutex_group
bw
2
1 34
139 0
end_mutex_group
begin_mutex_group
bw
2
1 34
141 0
end_mutex_group
begin_mutex_group
bw
2
1 34
143 0
end_mutex_group
begin_mutex_group
bw
2
1 34
145 0
end_mutex_group
begin_mutex_group
bw
2
1 34
147 0
end_mutex_group
begin_mutex_group
bw
2
1 34
149 0
end_mutex_group
begin_mutex_group
bw
2
1 34
151 0
end_mutex_group
begin_mutex_group
bw
2
1 34
153 0
end_mutex_group
begin_mutex_group
bw
2
1 34
155 0
end_mutex_group
begin_mutex_group
bw
2
1 34
157 0
end_mutex_group
begin_mutex_group
bw
2
1 34
159 0
end_mutex_group
begin_mutex_group
bw
2
1 34
161 0
end_mutex_group
begin_mutex_group
bw
2
1 34
163 0
end_mutex_group
begin_mutex_group
bw
2
1 34
165 0
end_mutex_group
begin_mutex_group
bw
2
1 34
167 0
end_mutex_group
begin_mutex_group
bw
2
1 34
169 0
end_mutex_group
begin_mutex_group
bw
2
1 34
171 0
end_mutex_group
begin_mutex_group
bw
2
1 34
173 0
end_mutex_group
begin_mutex_group
bw
2
1 34
175 0
end_mutex_group
begin_mutex_group
bw
2
1 34
177 0
end_mutex_group
begin_mutex_group
bw
2
1 34
179 0
end_mutex_group
begin_mutex_group
bw
2
1 34
181 0
end_mutex_group
begin_mutex_group
bw
2
1 34
183 0
end_mutex_group
begin_mutex_group
bw
2
1 34
185 0
end_mutex_group
begin_mutex_group
bw
2
1 34
187 0
end_mutex_group
begin_mutex_group
bw
2
1 34
189 0
end_mutex_group
begin_mutex_group
bw
2
1 34
191 0
end_mutex_group
begin_mutex_group
bw
2
1 34
193 0
end_mutex_group
begin_mutex_group
bw
2
1 34
195 0
end_mutex_group
begin_mutex_group
bw
2
1 34
197 0
end_mutex_group
begin_mutex_group
bw
2
1 34
199 0
end_mutex_group
begin_mutex_group
bw
2
1 34
201 0
end_mutex_group
begin_mutex_group
bw
2
1 34
203 0
end_mutex_group
begin_mutex_group
bw
2
1 34
205 0
end_mutex_group
begin_mutex_group
bw
2
1 34
207 0
end_mutex_group
begin_mutex_group
bw
2
1 34
209 0
end_mutex_group
begin_mutex_group
bw
2
1 34
211 0
end_mutex_group
begin_mutex_group
bw
2
1 34
213 0
end_mutex_group
begin_mutex_group
bw
2
1 34
215 0
end_mutex_group
begin_mutex_group
bw
2
1 34
217 0
end_mutex_group
begin_mutex_group
bw
2
1 34
219 0
end_mutex_group
begin_mutex_group
bw
2
1 34
221 0
end_mutex_group
begin_mutex_group
bw
2
1 34
223 0
end_mutex_group
begin_mutex_group
bw
2
1 34
225 0
end_mutex_group
begin_mutex_group
bw
2
1 34
227 0
end_mutex_group
begin_mutex_group
bw
2
1 34
229 0
end_mutex_group
begin_mutex_group
bw
2
1 34
231 0
end_mutex_group
begin_mutex_group
bw
2
1 34
233 0
end_mutex_group
begin_mutex_group
bw
2
1 34
235 0
end_mutex_group
begin_mutex_group
bw
2
1 34
237 0
end_mutex_group
begin_mutex_group
bw
2
1 34
239 0
end_mutex_group
begin_mutex_group
bw
2
1 34
241 0
end_mutex_group
begin_mutex_group
bw
2
1 34
243 0
end_mutex_group
begin_mutex_group
bw
2
1 34
245 0
end_mutex_group
begin_mutex_group
bw
2
1 34
247 0
end_mutex_group
begin_mutex_group
bw
2
1 34
249 0
end_mutex_group
begin_mutex_group
bw
2
1 34
251 0
end_mutex_group
begin_mutex_group
bw
2
1 34
253 0
end_mutex_group
begin_mutex_group
bw
2
1 34
255 0
end_mutex_group
begin_mutex_group
bw
2
1 34
257 0
end_mutex_group
begin_mutex_group
bw
2
1 34
259 0
end_mutex_group
begin_mutex_group
bw
2
1 35
3 0
end_mutex_group
begin_mutex_group
bw
2
1 35
5 0
end_mutex_group
begin_mutex_group
bw
2
1 35
7 0
end_mutex_group
begin_mutex_group
bw
2
1 35
9 0
end_mutex_group
begin_mutex_group
bw
2
1 35
11 0
end_mutex_group
begin_mutex_group
bw
2
1 35
13 0
end_mutex_group
begin_mutex_group
bw
2
1 35
15 0
end_mutex_group
begin_mutex_group
bw
2
1 35
17 0
end_mutex_group
begin_mutex_group
bw
2
1 35
19 0
end_mutex_group
begin_mutex_group
bw
2
1 35
21 0
end_mutex_group
begin_mutex_group
bw
2
1 35
23 0
end_mutex_group
begin_mutex_group
bw
2
1 35
25 0
end_mutex_group
begin_mutex_group
bw
2
1 35
27 0
end_mutex_group
begin_mutex_group
bw
2
1 35
29 0
end_mutex_group
begin_mutex_group
bw
2
1 35
31 0
end_mutex_group
begin_mutex_group
bw
2
1 35
33 0
end_mutex_group
begin_mutex_group
bw
2
1 35
35 0
end_mutex_group
begin_mutex_group
bw
2
1 35
37 0
end_mutex_group
begin_mutex_group
bw
2
1 35
39 0
end_mutex_group
begin_mutex_group
bw
2
1 35
41 0
end_mutex_group
begin_mutex_group
bw
2
1 35
43 0
end_mutex_group
begin_mutex_group
bw
2
1 35
45 0
end_mutex_group
begin_mutex_group
bw
2
1 35
47 0
end_mutex_group
begin_mutex_group
bw
2
1 35
49 0
end_mutex_group
begin_mutex_group
bw
2
1 35
51 0
end_mutex_group
begin_mutex_group
bw
2
1 35
53 0
end_mutex_group
begin_mutex_group
bw
2
1 35
55 0
end_mutex_group
begin_mutex_group
bw
2
1 35
57 0
end_mutex_group
begin_mutex_group
bw
2
1 35
59 0
end_mutex_group
begin_mutex_group
bw
2
1 35
61 0
end_mutex_group
begin_mutex_group
bw
2
1 35
63 0
end_mutex_group
begin_mutex_group
bw
2
1 35
65 0
end_mutex_group
begin_mutex_group
bw
2
1 35
67 0
end_mutex_group
begin_mutex_group
bw
2
1 35
69 0
end_mutex_group
begin_mutex_group
bw
2
1 35
71 0
end_mutex_group
begin_mutex_group
bw
2
1 35
73 0
end_mutex_group
begin_mutex_group
bw
2
1 35
75 0
end_mutex_group
begin_mutex_group
bw
2
1 35
77 0
end_mutex_group
begin_mutex_group
bw
2
1 35
79 0
end_mutex_group
begin_mutex_group
bw
2
1 35
81 0
end_mutex_group
begin_mutex_group
bw
2
1 35
83 0
end_mutex_group
begin_mutex_group
bw
2
1 35
85 0
end_mutex_group
begin_mutex_group
bw
2
1 35
87 0
end_mutex_group
begin_mutex_group
bw
2
1 35
89 0
end_mutex_group
begin_mutex_group
bw
2
1 35
91 0
end_mutex_group
begin_mutex_group
bw
2
1 35
93 0
end_mutex_group
begin_mutex_group
bw
2
1 35
95 0
end_mutex_group
begin_mutex_group
bw
2
1 35
97 0
end_mutex_group
begin_mutex_group
bw
2
1 35
99 0
end_mutex_group
begin_mutex_group
bw
2
1 35
101 0
end_mutex_group
begin_mutex_group
bw
2
1 35
103 0
end_mutex_group
begin_mutex_group
bw
2
1 35
105 0
end_mutex_group
begin_mutex_group
bw
2
1 35
107 0
end_mutex_group
begin_mutex_group
bw
2
1 35
109 0
end_mutex_group
begin_mutex_group
bw
2
1 35
111 0
end_mutex_group
begin_mutex_group
bw
2
1 35
113 0
end_mutex_group
begin_mutex_group
bw
2
1 35
115 0
end_mutex_group
begin_mutex_group
bw
2
1 35
117 0
end_mutex_group
begin_mutex_group
bw
2
1 35
119 0
end_mutex_group
begin_mutex_group
bw
2
1 35
121 0
end_mutex_group
begin_mutex_group
bw
2
1 35
123 0
end_mutex_group
begin_mutex_group
bw
2
1 35
125 0
end_mutex_group
begin_mutex_group
bw
2
1 35
127 0
end_mutex_group
begin_mutex_group
bw
2
1 35
129 0
end_mutex_group
begin_mutex_group
bw
2
1 35
131 0
end_mutex_group
begin_mutex_group
bw
2
1 35
133 0
end_mutex_group
begin_mutex_group
bw
2
1 35
135 0
end_mutex_group
begin_mutex_group
bw
2
1 35
137 0
end_mutex_group
begin_mutex_group
bw
2
1 35
139 0
end_mutex_group
begin_mutex_group
bw
2
1 35
141 0
end_mutex_group
begin_mutex_group
bw
2
1 35
143 0
end_mutex_group
begin_mutex_group
bw
2
1 35
145 0
end_mutex_group
begin_mutex_group
bw
2
1 35
147 0
end_mutex_group
begin_mutex_group
bw
2
1 35
149 0
end_mutex_group
begin_mutex_group
bw
2
1 35
151 0
end_mutex_group
begin_mutex_group
bw
2
1 35
153 0
end_mutex_group
begin_mutex_group
bw
2
1 35
155 0
end_mutex_group
begin_mutex_group
bw
2
1 35
157 0
end_mutex_group
begin_mutex_group
bw
2
1 35
159 0
end_mutex_group
begin_mutex_group
bw
2
1 35
161 0
end_mutex_group
begin_mutex_group
bw
2
1 35
163 0
end_mutex_group
begin_mutex_group
bw
2
1 35
165 0
end_mutex_group
begin_mutex_group
bw
2
1 35
167 0
end_mutex_group
begin_mutex_group
bw
2
1 35
169 0
end_mutex_group
begin_mutex_group
bw
2
1 35
171 0
end_mutex_group
begin_mutex_group
bw
2
1 35
173 0
end_mutex_group
begin_mutex_group
bw
2
1 35
175 0
end_mutex_group
begin_mutex_group
bw
2
1 35
177 0
end_mutex_group
begin_mutex_group
bw
2
1 35
179 0
end_mutex_group
begin_mutex_group
bw
2
1 35
181 0
end_mutex_group
begin_mutex_group
bw
2
1 35
183 0
end_mutex_group
begin_mutex_group
bw
2
1 35
185 0
end_mutex_group
begin_mutex_group
bw
2
1 35
187 0
end_mutex_group
begin_mutex_group
bw
2
1 35
189 0
end_mutex_group
begin_mutex_group
bw
2
1 35
191 0
end_mutex_group
begin_mutex_group
bw
2
1 35
193 0
end_mutex_group
begin_mutex_group
bw
2
1 35
195 0
end_mutex_group
begin_mutex_group
bw
2
1 35
197 0
end_mutex_group
begin_mutex_group
bw
2
1 35
199 0
end_mutex_group
begin_mutex_group
bw
2
1 35
201 0
end_mutex_group
begin_mutex_group
bw
2
1 35
203 0
end_mutex_group
begin_mutex_group
bw
2
1 35
205 0
end_mutex_group
begin_mutex_group
bw
2
1 35
207 0
end_mutex_group
begin_mutex_group
bw
2
1 35
209 0
end_mutex_group
begin_mutex_group
bw
2
1 35
211 0
end_mutex_group
begin_mutex_group
bw
2
1 35
213 0
end_mutex_group
begin_mutex_group
bw
2
1 35
215 0
end_mutex_group
begin_mutex_group
bw
2
1 35
217 0
end_mutex_group
begin_mutex_group
bw
2
1 35
219 0
end_mutex_group
begin_mutex_group
bw
2
1 35
221 0
end_mutex_group
begin_mutex_group
bw
2
1 35
223 0
end_mutex_group
begin_mutex_group
bw
2
1 35
225 0
end_mutex_group
begin_mutex_group
bw
2
1 35
227 0
end_mutex_group
begin_mutex_group
bw
2
1 35
229 0
end_mutex_group
begin_mutex_group
bw
2
1 35
231 0
end_mutex_group
begin_mutex_group
bw
2
1 35
233 0
end_mutex_group
begin_mutex_group
bw
2
1 35
235 0
end_mutex_group
begin_mutex_group
bw
2
1 35
237 0
end_mutex_group
begin_mutex_group
bw
2
1 35
239 0
end_mutex_group
begin_mutex_group
bw
2
1 35
241 0
end_mutex_group
begin_mutex_group
bw
2
1 35
243 0
end_mutex_group
begin_mutex_group
bw
2
1 35
245 0
end_mutex_group
begin_mutex_group
bw
2
1 35
247 0
end_mutex_group
begin_mutex_group
bw
2
1 35
249 0
end_mutex_group
begin_mutex_group
bw
2
1 35
251 0
end_mutex_group
begin_mutex_group
bw
2
1 35
253 0
end_mutex_group
begin_mutex_group
bw
2
1 35
255 0
end_mutex_group
begin_mutex_group
bw
2
1 35
257 0
end_mutex_group
begin_mutex_group
bw
2
1 35
259 0
end_mutex_group
begin_mutex_group
bw
2
1 36
3 0
end_mutex_group
begin_mutex_group
bw
2
1 36
5 0
end_mutex_group
begin_mutex_group
bw
2
1 36
7 0
end_mutex_group
begin_mutex_group
bw
2
1 36
9 0
end_mutex_group
begin_mutex_group
bw
2
1 36
11 0
end_mutex_group
begin_mutex_group
bw
2
1 36
13 0
end_mutex_group
begin_mutex_group
bw
2
1 36
15 0
end_mutex_group
begin_mutex_group
bw
2
1 36
17 0
end_mutex_group
begin_mutex_group
bw
2
1 36
19 0
end_mutex_group
begin_mutex_group
bw
2
1 36
21 0
end_mutex_group
begin_mutex_group
bw
2
1 36
23 0
end_mutex_group
begin_mutex_group
bw
2
1 36
25 0
end_mutex_group
begin_mutex_group
bw
2
1 36
27 0
end_mutex_group
begin_mutex_group
bw
2
1 36
29 0
end_mutex_group
begin_mutex_group
bw
2
1 36
31 0
end_mutex_group
begin_mutex_group
bw
2
1 36
33 0
end_mutex_group
begin_mutex_group
bw
2
1 36
35 0
end_mutex_group
begin_mutex_group
bw
2
1 36
37 0
end_mutex_group
begin_mutex_group
bw
2
1 36
39 0
end_mutex_group
begin_mutex_group
bw
2
1 36
41 0
end_mutex_group
begin_mutex_group
bw
2
1 36
43 0
end_mutex_group
begin_mutex_group
bw
2
1 36
45 0
end_mutex_group
begin_mutex_group
bw
2
1 36
47 0
end_mutex_group
begin_mutex_group
bw
2
1 36
49 0
end_mutex_group
begin_mutex_group
bw
2
1 36
51 0
end_mutex_group
begin_mutex_group
bw
2
1 36
53 0
end_mutex_group
begin_mutex_group
bw
2
1 36
55 0
end_mutex_group
begin_mutex_group
bw
2
1 36
57 0
end_mutex_group
begin_mutex_group
bw
2
1 36
59 0
end_mutex_group
begin_mutex_group
bw
2
1 36
61 0
end_mutex_group
begin_mutex_group
bw
2
1 36
63 0
end_mutex_group
begin_mutex_group
bw
2
1 36
65 0
end_mutex_group
begin_mutex_group
bw
2
1 36
67 0
end_mutex_group
begin_mutex_group
bw
2
1 36
69 0
end_mutex_group
begin_mutex_group
bw
2
1 36
71 0
end_mutex_group
begin_mutex_group
bw
2
1 36
73 0
end_mutex_group
begin_mutex_group
bw
2
1 36
75 0
end_mutex_group
begin_mutex_group
bw
2
1 36
77 0
end_mutex_group
begin_mutex_group
bw
2
1 36
79 0
end_mutex_group
begin_mutex_group
bw
2
1 36
81 0
end_mutex_group
begin_mutex_group
bw
2
1 36
83 0
end_mutex_group
begin_mutex_group
bw
2
1 36
85 0
end_mutex_group
begin_mutex_group
bw
2
1 36
87 0
end_mutex_group
begin_mutex_group
bw
2
1 36
89 0
end_mutex_group
begin_mutex_group
bw
2
1 36
91 0
end_mutex_group
begin_mutex_group
bw
2
1 36
93 0
end_mutex_group
begin_mutex_group
bw
2
1 36
95 0
end_mutex_group
begin_mutex_group
bw
2
1 36
97 0
end_mutex_group
begin_mutex_group
bw
2
1 36
99 0
end_mutex_group
begin_mutex_group
bw
2
1 36
101 0
end_mutex_group
begin_mutex_group
bw
2
1 36
103 0
end_mutex_group
begin_mutex_group
bw
2
1 36
105 0
end_mutex_group
begin_mutex_group
bw
2
1 36
107 0
end_mutex_group
begin_mutex_group
bw
2
1 36
109 0
end_mutex_group
begin_mutex_group
bw
2
1 36
111 0
end_mutex_group
begin_mutex_group
bw
2
1 36
113 0
end_mutex_group
begin_mutex_group
bw
2
1 36
115 0
end_mutex_group
begin_mutex_group
bw
2
1 36
117 0
end_mutex_group
begin_mutex_group
bw
2
1 36
119 0
end_mutex_group
begin_mutex_group
bw
2
1 36
121 0
end_mutex_group
begin_mutex_group
bw
2
1 36
123 0
end_mutex_group
begin_mutex_group
bw
2
1 36
125 0
end_mutex_group
begin_mutex_group
bw
2
1 36
127 0
end_mutex_group
begin_mutex_group
bw
2
1 36
129 0
end_mutex_group
begin_mutex_group
bw
2
1 36
131 0
end_mutex_group
begin_mutex_group
bw
2
1 36
133 0
end_mutex_group
begin_mutex_group
bw
2
1 36
135 0
end_mutex_group
begin_mutex_group
bw
2
1 36
137 0
end_mutex_group
begin_mutex_group
bw
2
1 36
139 0
end_mutex_group
begin_mutex_group
bw
2
1 36
141 0
end_mutex_group
begin_mutex_group
bw
2
1 36
143 0
end_mutex_group
begin_mutex_group
bw
2
1 36
145 0
end_mutex_group
begin_mutex_group
bw
2
1 36
147 0
end_mutex_group
begin_mutex_group
bw
2
1 36
149 0
end_mutex_group
begin_mutex_group
bw
2
1 36
151 0
end_mutex_group
begin_mutex_group
bw
2
1 36
153 0
end_mutex_group
begin_mutex_group
bw
2
1 36
155 0
end_mutex_group
begin_mutex_group
bw
2
1 36
157 0
end_mutex_group
begin_mutex_group
bw
2
1 36
159 0
end_mutex_group
begin_mutex_group
bw
2
1 36
161 0
end_mutex_group
begin_mutex_group
bw
2
1 36
163 0
end_mutex_group
begin_mutex_group
bw
2
1 36
165 0
end_mutex_group
begin_mutex_group
bw
2
1 36
167 0
end_mutex_group
begin_mutex_group
bw
2
1 36
169 0
end_mutex_group
begin_mutex_group
bw
2
1 36
171 0
end_mutex_group
begin_mutex_group
bw
2
1 36
173 0
end_mutex_group
begin_mutex_group
bw
2
1 36
175 0
end_mutex_group
begin_mutex_group
bw
2
1 36
177 0
end_mutex_group
begin_mutex_group
bw
2
1 36
179 0
end_mutex_group
begin_mutex_group
bw
2
1 36
181 0
end_mutex_group
begin_mutex_group
bw
2
1 36
183 0
end_mutex_group
begin_mutex_group
bw
2
1 36
185 0
end_mutex_group
begin_mutex_group
bw
2
1 36
187 0
end_mutex_group
begin_mutex_group
bw
2
1 36
189 0
end_mutex_group
begin_mutex_group
bw
2
1 36
191 0
end_mutex_group
begin_mutex_group
bw
2
1 36
193 0
end_mutex_group
begin_mutex_group
bw
2
1 36
195 0
end_mutex_group
begin_mutex_group
bw
2
1 36
197 0
end_mutex_group
begin_mutex_group
bw
2
1 36
199 0
end_mutex_group
begin_mutex_group
bw
2
1 36
201 0
end_mutex_group
begin_mutex_group
bw
2
1 36
203 0
end_mutex_group
begin_mutex_group
bw
2
1 36
205 0
end_mutex_group
begin_mutex_group
bw
2
1 36
207 0
end_mutex_group
begin_mutex_group
bw
2
1 36
209 0
end_mutex_group
begin_mutex_group
bw
2
1 36
211 0
end_mutex_group
begin_mutex_group
bw
2
1 36
213 0
end_mutex_group
begin_mutex_group
bw
2
1 36
215 0
end_mutex_group
begin_mutex_group
bw
2
1 36
217 0
end_mutex_group
begin_mutex_group
bw
2
1 36
219 0
end_mutex_group
begin_mutex_group
bw
2
1 36
221 0
end_mutex_group
begin_mutex_group
bw
2
1 36
223 0
end_mutex_group
begin_mutex_group
bw
2
1 36
225 0
end_mutex_group
begin_mutex_group
bw
2
1 36
227 0
end_mutex_group
begin_mutex_group
bw
2
1 36
229 0
end_mutex_group
begin_mutex_group
bw
2
1 36
231 0
end_mutex_group
begin_mutex_group
bw
2
1 36
233 0
end_mutex_group
begin_mutex_group
bw
2
1 36
235 0
end_mutex_group
begin_mutex_group
bw
2
1 36
237 0
end_mutex_group
begin_mutex_group
bw
2
1 36
239 0
end_mutex_group
begin_mutex_group
bw
2
1 36
241 0
end_mutex_group
begin_mutex_group
bw
2
1 36
243 0
end_mutex_group
begin_mutex_group
bw
2
1 36
245 0
end_mutex_group
begin_mutex_group
bw
2
1 36
247 0
end_mutex_group
begin_mutex_group
bw
2
1 36
249 0
end_mutex_group
begin_mutex_group
bw
2
1 36
251 0
end_mutex_group
begin_mutex_group
bw
2
1 36
253 0
end_mutex_group
begin_mutex_group
bw
2
1 36
255 0
end_mutex_group
begin_mutex_group
bw
2
1 36
257 0
end_mutex_group
begin_mutex_group
bw
2
1 36
259 0
end_mutex_group
begin_mutex_group
bw
2
1 37
3 0
end_mutex_group
begin_mutex_group
bw
2
1 37
5 0
end_mutex_group
begin_mutex_group
bw
2
1 37
7 0
end_mutex_group
begin_mutex_group
bw
2
1 37
9 0
end_mutex_group
begin_mutex_group
bw
2
1 37
11 0
end_mutex_group
begin_mutex_group
bw
2
1 37
13 0
end_mutex_group
begin_mutex_group
bw
2
1 37
15 0
end_mutex_group
begin_mutex_group
bw
2
1 37
17 0
end_mutex_group
begin_mutex_group
bw
2
1 37
19 0
end_mutex_group
begin_mutex_group
bw
2
1 37
21 0
end_mutex_group
begin_mutex_group
bw
2
1 37
23 0
end_mutex_group
begin_mutex_group
bw
2
1 37
25 0
end_mutex_group
begin_mutex_group
bw
2
1 37
27 0
end_mutex_group
begin_mutex_group
bw
2
1 37
29 0
end_mutex_group
begin_mutex_group
bw
2
1 37
31 0
end_mutex_group
begin_mutex_group
bw
2
1 37
33 0
end_mutex_group
begin_mutex_group
bw
2
1 37
35 0
end_mutex_group
begin_mutex_group
bw
2
1 37
37 0
end_mutex_group
begin_mutex_group
bw
2
1 37
39 0
end_mutex_group
begin_mutex_group
bw
2
1 37
41 0
end_mutex_group
begin_mutex_group
bw
2
1 37
43 0
end_mutex_group
begin_mutex_group
bw
2
1 37
45 0
end_mutex_group
begin_mutex_group
bw
2
1 37
47 0
end_mutex_group
begin_mutex_group
bw
2
1 37
49 0
end_mutex_group
begin_mutex_group
bw
2
1 37
51 0
end_mutex_group
begin_mutex_group
bw
2
1 37
53 0
end_mutex_group
begin_mutex_group
bw
2
1 37
55 0
end_mutex_group
begin_mutex_group
bw
2
1 37
57 0
end_mutex_group
begin_mutex_group
bw
2
1 37
59 0
end_mutex_group
begin_mutex_group
bw
2
1 37
61 0
end_mutex_group
begin_mutex_group
bw
2
1 37
63 0
end_mutex_group
begin_mutex_group
bw
2
1 37
65 0
end_mutex_group
begin_mutex_group
bw
2
1 37
67 0
end_mutex_group
begin_mutex_group
bw
2
1 37
69 0
end_mutex_group
begin_mutex_group
bw
2
1 37
71 0
end_mutex_group
begin_mutex_group
bw
2
1 37
73 0
end_mutex_group
begin_mutex_group
bw
2
1 37
75 0
end_mutex_group
begin_mutex_group
bw
2
1 37
77 0
end_mutex_group
begin_mutex_group
bw
2
1 37
79 0
end_mutex_group
begin_mutex_group
bw
2
1 37
81 0
end_mutex_group
begin_mutex_group
bw
2
1 37
83 0
end_mutex_group
begin_mutex_group
bw
2
1 37
85 0
end_mutex_group
begin_mutex_group
bw
2
1 37
87 0
end_mutex_group
begin_mutex_group
bw
2
1 37
89 0
end_mutex_group
begin_mutex_group
bw
2
1 37
91 0
end_mutex_group
begin_mutex_group
bw
2
1 37
93 0
end_mutex_group
begin_mutex_group
bw
2
1 37
95 0
end_mutex_group
begin_mutex_group
bw
2
1 37
97 0
end_mutex_group
begin_mutex_group
bw
2
1 37
99 0
end_mutex_group
begin_mutex_group
bw
2
1 37
101 0
end_mutex_group
begin_mutex_group
bw
2
1 37
103 0
end_mutex_group
begin_mutex_group
bw
2
1 37
105 0
end_mutex_group
begin_mutex_group
bw
2
1 37
107 0
end_mutex_group
begin_mutex_group
bw
2
1 37
109 0
end_mutex_group
begin_mutex_group
bw
2
1 37
111 0
end_mutex_group
begin_mutex_group
bw
2
1 37
113 0
end_mutex_group
begin_mutex_group
bw
2
1 37
115 0
end_mutex_group
begin_mutex_group
bw
2
1 37
117 0
end_mutex_group
begin_mutex_group
bw
2
1 37
119 0
end_mutex_group
begin_mutex_group
bw
2
1 37
121 0
end_mutex_group
begin_mutex_group
bw
2
1 37
123 0
end_mutex_group
begin_mutex_group
bw
2
1 37
125 0
end_mutex_group
begin_mutex_group
bw
2
1 37
127 0
end_mutex_group
begin_mutex_group
bw
2
1 37
129 0
end_mutex_group
begin_mutex_group
bw
2
1 37
131 0
end_mutex_group
begin_mutex_group
bw
2
1 37
133 0
end_mutex_group
begin_mutex_group
bw
2
1 37
135 0
end_mutex_group
begin_mutex_group
bw
2
1 37
137 0
end_mutex_group
begin_mutex_group
bw
2
1 37
139 0
end_mutex_group
begin_mutex_group
bw
2
1 37
141 0
end_mutex_group
begin_mutex_group
bw
2
1 37
143 0
end_mutex_group
begin_mutex_group
bw
2
1 37
145 0
end_mutex_group
begin_mutex_group
bw
2
1 37
147 0
end_mutex_group
begin_mutex_group
bw
2
1 37
149 0
end_mutex_group
begin_mutex_group
bw
2
1 37
151 0
end_mutex_group
begin_mutex_group
bw
2
1 37
153 0
end_mutex_group
begin_mutex_group
bw
2
1 37
155 0
end_mutex_group
begin_mutex_group
bw
2
1 37
157 0
end_mutex_group
begin_mutex_group
bw
2
1 37
159 0
end_mutex_group
begin_mutex_group
bw
2
1 37
161 0
end_mutex_group
begin_mutex_group
bw
2
1 37
163 0
end_mutex_group
begin_mutex_group
bw
2
1 37
165 0
end_mutex_group
begin_mutex_group
bw
2
1 37
167 0
end_mutex_group
begin_mutex_group
bw
2
1 37
169 0
end_mutex_group
begin_mutex_group
bw
2
1 37
171 0
end_mutex_group
begin_mutex_group
bw
2
1 37
173 0
end_mutex_group
begin_mutex_group
bw
2
1 37
175 0
end_mutex_group
begin_mutex_group
bw
2
1 37
177 0
end_mutex_group
begin_mutex_group
bw
2
1 37
179 0
end_mutex_group
begin_mutex_group
bw
2
1 37
181 0
end_mutex_group
begin_mutex_group
bw
2
1 37
183 0
end_mutex_group
begin_mutex_group
bw
2
1 37
185 0
end_mutex_group
begin_mutex_group
bw
2
1 37
187 0
end_mutex_group
begin_mutex_group
bw
2
1 37
189 0
end_mutex_group
begin_mutex_group
bw
2
1 37
191 0
end_mutex_group
begin_mutex_group
bw
2
1 37
193 0
end_mutex_group
begin_mutex_group
bw
2
1 37
195 0
end_mutex_group
begin_mutex_group
bw
2
1 37
197 0
end_mutex_group
begin_mutex_group
bw
2
1 37
199 0
end_mutex_group
begin_mutex_group
bw
2
1 37
201 0
end_mutex_group
begin_mutex_group
bw
2
1 37
203 0
end_mutex_group
begin_mutex_group
bw
2
1 37
205 0
end_mutex_group
begin_mutex_group
bw
2
1 37
207 0
end_mutex_group
begin_mutex_group
bw
2
1 37
209 0
end_mutex_group
begin_mutex_group
bw
2
1 37
211 0
end_mutex_group
begin_mutex_group
bw
2
1 37
213 0
end_mutex_group
begin_mutex_group
bw
2
1 37
215 0
end_mutex_group
begin_mutex_group
bw
2
1 37
217 0
end_mutex_group
begin_mutex_group
bw
2
1 37
219 0
end_mutex_group
begin_mutex_group
bw
2
1 37
221 0
end_mutex_group
begin_mutex_group
bw
2
1 37
223 0
end_mutex_group
begin_mutex_group
bw
2
1 37
225 0
end_mutex_group
begin_mutex_group
bw
2
1 37
227 0
end_mutex_group
begin_mutex_group
bw
2
1 37
229 0
end_mutex_group
begin_mutex_group
bw
2
1 37
231 0
end_mutex_group
begin_mutex_group
bw
2
1 37
233 0
end_mutex_group
begin_mutex_group
bw
2
1 37
235 0
end_mutex_group
begin_mutex_group
bw
2
1 37
237 0
end_mutex_group
begin_mutex_group
bw
2
1 37
239 0
end_mutex_group
begin_mutex_group
bw
2
1 37
241 0
end_mutex_group
begin_mutex_group
bw
2
1 37
243 0
end_mutex_group
begin_mutex_group
bw
2
1 37
245 0
end_mutex_group
begin_mutex_group
bw
2
1 37
247 0
end_mutex_group
begin_mutex_group
bw
2
1 37
249 0
end_mutex_group
begin_mutex_group
bw
2
1 37
251 0
end_mutex_group
begin_mutex_group
bw
2
1 37
253 0
end_mutex_group
begin_mutex_group
bw
2
1 37
255 0
end_mutex_group
begin_mutex_group
bw
2
1 37
257 0
end_mutex_group
begin_mutex_group
bw
2
1 37
259 0
end_mutex_group
begin_mutex_group
bw
2
1 38
3 0
end_mutex_group
begin_mutex_group
bw
2
1 38
5 0
end_mutex_group
begin_mutex_group
bw
2
1 38
7 0
end_mutex_group
begin_mutex_group
bw
2
1 38
9 0
end_mutex_group
begin_mutex_group
bw
2
1 38
11 0
end_mutex_group
begin_mutex_group
bw
2
1 38
13 0
end_mutex_group
begin_mutex_group
bw
2
1 38
15 0
end_mutex_group
begin_mutex_group
bw
2
1 38
17 0
end_mutex_group
begin_mutex_group
bw
2
1 38
19 0
end_mutex_group
begin_mutex_group
bw
2
1 38
21 0
end_mutex_group
begin_mutex_group
bw
2
1 38
23 0
end_mutex_group
begin_mutex_group
bw
2
1 38
25 0
end_mutex_group
begin_mutex_group
bw
2
1 38
27 0
end_mutex_group
begin_mutex_group
bw
2
1 38
29 0
end_mutex_group
begin_mutex_group
bw
2
1 38
31 0
end_mutex_group
begin_mutex_group
bw
2
1 38
33 0
end_mutex_group
begin_mutex_group
bw
2
1 38
35 0
end_mutex_group
begin_mutex_group
bw
2
1 38
37 0
end_mutex_group
begin_mutex_group
bw
2
1 38
39 0
end_mutex_group
begin_mutex_group
bw
2
1 38
41 0
end_mutex_group
begin_mutex_group
bw
2
1 38
43 0
end_mutex_group
begin_mutex_group
bw
2
1 38
45 0
end_mutex_group
begin_mutex_group
bw
2
1 38
47 0
end_mutex_group
begin_mutex_group
bw
2
1 38
49 0
end_mutex_group
begin_mutex_group
bw
2
1 38
51 0
end_mutex_group
begin_mutex_group
bw
2
1 38
53 0
end_mutex_group
begin_mutex_group
bw
2
1 38
55 0
end_mutex_group
begin_mutex_group
bw
2
1 38
57 0
end_mutex_group
begin_mutex_group
bw
2
1 38
59 0
end_mutex_group
begin_mutex_group
bw
2
1 38
61 0
end_mutex_group
begin_mutex_group
bw
2
1 38
63 0
end_mutex_group
begin_mutex_group
bw
2
1 38
65 0
end_mutex_group
begin_mutex_group
bw
2
1 38
67 0
end_mutex_group
begin_mutex_group
bw
2
1 38
69 0
end_mutex_group
begin_mutex_group
bw
2
1 38
71 0
end_mutex_group
begin_mutex_group
bw
2
1 38
73 0
end_mutex_group
begin_mutex_group
bw
2
1 38
75 0
end_mutex_group
begin_mutex_group
bw
2
1 38
77 0
end_mutex_group
begin_mutex_group
bw
2
1 38
79 0
end_mutex_group
begin_mutex_group
bw
2
1 38
81 0
end_mutex_group
begin_mutex_group
bw
2
1 38
83 0
end_mutex_group
begin_mutex_group
bw
2
1 38
85 0
end_mutex_group
begin_mutex_group
bw
2
1 38
87 0
end_mutex_group
begin_mutex_group
bw
2
1 38
89 0
end_mutex_group
begin_mutex_group
bw
2
1 38
91 0
end_mutex_group
begin_mutex_group
bw
2
1 38
93 0
end_mutex_group
begin_mutex_group
bw
2
1 38
95 0
end_mutex_group
begin_mutex_group
bw
2
1 38
97 0
end_mutex_group
begin_mutex_group
bw
2
1 38
99 0
end_mutex_group
begin_mutex_group
bw
2
1 38
101 0
end_mutex_group
begin_mutex_group
bw
2
1 38
103 0
end_mutex_group
begin_mutex_group
bw
2
1 38
105 0
end_mutex_group
begin_mutex_group
bw
2
1 38
107 0
end_mutex_group
begin_mutex_group
bw
2
1 38
109 0
end_mutex_group
begin_mutex_group
bw
2
1 38
111 0
end_mutex_group
begin_mutex_group
bw
2
1 38
113 0
end_mutex_group
begin_mutex_group
bw
2
1 38
115 0
end_mutex_group
begin_mutex_group
bw
2
1 38
117 0
end_mutex_group
begin_mutex_group
bw
2
1 38
119 0
end_mutex_group
begin_mutex_group
bw
2
1 38
121 0
end_mutex_group
begin_mutex_group
bw
2
1 38
123 0
end_mutex_group
begin_mutex_group
bw
2
1 38
125 0
end_mutex_group
begin_mutex_group
bw
2
1 38
127 0
end_mutex_group
begin_mutex_group
bw
2
1 38
129 0
end_mutex_group
begin_mutex_group
bw
2
1 38
131 0
end_mutex_group
begin_mutex_group
bw
2
1 38
133 0
end_mutex_group
begin_mutex_group
bw
2
1 38
135 0
end_mutex_group
begin_mutex_group
bw
2
1 38
137 0
end_mutex_group
begin_mutex_group
bw
2
1 38
139 0
end_mutex_group
begin_mutex_group
bw
2
1 38
141 0
end_mutex_group
begin_mutex_group
bw
2
1 38
143 0
end_mutex_group
begin_mutex_group
bw
2
1 38
145 0
end_mutex_group
begin_mutex_group
bw
2
1 38
147 0
end_mutex_group
begin_mutex_group
bw
2
1 38
149 0
end_mutex_group
begin_mutex_group
bw
2
1 38
151 0
end_mutex_group
begin_mutex_group
bw
2
1 38
153 0
end_mutex_group
begin_mutex_group
bw
2
1 38
155 0
end_mutex_group
begin_mutex_group
bw
2
1 38
157 0
end_mutex_group
begin_mutex_group
bw
2
1 38
159 0
end_mutex_group
begin_mutex_group
bw
2
1 38
161 0
end_mutex_group
begin_mutex_group
bw
2
1 38
163 0
end_mutex_group
begin_mutex_group
bw
2
1 38
165 0
end_mutex_group
begin_mutex_group
bw
2
1 38
167 0
end_mutex_group
begin_mutex_group
bw
2
1 38
169 0
end_mutex_group
begin_mutex_group
bw
2
1 38
171 0
end_mutex_group
begin_mutex_group
bw
2
1 38
173 0
end_mutex_group
begin_mutex_group
bw
2
1 38
175 0
end_mutex_group
begin_mutex_group
bw
2
1 38
177 0
end_mutex_group
begin_mutex_group
bw
2
1 38
179 0
end_mutex_group
begin_mutex_group
bw
2
1 38
181 0
end_mutex_group
begin_mutex_group
bw
2
1 38
183 0
end_mutex_group
begin_mutex_group
bw
2
1 38
185 0
end_mutex_group
begin_mutex_group
bw
2
1 38
187 0
end_mutex_group
begin_mutex_group
bw
2
1 38
189 0
end_mutex_group
begin_mutex_group
bw
2
1 38
191 0
end_mutex_group
begin_mutex_group
bw
2
1 38
193 0
end_mutex_group
begin_mutex_group
bw
2
1 38
195 0
end_mutex_group
begin_mutex_group
bw
2
1 38
197 0
end_mutex_group
begin_mutex_group
bw
2
1 38
199 0
end_mutex_group
begin_mutex_group
bw
2
1 38
201 0
end_mutex_group
begin_mutex_group
bw
2
1 38
203 0
end_mutex_group
begin_mutex_group
bw
2
1 38
205 0
end_mutex_group
begin_mutex_group
bw
2
1 38
207 0
end_mutex_group
begin_mutex_group
bw
2
1 38
209 0
end_mutex_group
begin_mutex_group
bw
2
1 38
211 0
end_mutex_group
begin_mutex_group
bw
2
1 38
213 0
end_mutex_group
begin_mutex_group
bw
2
1 38
215 0
end_mutex_group
begin_mutex_group
bw
2
1 38
217 0
end_mutex_group
begin_mutex_group
bw
2
1 38
219 0
end_mutex_group
begin_mutex_group
bw
2
1 38
221 0
end_mutex_group
begin_mutex_group
bw
2
1 38
223 0
end_mutex_group
begin_mutex_group
bw
2
1 38
225 0
end_mutex_group
begin_mutex_group
bw
2
1 38
227 0
end_mutex_group
begin_mutex_group
bw
2
1 38
229 0
end_mutex_group
begin_mutex_group
bw
2
1 38
231 0
end_mutex_group
begin_mutex_group
bw
2
1 38
233 0
end_mutex_group
begin_mutex_group
bw
2
1 38
235 0
end_mutex_group
begin_mutex_group
bw
2
1 38
237 0
end_mutex_group
begin_mutex_group
bw
2
1 38
239 0
end_mutex_group
begin_mutex_group
bw
2
1 38
241 0
end_mutex_group
begin_mutex_group
bw
2
1 38
243 0
end_mutex_group
begin_mutex_group
bw
2
1 38
245 0
end_mutex_group
begin_mutex_group
bw
2
1 38
247 0
end_mutex_group
begin_mutex_group
bw
2
1 38
249 0
end_mutex_group
begin_mutex_group
bw
2
1 38
251 0
end_mutex_group
begin_mutex_group
bw
2
1 38
253 0
end_mutex_group
begin_mutex_group
bw
2
1 38
255 0
end_mutex_group
begin_mutex_group
bw
2
1 38
257 0
end_mutex_group
begin_mutex_group
bw
2
1 38
259 0
end_mutex_group
begin_mutex_group
bw
2
1 39
3 0
end_mutex_group
begin_mutex_group
bw
2
1 39
5 0
end_mutex_group
begin_mutex_group
bw
2
1 39
7 0
end_mutex_group
begin_mutex_group
bw
2
1 39
9 0
end_mutex_group
begin_mutex_group
bw
2
1 39
11 0
end_mutex_group
begin_mutex_group
bw
2
1 39
13 0
end_mutex_group
begin_mutex_group
bw
2
1 39
15 0
end_mutex_group
begin_mutex_group
bw
2
1 39
17 0
end_mutex_group
begin_mutex_group
bw
2
1 39
19 0
end_mutex_group
begin_mutex_group
bw
2
1 39
21 0
end_mutex_group
begin_mutex_group
bw
2
1 39
23 0
end_mutex_group
begin_mutex_group
bw
2
1 39
25 0
end_mutex_group
begin_mutex_group
bw
2
1 39
27 0
end_mutex_group
begin_mutex_group
bw
2
1 39
29 0
end_mutex_group
begin_mutex_group
bw
2
1 39
31 0
end_mutex_group
begin_mutex_group
bw
2
1 39
33 0
end_mutex_group
begin_mutex_group
bw
2
1 39
35 0
end_mutex_group
begin_mutex_group
bw
2
1 39
37 0
end_mutex_group
begin_mutex_group
bw
2
1 39
39 0
end_mutex_group
begin_mutex_group
bw
2
1 39
41 0
end_mutex_group
begin_mutex_group
bw
2
1 39
43 0
end_mutex_group
begin_mutex_group
bw
2
1 39
45 0
end_mutex_group
begin_mutex_group
bw
2
1 39
47 0
end_mutex_group
begin_mutex_group
bw
2
1 39
49 0
end_mutex_group
begin_mutex_group
bw
2
1 39
51 0
end_mutex_group
begin_mutex_group
bw
2
1 39
53 0
end_mutex_group
begin_mutex_group
bw
2
1 39
55 0
end_mutex_group
begin_mutex_group
bw
2
1 39
57 0
end_mutex_group
begin_mutex_group
bw
2
1 39
59 0
end_mutex_group
begin_mutex_group
bw
2
1 39
61 0
end_mutex_group
begin_mutex_group
bw
2
1 39
63 0
end_mutex_group
begin_mutex_group
bw
2
1 39
65 0
end_mutex_group
begin_mutex_group
bw
2
1 39
67 0
end_mutex_group
begin_mutex_group
bw
2
1 39
69 0
end_mutex_group
begin_mutex_group
bw
2
1 39
71 0
end_mutex_group
begin_mutex_group
bw
2
1 39
73 0
end_mutex_group
begin_mutex_group
bw
2
1 39
75 0
end_mutex_group
begin_mutex_group
bw
2
1 39
77 0
end_mutex_group
begin_mutex_group
bw
2
1 39
79 0
end_mutex_group
begin_mutex_group
bw
2
1 39
81 0
end_mutex_group
begin_mutex_group
bw
2
1 39
83 0
end_mutex_group
begin_mutex_group
bw
2
1 39
85 0
end_mutex_group
begin_mutex_group
bw
2
1 39
87 0
end_mutex_group
begin_mutex_group
bw
2
1 39
89 0
end_mutex_group
begin_mutex_group
bw
2
1 39
91 0
end_mutex_group
begin_mutex_group
bw
2
1 39
93 0
end_mutex_group
begin_mutex_group
bw
2
1 39
95 0
end_mutex_group
begin_mutex_group
bw
2
1 39
97 0
end_mutex_group
begin_mutex_group
bw
2
1 39
99 0
end_mutex_group
begin_mutex_group
bw
2
1 39
101 0
end_mutex_group
begin_mutex_group
bw
2
1 39
103 0
end_mutex_group
begin_mutex_group
bw
2
1 39
105 0
end_mutex_group
begin_mutex_group
bw
2
1 39
107 0
end_mutex_group
begin_mutex_group
bw
2
1 39
109 0
end_mutex_group
begin_mutex_group
bw
2
1 39
111 0
end_mutex_group
begin_mutex_group
bw
2
1 39
113 0
end_mutex_group
begin_mutex_group
bw
2
1 39
115 0
end_mutex_group
begin_mutex_group
bw
2
1 39
117 0
end_mutex_group
begin_mutex_group
bw
2
1 39
119 0
end_mutex_group
begin_mutex_group
bw
2
1 39
121 0
end_mutex_group
begin_mutex_group
bw
2
1 39
123 0
end_mutex_group
begin_mutex_group
bw
2
1 39
125 0
end_mutex_group
begin_mutex_group
bw
2
1 39
127 0
end_mutex_group
begin_mutex_group
bw
2
1 39
129 0
end_mutex_group
begin_mutex_group
bw
2
1 39
131 0
end_mutex_group
begin_mutex_group
bw
2
1 39
133 0
end_mutex_group
begin_mutex_group
bw
2
1 39
135 0
end_mutex_group
begin_mutex_group
bw
2
1 39
137 0
end_mutex_group
begin_mutex_group
bw
2
1 39
139 0
end_mutex_group
begin_mutex_group
bw
2
1 39
141 0
end_mutex_group
begin_mutex_group
bw
2
1 39
143 0
end_mutex_group
begin_mutex_group
bw
2
1 39
145 0
end_mutex_group
begin_mutex_group
bw
2
1 39
147 0
end_mutex_group
begin_mutex_group
bw
2
1 39
149 0
end_mutex_group
begin_mutex_group
bw
2
1 39
151 0
end_mutex_group
begin_mutex_group
bw
2
1 39
153 0
end_mutex_group
begin_mutex_group
bw
2
1 39
155 0
end_mutex_group
begin_mutex_group
bw
2
1 39
157 0
end_mutex_group
begin_mutex_group
bw
2
1 39
159 0
end_mutex_group
begin_mutex_group
bw
2
1 39
161 0
end_mutex_group
begin_mutex_group
bw
2
1 39
163 0
end_mutex_group
begin_mutex_group
bw
2
1 39
165 0
end_mutex_group
begin_mutex_group
bw
2
1 39
167 0
end_mutex_group
begin_mutex_group
bw
2
1 39
169 0
end_mutex_group
begin_mutex_group
bw
2
1 39
171 0
end_mutex_group
begin_mutex_group
bw
2
1 39
173 0
end_mutex_group
begin_mutex_group
bw
2
1 39
175 0
end_mutex_group
begin_mutex_group
bw
2
1 39
177 0
end_mutex_group
begin_mutex_group
bw
2
1 39
179 0
end_mutex_group
begin_mutex_group
bw
2
1 39
181 0
end_mutex_group
begin_mutex_group
bw
2
1 39
183 0
end_mutex_group
begin_mutex_group
bw
2
1 39
185 0
end_mutex_group
begin_mutex_group
bw
2
1 39
187 0
end_mutex_group
begin_mutex_group
bw
2
1 39
189 0
end_mutex_group
begin_mutex_group
bw
2
1 39
191 0
end_mutex_group
begin_mutex_group
bw
2
1 39
193 0
end_mutex_group
begin_mutex_group
bw
2
1 39
195 0
end_mutex_group
begin_mutex_group
bw
2
1 39
197 0
end_mutex_group
begin_mutex_group
bw
2
1 39
199 0
end_mutex_group
begin_mutex_group
bw
2
1 39
201 0
end_mutex_group
begin_mutex_group
bw
2
1 39
203 0
end_mutex_group
begin_mutex_group
bw
2
1 39
205 0
end_mutex_group
begin_mutex_group
bw
2
1 39
207 0
end_mutex_group
begin_mutex_group
bw
2
1 39
209 0
end_mutex_group
begin_mutex_group
bw
2
1 39
211 0
end_mutex_group
begin_mutex_group
bw
2
1 39
213 0
end_mutex_group
begin_mutex_group
bw
2
1 39
215 0
end_mutex_group
begin_mutex_group
bw
2
1 39
217 0
end_mutex_group
begin_mutex_group
bw
2
1 39
219 0
end_mutex_group
begin_mutex_group
bw
2
1 39
221 0
end_mutex_group
begin_mutex_group
bw
2
1 39
223 0
end_mutex_group
begin_mutex_group
bw
2
1 39
225 0
end_mutex_group
begin_mutex_group
bw
2
1 39
227 0
end_mutex_group
begin_mutex_group
bw
2
1 39
229 0
end_mutex_group
begin_mutex_group
bw
2
1 39
231 0
end_mutex_group
begin_mutex_group
bw
2
1 39
233 0
end_mutex_group
begin_mutex_group
bw
2
1 39
235 0
end_mutex_group
begin_mutex_group
bw
2
1 39
237 0
end_mutex_group
begin_mutex_group
bw
2
1 39
239 0
end_mutex_group
begin_mutex_group
bw
2
1 39
241 0
end_mutex_group
begin_mutex_group
bw
2
1 39
243 0
end_mutex_group
begin_mutex_group
bw
2
1 39
245 0
end_mutex_group
begin_mutex_group
bw
2
1 39
247 0
end_mutex_group
begin_mutex_group
bw
2
1 39
249 0
end_mutex_group
begin_mutex_group
bw
2
1 39
251 0
end_mutex_group
begin_mutex_group
bw
2
1 39
253 0
end_mutex_group
begin_mutex_group
bw
2
1 39
255 0
end_mutex_group
begin_mutex_group
bw
2
1 39
257 0
end_mutex_group
begin_mutex_group
bw
2
1 39
259 0
end_mutex_group
begin_mutex_group
bw
2
1 40
3 0
end_mutex_group
begin_mutex_group
bw
2
1 40
5 0
end_mutex_group
begin_mutex_group
bw
2
1 40
7 0
end_mutex_group
begin_mutex_group
bw
2
1 40
9 0
end_mutex_group
begin_mutex_group
bw
2
1 40
11 0
end_mutex_group
begin_mutex_group
bw
2
1 40
13 0
end_mutex_group
begin_mutex_group
bw
2
1 40
15 0
end_mutex_group
begin_mutex_group
bw
2
1 40
17 0
end_mutex_group
begin_mutex_group
bw
2
1 40
19 0
end_mutex_group
begin_mutex_group
bw
2
1 40
21 0
end_mutex_group
begin_mutex_group
bw
2
1 40
23 0
end_mutex_group
begin_mutex_group
bw
2
1 40
25 0
end_mutex_group
begin_mutex_group
bw
2
1 40
27 0
end_mutex_group
begin_mutex_group
bw
2
1 40
29 0
end_mutex_group
begin_mutex_group
bw
2
1 40
31 0
end_mutex_group
begin_mutex_group
bw
2
1 40
33 0
end_mutex_group
begin_mutex_group
bw
2
1 40
35 0
end_mutex_group
begin_mutex_group
bw
2
1 40
37 0
end_mutex_group
begin_mutex_group
bw
2
1 40
39 0
end_mutex_group
begin_mutex_group
bw
2
1 40
41 0
end_mutex_group
begin_mutex_group
bw
2
1 40
43 0
end_mutex_group
begin_mutex_group
bw
2
1 40
45 0
end_mutex_group
begin_mutex_group
bw
2
1 40
47 0
end_mutex_group
begin_mutex_group
bw
2
1 40
49 0
end_mutex_group
begin_mutex_group
bw
2
1 40
51 0
end_mutex_group
begin_mutex_group
bw
2
1 40
53 0
end_mutex_group
begin_mutex_group
bw
2
1 40
55 0
end_mutex_group
begin_mutex_group
bw
2
1 40
57 0
end_mutex_group
begin_mutex_group
bw
2
1 40
59 0
end_mutex_group
begin_mutex_group
bw
2
1 40
61 0
end_mutex_group
begin_mutex_group
bw
2
1 40
63 0
end_mutex_group
begin_mutex_group
bw
2
1 40
65 0
end_mutex_group
begin_mutex_group
bw
2
1 40
67 0
end_mutex_group
begin_mutex_group
bw
2
1 40
69 0
end_mutex_group
begin_mutex_group
bw
2
1 40
71 0
end_mutex_group
begin_mutex_group
bw
2
1 40
73 0
end_mutex_group
begin_mutex_group
bw
2
1 40
75 0
end_mutex_group
begin_mutex_group
bw
2
1 40
77 0
end_mutex_group
begin_mutex_group
bw
2
1 40
79 0
end_mutex_group
begin_mutex_group
bw
2
1 40
81 0
end_mutex_group
begin_mutex_group
bw
2
1 40
83 0
end_mutex_group
begin_mutex_group
bw
2
1 40
85 0
end_mutex_group
begin_mutex_group
bw
2
1 40
87 0
end_mutex_group
begin_mutex_group
bw
2
1 40
89 0
end_mutex_group
begin_mutex_group
bw
2
1 40
91 0
end_mutex_group
begin_mutex_group
bw
2
1 40
93 0
end_mutex_group
begin_mutex_group
bw
2
1 40
95 0
end_mutex_group
begin_mutex_group
bw
2
1 40
97 0
end_mutex_group
begin_mutex_group
bw
2
1 40
99 0
end_mutex_group
begin_mutex_group
bw
2
1 40
101 0
end_mutex_group
begin_mutex_group
bw
2
1 40
103 0
end_mutex_group
begin_mutex_group
bw
2
1 40
105 0
end_mutex_group
begin_mutex_group
bw
2
1 40
107 0
end_mutex_group
begin_mutex_group
bw
2
1 40
109 0
end_mutex_group
begin_mutex_group
bw
2
1 40
111 0
end_mutex_group
begin_mutex_group
bw
2
1 40
113 0
end_mutex_group
begin_mutex_group
bw
2
1 40
115 0
end_mutex_group
begin_mutex_group
bw
2
1 40
117 0
end_mutex_group
begin_mutex_group
bw
2
1 40
119 0
end_mutex_group
begin_mutex_group
bw
2
1 40
121 0
end_mutex_group
begin_mutex_group
bw
2
1 40
123 0
end_mutex_group
begin_mutex_group
bw
2
1 40
125 0
end_mutex_group
begin_mutex_group
bw
2
1 40
127 0
end_mutex_group
begin_mutex_group
bw
2
1 40
129 0
end_mutex_group
begin_mutex_group
bw
2
1 40
131 0
end_mutex_group
begin_mutex_group
bw
2
1 40
133 0
end_mutex_group
begin_mutex_group
bw
2
1 40
135 0
end_mutex_group
begin_mutex_group
bw
2
1 40
137 0
end_mutex_group
begin_mutex_group
bw
2
1 40
139 0
end_mutex_group
begin_mutex_group
bw
2
1 40
141 0
end_mutex_group
begin_mutex_group
bw
2
1 40
143 0
end_mutex_group
begin_mutex_group
bw
2
1 40
145 0
end_mutex_group
begin_mutex_group
bw
2
1 40
147 0
end_mutex_group
begin_mutex_group
bw
2
1 40
149 0
end_mutex_group
begin_mutex_group
bw
2
1 40
151 0
end_mutex_group
begin_mutex_group
bw
2
1 40
153 0
end_mutex_group
begin_mutex_group
bw
2
1 40
155 0
end_mutex_group
begin_mutex_group
bw
2
1 40
157 0
end_mutex_group
begin_mutex_group
bw
2
1 40
159 0
end_mutex_group
begin_mutex_group
bw
2
1 40
161 0
end_mutex_group
begin_mutex_group
bw
2
1 40
163 0
end_mutex_group
begin_mutex_group
bw
2
1 40
165 0
end_mutex_group
begin_mutex_group
bw
2
1 40
167 0
end_mutex_group
begin_mutex_group
bw
2
1 40
169 0
end_mutex_group
begin_mutex_group
bw
2
1 40
171 0
end_mutex_group
begin_mutex_group
bw
2
1 40
173 0
end_mutex_group
begin_mutex_group
bw
2
1 40
175 0
end_mutex_group
begin_mutex_group
bw
2
1 40
177 0
end_mutex_group
begin_mutex_group
bw
2
1 40
179 0
end_mutex_group
begin_mutex_group
bw
2
1 40
181 0
end_mutex_group
begin_mutex_group
bw
2
1 40
183 0
end_mutex_group
begin_mutex_group
bw
2
1 40
185 0
end_mutex_group
begin_mutex_group
bw
2
1 40
187 0
end_mutex_group
begin_mutex_group
bw
2
1 40
189 0
end_mutex_group
begin_mutex_group
bw
2
1 40
191 0
end_mutex_group
begin_mutex_group
bw
2
1 40
193 0
end_mutex_group
begin_mutex_group
bw
2
1 40
195 0
end_mutex_group
begin_mutex_group
bw
2
1 40
197 0
end_mutex_group
begin_mutex_group
bw
2
1 40
199 0
end_mutex_group
begin_mutex_group
bw
2
1 40
201 0
end_mutex_group
begin_mutex_group
bw
2
1 40
203 0
end_mutex_group
begin_mutex_group
bw
2
1 40
205 0
end_mutex_group
begin_mutex_group
bw
2
1 40
207 0
end_mutex_group
begin_mutex_group
bw
2
1 40
209 0
end_mutex_group
begin_mutex_group
bw
2
1 40
211 0
end_mutex_group
begin_mutex_group
bw
2
1 40
213 0
end_mutex_group
begin_mutex_group
bw
2
1 40
215 0
end_mutex_group
begin_mutex_group
bw
2
1 40
217 0
end_mutex_group
begin_mutex_group
bw
2
1 40
219 0
end_mutex_group
begin_mutex_group
bw
2
1 40
221 0
end_mutex_group
begin_mutex_group
bw
2
1 40
223 0
end_mutex_group
begin_mutex_group
bw
2
1 40
225 0
end_mutex_group
begin_mutex_group
bw
2
1 40
227 0
end_mutex_group
begin_mutex_group
bw
2
1 40
229 0
end_mutex_group
begin_mutex_group
bw
2
1 40
231 0
end_mutex_group
begin_mutex_group
bw
2
1 40
233 0
end_mutex_group
begin_mutex_group
bw
2
1 40
235 0
end_mutex_group
begin_mutex_group
bw
2
1 40
237 0
end_mutex_group
begin_mutex_group
bw
2
1 40
239 0
end_mutex_group
begin_mutex_group
bw
2
1 40
241 0
end_mutex_group
begin_mutex_group
bw
2
1 40
243 0
end_mutex_group
begin_mutex_group
bw
2
1 40
245 0
end_mutex_group
begin_mutex_group
bw
2
1 40
247 0
end_mutex_group
begin_mutex_group
bw
2
1 40
249 0
end_mutex_group
begin_mutex_group
bw
2
1 40
251 0
end_mutex_group
begin_mutex_group
bw
2
1 40
253 0
end_mutex_group
begin_mutex_group
bw
2
1 40
255 0
end_mutex_group
begin_mutex_group
bw
2
1 40
257 0
end_mutex_group
begin_mutex_group
bw
2
1 40
259 0
end_mutex_group
begin_mutex_group
bw
2
1 41
3 0
end_mutex_group
begin_mutex_group
bw
2
1 41
5 0
end_mutex_group
begin_mutex_group
bw
2
1 41
7 0
end_mutex_group
begin_mutex_group
bw
2
1 41
9 0
end_mutex_group
begin_mutex_group
bw
2
1 41
11 0
end_mutex_group
begin_mutex_group
bw
2
1 41
13 0
end_mutex_group
begin_mutex_group
bw
2
1 41
15 0
end_mutex_group
begin_mutex_group
bw
2
1 41
17 0
end_mutex_group
begin_mutex_group
bw
2
1 41
19 0
end_mutex_group
begin_mutex_group
bw
2
1 41
21 0
end_mutex_group
begin_mutex_group
bw
2
1 41
23 0
end_mutex_group
begin_mutex_group
bw
2
1 41
25 0
end_mutex_group
begin_mutex_group
bw
2
1 41
27 0
end_mutex_group
begin_mutex_group
bw
2
1 41
29 0
end_mutex_group
begin_mutex_group
bw
2
1 41
31 0
end_mutex_group
begin_mutex_group
bw
2
1 41
33 0
end_mutex_group
begin_mutex_group
bw
2
1 41
35 0
end_mutex_group
begin_mutex_group
bw
2
1 41
37 0
end_mutex_group
begin_mutex_group
bw
2
1 41
39 0
end_mutex_group
begin_mutex_group
bw
2
1 41
41 0
end_mutex_group
begin_mutex_group
bw
2
1 41
43 0
end_mutex_group
begin_mutex_group
bw
2
1 41
45 0
end_mutex_group
begin_mutex_group
bw
2
1 41
47 0
end_mutex_group
begin_mutex_group
bw
2
1 41
49 0
end_mutex_group
begin_mutex_group
bw
2
1 41
51 0
end_mutex_group
begin_mutex_group
bw
2
1 41
53 0
end_mutex_group
begin_mutex_group
bw
2
1 41
55 0
end_mutex_group
begin_mutex_group
bw
2
1 41
57 0
end_mutex_group
begin_mutex_group
bw
2
1 41
59 0
end_mutex_group
begin_mutex_group
bw
2
1 41
61 0
end_mutex_group
begin_mutex_group
bw
2
1 41
63 0
end_mutex_group
begin_mutex_group
bw
2
1 41
65 0
end_mutex_group
begin_mutex_group
bw
2
1 41
67 0
end_mutex_group
begin_mutex_group
bw
2
1 41
69 0
end_mutex_group
begin_mutex_group
bw
2
1 41
71 0
end_mutex_group
begin_mutex_group
bw
2
1 41
73 0
end_mutex_group
begin_mutex_group
bw
2
1 41
75 0
end_mutex_group
begin_mutex_group
bw
2
1 41
77 0
end_mutex_group
begin_mutex_group
bw
2
1 41
79 0
end_mutex_group
begin_mutex_group
bw
2
1 41
81 0
end_mutex_group
begin_mutex_group
bw
2
1 41
83 0
end_mutex_group
begin_mutex_group
bw
2
1 41
85 0
end_mutex_group
begin_mutex_group
bw
2
1 41
87 0
end_mutex_group
begin_mutex_group
bw
2
1 41
89 0
end_mutex_group
begin_mutex_group
bw
2
1 41
91 0
end_mutex_group
begin_mutex_group
bw
2
1 41
93 0
end_mutex_group
begin_mutex_group
bw
2
1 41
95 0
end_mutex_group
begin_mutex_group
bw
2
1 41
97 0
end_mutex_group
begin_mutex_group
bw
2
1 41
99 0
end_mutex_group
begin_mutex_group
bw
2
1 41
101 0
end_mutex_group
begin_mutex_group
bw
2
1 41
103 0
end_mutex_group
begin_mutex_group
bw
2
1 41
105 0
end_mutex_group
begin_mutex_group
bw
2
1 41
107 0
end_mutex_group
begin_mutex_group
bw
2
1 41
109 0
end_mutex_group
begin_mutex_group
bw
2
1 41
111 0
end_mutex_group
begin_mutex_group
bw
2
1 41
113 0
end_mutex_group
begin_mutex_group
bw
2
1 41
115 0
end_mutex_group
begin_mutex_group
bw
2
1 41
117 0
end_mutex_group
begin_mutex_group
bw
2
1 41
119 0
end_mutex_group
begin_mutex_group
bw
2
1 41
121 0
end_mutex_group
begin_mutex_group
bw
2
1 41
123 0
end_mutex_group
begin_mutex_group
bw
2
1 41
125 0
end_mutex_group
begin_mutex_group
bw
2
1 41
127 0
end_mutex_group
begin_mutex_group
bw
2
1 41
129 0
end_mutex_group
begin_mutex_group
bw
2
1 41
131 0
end_mutex_group
begin_mutex_group
bw
2
1 41
133 0
end_mutex_group
begin_mutex_group
bw
2
1 41
135 0
end_mutex_group
begin_mutex_group
bw
2
1 41
137 0
end_mutex_group
begin_mutex_group
bw
2
1 41
139 0
end_mutex_group
begin_mutex_group
bw
2
1 41
141 0
end_mutex_group
begin_mutex_group
bw
2
1 41
143 0
end_mutex_group
begin_mutex_group
bw
2
1 41
145 0
end_mutex_group
begin_mutex_group
bw
2
1 41
147 0
end_mutex_group
begin_mutex_group
bw
2
1 41
149 0
end_mutex_group
begin_mutex_group
bw
2
1 41
151 0
end_mutex_group
begin_mutex_group
bw
2
1 41
153 0
end_mutex_group
begin_mutex_group
bw
2
1 41
155 0
end_mutex_group
begin_mutex_group
bw
2
1 41
157 0
end_mutex_group
begin_mutex_group
bw
2
1 41
159 0
end_mutex_group
begin_mutex_group
bw
2
1 41
161 0
end_mutex_group
begin_mutex_group
bw
2
1 41
163 0
end_mutex_group
begin_mutex_group
bw
2
1 41
165 0
end_mutex_group
begin_mutex_group
bw
2
1 41
167 0
end_mutex_group
begin_mutex_group
bw
2
1 41
169 0
end_mutex_group
begin_mutex_group
bw
2
1 41
171 0
end_mutex_group
begin_mutex_group
bw
2
1 41
173 0
end_mutex_group
begin_mutex_group
bw
2
1 41
175 0
end_mutex_group
begin_mutex_group
bw
2
1 41
177 0
end_mutex_group
begin_mutex_group
bw
2
1 41
179 0
end_mutex_group
begin_mutex_group
bw
2
1 41
181 0
end_mutex_group
begin_mutex_group
bw
2
1 41
183 0
end_mutex_group
begin_mutex_group
bw
2
1 41
185 0
end_mutex_group
begin_mutex_group
bw
2
1 41
187 0
end_mutex_group
begin_mutex_group
bw
2
1 41
189 0
end_mutex_group
begin_mutex_group
bw
2
1 41
191 0
end_mutex_group
begin_mutex_group
bw
2
1 41
193 0
end_mutex_group
begin_mutex_group
bw
2
1 41
195 0
end_mutex_group
begin_mutex_group
bw
2
1 41
197 0
end_mutex_group
begin_mutex_group
bw
2
1 41
199 0
end_mutex_group
begin_mutex_group
bw
2
1 41
201 0
end_mutex_group
begin_mutex_group
bw
2
1 41
203 0
end_mutex_group
begin_mutex_group
bw
2
1 41
205 0
end_mutex_group
begin_mutex_group
bw
2
1 41
207 0
end_mutex_group
begin_mutex_group
bw
2
1 41
209 0
end_mutex_group
begin_mutex_group
bw
2
1 41
211 0
end_mutex_group
begin_mutex_group
bw
2
1 41
213 0
end_mutex_group
begin_mutex_group
bw
2
1 41
215 0
end_mutex_group
begin_mutex_group
bw
2
1 41
217 0
end_mutex_group
begin_mutex_group
bw
2
1 41
219 0
end_mutex_group
begin_mutex_group
bw
2
1 41
221 0
end_mutex_group
begin_mutex_group
bw
2
1 41
223 0
end_mutex_group
begin_mutex_group
bw
2
1 41
225 0
end_mutex_group
begin_mutex_group
bw
2
1 41
227 0
end_mutex_group
begin_mutex_group
bw
2
1 41
229 0
end_mutex_group
begin_mutex_group
bw
2
1 41
231 0
end_mutex_group
begin_mutex_group
bw
2
1 41
233 0
end_mutex_group
begin_mutex_group
bw
2
1 41
235 0
end_mutex_group
begin_mutex_group
bw
2
1 41
237 0
end_mutex_group
begin_mutex_group
bw
2
1 41
239 0
end_mutex_group
begin_mutex_group
bw
2
1 41
241 0
end_mutex_group
begin_mutex_group
bw
2
1 41
243 0
end_mutex_group
begin_mutex_group
bw
2
1 41
245 0
end_mutex_group
begin_mutex_group
bw
2
1 41
247 0
end_mutex_group
begin_mutex_group
bw
2
1 41
249 0
end_mutex_group
begin_mutex_group
bw
2
1 41
251 0
end_mutex_group
begin_mutex_group
bw
2
1 41
253 0
end_mutex_group
begin_mutex_group
bw
2
1 41
255 0
end_mutex_group
begin_mutex_group
bw
2
1 41
257 0
end_mutex_group
begin_mutex_group
bw
2
1 41
259 0
end_mutex_group
begin_mutex_group
bw
2
1 42
3 0
end_mutex_group
begin_mutex_group
bw
2
1 42
5 0
end_mutex_group
begin_mutex_group
bw
2
1 42
7 0
end_mutex_group
begin_mutex_group
bw
2
1 42
9 0
end_mutex_group
begin_mutex_group
bw
2
1 42
11 0
end_mutex_group
begin_mutex_group
bw
2
1 42
13 0
end_mutex_group
begin_mutex_group
bw
2
1 42
15 0
end_mutex_group
begin_mutex_group
bw
2
1 42
17 0
end_mutex_group
begin_mutex_group
bw
2
1 42
19 0
end_mutex_group
begin_mutex_group
bw
2
1 42
21 0
end_mutex_group
begin_mutex_group
bw
2
1 42
23 0
end_mutex_group
begin_mutex_group
bw
2
1 42
25 0
end_mutex_group
begin_mutex_group
bw
2
1 42
27 0
end_mutex_group
begin_mutex_group
bw
2
1 42
29 0
end_mutex_group
begin_mutex_group
bw
2
1 42
31 0
end_mutex_group
begin_mutex_group
bw
2
1 42
33 0
end_mutex_group
begin_mutex_group
bw
2
1 42
35 0
end_mutex_group
begin_mutex_group
bw
2
1 42
37 0
end_mutex_group
begin_mutex_group
bw
2
1 42
39 0
end_mutex_group
begin_mutex_group
bw
2
1 42
41 0
end_mutex_group
begin_mutex_group
bw
2
1 42
43 0
end_mutex_group
begin_mutex_group
bw
2
1 42
45 0
end_mutex_group
begin_mutex_group
bw
2
1 42
47 0
end_mutex_group
begin_mutex_group
bw
2
1 42
49 0
end_mutex_group
begin_mutex_group
bw
2
1 42
51 0
end_mutex_group
begin_mutex_group
bw
2
1 42
53 0
end_mutex_group
begin_mutex_group
bw
2
1 42
55 0
end_mutex_group
begin_mutex_group
bw
2
1 42
57 0
end_mutex_group
begin_mutex_group
bw
2
1 42
59 0
end_mutex_group
begin_mutex_group
bw
2
1 42
61 0
end_mutex_group
begin_mutex_group
bw
2
1 42
63 0
end_mutex_group
begin_mutex_group
bw
2
1 42
65 0
end_mutex_group
begin_mutex_group
bw
2
1 42
67 0
end_mutex_group
begin_mutex_group
bw
2
1 42
69 0
end_mutex_group
begin_mutex_group
bw
2
1 42
71 0
end_mutex_group
begin_mutex_group
bw
2
1 42
73 0
end_mutex_group
begin_mutex_group
bw
2
1 42
75 0
end_mutex_group
begin_mutex_group
bw
2
1 42
77 0
end_mutex_group
begin_mutex_group
bw
2
1 42
79 0
end_mutex_group
begin_mutex_group
bw
2
1 42
81 0
end_mutex_group
begin_mutex_group
bw
2
1 42
83 0
end_mutex_group
begin_mutex_group
bw
2
1 42
85 0
end_mutex_group
begin_mutex_group
bw
2
1 42
87 0
end_mutex_group
begin_mutex_group
bw
2
1 42
89 0
end_mutex_group
begin_mutex_group
bw
2
1 42
91 0
end_mutex_group
begin_mutex_group
bw
2
1 42
93 0
end_mutex_group
begin_mutex_group
bw
2
1 42
95 0
end_mutex_group
begin_mutex_group
bw
2
1 42
97 0
end_mutex_group
begin_mutex_group
bw
2
1 42
99 0
end_mutex_group
begin_mutex_group
bw
2
1 42
101 0
end_mutex_group
begin_mutex_group
bw
2
1 42
103 0
end_mutex_group
begin_mutex_group
bw
2
1 42
105 0
end_mutex_group
begin_mutex_group
bw
2
1 42
107 0
end_mutex_group
begin_mutex_group
bw
2
1 42
109 0
end_mutex_group
begin_mutex_group
bw
2
1 42
111 0
end_mutex_group
begin_mutex_group
bw
2
1 42
113 0
end_mutex_group
begin_mutex_group
bw
2
1 42
115 0
end_mutex_group
begin_mutex_group
bw
2
1 42
117 0
end_mutex_group
begin_mutex_group
bw
2
1 42
119 0
end_mutex_group
begin_mutex_group
bw
2
1 42
121 0
end_mutex_group
begin_mutex_group
bw
2
1 42
123 0
end_mutex_group
begin_mutex_group
bw
2
1 42
125 0
end_mutex_group
begin_mutex_group
bw
2
1 42
127 0
end_mutex_group
begin_mutex_group
bw
2
1 42
129 0
end_mutex_group
begin_mutex_group
bw
2
1 42
131 0
end_mutex_group
begin_mutex_group
bw
2
1 42
133 0
end_mutex_group
begin_mutex_group
bw
2
1 42
135 0
end_mutex_group
begin_mutex_group
bw
2
1 42
137 0
end_mutex_group
begin_mutex_group
bw
2
1 42
139 0
end_mutex_group
begin_mutex_group
bw
2
1 42
141 0
end_mutex_group
begin_mutex_group
bw
2
1 42
143 0
end_mutex_group
begin_mutex_group
bw
2
1 42
145 0
end_mutex_group
begin_mutex_group
bw
2
1 42
147 0
end_mutex_group
begin_mutex_group
bw
2
1 42
149 0
end_mutex_group
begin_mutex_group
bw
2
1 42
151 0
end_mutex_group
begin_mutex_group
bw
2
1 42
153 0
end_mutex_group
begin_mutex_group
bw
2
1 42
155 0
end_mutex_group
begin_mutex_group
bw
2
1 42
157 0
end_mutex_group
begin_mutex_group
bw
2
1 42
159 0
end_mutex_group
begin_mutex_group
bw
2
1 42
161 0
end_mutex_group
begin_mutex_group
bw
2
1 42
163 0
end_mutex_group
begin_mutex_group
bw
2
1 42
165 0
end_mutex_group
begin_mutex_group
bw
2
1 42
167 0
end_mutex_group
begin_mutex_group
bw
2
1 42
169 0
end_mutex_group
begin_mutex_group
bw
2
1 42
171 0
end_mutex_group
begin_mutex_group
bw
2
1 42
173 0
end_mutex_group
begin_mutex_group
bw
2
1 42
175 0
end_mutex_group
begin_mutex_group
bw
2
1 42
177 0
end_mutex_group
begin_mutex_group
bw
2
1 42
179 0
end_mutex_group
begin_mutex_group
bw
2
1 42
181 0
end_mutex_group
begin_mutex_group
bw
2
1 42
183 0
end_mutex_group
begin_mutex_group
bw
2
1 42
185 0
end_mutex_group
begin_mutex_group
bw
2
1 42
187 0
end_mutex_group
begin_mutex_group
bw
2
1 42
189 0
end_mutex_group
begin_mutex_group
bw
2
1 42
191 0
end_mutex_group
begin_mutex_group
bw
2
1 42
193 0
end_mutex_group
begin_mutex_group
bw
2
1 42
195 0
end_mutex_group
begin_mutex_group
bw
2
1 42
197 0
end_mutex_group
begin_mutex_group
bw
2
1 42
199 0
end_mutex_group
begin_mutex_group
bw
2
1 42
201 0
end_mutex_group
begin_mutex_group
bw
2
1 42
203 0
end_mutex_group
begin_mutex_group
bw
2
1 42
205 0
end_mutex_group
begin_mutex_group
bw
2
1 42
207 0
end_mutex_group
begin_mutex_group
bw
2
1 42
209 0
end_mutex_group
begin_mutex_group
bw
2
1 42
211 0
end_mutex_group
begin_mutex_group
bw
2
1 42
213 0
end_mutex_group
begin_mutex_group
bw
2
1 42
215 0
end_mutex_group
begin_mutex_group
bw
2
1 42
217 0
end_mutex_group
begin_mutex_group
bw
2
1 42
219 0
end_mutex_group
begin_mutex_group
bw
2
1 42
221 0
end_mutex_group
begin_mutex_group
bw
2
1 42
223 0
end_mutex_group
begin_mutex_group
bw
2
1 42
225 0
end_mutex_group
begin_mutex_group
bw
2
1 42
227 0
end_mutex_group
begin_mutex_group
bw
2
1 42
229 0
end_mutex_group
begin_mutex_group
bw
2
1 42
231 0
end_mutex_group
begin_mutex_group
bw
2
1 42
233 0
end_mutex_group
begin_mutex_group
bw
2
1 42
235 0
end_mutex_group
begin_mutex_group
bw
2
1 42
237 0
end_mutex_group
begin_mutex_group
bw
2
1 42
239 0
end_mutex_group
begin_mutex_group
bw
2
1 42
241 0
end_mutex_group
begin_mutex_group
bw
2
1 42
243 0
end_mutex_group
begin_mutex_group
bw
2
1 42
245 0
end_mutex_group
begin_mutex_group
bw
2
1 42
247 0
end_mutex_group
begin_mutex_group
bw
2
1 42
249 0
end_mutex_group
begin_mutex_group
bw
2
1 42
251 0
end_mutex_group
begin_mutex_group
bw
2
1 42
253 0
end_mutex_group
begin_mutex_group
bw
2
1 42
255 0
end_mutex_group
begin_mutex_group
bw
2
1 42
257 0
end_mutex_group
begin_mutex_group
bw
2
1 42
259 0
end_mutex_group
begin_mutex_group
bw
2
1 43
3 0
end_mutex_group
begin_mutex_group
bw
2
1 43
5 0
end_mutex_group
begin_mutex_group
bw
2
1 43
7 0
end_mutex_group
begin_mutex_group
bw
2
1 43
9 0
end_mutex_group
begin_mutex_group
bw
2
1 43
11 0
end_mutex_group
begin_mutex_group
bw
2
1 43
13 0
end_mutex_group
begin_mutex_group
bw
2
1 43
15 0
end_mutex_group
begin_mutex_group
bw
2
1 43
17 0
end_mutex_group
begin_mutex_group
bw
2
1 43
19 0
end_mutex_group
begin_mutex_group
bw
2
1 43
21 0
end_mutex_group
begin_mutex_group
bw
2
1 43
23 0
end_mutex_group
begin_mutex_group
bw
2
1 43
25 0
end_mutex_group
begin_mutex_group
bw
2
1 43
27 0
end_mutex_group
begin_mutex_group
bw
2
1 43
29 0
end_mutex_group
begin_mutex_group
bw
2
1 43
31 0
end_mutex_group
begin_mutex_group
bw
2
1 43
33 0
end_mutex_group
begin_mutex_group
bw
2
1 43
35 0
end_mutex_group
begin_mutex_group
bw
2
1 43
37 0
end_mutex_group
begin_mutex_group
bw
2
1 43
39 0
end_mutex_group
begin_mutex_group
bw
2
1 43
41 0
end_mutex_group
begin_mutex_group
bw
2
1 43
43 0
end_mutex_group
begin_mutex_group
bw
2
1 43
45 0
end_mutex_group
begin_mutex_group
bw
2
1 43
47 0
end_mutex_group
begin_mutex_group
bw
2
1 43
49 0
end_mutex_group
begin_mutex_group
bw
2
1 43
51 0
end_mutex_group
begin_mutex_group
bw
2
1 43
53 0
end_mutex_group
begin_mutex_group
bw
2
1 43
55 0
end_mutex_group
begin_mutex_group
bw
2
1 43
57 0
end_mutex_group
begin_mutex_group
bw
2
1 43
59 0
end_mutex_group
begin_mutex_group
bw
2
1 43
61 0
end_mutex_group
begin_mutex_group
bw
2
1 43
63 0
end_mutex_group
begin_mutex_group
bw
2
1 43
65 0
end_mutex_group
begin_mutex_group
bw
2
1 43
67 0
end_mutex_group
begin_mutex_group
bw
2
1 43
69 0
end_mutex_group
begin_mutex_group
bw
2
1 43
71 0
end_mutex_group
begin_mutex_group
bw
2
1 43
73 0
end_mutex_group
begin_mutex_group
bw
2
1 43
75 0
end_mutex_group
begin_mutex_group
bw
2
1 43
77 0
end_mutex_group
begin_mutex_group
bw
2
1 43
79 0
end_mutex_group
begin_mutex_group
bw
2
1 43
81 0
end_mutex_group
begin_mutex_group
bw
2
1 43
83 0
end_mutex_group
begin_mutex_group
bw
2
1 43
85 0
end_mutex_group
begin_mutex_group
bw
2
1 43
87 0
end_mutex_group
begin_mutex_group
bw
2
1 43
89 0
end_mutex_group
begin_mutex_group
bw
2
1 43
91 0
end_mutex_group
begin_mutex_group
bw
2
1 43
93 0
end_mutex_group
begin_mutex_group
bw
2
1 43
95 0
end_mutex_group
begin_mutex_group
bw
2
1 43
97 0
end_mutex_group
begin_mutex_group
bw
2
1 43
99 0
end_mutex_group
begin_mutex_group
bw
2
1 43
101 0
end_mutex_group
begin_mutex_group
bw
2
1 43
103 0
end_mutex_group
begin_mutex_group
bw
2
1 43
105 0
end_mutex_group
begin_mutex_group
bw
2
1 43
107 0
end_mutex_group
begin_mutex_group
bw
2
1 43
109 0
end_mutex_group
begin_mutex_group
bw
2
1 43
111 0
end_mutex_group
begin_mutex_group
bw
2
1 43
113 0
end_mutex_group
begin_mutex_group
bw
2
1 43
115 0
end_mutex_group
begin_mutex_group
bw
2
1 43
117 0
end_mutex_group
begin_mutex_group
bw
2
1 43
119 0
end_mutex_group
begin_mutex_group
bw
2
1 43
121 0
end_mutex_group
begin_mutex_group
bw
2
1 43
123 0
end_mutex_group
begin_mutex_group
bw
2
1 43
125 0
end_mutex_group
begin_mutex_group
bw
2
1 43
127 0
end_mutex_group
begin_mutex_group
bw
2
1 43
129 0
end_mutex_group
begin_mutex_group
bw
2
1 43
131 0
end_mutex_group
begin_mutex_group
bw
2
1 43
133 0
end_mutex_group
begin_mutex_group
bw
2
1 43
135 0
end_mutex_group
begin_mutex_group
bw
2
1 43
137 0
end_mutex_group
begin_mutex_group
bw
2
1 43
139 0
end_mutex_group
begin_mutex_group
bw
2
1 43
141 0
end_mutex_group
begin_mutex_group
bw
2
1 43
143 0
end_mutex_group
begin_mutex_group
bw
2
1 43
145 0
end_mutex_group
begin_mutex_group
bw
2
1 43
147 0
end_mutex_group
begin_mutex_group
bw
2
1 43
149 0
end_mutex_group
begin_mutex_group
bw
2
1 43
151 0
end_mutex_group
begin_mutex_group
bw
2
1 43
153 0
end_mutex_group
begin_mutex_group
bw
2
1 43
155 0
end_mutex_group
begin_mutex_group
bw
2
1 43
157 0
end_mutex_group
begin_mutex_group
bw
2
1 43
159 0
end_mutex_group
begin_mutex_group
bw
2
1 43
161 0
end_mutex_group
begin_mutex_group
bw
2
1 43
163 0
end_mutex_group
begin_mutex_group
bw
2
1 43
165 0
end_mutex_group
begin_mutex_group
bw
2
1 43
167 0
end_mutex_group
begin_mutex_group
bw
2
1 43
169 0
end_mutex_group
begin_mutex_group
bw
2
1 43
171 0
end_mutex_group
begin_mutex_group
bw
2
1 43
173 0
end_mutex_group
begin_mutex_group
bw
2
1 43
175 0
end_mutex_group
begin_mutex_group
bw
2
1 43
177 0
end_mutex_group
begin_mutex_group
bw
2
1 43
179 0
end_mutex_group
begin_mutex_group
bw
2
1 43
181 0
end_mutex_group
begin_mutex_group
bw
2
1 43
183 0
end_mutex_group
begin_mutex_group
bw
2
1 43
185 0
end_mutex_group
begin_mutex_group
bw
2
1 43
187 0
end_mutex_group
begin_mutex_group
bw
2
1 43
189 0
end_mutex_group
begin_mutex_group
bw
2
1 43
191 0
end_mutex_group
begin_mutex_group
bw
2
1 43
193 0
end_mutex_group
begin_mutex_group
bw
2
1 43
195 0
end_mutex_group
begin_mutex_group
bw
2
1 43
197 0
end_mutex_group
begin_mutex_group
bw
2
1 43
199 0
end_mutex_group
begin_mutex_group
bw
2
1 43
201 0
end_mutex_group
begin_mutex_group
bw
2
1 43
203 0
end_mutex_group
begin_mutex_group
bw
2
1 43
205 0
end_mutex_group
begin_mutex_group
bw
2
1 43
207 0
end_mutex_group
begin_mutex_group
bw
2
1 43
209 0
end_mutex_group
begin_mutex_group
bw
2
1 43
211 0
end_mutex_group
begin_mutex_group
bw
2
1 43
213 0
end_mutex_group
begin_mutex_group
bw
2
1 43
215 0
end_mutex_group
begin_mutex_group
bw
2
1 43
217 0
end_mutex_group
begin_mutex_group
bw
2
1 43
219 0
end_mutex_group
begin_mutex_group
bw
2
1 43
221 0
end_mutex_group
begin_mutex_group
bw
2
1 43
223 0
end_mutex_group
begin_mutex_group
bw
2
1 43
225 0
end_mutex_group
begin_mutex_group
bw
2
1 43
227 0
end_mutex_group
begin_mutex_group
bw
2
1 43
229 0
end_mutex_group
begin_mutex_group
bw
2
1 43
231 0
end_mutex_group
begin_mutex_group
bw
2
1 43
233 0
end_mutex_group
begin_mutex_group
bw
2
1 43
235 0
end_mutex_group
begin_mutex_group
bw
2
1 43
237 0
end_mutex_group
begin_mutex_group
bw
2
1 43
239 0
end_mutex_group
begin_mutex_group
bw
2
1 43
241 0
end_mutex_group
begin_mutex_group
bw
2
1 43
243 0
end_mutex_group
begin_mutex_group
bw
2
1 43
245 0
end_mutex_group
begin_mutex_group
bw
2
1 43
247 0
end_mutex_group
begin_mutex_group
bw
2
1 43
249 0
end_mutex_group
begin_mutex_group
bw
2
1 43
251 0
end_mutex_group
begin_mutex_group
bw
2
1 43
253 0
end_mutex_group
begin_mutex_group
bw
2
1 43
255 0
end_mutex_group
begin_mutex_group
bw
2
1 43
257 0
end_mutex_group
begin_mutex_group
bw
2
1 43
259 0
end_mutex_group
begin_mutex_group
bw
2
1 44
3 0
end_mutex_group
begin_mutex_group
bw
2
1 44
5 0
end_mutex_group
begin_mutex_group
bw
2
1 44
7 0
end_mutex_group
begin_mutex_group
bw
2
1 44
9 0
end_mutex_group
begin_mutex_group
bw
2
1 44
11 0
end_mutex_group
begin_mutex_group
bw
2
1 44
13 0
end_mutex_group
begin_mutex_group
bw
2
1 44
15 0
end_mutex_group
begin_mutex_group
bw
2
1 44
17 0
end_mutex_group
begin_mutex_group
bw
2
1 44
19 0
end_mutex_group
begin_mutex_group
bw
2
1 44
21 0
end_mutex_group
begin_mutex_group
bw
2
1 44
23 0
end_mutex_group
begin_mutex_group
bw
2
1 44
25 0
end_mutex_group
begin_mutex_group
bw
2
1 44
27 0
end_mutex_group
begin_mutex_group
bw
2
1 44
29 0
end_mutex_group
begin_mutex_group
bw
2
1 44
31 0
end_mutex_group
begin_mutex_group
bw
2
1 44
33 0
end_mutex_group
begin_mutex_group
bw
2
1 44
35 0
end_mutex_group
begin_mutex_group
bw
2
1 44
37 0
end_mutex_group
begin_mutex_group
bw
2
1 44
39 0
end_mutex_group
begin_mutex_group
bw
2
1 44
41 0
end_mutex_group
begin_mutex_group
bw
2
1 44
43 0
end_mutex_group
begin_mutex_group
bw
2
1 44
45 0
end_mutex_group
begin_mutex_group
bw
2
1 44
47 0
end_mutex_group
begin_mutex_group
bw
2
1 44
49 0
end_mutex_group
begin_mutex_group
bw
2
1 44
51 0
end_mutex_group
begin_mutex_group
bw
2
1 44
53 0
end_mutex_group
begin_mutex_group
bw
2
1 44
55 0
end_mutex_group
begin_mutex_group
bw
2
1 44
57 0
end_mutex_group
begin_mutex_group
bw
2
1 44
59 0
end_mutex_group
begin_mutex_group
bw
2
1 44
61 0
end_mutex_group
begin_mutex_group
bw
2
1 44
63 0
end_mutex_group
begin_mutex_group
bw
2
1 44
65 0
end_mutex_group
begin_mutex_group
bw
2
1 44
67 0
end_mutex_group
begin_mutex_group
bw
2
1 44
69 0
end_mutex_group
begin_mutex_group
bw
2
1 44
71 0
end_mutex_group
begin_mutex_group
bw
2
1 44
73 0
end_mutex_group
begin_mutex_group
bw
2
1 44
75 0
end_mutex_group
begin_mutex_group
bw
2
1 44
77 0
end_mutex_group
begin_mutex_group
bw
2
1 44
79 0
end_mutex_group
begin_mutex_group
bw
2
1 44
81 0
end_mutex_group
begin_mutex_group
bw
2
1 44
83 0
end_mutex_group
begin_mutex_group
bw
2
1 44
85 0
end_mutex_group
begin_mutex_group
bw
2
1 44
87 0
end_mutex_group
begin_mutex_group
bw
2
1 44
89 0
end_mutex_group
begin_mutex_group
bw
2
1 44
91 0
end_mutex_group
begin_mutex_group
bw
2
1 44
93 0
end_mutex_group
begin_mutex_group
bw
2
1 44
95 0
end_mutex_group
begin_mutex_group
bw
2
1 44
97 0
end_mutex_group
begin_mutex_group
bw
2
1 44
99 0
end_mutex_group
begin_mutex_group
bw
2
1 44
101 0
end_mutex_group
begin_mutex_group
bw
2
1 44
103 0
end_mutex_group
begin_mutex_group
bw
2
1 44
105 0
end_mutex_group
begin_mutex_group
bw
2
1 44
107 0
end_mutex_group
begin_mutex_group
bw
2
1 44
109 0
end_mutex_group
begin_mutex_group
bw
2
1 44
111 0
end_mutex_group
begin_mutex_group
bw
2
1 44
113 0
end_mutex_group
begin_mutex_group
bw
2
1 44
115 0
end_mutex_group
begin_mutex_group
bw
2
1 44
117 0
end_mutex_group
begin_mutex_group
bw
2
1 44
119 0
end_mutex_group
begin_mutex_group
bw
2
1 44
121 0
end_mutex_group
begin_mutex_group
bw
2
1 44
123 0
end_mutex_group
begin_mutex_group
bw
2
1 44
125 0
end_mutex_group
begin_mutex_group
bw
2
1 44
127 0
end_mutex_group
begin_mutex_group
bw
2
1 44
129 0
end_mutex_group
begin_mutex_group
bw
2
1 44
131 0
end_mutex_group
begin_mutex_group
bw
2
1 44
133 0
end_mutex_group
begin_mutex_group
bw
2
1 44
135 0
end_mutex_group
begin_mutex_group
bw
2
1 44
137 0
end_mutex_group
begin_mutex_group
bw
2
1 44
139 0
end_mutex_group
begin_mutex_group
bw
2
1 44
141 0
end_mutex_group
begin_mutex_group
bw
2
1 44
143 0
end_mutex_group
begin_mutex_group
bw
2
1 44
145 0
end_mutex_group
begin_mutex_group
bw
2
1 44
147 0
end_mutex_group
begin_mutex_group
bw
2
1 44
149 0
end_mutex_group
begin_mutex_group
bw
2
1 44
151 0
end_mutex_group
begin_mutex_group
bw
2
1 44
153 0
end_mutex_group
begin_mutex_group
bw
2
1 44
155 0
end_mutex_group
begin_mutex_group
bw
2
1 44
157 0
end_mutex_group
begin_mutex_group
bw
2
1 44
159 0
end_mutex_group
begin_mutex_group
bw
2
1 44
161 0
end_mutex_group
begin_mutex_group
bw
2
1 44
163 0
end_mutex_group
begin_mutex_group
bw
2
1 44
165 0
end_mutex_group
begin_mutex_group
bw
2
1 44
167 0
end_mutex_group
begin_mutex_group
bw
2
1 44
169 0
end_mutex_group
begin_mutex_group
bw
2
1 44
171 0
end_mutex_group
begin_mutex_group
bw
2
1 44
173 0
end_mutex_group
begin_mutex_group
bw
2
1 44
175 0
end_mutex_group
begin_mutex_group
bw
2
1 44
177 0
end_mutex_group
begin_mutex_group
bw
2
1 44
179 0
end_mutex_group
begin_mutex_group
bw
2
1 44
181 0
end_mutex_group
begin_mutex_group
bw
2
1 44
183 0
end_mutex_group
begin_mutex_group
bw
2
1 44
185 0
end_mutex_group
begin_mutex_group
bw
2
1 44
187 0
end_mutex_group
begin_mutex_group
bw
2
1 44
189 0
end_mutex_group
begin_mutex_group
bw
2
1 44
191 0
end_mutex_group
begin_mutex_group
bw
2
1 44
193 0
end_mutex_group
begin_mutex_group
bw
2
1 44
195 0
end_mutex_group
begin_mutex_group
bw
2
1 44
197 0
end_mutex_group
begin_mutex_group
bw
2
1 44
199 0
end_mutex_group
begin_mutex_group
bw
2
1 44
201 0
end_mutex_group
begin_mutex_group
bw
2
1 44
203 0
end_mutex_group
begin_mutex_group
bw
2
1 44
205 0
end_mutex_group
begin_mutex_group
bw
2
1 44
207 0
end_mutex_group
begin_mutex_group
bw
2
1 44
209 0
end_mutex_group
begin_mutex_group
bw
2
1 44
211 0
end_mutex_group
begin_mutex_group
bw
2
1 44
213 0
end_mutex_group
begin_mutex_group
bw
2
1 44
215 0
end_mutex_group
begin_mutex_group
bw
2
1 44
217 0
end_mutex_group
begin_mutex_group
bw
2
1 44
219 0
end_mutex_group
begin_mutex_group
bw
2
1 44
221 0
end_mutex_group
begin_mutex_group
bw
2
1 44
223 0
end_mutex_group
begin_mutex_group
bw
2
1 44
225 0
end_mutex_group
begin_mutex_group
bw
2
1 44
227 0
end_mutex_group
begin_mutex_group
bw
2
1 44
229 0
end_mutex_group
begin_mutex_group
bw
2
1 44
231 0
end_mutex_group
begin_mutex_group
bw
2
1 44
233 0
end_mutex_group
begin_mutex_group
bw
2
1 44
235 0
end_mutex_group
begin_mutex_group
bw
2
1 44
237 0
end_mutex_group
begin_mutex_group
bw
2
1 44
239 0
end_mutex_group
begin_mutex_group
bw
2
1 44
241 0
end_mutex_group
begin_mutex_group
bw
2
1 44
243 0
end_mutex_group
begin_mutex_group
bw
2
1 44
245 0
end_mutex_group
begin_mutex_group
bw
2
1 44
247 0
end_mutex_group
begin_mutex_group
bw
2
1 44
249 0
end_mutex_group
begin_mutex_group
bw
2
1 44
251 0
end_mutex_group
begin_mutex_group
bw
2
1 44
253 0
end_mutex_group
begin_mutex_group
bw
2
1 44
255 0
end_mutex_group
begin_mutex_group
bw
2
1 44
257 0
end_mutex_group
begin_mutex_group
bw
2
1 44
259 0
end_mutex_group
begin_mutex_group
bw
2
1 45
3 0
end_mutex_group
begin_mutex_group
bw
2
1 45
5 0
end_mutex_group
begin_mutex_group
bw
2
1 45
7 0
end_mutex_group
begin_mutex_group
bw
2
1 45
9 0
end_mutex_group
begin_mutex_group
bw
2
1 45
11 0
end_mutex_group
begin_mutex_group
bw
2
1 45
13 0
end_mutex_group
begin_mutex_group
bw
2
1 45
15 0
end_mutex_group
begin_mutex_group
bw
2
1 45
17 0
end_mutex_group
begin_mutex_group
bw
2
1 45
19 0
end_mutex_group
begin_mutex_group
bw
2
1 45
21 0
end_mutex_group
begin_mutex_group
bw
2
1 45
23 0
end_mutex_group
begin_mutex_group
bw
2
1 45
25 0
end_mutex_group
begin_mutex_group
bw
2
1 45
27 0
end_mutex_group
begin_mutex_group
bw
2
1 45
29 0
end_mutex_group
begin_mutex_group
bw
2
1 45
31 0
end_mutex_group
begin_mutex_group
bw
2
1 45
33 0
end_mutex_group
begin_mutex_group
bw
2
1 45
35 0
end_mutex_group
begin_mutex_group
bw
2
1 45
37 0
end_mutex_group
begin_mutex_group
bw
2
1 45
39 0
end_mutex_group
begin_mutex_group
bw
2
1 45
41 0
end_mutex_group
begin_mutex_group
bw
2
1 45
43 0
end_mutex_group
begin_mutex_group
bw
2
1 45
45 0
end_mutex_group
begin_mutex_group
bw
2
1 45
47 0
end_mutex_group
begin_mutex_group
bw
2
1 45
49 0
end_mutex_group
begin_mutex_group
bw
2
1 45
51 0
end_mutex_group
begin_mutex_group
bw
2
1 45
53 0
end_mutex_group
begin_mutex_group
bw
2
1 45
55 0
end_mutex_group
begin_mutex_group
bw
2
1 45
57 0
end_mutex_group
begin_mutex_group
bw
2
1 45
59 0
end_mutex_group
begin_mutex_group
bw
2
1 45
61 0
end_mutex_group
begin_mutex_group
bw
2
1 45
63 0
end_mutex_group
begin_mutex_group
bw
2
1 45
65 0
end_mutex_group
begin_mutex_group
bw
2
1 45
67 0
end_mutex_group
begin_mutex_group
bw
2
1 45
69 0
end_mutex_group
begin_mutex_group
bw
2
1 45
71 0
end_mutex_group
begin_mutex_group
bw
2
1 45
73 0
end_mutex_group
begin_mutex_group
bw
2
1 45
75 0
end_mutex_group
begin_mutex_group
bw
2
1 45
77 0
end_mutex_group
begin_mutex_group
bw
2
1 45
79 0
end_mutex_group
begin_mutex_group
bw
2
1 45
81 0
end_mutex_group
begin_mutex_group
bw
2
1 45
83 0
end_mutex_group
begin_mutex_group
bw
2
1 45
85 0
end_mutex_group
begin_mutex_group
bw
2
1 45
87 0
end_mutex_group
begin_mutex_group
bw
2
1 45
89 0
end_mutex_group
begin_mutex_group
bw
2
1 45
91 0
end_mutex_group
begin_mutex_group
bw
2
1 45
93 0
end_mutex_group
begin_mutex_group
bw
2
1 45
95 0
end_mutex_group
begin_mutex_group
bw
2
1 45
97 0
end_mutex_group
begin_mutex_group
bw
2
1 45
99 0
end_mutex_group
begin_mutex_group
bw
2
1 45
101 0
end_mutex_group
begin_mutex_group
bw
2
1 45
103 0
end_mutex_group
begin_mutex_group
bw
2
1 45
105 0
end_mutex_group
begin_mutex_group
bw
2
1 45
107 0
end_mutex_group
begin_mutex_group
bw
2
1 45
109 0
end_mutex_group
begin_mutex_group
bw
2
1 45
111 0
end_mutex_group
begin_mutex_group
bw
2
1 45
113 0
end_mutex_group
begin_mutex_group
bw
2
1 45
115 0
end_mutex_group
begin_mutex_group
bw
2
1 45
117 0
end_mutex_group
begin_mutex_group
bw
2
1 45
119 0
end_mutex_group
begin_mutex_group
bw
2
1 45
121 0
end_mutex_group
begin_mutex_group
bw
2
1 45
123 0
end_mutex_group
begin_mutex_group
bw
2
1 45
125 0
end_mutex_group
begin_mutex_group
bw
2
1 45
127 0
end_mutex_group
begin_mutex_group
bw
2
1 45
129 0
end_mutex_group
begin_mutex_group
bw
2
1 45
131 0
end_mutex_group
begin_mutex_group
bw
2
1 45
133 0
end_mutex_group
begin_mutex_group
bw
2
1 45
135 0
end_mutex_group
begin_mutex_group
bw
2
1 45
137 0
end_mutex_group
begin_mutex_group
bw
2
1 45
139 0
end_mutex_group
begin_mutex_group
bw
2
1 45
141 0
end_mutex_group
begin_mutex_group
bw
2
1 45
143 0
end_mutex_group
begin_mutex_group
bw
2
1 45
145 0
end_mutex_group
begin_mutex_group
bw
2
1 45
147 0
end_mutex_group
begin_mutex_group
bw
2
1 45
149 0
end_mutex_group
begin_mutex_group
bw
2
1 45
151 0
end_mutex_group
begin_mutex_group
bw
2
1 45
153 0
end_mutex_group
begin_mutex_group
bw
2
1 45
155 0
end_mutex_group
begin_mutex_group
bw
2
1 45
157 0
end_mutex_group
begin_mutex_group
bw
2
1 45
159 0
end_mutex_group
begin_mutex_group
bw
2
1 45
161 0
end_mutex_group
begin_mutex_group
bw
2
1 45
163 0
end_mutex_group
begin_mutex_group
bw
2
1 45
165 0
end_mutex_group
begin_mutex_group
bw
2
1 45
167 0
end_mutex_group
begin_mutex_group
bw
2
1 45
169 0
end_mutex_group
begin_mutex_group
bw
2
1 45
171 0
end_mutex_group
begin_mutex_group
bw
2
1 45
173 0
end_mutex_group
begin_mutex_group
bw
2
1 45
175 0
end_mutex_group
begin_mutex_group
bw
2
1 45
177 0
end_mutex_group
begin_mutex_group
bw
2
1 45
179 0
end_mutex_group
begin_mutex_group
bw
2
1 45
181 0
end_mutex_group
begin_mutex_group
bw
2
1 45
183 0
end_mutex_group
begin_mutex_group
bw
2
1 45
185 0
end_mutex_group
begin_mutex_group
bw
2
1 45
187 0
end_mutex_group
begin_mutex_group
bw
2
1 45
189 0
end_mutex_group
begin_mutex_group
bw
2
1 45
191 0
end_mutex_group
begin_mutex_group
bw
2
1 45
193 0
end_mutex_group
begin_mutex_group
bw
2
1 45
195 0
end_mutex_group
begin_mutex_group
bw
2
1 45
197 0
end_mutex_group
begin_mutex_group
bw
2
1 45
199 0
end_mutex_group
begin_mutex_group
bw
2
1 45
201 0
end_mutex_group
begin_mutex_group
bw
2
1 45
203 0
end_mutex_group
begin_mutex_group
bw
2
1 45
205 0
end_mutex_group
begin_mutex_group
bw
2
1 45
207 0
end_mutex_group
begin_mutex_group
bw
2
1 45
209 0
end_mutex_group
begin_mutex_group
bw
2
1 45
211 0
end_mutex_group
begin_mutex_group
bw
2
1 45
213 0
end_mutex_group
begin_mutex_group
bw
2
1 45
215 0
end_mutex_group
begin_mutex_group
bw
2
1 45
217 0
end_mutex_group
begin_mutex_group
bw
2
1 45
219 0
end_mutex_group
begin_mutex_group
bw
2
1 45
221 0
end_mutex_group
begin_mutex_group
bw
2
1 45
223 0
end_mutex_group
begin_mutex_group
bw
2
1 45
225 0
end_mutex_group
begin_mutex_group
bw
2
1 45
227 0
end_mutex_group
begin_mutex_group
bw
2
1 45
229 0
end_mutex_group
begin_mutex_group
bw
2
1 45
231 0
end_mutex_group
begin_mutex_group
bw
2
1 45
233 0
end_mutex_group
begin_mutex_group
bw
2
1 45
235 0
end_mutex_group
begin_mutex_group
bw
2
1 45
237 0
end_mutex_group
begin_mutex_group
bw
2
1 45
239 0
end_mutex_group
begin_mutex_group
bw
2
1 45
241 0
end_mutex_group
begin_mutex_group
bw
2
1 45
243 0
end_mutex_group
begin_mutex_group
bw
2
1 45
245 0
end_mutex_group
begin_mutex_group
bw
2
1 45
247 0
end_mutex_group
begin_mutex_group
bw
2
1 45
249 0
end_mutex_group
begin_mutex_group
bw
2
1 45
251 0
end_mutex_group
begin_mutex_group
bw
2
1 45
253 0
end_mutex_group
begin_mutex_group
bw
2
1 45
255 0
end_mutex_group
begin_mutex_group
bw
2
1 45
257 0
end_mutex_group
begin_mutex_group
bw
2
1 45
259 0
end_mutex_group
begin_mutex_group
bw
2
1 46
3 0
end_mutex_group
begin_mutex_group
bw
2
1 46
5 0
end_mutex_group
begin_mutex_group
bw
2
1 46
7 0
end_mutex_group
begin_mutex_group
bw
2
1 46
9 0
end_mutex_group
begin_mutex_group
bw
2
1 46
11 0
end_mutex_group
begin_mutex_group
bw
2
1 46
13 0
end_mutex_group
begin_mutex_group
bw
2
1 46
15 0
end_mutex_group
begin_mutex_group
bw
2
1 46
17 0
end_mutex_group
begin_mutex_group
bw
2
1 46
19 0
end_mutex_group
begin_mutex_group
bw
2
1 46
21 0
end_mutex_group
begin_mutex_group
bw
2
1 46
23 0
end_mutex_group
begin_mutex_group
bw
2
1 46
25 0
end_mutex_group
begin_mutex_group
bw
2
1 46
27 0
end_mutex_group
begin_mutex_group
bw
2
1 46
29 0
end_mutex_group
begin_mutex_group
bw
2
1 46
31 0
end_mutex_group
begin_mutex_group
bw
2
1 46
33 0
end_mutex_group
begin_mutex_group
bw
2
1 46
35 0
end_mutex_group
begin_mutex_group
bw
2
1 46
37 0
end_mutex_group
begin_mutex_group
bw
2
1 46
39 0
end_mutex_group
begin_mutex_group
bw
2
1 46
41 0
end_mutex_group
begin_mutex_group
bw
2
1 46
43 0
end_mutex_group
begin_mutex_group
bw
2
1 46
45 0
end_mutex_group
begin_mutex_group
bw
2
1 46
47 0
end_mutex_group
begin_mutex_group
bw
2
1 46
49 0
end_mutex_group
begin_mutex_group
bw
2
1 46
51 0
end_mutex_group
begin_mutex_group
bw
2
1 46
53 0
end_mutex_group
begin_mutex_group
bw
2
1 46
55 0
end_mutex_group
begin_mutex_group
bw
2
1 46
57 0
end_mutex_group
begin_mutex_group
bw
2
1 46
59 0
end_mutex_group
begin_mutex_group
bw
2
1 46
61 0
end_mutex_group
begin_mutex_group
bw
2
1 46
63 0
end_mutex_group
begin_mutex_group
bw
2
1 46
65 0
end_mutex_group
begin_mutex_group
bw
2
1 46
67 0
end_mutex_group
begin_mutex_group
bw
2
1 46
69 0
end_mutex_group
begin_mutex_group
bw
2
1 46
71 0
end_mutex_group
begin_mutex_group
bw
2
1 46
73 0
end_mutex_group
begin_mutex_group
bw
2
1 46
75 0
end_mutex_group
begin_mutex_group
bw
2
1 46
77 0
end_mutex_group
begin_mutex_group
bw
2
1 46
79 0
end_mutex_group
begin_mutex_group
bw
2
1 46
81 0
end_mutex_group
begin_mutex_group
bw
2
1 46
83 0
end_mutex_group
begin_mutex_group
bw
2
1 46
85 0
end_mutex_group
begin_mutex_group
bw
2
1 46
87 0
end_mutex_group
begin_mutex_group
bw
2
1 46
89 0
end_mutex_group
begin_mutex_group
bw
2
1 46
91 0
end_mutex_group
begin_mutex_group
bw
2
1 46
93 0
end_mutex_group
begin_mutex_group
bw
2
1 46
95 0
end_mutex_group
begin_mutex_group
bw
2
1 46
97 0
end_mutex_group
begin_mutex_group
bw
2
1 46
99 0
end_mutex_group
begin_mutex_group
bw
2
1 46
101 0
end_mutex_group
begin_mutex_group
bw
2
1 46
103 0
end_mutex_group
begin_mutex_group
bw
2
1 46
105 0
end_mutex_group
begin_mutex_group
bw
2
1 46
107 0
end_mutex_group
begin_mutex_group
bw
2
1 46
109 0
end_mutex_group
begin_mutex_group
bw
2
1 46
111 0
end_mutex_group
begin_mutex_group
bw
2
1 46
113 0
end_mutex_group
begin_mutex_group
bw
2
1 46
115 0
end_mutex_group
begin_mutex_group
bw
2
1 46
117 0
end_mutex_group
begin_mutex_group
bw
2
1 46
119 0
end_mutex_group
begin_mutex_group
bw
2
1 46
121 0
end_mutex_group
begin_mutex_group
bw
2
1 46
123 0
end_mutex_group
begin_mutex_group
bw
2
1 46
125 0
end_mutex_group
begin_mutex_group
bw
2
1 46
127 0
end_mutex_group
begin_mutex_group
bw
2
1 46
129 0
end_mutex_group
begin_mutex_group
bw
2
1 46
131 0
end_mutex_group
begin_mutex_group
bw
2
1 46
133 0
end_mutex_group
begin_mutex_group
bw
2
1 46
135 0
end_mutex_group
begin_mutex_group
bw
2
1 46
137 0
end_mutex_group
begin_mutex_group
bw
2
1 46
139 0
end_mutex_group
begin_mutex_group
bw
2
1 46
141 0
end_mutex_group
begin_mutex_group
bw
2
1 46
143 0
end_mutex_group
begin_mutex_group
bw
2
1 46
145 0
end_mutex_group
begin_mutex_group
bw
2
1 46
147 0
end_mutex_group
begin_mutex_group
bw
2
1 46
149 0
end_mutex_group
begin_mutex_group
bw
2
1 46
151 0
end_mutex_group
begin_mutex_group
bw
2
1 46
153 0
end_mutex_group
begin_mutex_group
bw
2
1 46
155 0
end_mutex_group
begin_mutex_group
bw
2
1 46
157 0
end_mutex_group
begin_mutex_group
bw
2
1 46
159 0
end_mutex_group
begin_mutex_group
bw
2
1 46
161 0
end_mutex_group
begin_mutex_group
bw
2
1 46
163 0
end_mutex_group
begin_mutex_group
bw
2
1 46
165 0
end_mutex_group
begin_mutex_group
bw
2
1 46
167 0
end_mutex_group
begin_mutex_group
bw
2
1 46
169 0
end_mutex_group
begin_mutex_group
bw
2
1 46
171 0
end_mutex_group
begin_mutex_group
bw
2
1 46
173 0
end_mutex_group
begin_mutex_group
bw
2
1 46
175 0
end_mutex_group
begin_mutex_group
bw
2
1 46
177 0
end_mutex_group
begin_mutex_group
bw
2
1 46
179 0
end_mutex_group
begin_mutex_group
bw
2
1 46
181 0
end_mutex_group
begin_mutex_group
bw
2
1 46
183 0
end_mutex_group
begin_mutex_group
bw
2
1 46
185 0
end_mutex_group
begin_mutex_group
bw
2
1 46
187 0
end_mutex_group
begin_mutex_group
bw
2
1 46
189 0
end_mutex_group
begin_mutex_group
bw
2
1 46
191 0
end_mutex_group
begin_mutex_group
bw
2
1 46
193 0
end_mutex_group
begin_mutex_group
bw
2
1 46
195 0
end_mutex_group
begin_mutex_group
bw
2
1 46
197 0
end_mutex_group
begin_mutex_group
bw
2
1 46
199 0
end_mutex_group
begin_mutex_group
bw
2
1 46
201 0
end_mutex_group
begin_mutex_group
bw
2
1 46
203 0
end_mutex_group
begin_mutex_group
bw
2
1 46
205 0
end_mutex_group
begin_mutex_group
bw
2
1 46
207 0
end_mutex_group
begin_mutex_group
bw
2
1 46
209 0
end_mutex_group
begin_mutex_group
bw
2
1 46
211 0
end_mutex_group
begin_mutex_group
bw
2
1 46
213 0
end_mutex_group
begin_mutex_group
bw
2
1 46
215 0
end_mutex_group
begin_mutex_group
bw
2
1 46
217 0
end_mutex_group
begin_mutex_group
bw
2
1 46
219 0
end_mutex_group
begin_mutex_group
bw
2
1 46
221 0
end_mutex_group
begin_mutex_group
bw
2
1 46
223 0
end_mutex_group
begin_mutex_group
bw
2
1 46
225 0
end_mutex_group
begin_mutex_group
bw
2
1 46
227 0
end_mutex_group
begin_mutex_group
bw
2
1 46
229 0
end_mutex_group
begin_mutex_group
bw
2
1 46
231 0
end_mutex_group
begin_mutex_group
bw
2
1 46
233 0
end_mutex_group
begin_mutex_group
bw
2
1 46
235 0
end_mutex_group
begin_mutex_group
bw
2
1 46
237 0
end_mutex_group
begin_mutex_group
bw
2
1 46
239 0
end_mutex_group
begin_mutex_group
bw
2
1 46
241 0
end_mutex_group
begin_mutex_group
bw
2
1 46
243 0
end_mutex_group
begin_mutex_group
bw
2
1 46
245 0
end_mutex_group
begin_mutex_group
bw
2
1 46
247 0
end_mutex_group
begin_mutex_group
bw
2
1 46
249 0
end_mutex_group
begin_mutex_group
bw
2
1 46
251 0
end_mutex_group
begin_mutex_group
bw
2
1 46
253 0
end_mutex_group
begin_mutex_group
bw
2
1 46
255 0
end_mutex_group
begin_mutex_group
bw
2
1 46
257 0
end_mutex_group
begin_mutex_group
bw
2
1 46
259 0
end_mutex_group
begin_mutex_group
bw
2
1 47
3 0
end_mutex_group
begin_mutex_group
bw
2
1 47
5 0
end_mutex_group
begin_mutex_group
bw
2
1 47
7 0
end_mutex_group
begin_mutex_group
bw
2
1 47
9 0
end_mutex_group
begin_mutex_group
bw
2
1 47
11 0
end_mutex_group
begin_mutex_group
bw
2
1 47
13 0
end_mutex_group
begin_mutex_group
bw
2
1 47
15 0
end_mutex_group
begin_mutex_group
bw
2
1 47
17 0
end_mutex_group
begin_mutex_group
bw
2
1 47
19 0
end_mutex_group
begin_mutex_group
bw
2
1 47
21 0
end_mutex_group
begin_mutex_group
bw
2
1 47
23 0
end_mutex_group
begin_mutex_group
bw
2
1 47
25 0
end_mutex_group
begin_mutex_group
bw
2
1 47
27 0
end_mutex_group
begin_mutex_group
bw
2
1 47
29 0
end_mutex_group
begin_mutex_group
bw
2
1 47
31 0
end_mutex_group
begin_mutex_group
bw
2
1 47
33 0
end_mutex_group
begin_mutex_group
bw
2
1 47
35 0
end_mutex_group
begin_mutex_group
bw
2
1 47
37 0
end_mutex_group
begin_mutex_group
bw
2
1 47
39 0
end_mutex_group
begin_mutex_group
bw
2
1 47
41 0
end_mutex_group
begin_mutex_group
bw
2
1 47
43 0
end_mutex_group
begin_mutex_group
bw
2
1 47
45 0
end_mutex_group
begin_mutex_group
bw
2
1 47
47 0
end_mutex_group
begin_mutex_group
bw
2
1 47
49 0
end_mutex_group
begin_mutex_group
bw
2
1 47
51 0
end_mutex_group
begin_mutex_group
bw
2
1 47
53 0
end_mutex_group
begin_mutex_group
bw
2
1 47
55 0
end_mutex_group
begin_mutex_group
bw
2
1 47
57 0
end_mutex_group
begin_mutex_group
bw
2
1 47
59 0
end_mutex_group
begin_mutex_group
bw
2
1 47
61 0
end_mutex_group
begin_mutex_group
bw
2
1 47
63 0
end_mutex_group
begin_mutex_group
bw
2
1 47
65 0
end_mutex_group
begin_mutex_group
bw
2
1 47
67 0
end_mutex_group
begin_mutex_group
bw
2
1 47
69 0
end_mutex_group
begin_mutex_group
bw
2
1 47
71 0
end_mutex_group
begin_mutex_group
bw
2
1 47
73 0
end_mutex_group
begin_mutex_group
bw
2
1 47
75 0
end_mutex_group
begin_mutex_group
bw
2
1 47
77 0
end_mutex_group
begin_mutex_group
bw
2
1 47
79 0
end_mutex_group
begin_mutex_group
bw
2
1 47
81 0
end_mutex_group
begin_mutex_group
bw
2
1 47
83 0
end_mutex_group
begin_mutex_group
bw
2
1 47
85 0
end_mutex_group
begin_mutex_group
bw
2
1 47
87 0
end_mutex_group
begin_mutex_group
bw
2
1 47
89 0
end_mutex_group
begin_mutex_group
bw
2
1 47
91 0
end_mutex_group
begin_mutex_group
bw
2
1 47
93 0
end_mutex_group
begin_mutex_group
bw
2
1 47
95 0
end_mutex_group
begin_mutex_group
bw
2
1 47
97 0
end_mutex_group
begin_mutex_group
bw
2
1 47
99 0
end_mutex_group
begin_mutex_group
bw
2
1 47
101 0
end_mutex_group
begin_mutex_group
bw
2
1 47
103 0
end_mutex_group
begin_mutex_group
bw
2
1 47
105 0
end_mutex_group
begin_mutex_group
bw
2
1 47
107 0
end_mutex_group
begin_mutex_group
bw
2
1 47
109 0
end_mutex_group
begin_mutex_group
bw
2
1 47
111 0
end_mutex_group
begin_mutex_group
bw
2
1 47
113 0
end_mutex_group
begin_mutex_group
bw
2
1 47
115 0
end_mutex_group
begin_mutex_group
bw
2
1 47
117 0
end_mutex_group
begin_mutex_group
bw
2
1 47
119 0
end_mutex_group
begin_mutex_group
bw
2
1 47
121 0
end_mutex_group
begin_mutex_group
bw
2
1 47
123 0
end_mutex_group
begin_mutex_group
bw
2
1 47
125 0
end_mutex_group
begin_mutex_group
bw
2
1 47
127 0
end_mutex_group
begin_mutex_group
bw
2
1 47
129 0
end_mutex_group
begin_mutex_group
bw
2
1 47
131 0
end_mutex_group
begin_mutex_group
bw
2
1 47
133 0
end_mutex_group
begin_mutex_group
bw
2
1 47
135 0
end_mutex_group
begin_mutex_group
bw
2
1 47
137 0
end_mutex_group
begin_mutex_group
bw
2
1 47
139 0
end_mutex_group
begin_mutex_group
bw
2
1 47
141 0
end_mutex_group
begin_mutex_group
bw
2
1 47
143 0
end_mutex_group
begin_mutex_group
bw
2
1 47
145 0
end_mutex_group
begin_mutex_group
bw
2
1 47
147 0
end_mutex_group
begin_mutex_group
bw
2
1 47
149 0
end_mutex_group
begin_mutex_group
bw
2
1 47
151 0
end_mutex_group
begin_mutex_group
bw
2
1 47
153 0
end_mutex_group
begin_mutex_group
bw
2
1 47
155 0
end_mutex_group
begin_mutex_group
bw
2
1 47
157 0
end_mutex_group
begin_mutex_group
bw
2
1 47
159 0
end_mutex_group
begin_mutex_group
bw
2
1 47
161 0
end_mutex_group
begin_mutex_group
bw
2
1 47
163 0
end_mutex_group
begin_mutex_group
bw
2
1 47
165 0
end_mutex_group
begin_mutex_group
bw
2
1 47
167 0
end_mutex_group
begin_mutex_group
bw
2
1 47
169 0
end_mutex_group
begin_mutex_group
bw
2
1 47
171 0
end_mutex_group
begin_mutex_group
bw
2
1 47
173 0
end_mutex_group
begin_mutex_group
bw
2
1 47
175 0
end_mutex_group
begin_mutex_group
bw
2
1 47
177 0
end_mutex_group
begin_mutex_group
bw
2
1 47
179 0
end_mutex_group
begin_mutex_group
bw
2
1 47
181 0
end_mutex_group
begin_mutex_group
bw
2
1 47
183 0
end_mutex_group
begin_mutex_group
bw
2
1 47
185 0
end_mutex_group
begin_mutex_group
bw
2
1 47
187 0
end_mutex_group
begin_mutex_group
bw
2
1 47
189 0
end_mutex_group
begin_mutex_group
bw
2
1 47
191 0
end_mutex_group
begin_mutex_group
bw
2
1 47
193 0
end_mutex_group
begin_mutex_group
bw
2
1 47
195 0
end_mutex_group
begin_mutex_group
bw
2
1 47
197 0
end_mutex_group
begin_mutex_group
bw
2
1 47
199 0
end_mutex_group
begin_mutex_group
bw
2
1 47
201 0
end_mutex_group
begin_mutex_group
bw
2
1 47
203 0
end_mutex_group
begin_mutex_group
bw
2
1 47
205 0
end_mutex_group
begin_mutex_group
bw
2
1 47
207 0
end_mutex_group
begin_mutex_group
bw
2
1 47
209 0
end_mutex_group
begin_mutex_group
bw
2
1 47
211 0
end_mutex_group
begin_mutex_group
bw
2
1 47
213 0
end_mutex_group
begin_mutex_group
bw
2
1 47
215 0
end_mutex_group
begin_mutex_group
bw
2
1 47
217 0
end_mutex_group
begin_mutex_group
bw
2
1 47
219 0
end_mutex_group
begin_mutex_group
bw
2
1 47
221 0
end_mutex_group
begin_mutex_group
bw
2
1 47
223 0
end_mutex_group
begin_mutex_group
bw
2
1 47
225 0
end_mutex_group
begin_mutex_group
bw
2
1 47
227 0
end_mutex_group
begin_mutex_group
bw
2
1 47
229 0
end_mutex_group
begin_mutex_group
bw
2
1 47
231 0
end_mutex_group
begin_mutex_group
bw
2
1 47
233 0
end_mutex_group
begin_mutex_group
bw
2
1 47
235 0
end_mutex_group
begin_mutex_group
bw
2
1 47
237 0
end_mutex_group
begin_mutex_group
bw
2
1 47
239 0
end_mutex_group
begin_mutex_group
bw
2
1 47
241 0
end_mutex_group
begin_mutex_group
bw
2
1 47
243 0
end_mutex_group
begin_mutex_group
bw
2
1 47
245 0
end_mutex_group
begin_mutex_group
bw
2
1 47
247 0
end_mutex_group
begin_mutex_group
bw
2
1 47
249 0
end_mutex_group
begin_mutex_group
bw
2
1 47
251 0
end_mutex_group
begin_mutex_group
bw
2
1 47
253 0
end_mutex_group
begin_mutex_group
bw
2
1 47
255 0
end_mutex_group
begin_mutex_group
bw
2
1 47
257 0
end_mutex_group
begin_mutex_group
bw
2
1 47
259 0
end_mutex_group
begin_mutex_group
bw
2
1 48
3 0
end_mutex_group
begin_mutex_group
bw
2
1 48
5 0
end_mutex_group
begin_mutex_group
bw
2
1 48
7 0
end_mutex_group
begin_mutex_group
bw
2
1 48
9 0
end_mutex_group
begin_mutex_group
bw
2
1 48
11 0
end_mutex_group
begin_mutex_group
bw
2
1 48
13 0
end_mutex_group
begin_mutex_group
bw
2
1 48
15 0
end_mutex_group
begin_mutex_group
bw
2
1 48
17 0
end_mutex_group
begin_mutex_group
bw
2
1 48
19 0
end_mutex_group
begin_mutex_group
bw
2
1 48
21 0
end_mutex_group
begin_mutex_group
bw
2
1 48
23 0
end_mutex_group
begin_mutex_group
bw
2
1 48
25 0
end_mutex_group
begin_mutex_group
bw
2
1 48
27 0
end_mutex_group
begin_mutex_group
bw
2
1 48
29 0
end_mutex_group
begin_mutex_group
bw
2
1 48
31 0
end_mutex_group
begin_mutex_group
bw
2
1 48
33 0
end_mutex_group
begin_mutex_group
bw
2
1 48
35 0
end_mutex_group
begin_mutex_group
bw
2
1 48
37 0
end_mutex_group
begin_mutex_group
bw
2
1 48
39 0
end_mutex_group
begin_mutex_group
bw
2
1 48
41 0
end_mutex_group
begin_mutex_group
bw
2
1 48
43 0
end_mutex_group
begin_mutex_group
bw
2
1 48
45 0
end_mutex_group
begin_mutex_group
bw
2
1 48
47 0
end_mutex_group
begin_mutex_group
bw
2
1 48
49 0
end_mutex_group
begin_mutex_group
bw
2
1 48
51 0
end_mutex_group
begin_mutex_group
bw
2
1 48
53 0
end_mutex_group
begin_mutex_group
bw
2
1 48
55 0
end_mutex_group
begin_mutex_group
bw
2
1 48
57 0
end_mutex_group
begin_mutex_group
bw
2
1 48
59 0
end_mutex_group
begin_mutex_group
bw
2
1 48
61 0
end_mutex_group
begin_mutex_group
bw
2
1 48
63 0
end_mutex_group
begin_mutex_group
bw
2
1 48
65 0
end_mutex_group
begin_mutex_group
bw
2
1 48
67 0
end_mutex_group
begin_mutex_group
bw
2
1 48
69 0
end_mutex_group
begin_mutex_group
bw
2
1 48
71 0
end_mutex_group
begin_mutex_group
bw
2
1 48
73 0
end_mutex_group
begin_mutex_group
bw
2
1 48
75 0
end_mutex_group
begin_mutex_group
bw
2
1 48
77 0
end_mutex_group
begin_mutex_group
bw
2
1 48
79 0
end_mutex_group
begin_mutex_group
bw
2
1 48
81 0
end_mutex_group
begin_mutex_group
bw
2
1 48
83 0
end_mutex_group
begin_mutex_group
bw
2
1 48
85 0
end_mutex_group
begin_mutex_group
bw
2
1 48
87 0
end_mutex_group
begin_mutex_group
bw
2
1 48
89 0
end_mutex_group
begin_mutex_group
bw
2
1 48
91 0
end_mutex_group
begin_mutex_group
bw
2
1 48
93 0
end_mutex_group
begin_mutex_group
bw
2
1 48
95 0
end_mutex_group
begin_mutex_group
bw
2
1 48
97 0
end_mutex_group
begin_mutex_group
bw
2
1 48
99 0
end_mutex_group
begin_mutex_group
bw
2
1 48
101 0
end_mutex_group
begin_mutex_group
bw
2
1 48
103 0
end_mutex_group
begin_mutex_group
bw
2
1 48
105 0
end_mutex_group
begin_mutex_group
bw
2
1 48
107 0
end_mutex_group
begin_mutex_group
bw
2
1 48
109 0
end_mutex_group
begin_mutex_group
bw
2
1 48
111 0
end_mutex_group
begin_mutex_group
bw
2
1 48
113 0
end_mutex_group
begin_mutex_group
bw
2
1 48
115 0
end_mutex_group
begin_mutex_group
bw
2
1 48
117 0
end_mutex_group
begin_mutex_group
bw
2
1 48
119 0
end_mutex_group
begin_mutex_group
bw
2
1 48
121 0
end_mutex_group
begin_mutex_group
bw
2
1 48
123 0
end_mutex_group
begin_mutex_group
bw
2
1 48
125 0
end_mutex_group
begin_mutex_group
bw
2
1 48
127 0
end_mutex_group
begin_mutex_group
bw
2
1 48
129 0
end_mutex_group
begin_mutex_group
bw
2
1 48
131 0
end_mutex_group
begin_mutex_group
bw
2
1 48
133 0
end_mutex_group
begin_mutex_group
bw
2
1 48
135 0
end_mutex_group
begin_mutex_group
bw
2
1 48
137 0
end_mutex_group
begin_mutex_group
bw
2
1 48
139 0
end_mutex_group
begin_mutex_group
bw
2
1 48
141 0
end_mutex_group
begin_mutex_group
bw
2
1 48
143 0
end_mutex_group
begin_mutex_group
bw
2
1 48
145 0
end_mutex_group
begin_mutex_group
bw
2
1 48
147 0
end_mutex_group
begin_mutex_group
bw
2
1 48
149 0
end_mutex_group
begin_mutex_group
bw
2
1 48
151 0
end_mutex_group
begin_mutex_group
bw
2
1 48
153 0
end_mutex_group
begin_mutex_group
bw
2
1 48
155 0
end_mutex_group
begin_mutex_group
bw
2
1 48
157 0
end_mutex_group
begin_mutex_group
bw
2
1 48
159 0
end_mutex_group
begin_mutex_group
bw
2
1 48
161 0
end_mutex_group
begin_mutex_group
bw
2
1 48
163 0
end_mutex_group
begin_mutex_group
bw
2
1 48
165 0
end_mutex_group
begin_mutex_group
bw
2
1 48
167 0
end_mutex_group
begin_mutex_group
bw
2
1 48
169 0
end_mutex_group
begin_mutex_group
bw
2
1 48
171 0
end_mutex_group
begin_mutex_group
bw
2
1 48
173 0
end_mutex_group
begin_mutex_group
bw
2
1 48
175 0
end_mutex_group
begin_mutex_group
bw
2
1 48
177 0
end_mutex_group
begin_mutex_group
bw
2
1 48
179 0
end_mutex_group
begin_mutex_group
bw
2
1 48
181 0
end_mutex_group
begin_mutex_group
bw
2
1 48
183 0
end_mutex_group
begin_mutex_group
bw
2
1 48
185 0
end_mutex_group
begin_mutex_group
bw
2
1 48
187 0
end_mutex_group
begin_mutex_group
bw
2
1 48
189 0
end_mutex_group
begin_mutex_group
bw
2
1 48
191 0
end_mutex_group
begin_mutex_group
bw
2
1 48
193 0
end_mutex_group
begin_mutex_group
bw
2
1 48
195 0
end_mutex_group
begin_mutex_group
bw
2
1 48
197 0
end_mutex_group
begin_mutex_group
bw
2
1 48
199 0
end_mutex_group
begin_mutex_group
bw
2
1 48
201 0
end_mutex_group
begin_mutex_group
bw
2
1 48
203 0
end_mutex_group
begin_mutex_group
bw
2
1 48
205 0
end_mutex_group
begin_mutex_group
bw
2
1 48
207 0
end_mutex_group
begin_mutex_group
bw
2
1 48
209 0
end_mutex_group
begin_mutex_group
bw
2
1 48
211 0
end_mutex_group
begin_mutex_group
bw
2
1 48
213 0
end_mutex_group
begin_mutex_group
bw
2
1 48
215 0
end_mutex_group
begin_mutex_group
bw
2
1 48
217 0
end_mutex_group
begin_mutex_group
bw
2
1 48
219 0
end_mutex_group
begin_mutex_group
bw
2
1 48
221 0
end_mutex_group
begin_mutex_group
bw
2
1 48
223 0
end_mutex_group
begin_mutex_group
bw
2
1 48
225 0
end_mutex_group
begin_mutex_group
bw
2
1 48
227 0
end_mutex_group
begin_mutex_group
bw
2
1 48
229 0
end_mutex_group
begin_mutex_group
bw
2
1 48
231 0
end_mutex_group
begin_mutex_group
bw
2
1 48
233 0
end_mutex_group
begin_mutex_group
bw
2
1 48
235 0
end_mutex_group
begin_mutex_group
bw
2
1 48
237 0
end_mutex_group
begin_mutex_group
bw
2
1 48
239 0
end_mutex_group
begin_mutex_group
bw
2
1 48
241 0
end_mutex_group
begin_mutex_group
bw
2
1 48
243 0
end_mutex_group
begin_mutex_group
bw
2
1 48
245 0
end_mutex_group
begin_mutex_group
bw
2
1 48
247 0
end_mutex_group
begin_mutex_group
bw
2
1 48
249 0
end_mutex_group
begin_mutex_group
bw
2
1 48
251 0
end_mutex_group
begin_mutex_group
bw
2
1 48
253 0
end_mutex_group
begin_mutex_group
bw
2
1 48
255 0
end_mutex_group
begin_mutex_group
bw
2
1 48
257 0
end_mutex_group
begin_mutex_group
bw
2
1 48
259 0
end_mutex_group
begin_mutex_group
bw
2
1 49
3 0
end_mutex_group
begin_mutex_group
bw
2
1 49
5 0
end_mutex_group
begin_mutex_group
bw
2
1 49
7 0
end_mutex_group
begin_mutex_group
bw
2
1 49
9 0
end_mutex_group
begin_mutex_group
bw
2
1 49
11 0
end_mutex_group
begin_mutex_group
bw
2
1 49
13 0
end_mutex_group
begin_mutex_group
bw
2
1 49
15 0
end_mutex_group
begin_mutex_group
bw
2
1 49
17 0
end_mutex_group
begin_mutex_group
bw
2
1 49
19 0
end_mutex_group
begin_mutex_group
bw
2
1 49
21 0
end_mutex_group
begin_mutex_group
bw
2
1 49
23 0
end_mutex_group
begin_mutex_group
bw
2
1 49
25 0
end_mutex_group
begin_mutex_group
bw
2
1 49
27 0
end_mutex_group
begin_mutex_group
bw
2
1 49
29 0
end_mutex_group
begin_mutex_group
bw
2
1 49
31 0
end_mutex_group
begin_mutex_group
bw
2
1 49
33 0
end_mutex_group
begin_mutex_group
bw
2
1 49
35 0
end_mutex_group
begin_mutex_group
bw
2
1 49
37 0
end_mutex_group
begin_mutex_group
bw
2
1 49
39 0
end_mutex_group
begin_mutex_group
bw
2
1 49
41 0
end_mutex_group
begin_mutex_group
bw
2
1 49
43 0
end_mutex_group
begin_mutex_group
bw
2
1 49
45 0
end_mutex_group
begin_mutex_group
bw
2
1 49
47 0
end_mutex_group
begin_mutex_group
bw
2
1 49
49 0
end_mutex_group
begin_mutex_group
bw
2
1 49
51 0
end_mutex_group
begin_mutex_group
bw
2
1 49
53 0
end_mutex_group
begin_mutex_group
bw
2
1 49
55 0
end_mutex_group
begin_mutex_group
bw
2
1 49
57 0
end_mutex_group
begin_mutex_group
bw
2
1 49
59 0
end_mutex_group
begin_mutex_group
bw
2
1 49
61 0
end_mutex_group
begin_mutex_group
bw
2
1 49
63 0
end_mutex_group
begin_mutex_group
bw
2
1 49
65 0
end_mutex_group
begin_mutex_group
bw
2
1 49
67 0
end_mutex_group
begin_mutex_group
bw
2
1 49
69 0
end_mutex_group
begin_mutex_group
bw
2
1 49
71 0
end_mutex_group
begin_mutex_group
bw
2
1 49
73 0
end_mutex_group
begin_mutex_group
bw
2
1 49
75 0
end_mutex_group
begin_mutex_group
bw
2
1 49
77 0
end_mutex_group
begin_mutex_group
bw
2
1 49
79 0
end_mutex_group
begin_mutex_group
bw
2
1 49
81 0
end_mutex_group
begin_mutex_group
bw
2
1 49
83 0
end_mutex_group
begin_mutex_group
bw
2
1 49
85 0
end_mutex_group
begin_mutex_group
bw
2
1 49
87 0
end_mutex_group
begin_mutex_group
bw
2
1 49
89 0
end_mutex_group
begin_mutex_group
bw
2
1 49
91 0
end_mutex_group
begin_mutex_group
bw
2
1 49
93 0
end_mutex_group
begin_mutex_group
bw
2
1 49
95 0
end_mutex_group
begin_mutex_group
bw
2
1 49
97 0
end_mutex_group
begin_mutex_group
bw
2
1 49
99 0
end_mutex_group
begin_mutex_group
bw
2
1 49
101 0
end_mutex_group
begin_mutex_group
bw
2
1 49
103 0
end_mutex_group
begin_mutex_group
bw
2
1 49
105 0
end_mutex_group
begin_mutex_group
bw
2
1 49
107 0
end_mutex_group
begin_mutex_group
bw
2
1 49
109 0
end_mutex_group
begin_mutex_group
bw
2
1 49
111 0
end_mutex_group
begin_mutex_group
bw
2
1 49
113 0
end_mutex_group
begin_mutex_group
bw
2
1 49
115 0
end_mutex_group
begin_mutex_group
bw
2
1 49
117 0
end_mutex_group
begin_mutex_group
bw
2
1 49
119 0
end_mutex_group
begin_mutex_group
bw
2
1 49
121 0
end_mutex_group
begin_mutex_group
bw
2
1 49
123 0
end_mutex_group
begin_mutex_group
bw
2
1 49
125 0
end_mutex_group
begin_mutex_group
bw
2
1 49
127 0
end_mutex_group
begin_mutex_group
bw
2
1 49
129 0
end_mutex_group
begin_mutex_group
bw
2
1 49
131 0
end_mutex_group
begin_mutex_group
bw
2
1 49
133 0
end_mutex_group
begin_mutex_group
bw
2
1 49
135 0
end_mutex_group
begin_mutex_group
bw
2
1 49
137 0
end_mutex_group
begin_mutex_group
bw
2
1 49
139 0
end_mutex_group
begin_mutex_group
bw
2
1 49
141 0
end_mutex_group
begin_mutex_group
bw
2
1 49
143 0
end_mutex_group
begin_mutex_group
bw
2
1 49
145 0
end_mutex_group
begin_mutex_group
bw
2
1 49
147 0
end_mutex_group
begin_mutex_group
bw
2
1 49
149 0
end_mutex_group
begin_mutex_group
bw
2
1 49
151 0
end_mutex_group
begin_mutex_group
bw
2
1 49
153 0
end_mutex_group
begin_mutex_group
bw
2
1 49
155 0
end_mutex_group
begin_mutex_group
bw
2
1 49
157 0
end_mutex_group
begin_mutex_group
bw
2
1 49
159 0
end_mutex_group
begin_mutex_group
bw
2
1 49
161 0
end_mutex_group
begin_mutex_group
bw
2
1 49
163 0
end_mutex_group
begin_mutex_group
bw
2
1 49
165 0
end_mutex_group
begin_mutex_group
bw
2
1 49
167 0
end_mutex_group
begin_mutex_group
bw
2
1 49
169 0
end_mutex_group
begin_mutex_group
bw
2
1 49
171 0
end_mutex_group
begin_mutex_group
bw
2
1 49
173 0
end_mutex_group
begin_mutex_group
bw
2
1 49
175 0
end_mutex_group
begin_mutex_group
bw
2
1 49
177 0
end_mutex_group
begin_mutex_group
bw
2
1 49
179 0
end_mutex_group
begin_mutex_group
bw
2
1 49
181 0
end_mutex_group
begin_mutex_group
bw
2
1 49
183 0
end_mutex_group
begin_mutex_group
bw
2
1 49
185 0
end_mutex_group
begin_mutex_group
bw
2
1 49
187 0
end_mutex_group
begin_mutex_group
bw
2
1 49
189 0
end_mutex_group
begin_mutex_group
bw
2
1 49
191 0
end_mutex_group
begin_mutex_group
bw
2
1 49
193 0
end_mutex_group
begin_mutex_group
bw
2
1 49
195 0
end_mutex_group
begin_mutex_group
bw
2
1 49
197 0
end_mutex_group
begin_mutex_group
bw
2
1 49
199 0
end_mutex_group
begin_mutex_group
bw
2
1 49
201 0
end_mutex_group
begin_mutex_group
bw
2
1 49
203 0
end_mutex_group
begin_mutex_group
bw
2
1 49
205 0
end_mutex_group
begin_mutex_group
bw
2
1 49
207 0
end_mutex_group
begin_mutex_group
bw
2
1 49
209 0
end_mutex_group
begin_mutex_group
bw
2
1 49
211 0
end_mutex_group
begin_mutex_group
bw
2
1 49
213 0
end_mutex_group
begin_mutex_group
bw
2
1 49
215 0
end_mutex_group
begin_mutex_group
bw
2
1 49
217 0
end_mutex_group
begin_mutex_group
bw
2
1 49
219 0
end_mutex_group
begin_mutex_group
bw
2
1 49
221 0
end_mutex_group
begin_mutex_group
bw
2
1 49
223 0
end_mutex_group
begin_mutex_group
bw
2
1 49
225 0
end_mutex_group
begin_mutex_group
bw
2
1 49
227 0
end_mutex_group
begin_mutex_group
bw
2
1 49
229 0
end_mutex_group
begin_mutex_group
bw
2
1 49
231 0
end_mutex_group
begin_mutex_group
bw
2
1 49
233 0
end_mutex_group
begin_mutex_group
bw
2
1 49
235 0
end_mutex_group
begin_mutex_group
bw
2
1 49
237 0
end_mutex_group
begin_mutex_group
bw
2
1 49
239 0
end_mutex_group
begin_mutex_group
bw
2
1 49
241 0
end_mutex_group
begin_mutex_group
bw
2
1 49
243 0
end_mutex_group
begin_mutex_group
bw
2
1 49
245 0
end_mutex_group
begin_mutex_group
bw
2
1 49
247 0
end_mutex_group
begin_mutex_group
bw
2
1 49
249 0
end_mutex_group
begin_mutex_group
bw
2
1 49
251 0
end_mutex_group
begin_mutex_group
bw
2
1 49
253 0
end_mutex_group
begin_mutex_group
bw
2
1 49
255 0
end_mutex_group
begin_mutex_group
bw
2
1 49
257 0
end_mutex_group
begin_mutex_group
bw
2
1 49
259 0
end_mutex_group
begin_mutex_group
bw
2
1 50
3 0
end_mutex_group
begin_mutex_group
bw
2
1 50
5 0
end_mutex_group
begin_mutex_group
bw
2
1 50
7 0
end_mutex_group
begin_mutex_group
bw
2
1 50
9 0
end_mutex_group
begin_mutex_group
bw
2
1 50
11 0
end_mutex_group
begin_mutex_group
bw
2
1 50
13 0
end_mutex_group
begin_mutex_group
bw
2
1 50
15 0
end_mutex_group
begin_mutex_group
bw
2
1 50
17 0
end_mutex_group
begin_mutex_group
bw
2
1 50
19 0
end_mutex_group
begin_mutex_group
bw
2
1 50
21 0
end_mutex_group
begin_mutex_group
bw
2
1 50
23 0
end_mutex_group
begin_mutex_group
bw
2
1 50
25 0
end_mutex_group
begin_mutex_group
bw
2
1 50
27 0
end_mutex_group
begin_mutex_group
bw
2
1 50
29 0
end_mutex_group
begin_mutex_group
bw
2
1 50
31 0
end_mutex_group
begin_mutex_group
bw
2
1 50
33 0
end_mutex_group
begin_mutex_group
bw
2
1 50
35 0
end_mutex_group
begin_mutex_group
bw
2
1 50
37 0
end_mutex_group
begin_mutex_group
bw
2
1 50
39 0
end_mutex_group
begin_mutex_group
bw
2
1 50
41 0
end_mutex_group
begin_mutex_group
bw
2
1 50
43 0
end_mutex_group
begin_mutex_group
bw
2
1 50
45 0
end_mutex_group
begin_mutex_group
bw
2
1 50
47 0
end_mutex_group
begin_mutex_group
bw
2
1 50
49 0
end_mutex_group
begin_mutex_group
bw
2
1 50
51 0
end_mutex_group
begin_mutex_group
bw
2
1 50
53 0
end_mutex_group
begin_mutex_group
bw
2
1 50
55 0
end_mutex_group
begin_mutex_group
bw
2
1 50
57 0
end_mutex_group
begin_mutex_group
bw
2
1 50
59 0
end_mutex_group
begin_mutex_group
bw
2
1 50
61 0
end_mutex_group
begin_mutex_group
bw
2
1 50
63 0
end_mutex_group
begin_mutex_group
bw
2
1 50
65 0
end_mutex_group
begin_mutex_group
bw
2
1 50
67 0
end_mutex_group
begin_mutex_group
bw
2
1 50
69 0
end_mutex_group
begin_mutex_group
bw
2
1 50
71 0
end_mutex_group
begin_mutex_group
bw
2
1 50
73 0
end_mutex_group
begin_mutex_group
bw
2
1 50
75 0
end_mutex_group
begin_mutex_group
bw
2
1 50
77 0
end_mutex_group
begin_mutex_group
bw
2
1 50
79 0
end_mutex_group
begin_mutex_group
bw
2
1 50
81 0
end_mutex_group
begin_mutex_group
bw
2
1 50
83 0
end_mutex_group
begin_mutex_group
bw
2
1 50
85 0
end_mutex_group
begin_mutex_group
bw
2
1 50
87 0
end_mutex_group
begin_mutex_group
bw
2
1 50
89 0
end_mutex_group
begin_mutex_group
bw
2
1 50
91 0
end_mutex_group
begin_mutex_group
bw
2
1 50
93 0
end_mutex_group
begin_mutex_group
bw
2
1 50
95 0
end_mutex_group
begin_mutex_group
bw
2
1 50
97 0
end_mutex_group
begin_mutex_group
bw
2
1 50
99 0
end_mutex_group
begin_mutex_group
bw
2
1 50
101 0
end_mutex_group
begin_mutex_group
bw
2
1 50
103 0
end_mutex_group
begin_mutex_group
bw
2
1 50
105 0
end_mutex_group
begin_mutex_group
bw
2
1 50
107 0
end_mutex_group
begin_mutex_group
bw
2
1 50
109 0
end_mutex_group
begin_mutex_group
bw
2
1 50
111 0
end_mutex_group
begin_mutex_group
bw
2
1 50
113 0
end_mutex_group
begin_mutex_group
bw
2
1 50
115 0
end_mutex_group
begin_mutex_group
bw
2
1 50
117 0
end_mutex_group
begin_mutex_group
bw
2
1 50
119 0
end_mutex_group
begin_mutex_group
bw
2
1 50
121 0
end_mutex_group
begin_mutex_group
bw
2
1 50
123 0
end_mutex_group
begin_mutex_group
bw
2
1 50
125 0
end_mutex_group
begin_mutex_group
bw
2
1 50
127 0
end_mutex_group
begin_mutex_group
bw
2
1 50
129 0
end_mutex_group
begin_mutex_group
bw
2
1 50
131 0
end_mutex_group
begin_mutex_group
bw
2
1 50
133 0
end_mutex_group
begin_mutex_group
bw
2
1 50
135 0
end_mutex_group
begin_mutex_group
bw
2
1 50
137 0
end_mutex_group
begin_mutex_group
bw
2
1 50
139 0
end_mutex_group
begin_mutex_group
bw
2
1 50
141 0
end_mutex_group
begin_mutex_group
bw
2
1 50
143 0
end_mutex_group
begin_mutex_group
bw
2
1 50
145 0
end_mutex_group
begin_mutex_group
bw
2
1 50
147 0
end_mutex_group
begin_mutex_group
bw
2
1 50
149 0
end_mutex_group
begin_mutex_group
bw
2
1 50
151 0
end_mutex_group
begin_mutex_group
bw
2
1 50
153 0
end_mutex_group
begin_mutex_group
bw
2
1 50
155 0
end_mutex_group
begin_mutex_group
bw
2
1 50
157 0
end_mutex_group
begin_mutex_group
bw
2
1 50
159 0
end_mutex_group
begin_mutex_group
bw
2
1 50
161 0
end_mutex_group
begin_mutex_group
bw
2
1 50
163 0
end_mutex_group
begin_mutex_group
bw
2
1 50
165 0
end_mutex_group
begin_mutex_group
bw
2
1 50
167 0
end_mutex_group
begin_mutex_group
bw
2
1 50
169 0
end_mutex_group
begin_mutex_group
bw
2
1 50
171 0
end_mutex_group
begin_mutex_group
bw
2
1 50
173 0
end_mutex_group
begin_mutex_group
bw
2
1 50
175 0
end_mutex_group
begin_mutex_group
bw
2
1 50
177 0
end_mutex_group
begin_mutex_group
bw
2
1 50
179 0
end_mutex_group
begin_mutex_group
bw
2
1 50
181 0
end_mutex_group
begin_mutex_group
bw
2
1 50
183 0
end_mutex_group
begin_mutex_group
bw
2
1 50
185 0
end_mutex_group
begin_mutex_group
bw
2
1 50
187 0
end_mutex_group
begin_mutex_group
bw
2
1 50
189 0
end_mutex_group
begin_mutex_group
bw
2
1 50
191 0
end_mutex_group
begin_mutex_group
bw
2
1 50
193 0
end_mutex_group
begin_mutex_group
bw
2
1 50
195 0
end_mutex_group
begin_mutex_group
bw
2
1 50
197 0
end_mutex_group
begin_mutex_group
bw
2
1 50
199 0
end_mutex_group
begin_mutex_group
bw
2
1 50
201 0
end_mutex_group
begin_mutex_group
bw
2
1 50
203 0
end_mutex_group
begin_mutex_group
bw
2
1 50
205 0
end_mutex_group
begin_mutex_group
bw
2
1 50
207 0
end_mutex_group
begin_mutex_group
bw
2
1 50
209 0
end_mutex_group
begin_mutex_group
bw
2
1 50
211 0
end_mutex_group
begin_mutex_group
bw
2
1 50
213 0
end_mutex_group
begin_mutex_group
bw
2
1 50
215 0
end_mutex_group
begin_mutex_group
bw
2
1 50
217 0
end_mutex_group
begin_mutex_group
bw
2
1 50
219 0
end_mutex_group
begin_mutex_group
bw
2
1 50
221 0
end_mutex_group
begin_mutex_group
bw
2
1 50
223 0
end_mutex_group
begin_mutex_group
bw
2
1 50
225 0
end_mutex_group
begin_mutex_group
bw
2
1 50
227 0
end_mutex_group
begin_mutex_group
bw
2
1 50
229 0
end_mutex_group
begin_mutex_group
bw
2
1 50
231 0
end_mutex_group
begin_mutex_group
bw
2
1 50
233 0
end_mutex_group
begin_mutex_group
bw
2
1 50
235 0
end_mutex_group
begin_mutex_group
bw
2
1 50
237 0
end_mutex_group
begin_mutex_group
bw
2
1 50
239 0
end_mutex_group
begin_mutex_group
bw
2
1 50
241 0
end_mutex_group
begin_mutex_group
bw
2
1 50
243 0
end_mutex_group
begin_mutex_group
bw
2
1 50
245 0
end_mutex_group
begin_mutex_group
bw
2
1 50
247 0
end_mutex_group
begin_mutex_group
bw
2
1 50
249 0
end_mutex_group
begin_mutex_group
bw
2
1 50
251 0
end_mutex_group
begin_mutex_group
bw
2
1 50
253 0
end_mutex_group
begin_mutex_group
bw
2
1 50
255 0
end_mutex_group
begin_mutex_group
bw
2
1 50
257 0
end_mutex_group
begin_mutex_group
bw
2
1 50
259 0
end_mutex_group
begin_mutex_group
bw
2
1 51
3 0
end_mutex_group
begin_mutex_group
bw
2
1 51
5 0
end_mutex_group
begin_mutex_group
bw
2
1 51
7 0
end_mutex_group
begin_mutex_group
bw
2
1 51
9 0
end_mutex_group
begin_mutex_group
bw
2
1 51
11 0
end_mutex_group
begin_mutex_group
bw
2
1 51
13 0
end_mutex_group
begin_mutex_group
bw
2
1 51
15 0
end_mutex_group
begin_mutex_group
bw
2
1 51
17 0
end_mutex_group
begin_mutex_group
bw
2
1 51
19 0
end_mutex_group
begin_mutex_group
bw
2
1 51
21 0
end_mutex_group
begin_mutex_group
bw
2
1 51
23 0
end_mutex_group
begin_mutex_group
bw
2
1 51
25 0
end_mutex_group
begin_mutex_group
bw
2
1 51
27 0
end_mutex_group
begin_mutex_group
bw
2
1 51
29 0
end_mutex_group
begin_mutex_group
bw
2
1 51
31 0
end_mutex_group
begin_mutex_group
bw
2
1 51
33 0
end_mutex_group
begin_mutex_group
bw
2
1 51
35 0
end_mutex_group
begin_mutex_group
bw
2
1 51
37 0
end_mutex_group
begin_mutex_group
bw
2
1 51
39 0
end_mutex_group
begin_mutex_group
bw
2
1 51
41 0
end_mutex_group
begin_mutex_group
bw
2
1 51
43 0
end_mutex_group
begin_mutex_group
bw
2
1 51
45 0
end_mutex_group
begin_mutex_group
bw
2
1 51
47 0
end_mutex_group
begin_mutex_group
bw
2
1 51
49 0
end_mutex_group
begin_mutex_group
bw
2
1 51
51 0
end_mutex_group
begin_mutex_group
bw
2
1 51
53 0
end_mutex_group
begin_mutex_group
bw
2
1 51
55 0
end_mutex_group
begin_mutex_group
bw
2
1 51
57 0
end_mutex_group
begin_mutex_group
bw
2
1 51
59 0
end_mutex_group
begin_mutex_group
bw
2
1 51
61 0
end_mutex_group
begin_mutex_group
bw
2
1 51
63 0
end_mutex_group
begin_mutex_group
bw
2
1 51
65 0
end_mutex_group
begin_mutex_group
bw
2
1 51
67 0
end_mutex_group
begin_mutex_group
bw
2
1 51
69 0
end_mutex_group
begin_mutex_group
bw
2
1 51
71 0
end_mutex_group
begin_mutex_group
bw
2
1 51
73 0
end_mutex_group
begin_mutex_group
bw
2
1 51
75 0
end_mutex_group
begin_mutex_group
bw
2
1 51
77 0
end_mutex_group
begin_mutex_group
bw
2
1 51
79 0
end_mutex_group
begin_mutex_group
bw
2
1 51
81 0
end_mutex_group
begin_mutex_group
bw
2
1 51
83 0
end_mutex_group
begin_mutex_group
bw
2
1 51
85 0
end_mutex_group
begin_mutex_group
bw
2
1 51
87 0
end_mutex_group
begin_mutex_group
bw
2
1 51
89 0
end_mutex_group
begin_mutex_group
bw
2
1 51
91 0
end_mutex_group
begin_mutex_group
bw
2
1 51
93 0
end_mutex_group
begin_mutex_group
bw
2
1 51
95 0
end_mutex_group
begin_mutex_group
bw
2
1 51
97 0
end_mutex_group
begin_mutex_group
bw
2
1 51
99 0
end_mutex_group
begin_mutex_group
bw
2
1 51
101 0
end_mutex_group
begin_mutex_group
bw
2
1 51
103 0
end_mutex_group
begin_mutex_group
bw
2
1 51
105 0
end_mutex_group
begin_mutex_group
bw
2
1 51
107 0
end_mutex_group
begin_mutex_group
bw
2
1 51
109 0
end_mutex_group
begin_mutex_group
bw
2
1 51
111 0
end_mutex_group
begin_mutex_group
bw
2
1 51
113 0
end_mutex_group
begin_mutex_group
bw
2
1 51
115 0
end_mutex_group
begin_mutex_group
bw
2
1 51
117 0
end_mutex_group
begin_mutex_group
bw
2
1 51
119 0
end_mutex_group
begin_mutex_group
bw
2
1 51
121 0
end_mutex_group
begin_mutex_group
bw
2
1 51
123 0
end_mutex_group
begin_mutex_group
bw
2
1 51
125 0
end_mutex_group
begin_mutex_group
bw
2
1 51
127 0
end_mutex_group
begin_mutex_group
bw
2
1 51
129 0
end_mutex_group
begin_mutex_group
bw
2
1 51
131 0
end_mutex_group
begin_mutex_group
bw
2
1 51
133 0
end_mutex_group
begin_mutex_group
bw
2
1 51
135 0
end_mutex_group
begin_mutex_group
bw
2
1 51
137 0
end_mutex_group
begin_mutex_group
bw
2
1 51
139 0
end_mutex_group
begin_mutex_group
bw
2
1 51
141 0
end_mutex_group
begin_mutex_group
bw
2
1 51
143 0
end_mutex_group
begin_mutex_group
bw
2
1 51
145 0
end_mutex_group
begin_mutex_group
bw
2
1 51
147 0
end_mutex_group
begin_mutex_group
bw
2
1 51
149 0
end_mutex_group
begin_mutex_group
bw
2
1 51
151 0
end_mutex_group
begin_mutex_group
bw
2
1 51
153 0
end_mutex_group
begin_mutex_group
bw
2
1 51
155 0
end_mutex_group
begin_mutex_group
bw
2
1 51
157 0
end_mutex_group
begin_mutex_group
bw
2
1 51
159 0
end_mutex_group
begin_mutex_group
bw
2
1 51
161 0
end_mutex_group
begin_mutex_group
bw
2
1 51
163 0
end_mutex_group
begin_mutex_group
bw
2
1 51
165 0
end_mutex_group
begin_mutex_group
bw
2
1 51
167 0
end_mutex_group
begin_mutex_group
bw
2
1 51
169 0
end_mutex_group
begin_mutex_group
bw
2
1 51
171 0
end_mutex_group
begin_mutex_group
bw
2
1 51
173 0
end_mutex_group
begin_mutex_group
bw
2
1 51
175 0
end_mutex_group
begin_mutex_group
bw
2
1 51
177 0
end_mutex_group
begin_mutex_group
bw
2
1 51
179 0
end_mutex_group
begin_mutex_group
bw
2
1 51
181 0
end_mutex_group
begin_mutex_group
bw
2
1 51
183 0
end_mutex_group
begin_mutex_group
bw
2
1 51
185 0
end_mutex_group
begin_mutex_group
bw
2
1 51
187 0
end_mutex_group
begin_mutex_group
bw
2
1 51
189 0
end_mutex_group
begin_mutex_group
bw
2
1 51
191 0
end_mutex_group
begin_mutex_group
bw
2
1 51
193 0
end_mutex_group
begin_mutex_group
bw
2
1 51
195 0
end_mutex_group
begin_mutex_group
bw
2
1 51
197 0
end_mutex_group
begin_mutex_group
bw
2
1 51
199 0
end_mutex_group
begin_mutex_group
bw
2
1 51
201 0
end_mutex_group
begin_mutex_group
bw
2
1 51
203 0
end_mutex_group
begin_mutex_group
bw
2
1 51
205 0
end_mutex_group
begin_mutex_group
bw
2
1 51
207 0
end_mutex_group
begin_mutex_group
bw
2
1 51
209 0
end_mutex_group
begin_mutex_group
bw
2
1 51
211 0
end_mutex_group
begin_mutex_group
bw
2
1 51
213 0
end_mutex_group
begin_mutex_group
bw
2
1 51
215 0
end_mutex_group
begin_mutex_group
bw
2
1 51
217 0
end_mutex_group
begin_mutex_group
bw
2
1 51
219 0
end_mutex_group
begin_mutex_group
bw
2
1 51
221 0
end_mutex_group
begin_mutex_group
bw
2
1 51
223 0
end_mutex_group
begin_mutex_group
bw
2
1 51
225 0
end_mutex_group
begin_mutex_group
bw
2
1 51
227 0
end_mutex_group
begin_mutex_group
bw
2
1 51
229 0
end_mutex_group
begin_mutex_group
bw
2
1 51
231 0
end_mutex_group
begin_mutex_group
bw
2
1 51
233 0
end_mutex_group
begin_mutex_group
bw
2
1 51
235 0
end_mutex_group
begin_mutex_group
bw
2
1 51
237 0
end_mutex_group
begin_mutex_group
bw
2
1 51
239 0
end_mutex_group
begin_mutex_group
bw
2
1 51
241 0
end_mutex_group
begin_mutex_group
bw
2
1 51
243 0
end_mutex_group
begin_mutex_group
bw
2
1 51
245 0
end_mutex_group
begin_mutex_group
bw
2
1 51
247 0
end_mutex_group
begin_mutex_group
bw
2
1 51
249 0
end_mutex_group
begin_mutex_group
bw
2
1 51
251 0
end_mutex_group
begin_mutex_group
bw
2
1 51
253 0
end_mutex_group
begin_mutex_group
bw
2
1 51
255 0
end_mutex_group
begin_mutex_group
bw
2
1 51
257 0
end_mutex_group
begin_mutex_group
bw
2
1 51
259 0
end_mutex_group
begin_mutex_group
bw
2
1 52
3 0
end_mutex_group
begin_mutex_group
bw
2
1 52
5 0
end_mutex_group
begin_mutex_group
bw
2
1 52
7 0
end_mutex_group
begin_mutex_group
bw
2
1 52
9 0
end_mutex_group
begin_mutex_group
bw
2
1 52
11 0
end_mutex_group
begin_mutex_group
bw
2
1 52
13 0
end_mutex_group
begin_mutex_group
bw
2
1 52
15 0
end_mutex_group
begin_mutex_group
bw
2
1 52
17 0
end_mutex_group
begin_mutex_group
bw
2
1 52
19 0
end_mutex_group
begin_mutex_group
bw
2
1 52
21 0
end_mutex_group
begin_mutex_group
bw
2
1 52
23 0
end_mutex_group
begin_mutex_group
bw
2
1 52
25 0
end_mutex_group
begin_mutex_group
bw
2
1 52
27 0
end_mutex_group
begin_mutex_group
bw
2
1 52
29 0
end_mutex_group
begin_mutex_group
bw
2
1 52
31 0
end_mutex_group
begin_mutex_group
bw
2
1 52
33 0
end_mutex_group
begin_mutex_group
bw
2
1 52
35 0
end_mutex_group
begin_mutex_group
bw
2
1 52
37 0
end_mutex_group
begin_mutex_group
bw
2
1 52
39 0
end_mutex_group
begin_mutex_group
bw
2
1 52
41 0
end_mutex_group
begin_mutex_group
bw
2
1 52
43 0
end_mutex_group
begin_mutex_group
bw
2
1 52
45 0
end_mutex_group
begin_mutex_group
bw
2
1 52
47 0
end_mutex_group
begin_mutex_group
bw
2
1 52
49 0
end_mutex_group
begin_mutex_group
bw
2
1 52
51 0
end_mutex_group
begin_mutex_group
bw
2
1 52
53 0
end_mutex_group
begin_mutex_group
bw
2
1 52
55 0
end_mutex_group
begin_mutex_group
bw
2
1 52
57 0
end_mutex_group
begin_mutex_group
bw
2
1 52
59 0
end_mutex_group
begin_mutex_group
bw
2
1 52
61 0
end_mutex_group
begin_mutex_group
bw
2
1 52
63 0
end_mutex_group
begin_mutex_group
bw
2
1 52
65 0
end_mutex_group
begin_mutex_group
bw
2
1 52
67 0
end_mutex_group
begin_mutex_group
bw
2
1 52
69 0
end_mutex_group
begin_mutex_group
bw
2
1 52
71 0
end_mutex_group
begin_mutex_group
bw
2
1 52
73 0
end_mutex_group
begin_mutex_group
bw
2
1 52
75 0
end_mutex_group
begin_mutex_group
bw
2
1 52
77 0
end_mutex_group
begin_mutex_group
bw
2
1 52
79 0
end_mutex_group
begin_mutex_group
bw
2
1 52
81 0
end_mutex_group
begin_mutex_group
bw
2
1 52
83 0
end_mutex_group
begin_mutex_group
bw
2
1 52
85 0
end_mutex_group
begin_mutex_group
bw
2
1 52
87 0
end_mutex_group
begin_mutex_group
bw
2
1 52
89 0
end_mutex_group
begin_mutex_group
bw
2
1 52
91 0
end_mutex_group
begin_mutex_group
bw
2
1 52
93 0
end_mutex_group
begin_mutex_group
bw
2
1 52
95 0
end_mutex_group
begin_mutex_group
bw
2
1 52
97 0
end_mutex_group
begin_mutex_group
bw
2
1 52
99 0
end_mutex_group
begin_mutex_group
bw
2
1 52
101 0
end_mutex_group
begin_mutex_group
bw
2
1 52
103 0
end_mutex_group
begin_mutex_group
bw
2
1 52
105 0
end_mutex_group
begin_mutex_group
bw
2
1 52
107 0
end_mutex_group
begin_mutex_group
bw
2
1 52
109 0
end_mutex_group
begin_mutex_group
bw
2
1 52
111 0
end_mutex_group
begin_mutex_group
bw
2
1 52
113 0
end_mutex_group
begin_mutex_group
bw
2
1 52
115 0
end_mutex_group
begin_mutex_group
bw
2
1 52
117 0
end_mutex_group
begin_mutex_group
bw
2
1 52
119 0
end_mutex_group
begin_mutex_group
bw
2
1 52
121 0
end_mutex_group
begin_mutex_group
bw
2
1 52
123 0
end_mutex_group
begin_mutex_group
bw
2
1 52
125 0
end_mutex_group
begin_mutex_group
bw
2
1 52
127 0
end_mutex_group
begin_mutex_group
bw
2
1 52
129 0
end_mutex_group
begin_mutex_group
bw
2
1 52
131 0
end_mutex_group
begin_mutex_group
bw
2
1 52
133 0
end_mutex_group
begin_mutex_group
bw
2
1 52
135 0
end_mutex_group
begin_mutex_group
bw
2
1 52
137 0
end_mutex_group
begin_mutex_group
bw
2
1 52
139 0
end_mutex_group
begin_mutex_group
bw
2
1 52
141 0
end_mutex_group
begin_mutex_group
bw
2
1 52
143 0
end_mutex_group
begin_mutex_group
bw
2
1 52
145 0
end_mutex_group
begin_mutex_group
bw
2
1 52
147 0
end_mutex_group
begin_mutex_group
bw
2
1 52
149 0
end_mutex_group
begin_mutex_group
bw
2
1 52
151 0
end_mutex_group
begin_mutex_group
bw
2
1 52
153 0
end_mutex_group
begin_mutex_group
bw
2
1 52
155 0
end_mutex_group
begin_mutex_group
bw
2
1 52
157 0
end_mutex_group
begin_mutex_group
bw
2
1 52
159 0
end_mutex_group
begin_mutex_group
bw
2
1 52
161 0
end_mutex_group
begin_mutex_group
bw
2
1 52
163 0
end_mutex_group
begin_mutex_group
bw
2
1 52
165 0
end_mutex_group
begin_mutex_group
bw
2
1 52
167 0
end_mutex_group
begin_mutex_group
bw
2
1 52
169 0
end_mutex_group
begin_mutex_group
bw
2
1 52
171 0
end_mutex_group
begin_mutex_group
bw
2
1 52
173 0
end_mutex_group
begin_mutex_group
bw
2
1 52
175 0
end_mutex_group
begin_mutex_group
bw
2
1 52
177 0
end_mutex_group
begin_mutex_group
bw
2
1 52
179 0
end_mutex_group
begin_mutex_group
bw
2
1 52
181 0
end_mutex_group
begin_mutex_group
bw
2
1 52
183 0
end_mutex_group
begin_mutex_group
bw
2
1 52
185 0
end_mutex_group
begin_mutex_group
bw
2
1 52
187 0
end_mutex_group
begin_mutex_group
bw
2
1 52
189 0
end_mutex_group
begin_mutex_group
bw
2
1 52
191 0
end_mutex_group
begin_mutex_group
bw
2
1 52
193 0
end_mutex_group
begin_mutex_group
bw
2
1 52
195 0
end_mutex_group
begin_mutex_group
bw
2
1 52
197 0
end_mutex_group
begin_mutex_group
bw
2
1 52
199 0
end_mutex_group
begin_mutex_group
bw
2
1 52
201 0
end_mutex_group
begin_mutex_group
bw
2
1 52
203 0
end_mutex_group
begin_mutex_group
bw
2
1 52
205 0
end_mutex_group
begin_mutex_group
bw
2
1 52
207 0
end_mutex_group
begin_mutex_group
bw
2
1 52
209 0
end_mutex_group
begin_mutex_group
bw
2
1 52
211 0
end_mutex_group
begin_mutex_group
bw
2
1 52
213 0
end_mutex_group
begin_mutex_group
bw
2
1 52
215 0
end_mutex_group
begin_mutex_group
bw
2
1 52
217 0
end_mutex_group
begin_mutex_group
bw
2
1 52
219 0
end_mutex_group
begin_mutex_group
bw
2
1 52
221 0
end_mutex_group
begin_mutex_group
bw
2
1 52
223 0
end_mutex_group
begin_mutex_group
bw
2
1 52
225 0
end_mutex_group
begin_mutex_group
bw
2
1 52
227 0
end_mutex_group
begin_mutex_group
bw
2
1 52
229 0
end_mutex_group
begin_mutex_group
bw
2
1 52
231 0
end_mutex_group
begin_mutex_group
bw
2
1 52
233 0
end_mutex_group
begin_mutex_group
bw
2
1 52
235 0
end_mutex_group
begin_mutex_group
bw
2
1 52
237 0
end_mutex_group
begin_mutex_group
bw
2
1 52
239 0
end_mutex_group
begin_mutex_group
bw
2
1 52
241 0
end_mutex_group
begin_mutex_group
bw
2
1 52
243 0
end_mutex_group
begin_mutex_group
bw
2
1 52
245 0
end_mutex_group
begin_mutex_group
bw
2
1 52
247 0
end_mutex_group
begin_mutex_group
bw
2
1 52
249 0
end_mutex_group
begin_mutex_group
bw
2
1 52
251 0
end_mutex_group
begin_mutex_group
bw
2
1 52
253 0
end_mutex_group
begin_mutex_group
bw
2
1 52
255 0
end_mutex_group
begin_mutex_group
bw
2
1 52
257 0
end_mutex_group
begin_mutex_group
bw
2
1 52
259 0
end_mutex_group
begin_mutex_group
bw
2
1 53
3 0
end_mutex_group
begin_mutex_group
bw
2
1 53
5 0
end_mutex_group
begin_mutex_group
bw
2
1 53
7 0
end_mutex_group
begin_mutex_group
bw
2
1 53
9 0
end_mutex_group
begin_mutex_group
bw
2
1 53
11 0
end_mutex_group
begin_mutex_group
bw
2
1 53
13 0
end_mutex_group
begin_mutex_group
bw
2
1 53
15 0
end_mutex_group
begin_mutex_group
bw
2
1 53
17 0
end_mutex_group
begin_mutex_group
bw
2
1 53
19 0
end_mutex_group
begin_mutex_group
bw
2
1 53
21 0
end_mutex_group
begin_mutex_group
bw
2
1 53
23 0
end_mutex_group
begin_mutex_group
bw
2
1 53
25 0
end_mutex_group
begin_mutex_group
bw
2
1 53
27 0
end_mutex_group
begin_mutex_group
bw
2
1 53
29 0
end_mutex_group
begin_mutex_group
bw
2
1 53
31 0
end_mutex_group
begin_mutex_group
bw
2
1 53
33 0
end_mutex_group
begin_mutex_group
bw
2
1 53
35 0
end_mutex_group
begin_mutex_group
bw
2
1 53
37 0
end_mutex_group
begin_mutex_group
bw
2
1 53
39 0
end_mutex_group
begin_mutex_group
bw
2
1 53
41 0
end_mutex_group
begin_mutex_group
bw
2
1 53
43 0
end_mutex_group
begin_mutex_group
bw
2
1 53
45 0
end_mutex_group
begin_mutex_group
bw
2
1 53
47 0
end_mutex_group
begin_mutex_group
bw
2
1 53
49 0
end_mutex_group
begin_mutex_group
bw
2
1 53
51 0
end_mutex_group
begin_mutex_group
bw
2
1 53
53 0
end_mutex_group
begin_mutex_group
bw
2
1 53
55 0
end_mutex_group
begin_mutex_group
bw
2
1 53
57 0
end_mutex_group
begin_mutex_group
bw
2
1 53
59 0
end_mutex_group
begin_mutex_group
bw
2
1 53
61 0
end_mutex_group
begin_mutex_group
bw
2
1 53
63 0
end_mutex_group
begin_mutex_group
bw
2
1 53
65 0
end_mutex_group
begin_mutex_group
bw
2
1 53
67 0
end_mutex_group
begin_mutex_group
bw
2
1 53
69 0
end_mutex_group
begin_mutex_group
bw
2
1 53
71 0
end_mutex_group
begin_mutex_group
bw
2
1 53
73 0
end_mutex_group
begin_mutex_group
bw
2
1 53
75 0
end_mutex_group
begin_mutex_group
bw
2
1 53
77 0
end_mutex_group
begin_mutex_group
bw
2
1 53
79 0
end_mutex_group
begin_mutex_group
bw
2
1 53
81 0
end_mutex_group
begin_mutex_group
bw
2
1 53
83 0
end_mutex_group
begin_mutex_group
bw
2
1 53
85 0
end_mutex_group
begin_mutex_group
bw
2
1 53
87 0
end_mutex_group
begin_mutex_group
bw
2
1 53
89 0
end_mutex_group
begin_mutex_group
bw
2
1 53
91 0
end_mutex_group
begin_mutex_group
bw
2
1 53
93 0
end_mutex_group
begin_mutex_group
bw
2
1 53
95 0
end_mutex_group
begin_mutex_group
bw
2
1 53
97 0
end_mutex_group
begin_mutex_group
bw
2
1 53
99 0
end_mutex_group
begin_mutex_group
bw
2
1 53
101 0
end_mutex_group
begin_mutex_group
bw
2
1 53
103 0
end_mutex_group
begin_mutex_group
bw
2
1 53
105 0
end_mutex_group
begin_mutex_group
bw
2
1 53
107 0
end_mutex_group
begin_mutex_group
bw
2
1 53
109 0
end_mutex_group
begin_mutex_group
bw
2
1 53
111 0
end_mutex_group
begin_mutex_group
bw
2
1 53
113 0
end_mutex_group
begin_mutex_group
bw
2
1 53
115 0
end_mutex_group
begin_mutex_group
bw
2
1 53
117 0
end_mutex_group
begin_mutex_group
bw
2
1 53
119 0
end_mutex_group
begin_mutex_group
bw
2
1 53
121 0
end_mutex_group
begin_mutex_group
bw
2
1 53
123 0
end_mutex_group
begin_mutex_group
bw
2
1 53
125 0
end_mutex_group
begin_mutex_group
bw
2
1 53
127 0
end_mutex_group
begin_mutex_group
bw
2
1 53
129 0
end_mutex_group
begin_mutex_group
bw
2
1 53
131 0
end_mutex_group
begin_mutex_group
bw
2
1 53
133 0
end_mutex_group
begin_mutex_group
bw
2
1 53
135 0
end_mutex_group
begin_mutex_group
bw
2
1 53
137 0
end_mutex_group
begin_mutex_group
bw
2
1 53
139 0
end_mutex_group
begin_mutex_group
bw
2
1 53
141 0
end_mutex_group
begin_mutex_group
bw
2
1 53
143 0
end_mutex_group
begin_mutex_group
bw
2
1 53
145 0
end_mutex_group
begin_mutex_group
bw
2
1 53
147 0
end_mutex_group
begin_mutex_group
bw
2
1 53
149 0
end_mutex_group
begin_mutex_group
bw
2
1 53
151 0
end_mutex_group
begin_mutex_group
bw
2
1 53
153 0
end_mutex_group
begin_mutex_group
bw
2
1 53
155 0
end_mutex_group
begin_mutex_group
bw
2
1 53
157 0
end_mutex_group
begin_mutex_group
bw
2
1 53
159 0
end_mutex_group
begin_mutex_group
bw
2
1 53
161 0
end_mutex_group
begin_mutex_group
bw
2
1 53
163 0
end_mutex_group
begin_mutex_group
bw
2
1 53
165 0
end_mutex_group
begin_mutex_group
bw
2
1 53
167 0
end_mutex_group
begin_mutex_group
bw
2
1 53
169 0
end_mutex_group
begin_mutex_group
bw
2
1 53
171 0
end_mutex_group
begin_mutex_group
bw
2
1 53
173 0
end_mutex_group
begin_mutex_group
bw
2
1 53
175 0
end_mutex_group
begin_mutex_group
bw
2
1 53
177 0
end_mutex_group
begin_mutex_group
bw
2
1 53
179 0
end_mutex_group
begin_mutex_group
bw
2
1 53
181 0
end_mutex_group
begin_mutex_group
bw
2
1 53
183 0
end_mutex_group
begin_mutex_group
bw
2
1 53
185 0
end_mutex_group
begin_mutex_group
bw
2
1 53
187 0
end_mutex_group
begin_mutex_group
bw
2
1 53
189 0
end_mutex_group
begin_mutex_group
bw
2
1 53
191 0
end_mutex_group
begin_mutex_group
bw
2
1 53
193 0
end_mutex_group
begin_mutex_group
bw
2
1 53
195 0
end_mutex_group
begin_mutex_group
bw
2
1 53
197 0
end_mutex_group
begin_mutex_group
bw
2
1 53
199 0
end_mutex_group
begin_mutex_group
bw
2
1 53
201 0
end_mutex_group
begin_mutex_group
bw
2
1 53
203 0
end_mutex_group
begin_mutex_group
bw
2
1 53
205 0
end_mutex_group
begin_mutex_group
bw
2
1 53
207 0
end_mutex_group
begin_mutex_group
bw
2
1 53
209 0
end_mutex_group
begin_mutex_group
bw
2
1 53
211 0
end_mutex_group
begin_mutex_group
bw
2
1 53
213 0
end_mutex_group
begin_mutex_group
bw
2
1 53
215 0
end_mutex_group
begin_mutex_group
bw
2
1 53
217 0
end_mutex_group
begin_mutex_group
bw
2
1 53
219 0
end_mutex_group
begin_mutex_group
bw
2
1 53
221 0
end_mutex_group
begin_mutex_group
bw
2
1 53
223 0
end_mutex_group
begin_mutex_group
bw
2
1 53
225 0
end_mutex_group
begin_mutex_group
bw
2
1 53
227 0
end_mutex_group
begin_mutex_group
bw
2
1 53
229 0
end_mutex_group
begin_mutex_group
bw
2
1 53
231 0
end_mutex_group
begin_mutex_group
bw
2
1 53
233 0
end_mutex_group
begin_mutex_group
bw
2
1 53
235 0
end_mutex_group
begin_mutex_group
bw
2
1 53
237 0
end_mutex_group
begin_mutex_group
bw
2
1 53
239 0
end_mutex_group
begin_mutex_group
bw
2
1 53
241 0
end_mutex_group
begin_mutex_group
bw
2
1 53
243 0
end_mutex_group
begin_mutex_group
bw
2
1 53
245 0
end_mutex_group
begin_mutex_group
bw
2
1 53
247 0
end_mutex_group
begin_mutex_group
bw
2
1 53
249 0
end_mutex_group
begin_mutex_group
bw
2
1 53
251 0
end_mutex_group
begin_mutex_group
bw
2
1 53
253 0
end_mutex_group
begin_mutex_group
bw
2
1 53
255 0
end_mutex_group
begin_mutex_group
bw
2
1 53
257 0
end_mutex_group
begin_mutex_group
bw
2
1 53
259 0
end_mutex_group
begin_mutex_group
bw
2
1 54
3 0
end_mutex_group
begin_mutex_group
bw
2
1 54
5 0
end_mutex_group
begin_mutex_group
bw
2
1 54
7 0
end_mutex_group
begin_mutex_group
bw
2
1 54
9 0
end_mutex_group
begin_mutex_group
bw
2
1 54
11 0
end_mutex_group
begin_mutex_group
bw
2
1 54
13 0
end_mutex_group
begin_mutex_group
bw
2
1 54
15 0
end_mutex_group
begin_mutex_group
bw
2
1 54
17 0
end_mutex_group
begin_mutex_group
bw
2
1 54
19 0
end_mutex_group
begin_mutex_group
bw
2
1 54
21 0
end_mutex_group
begin_mutex_group
bw
2
1 54
23 0
end_mutex_group
begin_mutex_group
bw
2
1 54
25 0
end_mutex_group
begin_mutex_group
bw
2
1 54
27 0
end_mutex_group
begin_mutex_group
bw
2
1 54
29 0
end_mutex_group
begin_mutex_group
bw
2
1 54
31 0
end_mutex_group
begin_mutex_group
bw
2
1 54
33 0
end_mutex_group
begin_mutex_group
bw
2
1 54
35 0
end_mutex_group
begin_mutex_group
bw
2
1 54
37 0
end_mutex_group
begin_mutex_group
bw
2
1 54
39 0
end_mutex_group
begin_mutex_group
bw
2
1 54
41 0
end_mutex_group
begin_mutex_group
bw
2
1 54
43 0
end_mutex_group
begin_mutex_group
bw
2
1 54
45 0
end_mutex_group
begin_mutex_group
bw
2
1 54
47 0
end_mutex_group
begin_mutex_group
bw
2
1 54
49 0
end_mutex_group
begin_mutex_group
bw
2
1 54
51 0
end_mutex_group
begin_mutex_group
bw
2
1 54
53 0
end_mutex_group
begin_mutex_group
bw
2
1 54
55 0
end_mutex_group
begin_mutex_group
bw
2
1 54
57 0
end_mutex_group
begin_mutex_group
bw
2
1 54
59 0
end_mutex_group
begin_mutex_group
bw
2
1 54
61 0
end_mutex_group
begin_mutex_group
bw
2
1 54
63 0
end_mutex_group
begin_mutex_group
bw
2
1 54
65 0
end_mutex_group
begin_mutex_group
bw
2
1 54
67 0
end_mutex_group
begin_mutex_group
bw
2
1 54
69 0
end_mutex_group
begin_mutex_group
bw
2
1 54
71 0
end_mutex_group
begin_mutex_group
bw
2
1 54
73 0
end_mutex_group
begin_mutex_group
bw
2
1 54
75 0
end_mutex_group
begin_mutex_group
bw
2
1 54
77 0
end_mutex_group
begin_mutex_group
bw
2
1 54
79 0
end_mutex_group
begin_mutex_group
bw
2
1 54
81 0
end_mutex_group
begin_mutex_group
bw
2
1 54
83 0
end_mutex_group
begin_mutex_group
bw
2
1 54
85 0
end_mutex_group
begin_mutex_group
bw
2
1 54
87 0
end_mutex_group
begin_mutex_group
bw
2
1 54
89 0
end_mutex_group
begin_mutex_group
bw
2
1 54
91 0
end_mutex_group
begin_mutex_group
bw
2
1 54
93 0
end_mutex_group
begin_mutex_group
bw
2
1 54
95 0
end_mutex_group
begin_mutex_group
bw
2
1 54
97 0
end_mutex_group
begin_mutex_group
bw
2
1 54
99 0
end_mutex_group
begin_mutex_group
bw
2
1 54
101 0
end_mutex_group
begin_mutex_group
bw
2
1 54
103 0
end_mutex_group
begin_mutex_group
bw
2
1 54
105 0
end_mutex_group
begin_mutex_group
bw
2
1 54
107 0
end_mutex_group
begin_mutex_group
bw
2
1 54
109 0
end_mutex_group
begin_mutex_group
bw
2
1 54
111 0
end_mutex_group
begin_mutex_group
bw
2
1 54
113 0
end_mutex_group
begin_mutex_group
bw
2
1 54
115 0
end_mutex_group
begin_mutex_group
bw
2
1 54
117 0
end_mutex_group
begin_mutex_group
bw
2
1 54
119 0
end_mutex_group
begin_mutex_group
bw
2
1 54
121 0
end_mutex_group
begin_mutex_group
bw
2
1 54
123 0
end_mutex_group
begin_mutex_group
bw
2
1 54
125 0
end_mutex_group
begin_mutex_group
bw
2
1 54
127 0
end_mutex_group
begin_mutex_group
bw
2
1 54
129 0
end_mutex_group
begin_mutex_group
bw
2
1 54
131 0
end_mutex_group
begin_mutex_group
bw
2
1 54
133 0
end_mutex_group
begin_mutex_group
bw
2
1 54
135 0
end_mutex_group
begin_mutex_group
bw
2
1 54
137 0
end_mutex_group
begin_mutex_group
bw
2
1 54
139 0
end_mutex_group
begin_mutex_group
bw
2
1 54
141 0
end_mutex_group
begin_mutex_group
bw
2
1 54
143 0
end_mutex_group
begin_mutex_group
bw
2
1 54
145 0
end_mutex_group
begin_mutex_group
bw
2
1 54
147 0
end_mutex_group
begin_mutex_group
bw
2
1 54
149 0
end_mutex_group
begin_mutex_group
bw
2
1 54
151 0
end_mutex_group
begin_mutex_group
bw
2
1 54
153 0
end_mutex_group
begin_mutex_group
bw
2
1 54
155 0
end_mutex_group
begin_mutex_group
bw
2
1 54
157 0
end_mutex_group
begin_mutex_group
bw
2
1 54
159 0
end_mutex_group
begin_mutex_group
bw
2
1 54
161 0
end_mutex_group
begin_mutex_group
bw
2
1 54
163 0
end_mutex_group
begin_mutex_group
bw
2
1 54
165 0
end_mutex_group
begin_mutex_group
bw
2
1 54
167 0
end_mutex_group
begin_mutex_group
bw
2
1 54
169 0
end_mutex_group
begin_mutex_group
bw
2
1 54
171 0
end_mutex_group
begin_mutex_group
bw
2
1 54
173 0
end_mutex_group
begin_mutex_group
bw
2
1 54
175 0
end_mutex_group
begin_mutex_group
bw
2
1 54
177 0
end_mutex_group
begin_mutex_group
bw
2
1 54
179 0
end_mutex_group
begin_mutex_group
bw
2
1 54
181 0
end_mutex_group
begin_mutex_group
bw
2
1 54
183 0
end_mutex_group
begin_mutex_group
bw
2
1 54
185 0
end_mutex_group
begin_mutex_group
bw
2
1 54
187 0
end_mutex_group
begin_mutex_group
bw
2
1 54
189 0
end_mutex_group
begin_mutex_group
bw
2
1 54
191 0
end_mutex_group
begin_mutex_group
bw
2
1 54
193 0
end_mutex_group
begin_mutex_group
bw
2
1 54
195 0
end_mutex_group
begin_mutex_group
bw
2
1 54
197 0
end_mutex_group
begin_mutex_group
bw
2
1 54
199 0
end_mutex_group
begin_mutex_group
bw
2
1 54
201 0
end_mutex_group
begin_mutex_group
bw
2
1 54
203 0
end_mutex_group
begin_mutex_group
bw
2
1 54
205 0
end_mutex_group
begin_mutex_group
bw
2
1 54
207 0
end_mutex_group
begin_mutex_group
bw
2
1 54
209 0
end_mutex_group
begin_mutex_group
bw
2
1 54
211 0
end_mutex_group
begin_mutex_group
bw
2
1 54
213 0
end_mutex_group
begin_mutex_group
bw
2
1 54
215 0
end_mutex_group
begin_mutex_group
bw
2
1 54
217 0
end_mutex_group
begin_mutex_group
bw
2
1 54
219 0
end_mutex_group
begin_mutex_group
bw
2
1 54
221 0
end_mutex_group
begin_mutex_group
bw
2
1 54
223 0
end_mutex_group
begin_mutex_group
bw
2
1 54
225 0
end_mutex_group
begin_mutex_group
bw
2
1 54
227 0
end_mutex_group
begin_mutex_group
bw
2
1 54
229 0
end_mutex_group
begin_mutex_group
bw
2
1 54
231 0
end_mutex_group
begin_mutex_group
bw
2
1 54
233 0
end_mutex_group
begin_mutex_group
bw
2
1 54
235 0
end_mutex_group
begin_mutex_group
bw
2
1 54
237 0
end_mutex_group
begin_mutex_group
bw
2
1 54
239 0
end_mutex_group
begin_mutex_group
bw
2
1 54
241 0
end_mutex_group
begin_mutex_group
bw
2
1 54
243 0
end_mutex_group
begin_mutex_group
bw
2
1 54
245 0
end_mutex_group
begin_mutex_group
bw
2
1 54
247 0
end_mutex_group
begin_mutex_group
bw
2
1 54
249 0
end_mutex_group
begin_mutex_group
bw
2
1 54
251 0
end_mutex_group
begin_mutex_group
bw
2
1 54
253 0
end_mutex_group
begin_mutex_group
bw
2
1 54
255 0
end_mutex_group
begin_mutex_group
bw
2
1 54
257 0
end_mutex_group
begin_mutex_group
bw
2
1 54
259 0
end_mutex_group
begin_mutex_group
bw
2
1 55
3 0
end_mutex_group
begin_mutex_group
bw
2
1 55
5 0
end_mutex_group
begin_mutex_group
bw
2
1 55
7 0
end_mutex_group
begin_mutex_group
bw
2
1 55
9 0
end_mutex_group
begin_mutex_group
bw
2
1 55
11 0
end_mutex_group
begin_mutex_group
bw
2
1 55
13 0
end_mutex_group
begin_mutex_group
bw
2
1 55
15 0
end_mutex_group
begin_mutex_group
bw
2
1 55
17 0
end_mutex_group
begin_mutex_group
bw
2
1 55
19 0
end_mutex_group
begin_mutex_group
bw
2
1 55
21 0
end_mutex_group
begin_mutex_group
bw
2
1 55
23 0
end_mutex_group
begin_mutex_group
bw
2
1 55
25 0
end_mutex_group
begin_mutex_group
bw
2
1 55
27 0
end_mutex_group
begin_mutex_group
bw
2
1 55
29 0
end_mutex_group
begin_mutex_group
bw
2
1 55
31 0
end_mutex_group
begin_mutex_group
bw
2
1 55
33 0
end_mutex_group
begin_mutex_group
bw
2
1 55
35 0
end_mutex_group
begin_mutex_group
bw
2
1 55
37 0
end_mutex_group
begin_mutex_group
bw
2
1 55
39 0
end_mutex_group
begin_mutex_group
bw
2
1 55
41 0
end_mutex_group
begin_mutex_group
bw
2
1 55
43 0
end_mutex_group
begin_mutex_group
bw
2
1 55
45 0
end_mutex_group
begin_mutex_group
bw
2
1 55
47 0
end_mutex_group
begin_mutex_group
bw
2
1 55
49 0
end_mutex_group
begin_mutex_group
bw
2
1 55
51 0
end_mutex_group
begin_mutex_group
bw
2
1 55
53 0
end_mutex_group
begin_mutex_group
bw
2
1 55
55 0
end_mutex_group
begin_mutex_group
bw
2
1 55
57 0
end_mutex_group
begin_mutex_group
bw
2
1 55
59 0
end_mutex_group
begin_mutex_group
bw
2
1 55
61 0
end_mutex_group
begin_mutex_group
bw
2
1 55
63 0
end_mutex_group
begin_mutex_group
bw
2
1 55
65 0
end_mutex_group
begin_mutex_group
bw
2
1 55
67 0
end_mutex_group
begin_mutex_group
bw
2
1 55
69 0
end_mutex_group
begin_mutex_group
bw
2
1 55
71 0
end_mutex_group
begin_mutex_group
bw
2
1 55
73 0
end_mutex_group
begin_mutex_group
bw
2
1 55
75 0
end_mutex_group
begin_mutex_group
bw
2
1 55
77 0
end_mutex_group
begin_mutex_group
bw
2
1 55
79 0
end_mutex_group
begin_mutex_group
bw
2
1 55
81 0
end_mutex_group
begin_mutex_group
bw
2
1 55
83 0
end_mutex_group
begin_mutex_group
bw
2
1 55
85 0
end_mutex_group
begin_mutex_group
bw
2
1 55
87 0
end_mutex_group
begin_mutex_group
bw
2
1 55
89 0
end_mutex_group
begin_mutex_group
bw
2
1 55
91 0
end_mutex_group
begin_mutex_group
bw
2
1 55
93 0
end_mutex_group
begin_mutex_group
bw
2
1 55
95 0
end_mutex_group
begin_mutex_group
bw
2
1 55
97 0
end_mutex_group
begin_mutex_group
bw
2
1 55
99 0
end_mutex_group
begin_mutex_group
bw
2
1 55
101 0
end_mutex_group
begin_mutex_group
bw
2
1 55
103 0
end_mutex_group
begin_mutex_group
bw
2
1 55
105 0
end_mutex_group
begin_mutex_group
bw
2
1 55
107 0
end_mutex_group
begin_mutex_group
bw
2
1 55
109 0
end_mutex_group
begin_mutex_group
bw
2
1 55
111 0
end_mutex_group
begin_mutex_group
bw
2
1 55
113 0
end_mutex_group
begin_mutex_group
bw
2
1 55
115 0
end_mutex_group
begin_mutex_group
bw
2
1 55
117 0
end_mutex_group
begin_mutex_group
bw
2
1 55
119 0
end_mutex_group
begin_mutex_group
bw
2
1 55
121 0
end_mutex_group
begin_mutex_group
bw
2
1 55
123 0
end_mutex_group
begin_mutex_group
bw
2
1 55
125 0
end_mutex_group
begin_mutex_group
bw
2
1 55
127 0
end_mutex_group
begin_mutex_group
bw
2
1 55
129 0
end_mutex_group
begin_mutex_group
bw
2
1 55
131 0
end_mutex_group
begin_mutex_group
bw
2
1 55
133 0
end_mutex_group
begin_mutex_group
bw
2
1 55
135 0
end_mutex_group
begin_mutex_group
bw
2
1 55
137 0
end_mutex_group
begin_mutex_group
bw
2
1 55
139 0
end_mutex_group
begin_mutex_group
bw
2
1 55
141 0
end_mutex_group
begin_mutex_group
bw
2
1 55
143 0
end_mutex_group
begin_mutex_group
bw
2
1 55
145 0
end_mutex_group
begin_mutex_group
bw
2
1 55
147 0
end_mutex_group
begin_mutex_group
bw
2
1 55
149 0
end_mutex_group
begin_mutex_group
bw
2
1 55
151 0
end_mutex_group
begin_mutex_group
bw
2
1 55
153 0
end_mutex_group
begin_mutex_group
bw
2
1 55
155 0
end_mutex_group
begin_mutex_group
bw
2
1 55
157 0
end_mutex_group
begin_mutex_group
bw
2
1 55
159 0
end_mutex_group
begin_mutex_group
bw
2
1 55
161 0
end_mutex_group
begin_mutex_group
bw
2
1 55
163 0
end_mutex_group
begin_mutex_group
bw
2
1 55
165 0
end_mutex_group
begin_mutex_group
bw
2
1 55
167 0
end_mutex_group
begin_mutex_group
bw
2
1 55
169 0
end_mutex_group
begin_mutex_group
bw
2
1 55
171 0
end_mutex_group
begin_mutex_group
bw
2
1 55
173 0
end_mutex_group
begin_mutex_group
bw
2
1 55
175 0
end_mutex_group
begin_mutex_group
bw
2
1 55
177 0
end_mutex_group
begin_mutex_group
bw
2
1 55
179 0
end_mutex_group
begin_mutex_group
bw
2
1 55
181 0
end_mutex_group
begin_mutex_group
bw
2
1 55
183 0
end_mutex_group
begin_mutex_group
bw
2
1 55
185 0
end_mutex_group
begin_mutex_group
bw
2
1 55
187 0
end_mutex_group
begin_mutex_group
bw
2
1 55
189 0
end_mutex_group
begin_mutex_group
bw
2
1 55
191 0
end_mutex_group
begin_mutex_group
bw
2
1 55
193 0
end_mutex_group
begin_mutex_group
bw
2
1 55
195 0
end_mutex_group
begin_mutex_group
bw
2
1 55
197 0
end_mutex_group
begin_mutex_group
bw
2
1 55
199 0
end_mutex_group
begin_mutex_group
bw
2
1 55
201 0
end_mutex_group
begin_mutex_group
bw
2
1 55
203 0
end_mutex_group
begin_mutex_group
bw
2
1 55
205 0
end_mutex_group
begin_mutex_group
bw
2
1 55
207 0
end_mutex_group
begin_mutex_group
bw
2
1 55
209 0
end_mutex_group
begin_mutex_group
bw
2
1 55
211 0
end_mutex_group
begin_mutex_group
bw
2
1 55
213 0
end_mutex_group
begin_mutex_group
bw
2
1 55
215 0
end_mutex_group
begin_mutex_group
bw
2
1 55
217 0
end_mutex_group
begin_mutex_group
bw
2
1 55
219 0
end_mutex_group
begin_mutex_group
bw
2
1 55
221 0
end_mutex_group
begin_mutex_group
bw
2
1 55
223 0
end_mutex_group
begin_mutex_group
bw
2
1 55
225 0
end_mutex_group
begin_mutex_group
bw
2
1 55
227 0
end_mutex_group
begin_mutex_group
bw
2
1 55
229 0
end_mutex_group
begin_mutex_group
bw
2
1 55
231 0
end_mutex_group
begin_mutex_group
bw
2
1 55
233 0
end_mutex_group
begin_mutex_group
bw
2
1 55
235 0
end_mutex_group
begin_mutex_group
bw
2
1 55
237 0
end_mutex_group
begin_mutex_group
bw
2
1 55
239 0
end_mutex_group
begin_mutex_group
bw
2
1 55
241 0
end_mutex_group
begin_mutex_group
bw
2
1 55
243 0
end_mutex_group
begin_mutex_group
bw
2
1 55
245 0
end_mutex_group
begin_mutex_group
bw
2
1 55
247 0
end_mutex_group
begin_mutex_group
bw
2
1 55
249 0
end_mutex_group
begin_mutex_group
bw
2
1 55
251 0
end_mutex_group
begin_mutex_group
bw
2
1 55
253 0
end_mutex_group
begin_mutex_group
bw
2
1 55
255 0
end_mutex_group
begin_mutex_group
bw
2
1 55
257 0
end_mutex_group
begin_mutex_group
bw
2
1 55
259 0
end_mutex_group
begin_mutex_group
bw
2
1 56
3 0
end_mutex_group
begin_mutex_group
bw
2
1 56
5 0
end_mutex_group
begin_mutex_group
bw
2
1 56
7 0
end_mutex_group
begin_mutex_group
bw
2
1 56
9 0
end_mutex_group
begin_mutex_group
bw
2
1 56
11 0
end_mutex_group
begin_mutex_group
bw
2
1 56
13 0
end_mutex_group
begin_mutex_group
bw
2
1 56
15 0
end_mutex_group
begin_mutex_group
bw
2
1 56
17 0
end_mutex_group
begin_mutex_group
bw
2
1 56
19 0
end_mutex_group
begin_mutex_group
bw
2
1 56
21 0
end_mutex_group
begin_mutex_group
bw
2
1 56
23 0
end_mutex_group
begin_mutex_group
bw
2
1 56
25 0
end_mutex_group
begin_mutex_group
bw
2
1 56
27 0
end_mutex_group
begin_mutex_group
bw
2
1 56
29 0
end_mutex_group
begin_mutex_group
bw
2
1 56
31 0
end_mutex_group
begin_mutex_group
bw
2
1 56
33 0
end_mutex_group
begin_mutex_group
bw
2
1 56
35 0
end_mutex_group
begin_mutex_group
bw
2
1 56
37 0
end_mutex_group
begin_mutex_group
bw
2
1 56
39 0
end_mutex_group
begin_mutex_group
bw
2
1 56
41 0
end_mutex_group
begin_mutex_group
bw
2
1 56
43 0
end_mutex_group
begin_mutex_group
bw
2
1 56
45 0
end_mutex_group
begin_mutex_group
bw
2
1 56
47 0
end_mutex_group
begin_mutex_group
bw
2
1 56
49 0
end_mutex_group
begin_mutex_group
bw
2
1 56
51 0
end_mutex_group
begin_mutex_group
bw
2
1 56
53 0
end_mutex_group
begin_mutex_group
bw
2
1 56
55 0
end_mutex_group
begin_mutex_group
bw
2
1 56
57 0
end_mutex_group
begin_mutex_group
bw
2
1 56
59 0
end_mutex_group
begin_mutex_group
bw
2
1 56
61 0
end_mutex_group
begin_mutex_group
bw
2
1 56
63 0
end_mutex_group
begin_mutex_group
bw
2
1 56
65 0
end_mutex_group
begin_mutex_group
bw
2
1 56
67 0
end_mutex_group
begin_mutex_group
bw
2
1 56
69 0
end_mutex_group
begin_mutex_group
bw
2
1 56
71 0
end_mutex_group
begin_mutex_group
bw
2
1 56
73 0
end_mutex_group
begin_mutex_group
bw
2
1 56
75 0
end_mutex_group
begin_mutex_group
bw
2
1 56
77 0
end_mutex_group
begin_mutex_group
bw
2
1 56
79 0
end_mutex_group
begin_mutex_group
bw
2
1 56
81 0
end_mutex_group
begin_mutex_group
bw
2
1 56
83 0
end_mutex_group
begin_mutex_group
bw
2
1 56
85 0
end_mutex_group
begin_mutex_group
bw
2
1 56
87 0
end_mutex_group
begin_mutex_group
bw
2
1 56
89 0
end_mutex_group
begin_mutex_group
bw
2
1 56
91 0
end_mutex_group
begin_mutex_group
bw
2
1 56
93 0
end_mutex_group
begin_mutex_group
bw
2
1 56
95 0
end_mutex_group
begin_mutex_group
bw
2
1 56
97 0
end_mutex_group
begin_mutex_group
bw
2
1 56
99 0
end_mutex_group
begin_mutex_group
bw
2
1 56
101 0
end_mutex_group
begin_mutex_group
bw
2
1 56
103 0
end_mutex_group
begin_mutex_group
bw
2
1 56
105 0
end_mutex_group
begin_mutex_group
bw
2
1 56
107 0
end_mutex_group
begin_mutex_group
bw
2
1 56
109 0
end_mutex_group
begin_mutex_group
bw
2
1 56
111 0
end_mutex_group
begin_mutex_group
bw
2
1 56
113 0
end_mutex_group
begin_mutex_group
bw
2
1 56
115 0
end_mutex_group
begin_mutex_group
bw
2
1 56
117 0
end_mutex_group
begin_mutex_group
bw
2
1 56
119 0
end_mutex_group
begin_mutex_group
bw
2
1 56
121 0
end_mutex_group
begin_mutex_group
bw
2
1 56
123 0
end_mutex_group
begin_mutex_group
bw
2
1 56
125 0
end_mutex_group
begin_mutex_group
bw
2
1 56
127 0
end_mutex_group
begin_mutex_group
bw
2
1 56
129 0
end_mutex_group
begin_mutex_group
bw
2
1 56
131 0
end_mutex_group
begin_mutex_group
bw
2
1 56
133 0
end_mutex_group
begin_mutex_group
bw
2
1 56
135 0
end_mutex_group
begin_mutex_group
bw
2
1 56
137 0
end_mutex_group
begin_mutex_group
bw
2
1 56
139 0
end_mutex_group
begin_mutex_group
bw
2
1 56
141 0
end_mutex_group
begin_mutex_group
bw
2
1 56
143 0
end_mutex_group
begin_mutex_group
bw
2
1 56
145 0
end_mutex_group
begin_mutex_group
bw
2
1 56
147 0
end_mutex_group
begin_mutex_group
bw
2
1 56
149 0
end_mutex_group
begin_mutex_group
bw
2
1 56
151 0
end_mutex_group
begin_mutex_group
bw
2
1 56
153 0
end_mutex_group
begin_mutex_group
bw
2
1 56
155 0
end_mutex_group
begin_mutex_group
bw
2
1 56
157 0
end_mutex_group
begin_mutex_group
bw
2
1 56
159 0
end_mutex_group
begin_mutex_group
bw
2
1 56
161 0
end_mutex_group
begin_mutex_group
bw
2
1 56
163 0
end_mutex_group
begin_mutex_group
bw
2
1 56
165 0
end_mutex_group
begin_mutex_group
bw
2
1 56
167 0
end_mutex_group
begin_mutex_group
bw
2
1 56
169 0
end_mutex_group
begin_mutex_group
bw
2
1 56
171 0
end_mutex_group
begin_mutex_group
bw
2
1 56
173 0
end_mutex_group
begin_mutex_group
bw
2
1 56
175 0
end_mutex_group
begin_mutex_group
bw
2
1 56
177 0
end_mutex_group
begin_mutex_group
bw
2
1 56
179 0
end_mutex_group
begin_mutex_group
bw
2
1 56
181 0
end_mutex_group
begin_mutex_group
bw
2
1 56
183 0
end_mutex_group
begin_mutex_group
bw
2
1 56
185 0
end_mutex_group
begin_mutex_group
bw
2
1 56
187 0
end_mutex_group
begin_mutex_group
bw
2
1 56
189 0
end_mutex_group
begin_mutex_group
bw
2
1 56
191 0
end_mutex_group
begin_mutex_group
bw
2
1 56
193 0
end_mutex_group
begin_mutex_group
bw
2
1 56
195 0
end_mutex_group
begin_mutex_group
bw
2
1 56
197 0
end_mutex_group
begin_mutex_group
bw
2
1 56
199 0
end_mutex_group
begin_mutex_group
bw
2
1 56
201 0
end_mutex_group
begin_mutex_group
bw
2
1 56
203 0
end_mutex_group
begin_mutex_group
bw
2
1 56
205 0
end_mutex_group
begin_mutex_group
bw
2
1 56
207 0
end_mutex_group
begin_mutex_group
bw
2
1 56
209 0
end_mutex_group
begin_mutex_group
bw
2
1 56
211 0
end_mutex_group
begin_mutex_group
bw
2
1 56
213 0
end_mutex_group
begin_mutex_group
bw
2
1 56
215 0
end_mutex_group
begin_mutex_group
bw
2
1 56
217 0
end_mutex_group
begin_mutex_group
bw
2
1 56
219 0
end_mutex_group
begin_mutex_group
bw
2
1 56
221 0
end_mutex_group
begin_mutex_group
bw
2
1 56
223 0
end_mutex_group
begin_mutex_group
bw
2
1 56
225 0
end_mutex_group
begin_mutex_group
bw
2
1 56
227 0
end_mutex_group
begin_mutex_group
bw
2
1 56
229 0
end_mutex_group
begin_mutex_group
bw
2
1 56
231 0
end_mutex_group
begin_mutex_group
bw
2
1 56
233 0
end_mutex_group
begin_mutex_group
bw
2
1 56
235 0
end_mutex_group
begin_mutex_group
bw
2
1 56
237 0
end_mutex_group
begin_mutex_group
bw
2
1 56
239 0
end_mutex_group
begin_mutex_group
bw
2
1 56
241 0
end_mutex_group
begin_mutex_group
bw
2
1 56
243 0
end_mutex_group
begin_mutex_group
bw
2
1 56
245 0
end_mutex_group
begin_mutex_group
bw
2
1 56
247 0
end_mutex_group
begin_mutex_group
bw
2
1 56
249 0
end_mutex_group
begin_mutex_group
bw
2
1 56
251 0
end_mutex_group
begin_mutex_group
bw
2
1 56
253 0
end_mutex_group
begin_mutex_group
bw
2
1 56
255 0
end_mutex_group
begin_mutex_group
bw
2
1 56
257 0
end_mutex_group
begin_mutex_group
bw
2
1 56
259 0
end_mutex_group
begin_mutex_group
bw
2
1 57
3 0
end_mutex_group
begin_mutex_group
bw
2
1 57
5 0
end_mutex_group
begin_mutex_group
bw
2
1 57
7 0
end_mutex_group
begin_mutex_group
bw
2
1 57
9 0
end_mutex_group
begin_mutex_group
bw
2
1 57
11 0
end_mutex_group
begin_mutex_group
bw
2
1 57
13 0
end_mutex_group
begin_mutex_group
bw
2
1 57
15 0
end_mutex_group
begin_mutex_group
bw
2
1 57
17 0
end_mutex_group
begin_mutex_group
bw
2
1 57
19 0
end_mutex_group
begin_mutex_group
bw
2
1 57
21 0
end_mutex_group
begin_mutex_group
bw
2
1 57
23 0
end_mutex_group
begin_mutex_group
bw
2
1 57
25 0
end_mutex_group
begin_mutex_group
bw
2
1 57
27 0
end_mutex_group
begin_mutex_group
bw
2
1 57
29 0
end_mutex_group
begin_mutex_group
bw
2
1 57
31 0
end_mutex_group
begin_mutex_group
bw
2
1 57
33 0
end_mutex_group
begin_mutex_group
bw
2
1 57
35 0
end_mutex_group
begin_mutex_group
bw
2
1 57
37 0
end_mutex_group
begin_mutex_group
bw
2
1 57
39 0
end_mutex_group
begin_mutex_group
bw
2
1 57
41 0
end_mutex_group
begin_mutex_group
bw
2
1 57
43 0
end_mutex_group
begin_mutex_group
bw
2
1 57
45 0
end_mutex_group
begin_mutex_group
bw
2
1 57
47 0
end_mutex_group
begin_mutex_group
bw
2
1 57
49 0
end_mutex_group
begin_mutex_group
bw
2
1 57
51 0
end_mutex_group
begin_mutex_group
bw
2
1 57
53 0
end_mutex_group
begin_mutex_group
bw
2
1 57
55 0
end_mutex_group
begin_mutex_group
bw
2
1 57
57 0
end_mutex_group
begin_mutex_group
bw
2
1 57
59 0
end_mutex_group
begin_mutex_group
bw
2
1 57
61 0
end_mutex_group
begin_mutex_group
bw
2
1 57
63 0
end_mutex_group
begin_mutex_group
bw
2
1 57
65 0
end_mutex_group
begin_mutex_group
bw
2
1 57
67 0
end_mutex_group
begin_mutex_group
bw
2
1 57
69 0
end_mutex_group
begin_mutex_group
bw
2
1 57
71 0
end_mutex_group
begin_mutex_group
bw
2
1 57
73 0
end_mutex_group
begin_mutex_group
bw
2
1 57
75 0
end_mutex_group
begin_mutex_group
bw
2
1 57
77 0
end_mutex_group
begin_mutex_group
bw
2
1 57
79 0
end_mutex_group
begin_mutex_group
bw
2
1 57
81 0
end_mutex_group
begin_mutex_group
bw
2
1 57
83 0
end_mutex_group
begin_mutex_group
bw
2
1 57
85 0
end_mutex_group
begin_mutex_group
bw
2
1 57
87 0
end_mutex_group
begin_mutex_group
bw
2
1 57
89 0
end_mutex_group
begin_mutex_group
bw
2
1 57
91 0
end_mutex_group
begin_mutex_group
bw
2
1 57
93 0
end_mutex_group
begin_mutex_group
bw
2
1 57
95 0
end_mutex_group
begin_mutex_group
bw
2
1 57
97 0
end_mutex_group
begin_mutex_group
bw
2
1 57
99 0
end_mutex_group
begin_mutex_group
bw
2
1 57
101 0
end_mutex_group
begin_mutex_group
bw
2
1 57
103 0
end_mutex_group
begin_mutex_group
bw
2
1 57
105 0
end_mutex_group
begin_mutex_group
bw
2
1 57
107 0
end_mutex_group
begin_mutex_group
bw
2
1 57
109 0
end_mutex_group
begin_mutex_group
bw
2
1 57
111 0
end_mutex_group
begin_mutex_group
bw
2
1 57
113 0
end_mutex_group
begin_mutex_group
bw
2
1 57
115 0
end_mutex_group
begin_mutex_group
bw
2
1 57
117 0
end_mutex_group
begin_mutex_group
bw
2
1 57
119 0
end_mutex_group
begin_mutex_group
bw
2
1 57
121 0
end_mutex_group
begin_mutex_group
bw
2
1 57
123 0
end_mutex_group
begin_mutex_group
bw
2
1 57
125 0
end_mutex_group
begin_mutex_group
bw
2
1 57
127 0
end_mutex_group
begin_mutex_group
bw
2
1 57
129 0
end_mutex_group
begin_mutex_group
bw
2
1 57
131 0
end_mutex_group
begin_mutex_group
bw
2
1 57
133 0
end_mutex_group
begin_mutex_group
bw
2
1 57
135 0
end_mutex_group
begin_mutex_group
bw
2
1 57
137 0
end_mutex_group
begin_mutex_group
bw
2
1 57
139 0
end_mutex_group
begin_mutex_group
bw
2
1 57
141 0
end_mutex_group
begin_mutex_group
bw
2
1 57
143 0
end_mutex_group
begin_mutex_group
bw
2
1 57
145 0
end_mutex_group
begin_mutex_group
bw
2
1 57
147 0
end_mutex_group
begin_mutex_group
bw
2
1 57
149 0
end_mutex_group
begin_mutex_group
bw
2
1 57
151 0
end_mutex_group
begin_mutex_group
bw
2
1 57
153 0
end_mutex_group
begin_mutex_group
bw
2
1 57
155 0
end_mutex_group
begin_mutex_group
bw
2
1 57
157 0
end_mutex_group
begin_mutex_group
bw
2
1 57
159 0
end_mutex_group
begin_mutex_group
bw
2
1 57
161 0
end_mutex_group
begin_mutex_group
bw
2
1 57
163 0
end_mutex_group
begin_mutex_group
bw
2
1 57
165 0
end_mutex_group
begin_mutex_group
bw
2
1 57
167 0
end_mutex_group
begin_mutex_group
bw
2
1 57
169 0
end_mutex_group
begin_mutex_group
bw
2
1 57
171 0
end_mutex_group
begin_mutex_group
bw
2
1 57
173 0
end_mutex_group
begin_mutex_group
bw
2
1 57
175 0
end_mutex_group
begin_mutex_group
bw
2
1 57
177 0
end_mutex_group
begin_mutex_group
bw
2
1 57
179 0
end_mutex_group
begin_mutex_group
bw
2
1 57
181 0
end_mutex_group
begin_mutex_group
bw
2
1 57
183 0
end_mutex_group
begin_mutex_group
bw
2
1 57
185 0
end_mutex_group
begin_mutex_group
bw
2
1 57
187 0
end_mutex_group
begin_mutex_group
bw
2
1 57
189 0
end_mutex_group
begin_mutex_group
bw
2
1 57
191 0
end_mutex_group
begin_mutex_group
bw
2
1 57
193 0
end_mutex_group
begin_mutex_group
bw
2
1 57
195 0
end_mutex_group
begin_mutex_group
bw
2
1 57
197 0
end_mutex_group
begin_mutex_group
bw
2
1 57
199 0
end_mutex_group
begin_mutex_group
bw
2
1 57
201 0
end_mutex_group
begin_mutex_group
bw
2
1 57
203 0
end_mutex_group
begin_mutex_group
bw
2
1 57
205 0
end_mutex_group
begin_mutex_group
bw
2
1 57
207 0
end_mutex_group
begin_mutex_group
bw
2
1 57
209 0
end_mutex_group
begin_mutex_group
bw
2
1 57
211 0
end_mutex_group
begin_mutex_group
bw
2
1 57
213 0
end_mutex_group
begin_mutex_group
bw
2
1 57
215 0
end_mutex_group
begin_mutex_group
bw
2
1 57
217 0
end_mutex_group
begin_mutex_group
bw
2
1 57
219 0
end_mutex_group
begin_mutex_group
bw
2
1 57
221 0
end_mutex_group
begin_mutex_group
bw
2
1 57
223 0
end_mutex_group
begin_mutex_group
bw
2
1 57
225 0
end_mutex_group
begin_mutex_group
bw
2
1 57
227 0
end_mutex_group
begin_mutex_group
bw
2
1 57
229 0
end_mutex_group
begin_mutex_group
bw
2
1 57
231 0
end_mutex_group
begin_mutex_group
bw
2
1 57
233 0
end_mutex_group
begin_mutex_group
bw
2
1 57
235 0
end_mutex_group
begin_mutex_group
bw
2
1 57
237 0
end_mutex_group
begin_mutex_group
bw
2
1 57
239 0
end_mutex_group
begin_mutex_group
bw
2
1 57
241 0
end_mutex_group
begin_mutex_group
bw
2
1 57
243 0
end_mutex_group
begin_mutex_group
bw
2
1 57
245 0
end_mutex_group
begin_mutex_group
bw
2
1 57
247 0
end_mutex_group
begin_mutex_group
bw
2
1 57
249 0
end_mutex_group
begin_mutex_group
bw
2
1 57
251 0
end_mutex_group
begin_mutex_group
bw
2
1 57
253 0
end_mutex_group
begin_mutex_group
bw
2
1 57
255 0
end_mutex_group
begin_mutex_group
bw
2
1 57
257 0
end_mutex_group
begin_mutex_group
bw
2
1 57
259 0
end_mutex_group
begin_mutex_group
bw
2
1 58
3 0
end_mutex_group
begin_mutex_group
bw
2
1 58
5 0
end_mutex_group
begin_mutex_group
bw
2
1 58
7 0
end_mutex_group
begin_mutex_group
bw
2
1 58
9 0
end_mutex_group
begin_mutex_group
bw
2
1 58
11 0
end_mutex_group
begin_mutex_group
bw
2
1 58
13 0
end_mutex_group
begin_mutex_group
bw
2
1 58
15 0
end_mutex_group
begin_mutex_group
bw
2
1 58
17 0
end_mutex_group
begin_mutex_group
bw
2
1 58
19 0
end_mutex_group
begin_mutex_group
bw
2
1 58
21 0
end_mutex_group
begin_mutex_group
bw
2
1 58
23 0
end_mutex_group
begin_mutex_group
bw
2
1 58
25 0
end_mutex_group
begin_mutex_group
bw
2
1 58
27 0
end_mutex_group
begin_mutex_group
bw
2
1 58
29 0
end_mutex_group
begin_mutex_group
bw
2
1 58
31 0
end_mutex_group
begin_mutex_group
bw
2
1 58
33 0
end_mutex_group
begin_mutex_group
bw
2
1 58
35 0
end_mutex_group
begin_mutex_group
bw
2
1 58
37 0
end_mutex_group
begin_mutex_group
bw
2
1 58
39 0
end_mutex_group
begin_mutex_group
bw
2
1 58
41 0
end_mutex_group
begin_mutex_group
bw
2
1 58
43 0
end_mutex_group
begin_mutex_group
bw
2
1 58
45 0
end_mutex_group
begin_mutex_group
bw
2
1 58
47 0
end_mutex_group
begin_mutex_group
bw
2
1 58
49 0
end_mutex_group
begin_mutex_group
bw
2
1 58
51 0
end_mutex_group
begin_mutex_group
bw
2
1 58
53 0
end_mutex_group
begin_mutex_group
bw
2
1 58
55 0
end_mutex_group
begin_mutex_group
bw
2
1 58
57 0
end_mutex_group
begin_mutex_group
bw
2
1 58
59 0
end_mutex_group
begin_mutex_group
bw
2
1 58
61 0
end_mutex_group
begin_mutex_group
bw
2
1 58
63 0
end_mutex_group
begin_mutex_group
bw
2
1 58
65 0
end_mutex_group
begin_mutex_group
bw
2
1 58
67 0
end_mutex_group
begin_mutex_group
bw
2
1 58
69 0
end_mutex_group
begin_mutex_group
bw
2
1 58
71 0
end_mutex_group
begin_mutex_group
bw
2
1 58
73 0
end_mutex_group
begin_mutex_group
bw
2
1 58
75 0
end_mutex_group
begin_mutex_group
bw
2
1 58
77 0
end_mutex_group
begin_mutex_group
bw
2
1 58
79 0
end_mutex_group
begin_mutex_group
bw
2
1 58
81 0
end_mutex_group
begin_mutex_group
bw
2
1 58
83 0
end_mutex_group
begin_mutex_group
bw
2
1 58
85 0
end_mutex_group
begin_mutex_group
bw
2
1 58
87 0
end_mutex_group
begin_mutex_group
bw
2
1 58
89 0
end_mutex_group
begin_mutex_group
bw
2
1 58
91 0
end_mutex_group
begin_mutex_group
bw
2
1 58
93 0
end_mutex_group
begin_mutex_group
bw
2
1 58
95 0
end_mutex_group
begin_mutex_group
bw
2
1 58
97 0
end_mutex_group
begin_mutex_group
bw
2
1 58
99 0
end_mutex_group
begin_mutex_group
bw
2
1 58
101 0
end_mutex_group
begin_mutex_group
bw
2
1 58
103 0
end_mutex_group
begin_mutex_group
bw
2
1 58
105 0
end_mutex_group
begin_mutex_group
bw
2
1 58
107 0
end_mutex_group
begin_mutex_group
bw
2
1 58
109 0
end_mutex_group
begin_mutex_group
bw
2
1 58
111 0
end_mutex_group
begin_mutex_group
bw
2
1 58
113 0
end_mutex_group
begin_mutex_group
bw
2
1 58
115 0
end_mutex_group
begin_mutex_group
bw
2
1 58
117 0
end_mutex_group
begin_mutex_group
bw
2
1 58
119 0
end_mutex_group
begin_mutex_group
bw
2
1 58
121 0
end_mutex_group
begin_mutex_group
bw
2
1 58
123 0
end_mutex_group
begin_mutex_group
bw
2
1 58
125 0
end_mutex_group
begin_mutex_group
bw
2
1 58
127 0
end_mutex_group
begin_mutex_group
bw
2
1 58
129 0
end_mutex_group
begin_mutex_group
bw
2
1 58
131 0
end_mutex_group
begin_mutex_group
bw
2
1 58
133 0
end_mutex_group
begin_mutex_group
bw
2
1 58
135 0
end_mutex_group
begin_mutex_group
bw
2
1 58
137 0
end_mutex_group
begin_mutex_group
bw
2
1 58
139 0
end_mutex_group
begin_mutex_group
bw
2
1 58
141 0
end_mutex_group
begin_mutex_group
bw
2
1 58
143 0
end_mutex_group
begin_mutex_group
bw
2
1 58
145 0
end_mutex_group
begin_mutex_group
bw
2
1 58
147 0
end_mutex_group
begin_mutex_group
bw
2
1 58
149 0
end_mutex_group
begin_mutex_group
bw
2
1 58
151 0
end_mutex_group
begin_mutex_group
bw
2
1 58
153 0
end_mutex_group
begin_mutex_group
bw
2
1 58
155 0
end_mutex_group
begin_mutex_group
bw
2
1 58
157 0
end_mutex_group
begin_mutex_group
bw
2
1 58
159 0
end_mutex_group
begin_mutex_group
bw
2
1 58
161 0
end_mutex_group
begin_mutex_group
bw
2
1 58
163 0
end_mutex_group
begin_mutex_group
bw
2
1 58
165 0
end_mutex_group
begin_mutex_group
bw
2
1 58
167 0
end_mutex_group
begin_mutex_group
bw
2
1 58
169 0
end_mutex_group
begin_mutex_group
bw
2
1 58
171 0
end_mutex_group
begin_mutex_group
bw
2
1 58
173 0
end_mutex_group
begin_mutex_group
bw
2
1 58
175 0
end_mutex_group
begin_mutex_group
bw
2
1 58
177 0
end_mutex_group
begin_mutex_group
bw
2
1 58
179 0
end_mutex_group
begin_mutex_group
bw
2
1 58
181 0
end_mutex_group
begin_mutex_group
bw
2
1 58
183 0
end_mutex_group
begin_mutex_group
bw
2
1 58
185 0
end_mutex_group
begin_mutex_group
bw
2
1 58
187 0
end_mutex_group
begin_mutex_group
bw
2
1 58
189 0
end_mutex_group
begin_mutex_group
bw
2
1 58
191 0
end_mutex_group
begin_mutex_group
bw
2
1 58
193 0
end_mutex_group
begin_mutex_group
bw
2
1 58
195 0
end_mutex_group
begin_mutex_group
bw
2
1 58
197 0
end_mutex_group
begin_mutex_group
bw
2
1 58
199 0
end_mutex_group
begin_mutex_group
bw
2
1 58
201 0
end_mutex_group
begin_mutex_group
bw
2
1 58
203 0
end_mutex_group
begin_mutex_group
bw
2
1 58
205 0
end_mutex_group
begin_mutex_group
bw
2
1 58
207 0
end_mutex_group
begin_mutex_group
bw
2
1 58
209 0
end_mutex_group
begin_mutex_group
bw
2
1 58
211 0
end_mutex_group
begin_mutex_group
bw
2
1 58
213 0
end_mutex_group
begin_mutex_group
bw
2
1 58
215 0
end_mutex_group
begin_mutex_group
bw
2
1 58
217 0
end_mutex_group
begin_mutex_group
bw
2
1 58
219 0
end_mutex_group
begin_mutex_group
bw
2
1 58
221 0
end_mutex_group
begin_mutex_group
bw
2
1 58
223 0
end_mutex_group
begin_mutex_group
bw
2
1 58
225 0
end_mutex_group
begin_mutex_group
bw
2
1 58
227 0
end_mutex_group
begin_mutex_group
bw
2
1 58
229 0
end_mutex_group
begin_mutex_group
bw
2
1 58
231 0
end_mutex_group
begin_mutex_group
bw
2
1 58
233 0
end_mutex_group
begin_mutex_group
bw
2
1 58
235 0
end_mutex_group
begin_mutex_group
bw
2
1 58
237 0
end_mutex_group
begin_mutex_group
bw
2
1 58
239 0
end_mutex_group
begin_mutex_group
bw
2
1 58
241 0
end_mutex_group
begin_mutex_group
bw
2
1 58
243 0
end_mutex_group
begin_mutex_group
bw
2
1 58
245 0
end_mutex_group
begin_mutex_group
bw
2
1 58
247 0
end_mutex_group
begin_mutex_group
bw
2
1 58
249 0
end_mutex_group
begin_mutex_group
bw
2
1 58
251 0
end_mutex_group
begin_mutex_group
bw
2
1 58
253 0
end_mutex_group
begin_mutex_group
bw
2
1 58
255 0
end_mutex_group
begin_mutex_group
bw
2
1 58
257 0
end_mutex_group
begin_mutex_group
bw
2
1 58
259 0
end_mutex_group
begin_mutex_group
bw
2
1 59
3 0
end_mutex_group
begin_mutex_group
bw
2
1 59
5 0
end_mutex_group
begin_mutex_group
bw
2
1 59
7 0
end_mutex_group
begin_mutex_group
bw
2
1 59
9 0
end_mutex_group
begin_mutex_group
bw
2
1 59
11 0
end_mutex_group
begin_mutex_group
bw
2
1 59
13 0
end_mutex_group
begin_mutex_group
bw
2
1 59
15 0
end_mutex_group
begin_mutex_group
bw
2
1 59
17 0
end_mutex_group
begin_mutex_group
bw
2
1 59
19 0
end_mutex_group
begin_mutex_group
bw
2
1 59
21 0
end_mutex_group
begin_mutex_group
bw
2
1 59
23 0
end_mutex_group
begin_mutex_group
bw
2
1 59
25 0
end_mutex_group
begin_mutex_group
bw
2
1 59
27 0
end_mutex_group
begin_mutex_group
bw
2
1 59
29 0
end_mutex_group
begin_mutex_group
bw
2
1 59
31 0
end_mutex_group
begin_mutex_group
bw
2
1 59
33 0
end_mutex_group
begin_mutex_group
bw
2
1 59
35 0
end_mutex_group
begin_mutex_group
bw
2
1 59
37 0
end_mutex_group
begin_mutex_group
bw
2
1 59
39 0
end_mutex_group
begin_mutex_group
bw
2
1 59
41 0
end_mutex_group
begin_mutex_group
bw
2
1 59
43 0
end_mutex_group
begin_mutex_group
bw
2
1 59
45 0
end_mutex_group
begin_mutex_group
bw
2
1 59
47 0
end_mutex_group
begin_mutex_group
bw
2
1 59
49 0
end_mutex_group
begin_mutex_group
bw
2
1 59
51 0
end_mutex_group
begin_mutex_group
bw
2
1 59
53 0
end_mutex_group
begin_mutex_group
bw
2
1 59
55 0
end_mutex_group
begin_mutex_group
bw
2
1 59
57 0
end_mutex_group
begin_mutex_group
bw
2
1 59
59 0
end_mutex_group
begin_mutex_group
bw
2
1 59
61 0
end_mutex_group
begin_mutex_group
bw
2
1 59
63 0
end_mutex_group
begin_mutex_group
bw
2
1 59
65 0
end_mutex_group
begin_mutex_group
bw
2
1 59
67 0
end_mutex_group
begin_mutex_group
bw
2
1 59
69 0
end_mutex_group
begin_mutex_group
bw
2
1 59
71 0
end_mutex_group
begin_mutex_group
bw
2
1 59
73 0
end_mutex_group
begin_mutex_group
bw
2
1 59
75 0
end_mutex_group
begin_mutex_group
bw
2
1 59
77 0
end_mutex_group
begin_mutex_group
bw
2
1 59
79 0
end_mutex_group
begin_mutex_group
bw
2
1 59
81 0
end_mutex_group
begin_mutex_group
bw
2
1 59
83 0
end_mutex_group
begin_mutex_group
bw
2
1 59
85 0
end_mutex_group
begin_mutex_group
bw
2
1 59
87 0
end_mutex_group
begin_mutex_group
bw
2
1 59
89 0
end_mutex_group
begin_mutex_group
bw
2
1 59
91 0
end_mutex_group
begin_mutex_group
bw
2
1 59
93 0
end_mutex_group
begin_mutex_group
bw
2
1 59
95 0
end_mutex_group
begin_mutex_group
bw
2
1 59
97 0
end_mutex_group
begin_mutex_group
bw
2
1 59
99 0
end_mutex_group
begin_mutex_group
bw
2
1 59
101 0
end_mutex_group
begin_mutex_group
bw
2
1 59
103 0
end_mutex_group
begin_mutex_group
bw
2
1 59
105 0
end_mutex_group
begin_mutex_group
bw
2
1 59
107 0
end_mutex_group
begin_mutex_group
bw
2
1 59
109 0
end_mutex_group
begin_mutex_group
bw
2
1 59
111 0
end_mutex_group
begin_mutex_group
bw
2
1 59
113 0
end_mutex_group
begin_mutex_group
bw
2
1 59
115 0
end_mutex_group
begin_mutex_group
bw
2
1 59
117 0
end_mutex_group
begin_mutex_group
bw
2
1 59
119 0
end_mutex_group
begin_mutex_group
bw
2
1 59
121 0
end_mutex_group
begin_mutex_group
bw
2
1 59
123 0
end_mutex_group
begin_mutex_group
bw
2
1 59
125 0
end_mutex_group
begin_mutex_group
bw
2
1 59
127 0
end_mutex_group
begin_mutex_group
bw
2
1 59
129 0
end_mutex_group
begin_mutex_group
bw
2
1 59
131 0
end_mutex_group
begin_mutex_group
bw
2
1 59
133 0
end_mutex_group
begin_mutex_group
bw
2
1 59
135 0
end_mutex_group
begin_mutex_group
bw
2
1 59
137 0
end_mutex_group
begin_mutex_group
bw
2
1 59
139 0
end_mutex_group
begin_mutex_group
bw
2
1 59
141 0
end_mutex_group
begin_mutex_group
bw
2
1 59
143 0
end_mutex_group
begin_mutex_group
bw
2
1 59
145 0
end_mutex_group
begin_mutex_group
bw
2
1 59
147 0
end_mutex_group
begin_mutex_group
bw
2
1 59
149 0
end_mutex_group
begin_mutex_group
bw
2
1 59
151 0
end_mutex_group
begin_mutex_group
bw
2
1 59
153 0
end_mutex_group
begin_mutex_group
bw
2
1 59
155 0
end_mutex_group
begin_mutex_group
bw
2
1 59
157 0
end_mutex_group
begin_mutex_group
bw
2
1 59
159 0
end_mutex_group
begin_mutex_group
bw
2
1 59
161 0
end_mutex_group
begin_mutex_group
bw
2
1 59
163 0
end_mutex_group
begin_mutex_group
bw
2
1 59
165 0
end_mutex_group
begin_mutex_group
bw
2
1 59
167 0
end_mutex_group
begin_mutex_group
bw
2
1 59
169 0
end_mutex_group
begin_mutex_group
bw
2
1 59
171 0
end_mutex_group
begin_mutex_group
bw
2
1 59
173 0
end_mutex_group
begin_mutex_group
bw
2
1 59
175 0
end_mutex_group
begin_mutex_group
bw
2
1 59
177 0
end_mutex_group
begin_mutex_group
bw
2
1 59
179 0
end_mutex_group
begin_mutex_group
bw
2
1 59
181 0
end_mutex_group
begin_mutex_group
bw
2
1 59
183 0
end_mutex_group
begin_mutex_group
bw
2
1 59
185 0
end_mutex_group
begin_mutex_group
bw
2
1 59
187 0
end_mutex_group
begin_mutex_group
bw
2
1 59
189 0
end_mutex_group
begin_mutex_group
bw
2
1 59
191 0
end_mutex_group
begin_mutex_group
bw
2
1 59
193 0
end_mutex_group
begin_mutex_group
bw
2
1 59
195 0
end_mutex_group
begin_mutex_group
bw
2
1 59
197 0
end_mutex_group
begin_mutex_group
bw
2
1 59
199 0
end_mutex_group
begin_mutex_group
bw
2
1 59
201 0
end_mutex_group
begin_mutex_group
bw
2
1 59
203 0
end_mutex_group
begin_mutex_group
bw
2
1 59
205 0
end_mutex_group
begin_mutex_group
bw
2
1 59
207 0
end_mutex_group
begin_mutex_group
bw
2
1 59
209 0
end_mutex_group
begin_mutex_group
bw
2
1 59
211 0
end_mutex_group
begin_mutex_group
bw
2
1 59
213 0
end_mutex_group
begin_mutex_group
bw
2
1 59
215 0
end_mutex_group
begin_mutex_group
bw
2
1 59
217 0
end_mutex_group
begin_mutex_group
bw
2
1 59
219 0
end_mutex_group
begin_mutex_group
bw
2
1 59
221 0
end_mutex_group
begin_mutex_group
bw
2
1 59
223 0
end_mutex_group
begin_mutex_group
bw
2
1 59
225 0
end_mutex_group
begin_mutex_group
bw
2
1 59
227 0
end_mutex_group
begin_mutex_group
bw
2
1 59
229 0
end_mutex_group
begin_mutex_group
bw
2
1 59
231 0
end_mutex_group
begin_mutex_group
bw
2
1 59
233 0
end_mutex_group
begin_mutex_group
bw
2
1 59
235 0
end_mutex_group
begin_mutex_group
bw
2
1 59
237 0
end_mutex_group
begin_mutex_group
bw
2
1 59
239 0
end_mutex_group
begin_mutex_group
bw
2
1 59
241 0
end_mutex_group
begin_mutex_group
bw
2
1 59
243 0
end_mutex_group
begin_mutex_group
bw
2
1 59
245 0
end_mutex_group
begin_mutex_group
bw
2
1 59
247 0
end_mutex_group
begin_mutex_group
bw
2
1 59
249 0
end_mutex_group
begin_mutex_group
bw
2
1 59
251 0
end_mutex_group
begin_mutex_group
bw
2
1 59
253 0
end_mutex_group
begin_mutex_group
bw
2
1 59
255 0
end_mutex_group
begin_mutex_group
bw
2
1 59
257 0
end_mutex_group
begin_mutex_group
bw
2
1 59
259 0
end_mutex_group
begin_mutex_group
bw
2
1 60
3 0
end_mutex_group
begin_mutex_group
bw
2
1 60
5 0
end_mutex_group
begin_mutex_group
bw
2
1 60
7 0
end_mutex_group
begin_mutex_group
bw
2
1 60
9 0
end_mutex_group
begin_mutex_group
bw
2
1 60
11 0
end_mutex_group
begin_mutex_group
bw
2
1 60
13 0
end_mutex_group
begin_mutex_group
bw
2
1 60
15 0
end_mutex_group
begin_mutex_group
bw
2
1 60
17 0
end_mutex_group
begin_mutex_group
bw
2
1 60
19 0
end_mutex_group
begin_mutex_group
bw
2
1 60
21 0
end_mutex_group
begin_mutex_group
bw
2
1 60
23 0
end_mutex_group
begin_mutex_group
bw
2
1 60
25 0
end_mutex_group
begin_mutex_group
bw
2
1 60
27 0
end_mutex_group
begin_mutex_group
bw
2
1 60
29 0
end_mutex_group
begin_mutex_group
bw
2
1 60
31 0
end_mutex_group
begin_mutex_group
bw
2
1 60
33 0
end_mutex_group
begin_mutex_group
bw
2
1 60
35 0
end_mutex_group
begin_mutex_group
bw
2
1 60
37 0
end_mutex_group
begin_mutex_group
bw
2
1 60
39 0
end_mutex_group
begin_mutex_group
bw
2
1 60
41 0
end_mutex_group
begin_mutex_group
bw
2
1 60
43 0
end_mutex_group
begin_mutex_group
bw
2
1 60
45 0
end_mutex_group
begin_mutex_group
bw
2
1 60
47 0
end_mutex_group
begin_mutex_group
bw
2
1 60
49 0
end_mutex_group
begin_mutex_group
bw
2
1 60
51 0
end_mutex_group
begin_mutex_group
bw
2
1 60
53 0
end_mutex_group
begin_mutex_group
bw
2
1 60
55 0
end_mutex_group
begin_mutex_group
bw
2
1 60
57 0
end_mutex_group
begin_mutex_group
bw
2
1 60
59 0
end_mutex_group
begin_mutex_group
bw
2
1 60
61 0
end_mutex_group
begin_mutex_group
bw
2
1 60
63 0
end_mutex_group
begin_mutex_group
bw
2
1 60
65 0
end_mutex_group
begin_mutex_group
bw
2
1 60
67 0
end_mutex_group
begin_mutex_group
bw
2
1 60
69 0
end_mutex_group
begin_mutex_group
bw
2
1 60
71 0
end_mutex_group
begin_mutex_group
bw
2
1 60
73 0
end_mutex_group
begin_mutex_group
bw
2
1 60
75 0
end_mutex_group
begin_mutex_group
bw
2
1 60
77 0
end_mutex_group
begin_mutex_group
bw
2
1 60
79 0
end_mutex_group
begin_mutex_group
bw
2
1 60
81 0
end_mutex_group
begin_mutex_group
bw
2
1 60
83 0
end_mutex_group
begin_mutex_group
bw
2
1 60
85 0
end_mutex_group
begin_mutex_group
bw
2
1 60
87 0
end_mutex_group
begin_mutex_group
bw
2
1 60
89 0
end_mutex_group
begin_mutex_group
bw
2
1 60
91 0
end_mutex_group
begin_mutex_group
bw
2
1 60
93 0
end_mutex_group
begin_mutex_group
bw
2
1 60
95 0
end_mutex_group
begin_mutex_group
bw
2
1 60
97 0
end_mutex_group
begin_mutex_group
bw
2
1 60
99 0
end_mutex_group
begin_mutex_group
bw
2
1 60
101 0
end_mutex_group
begin_mutex_group
bw
2
1 60
103 0
end_mutex_group
begin_mutex_group
bw
2
1 60
105 0
end_mutex_group
begin_mutex_group
bw
2
1 60
107 0
end_mutex_group
begin_mutex_group
bw
2
1 60
109 0
end_mutex_group
begin_mutex_group
bw
2
1 60
111 0
end_mutex_group
begin_mutex_group
bw
2
1 60
113 0
end_mutex_group
begin_mutex_group
bw
2
1 60
115 0
end_mutex_group
begin_mutex_group
bw
2
1 60
117 0
end_mutex_group
begin_mutex_group
bw
2
1 60
119 0
end_mutex_group
begin_mutex_group
bw
2
1 60
121 0
end_mutex_group
begin_mutex_group
bw
2
1 60
123 0
end_mutex_group
begin_mutex_group
bw
2
1 60
125 0
end_mutex_group
begin_mutex_group
bw
2
1 60
127 0
end_mutex_group
begin_mutex_group
bw
2
1 60
129 0
end_mutex_group
begin_mutex_group
bw
2
1 60
131 0
end_mutex_group
begin_mutex_group
bw
2
1 60
133 0
end_mutex_group
begin_mutex_group
bw
2
1 60
135 0
end_mutex_group
begin_mutex_group
bw
2
1 60
137 0
end_mutex_group
begin_mutex_group
bw
2
1 60
139 0
end_mutex_group
begin_mutex_group
bw
2
1 60
141 0
end_mutex_group
begin_mutex_group
bw
2
1 60
143 0
end_mutex_group
begin_mutex_group
bw
2
1 60
145 0
end_mutex_group
begin_mutex_group
bw
2
1 60
147 0
end_mutex_group
begin_mutex_group
bw
2
1 60
149 0
end_mutex_group
begin_mutex_group
bw
2
1 60
151 0
end_mutex_group
begin_mutex_group
bw
2
1 60
153 0
end_mutex_group
begin_mutex_group
bw
2
1 60
155 0
end_mutex_group
begin_mutex_group
bw
2
1 60
157 0
end_mutex_group
begin_mutex_group
bw
2
1 60
159 0
end_mutex_group
begin_mutex_group
bw
2
1 60
161 0
end_mutex_group
begin_mutex_group
bw
2
1 60
163 0
end_mutex_group
begin_mutex_group
bw
2
1 60
165 0
end_mutex_group
begin_mutex_group
bw
2
1 60
167 0
end_mutex_group
begin_mutex_group
bw
2
1 60
169 0
end_mutex_group
begin_mutex_group
bw
2
1 60
171 0
end_mutex_group
begin_mutex_group
bw
2
1 60
173 0
end_mutex_group
begin_mutex_group
bw
2
1 60
175 0
end_mutex_group
begin_mutex_group
bw
2
1 60
177 0
end_mutex_group
begin_mutex_group
bw
2
1 60
179 0
end_mutex_group
begin_mutex_group
bw
2
1 60
181 0
end_mutex_group
begin_mutex_group
bw
2
1 60
183 0
end_mutex_group
begin_mutex_group
bw
2
1 60
185 0
end_mutex_group
begin_mutex_group
bw
2
1 60
187 0
end_mutex_group
begin_mutex_group
bw
2
1 60
189 0
end_mutex_group
begin_mutex_group
bw
2
1 60
191 0
end_mutex_group
begin_mutex_group
bw
2
1 60
193 0
end_mutex_group
begin_mutex_group
bw
2
1 60
195 0
end_mutex_group
begin_mutex_group
bw
2
1 60
197 0
end_mutex_group
begin_mutex_group
bw
2
1 60
199 0
end_mutex_group
begin_mutex_group
bw
2
1 60
201 0
end_mutex_group
begin_mutex_group
bw
2
1 60
203 0
end_mutex_group
begin_mutex_group
bw
2
1 60
205 0
end_mutex_group
begin_mutex_group
bw
2
1 60
207 0
end_mutex_group
begin_mutex_group
bw
2
1 60
209 0
end_mutex_group
begin_mutex_group
bw
2
1 60
211 0
end_mutex_group
begin_mutex_group
bw
2
1 60
213 0
end_mutex_group
begin_mutex_group
bw
2
1 60
215 0
end_mutex_group
begin_mutex_group
bw
2
1 60
217 0
end_mutex_group
begin_mutex_group
bw
2
1 60
219 0
end_mutex_group
begin_mutex_group
bw
2
1 60
221 0
end_mutex_group
begin_mutex_group
bw
2
1 60
223 0
end_mutex_group
begin_mutex_group
bw
2
1 60
225 0
end_mutex_group
begin_mutex_group
bw
2
1 60
227 0
end_mutex_group
begin_mutex_group
bw
2
1 60
229 0
end_mutex_group
begin_mutex_group
bw
2
1 60
231 0
end_mutex_group
begin_mutex_group
bw
2
1 60
233 0
end_mutex_group
begin_mutex_group
bw
2
1 60
235 0
end_mutex_group
begin_mutex_group
bw
2
1 60
237 0
end_mutex_group
begin_mutex_group
bw
2
1 60
239 0
end_mutex_group
begin_mutex_group
bw
2
1 60
241 0
end_mutex_group
begin_mutex_group
bw
2
1 60
243 0
end_mutex_group
begin_mutex_group
bw
2
1 60
245 0
end_mutex_group
begin_mutex_group
bw
2
1 60
247 0
end_mutex_group
begin_mutex_group
bw
2
1 60
249 0
end_mutex_group
begin_mutex_group
bw
2
1 60
251 0
end_mutex_group
begin_mutex_group
bw
2
1 60
253 0
end_mutex_group
begin_mutex_group
bw
2
1 60
255 0
end_mutex_group
begin_mutex_group
bw
2
1 60
257 0
end_mutex_group
begin_mutex_group
bw
2
1 60
259 0
end_mutex_group
begin_mutex_group
bw
2
1 61
3 0
end_mutex_group
begin_mutex_group
bw
2
1 61
5 0
end_mutex_group
begin_mutex_group
bw
2
1 61
7 0
end_mutex_group
begin_mutex_group
bw
2
1 61
9 0
end_mutex_group
begin_mutex_group
bw
2
1 61
11 0
end_mutex_group
begin_mutex_group
bw
2
1 61
13 0
end_mutex_group
begin_mutex_group
bw
2
1 61
15 0
end_mutex_group
begin_mutex_group
bw
2
1 61
17 0
end_mutex_group
begin_mutex_group
bw
2
1 61
19 0
end_mutex_group
begin_mutex_group
bw
2
1 61
21 0
end_mutex_group
begin_mutex_group
bw
2
1 61
23 0
end_mutex_group
begin_mutex_group
bw
2
1 61
25 0
end_mutex_group
begin_mutex_group
bw
2
1 61
27 0
end_mutex_group
begin_mutex_group
bw
2
1 61
29 0
end_mutex_group
begin_mutex_group
bw
2
1 61
31 0
end_mutex_group
begin_mutex_group
bw
2
1 61
33 0
end_mutex_group
begin_mutex_group
bw
2
1 61
35 0
end_mutex_group
begin_mutex_group
bw
2
1 61
37 0
end_mutex_group
begin_mutex_group
bw
2
1 61
39 0
end_mutex_group
begin_mutex_group
bw
2
1 61
41 0
end_mutex_group
begin_mutex_group
bw
2
1 61
43 0
end_mutex_group
begin_mutex_group
bw
2
1 61
45 0
end_mutex_group
begin_mutex_group
bw
2
1 61
47 0
end_mutex_group
begin_mutex_group
bw
2
1 61
49 0
end_mutex_group
begin_mutex_group
bw
2
1 61
51 0
end_mutex_group
begin_mutex_group
bw
2
1 61
53 0
end_mutex_group
begin_mutex_group
bw
2
1 61
55 0
end_mutex_group
begin_mutex_group
bw
2
1 61
57 0
end_mutex_group
begin_mutex_group
bw
2
1 61
59 0
end_mutex_group
begin_mutex_group
bw
2
1 61
61 0
end_mutex_group
begin_mutex_group
bw
2
1 61
63 0
end_mutex_group
begin_mutex_group
bw
2
1 61
65 0
end_mutex_group
begin_mutex_group
bw
2
1 61
67 0
end_mutex_group
begin_mutex_group
bw
2
1 61
69 0
end_mutex_group
begin_mutex_group
bw
2
1 61
71 0
end_mutex_group
begin_mutex_group
bw
2
1 61
73 0
end_mutex_group
begin_mutex_group
bw
2
1 61
75 0
end_mutex_group
begin_mutex_group
bw
2
1 61
77 0
end_mutex_group
begin_mutex_group
bw
2
1 61
79 0
end_mutex_group
begin_mutex_group
bw
2
1 61
81 0
end_mutex_group
begin_mutex_group
bw
2
1 61
83 0
end_mutex_group
begin_mutex_group
bw
2
1 61
85 0
end_mutex_group
begin_mutex_group
bw
2
1 61
87 0
end_mutex_group
begin_mutex_group
bw
2
1 61
89 0
end_mutex_group
begin_mutex_group
bw
2
1 61
91 0
end_mutex_group
begin_mutex_group
bw
2
1 61
93 0
end_mutex_group
begin_mutex_group
bw
2
1 61
95 0
end_mutex_group
begin_mutex_group
bw
2
1 61
97 0
end_mutex_group
begin_mutex_group
bw
2
1 61
99 0
end_mutex_group
begin_mutex_group
bw
2
1 61
101 0
end_mutex_group
begin_mutex_group
bw
2
1 61
103 0
end_mutex_group
begin_mutex_group
bw
2
1 61
105 0
end_mutex_group
begin_mutex_group
bw
2
1 61
107 0
end_mutex_group
begin_mutex_group
bw
2
1 61
109 0
end_mutex_group
begin_mutex_group
bw
2
1 61
111 0
end_mutex_group
begin_mutex_group
bw
2
1 61
113 0
end_mutex_group
begin_mutex_group
bw
2
1 61
115 0
end_mutex_group
begin_mutex_group
bw
2
1 61
117 0
end_mutex_group
begin_mutex_group
bw
2
1 61
119 0
end_mutex_group
begin_mutex_group
bw
2
1 61
121 0
end_mutex_group
begin_mutex_group
bw
2
1 61
123 0
end_mutex_group
begin_mutex_group
bw
2
1 61
125 0
end_mutex_group
begin_mutex_group
bw
2
1 61
127 0
end_mutex_group
begin_mutex_group
bw
2
1 61
129 0
end_mutex_group
begin_mutex_group
bw
2
1 61
131 0
end_mutex_group
begin_mutex_group
bw
2
1 61
133 0
end_mutex_group
begin_mutex_group
bw
2
1 61
135 0
end_mutex_group
begin_mutex_group
bw
2
1 61
137 0
end_mutex_group
begin_mutex_group
bw
2
1 61
139 0
end_mutex_group
begin_mutex_group
bw
2
1 61
141 0
end_mutex_group
begin_mutex_group
bw
2
1 61
143 0
end_mutex_group
begin_mutex_group
bw
2
1 61
145 0
end_mutex_group
begin_mutex_group
bw
2
1 61
147 0
end_mutex_group
begin_mutex_group
bw
2
1 61
149 0
end_mutex_group
begin_mutex_group
bw
2
1 61
151 0
end_mutex_group
begin_mutex_group
bw
2
1 61
153 0
end_mutex_group
begin_mutex_group
bw
2
1 61
155 0
end_mutex_group
begin_mutex_group
bw
2
1 61
157 0
end_mutex_group
begin_mutex_group
bw
2
1 61
159 0
end_mutex_group
begin_mutex_group
bw
2
1 61
161 0
end_mutex_group
begin_mutex_group
bw
2
1 61
163 0
end_mutex_group
begin_mutex_group
bw
2
1 61
165 0
end_mutex_group
begin_mutex_group
bw
2
1 61
167 0
end_mutex_group
begin_mutex_group
bw
2
1 61
169 0
end_mutex_group
begin_mutex_group
bw
2
1 61
171 0
end_mutex_group
begin_mutex_group
bw
2
1 61
173 0
end_mutex_group
begin_mutex_group
bw
2
1 61
175 0
end_mutex_group
begin_mutex_group
bw
2
1 61
177 0
end_mutex_group
begin_mutex_group
bw
2
1 61
179 0
end_mutex_group
begin_mutex_group
bw
2
1 61
181 0
end_mutex_group
begin_mutex_group
bw
2
1 61
183 0
end_mutex_group
begin_mutex_group
bw
2
1 61
185 0
end_mutex_group
begin_mutex_group
bw
2
1 61
187 0
end_mutex_group
begin_mutex_group
bw
2
1 61
189 0
end_mutex_group
begin_mutex_group
bw
2
1 61
191 0
end_mutex_group
begin_mutex_group
bw
2
1 61
193 0
end_mutex_group
begin_mutex_group
bw
2
1 61
195 0
end_mutex_group
begin_mutex_group
bw
2
1 61
197 0
end_mutex_group
begin_mutex_group
bw
2
1 61
199 0
end_mutex_group
begin_mutex_group
bw
2
1 61
201 0
end_mutex_group
begin_mutex_group
bw
2
1 61
203 0
end_mutex_group
begin_mutex_group
bw
2
1 61
205 0
end_mutex_group
begin_mutex_group
bw
2
1 61
207 0
end_mutex_group
begin_mutex_group
bw
2
1 61
209 0
end_mutex_group
begin_mutex_group
bw
2
1 61
211 0
end_mutex_group
begin_mutex_group
bw
2
1 61
213 0
end_mutex_group
begin_mutex_group
bw
2
1 61
215 0
end_mutex_group
begin_mutex_group
bw
2
1 61
217 0
end_mutex_group
begin_mutex_group
bw
2
1 61
219 0
end_mutex_group
begin_mutex_group
bw
2
1 61
221 0
end_mutex_group
begin_mutex_group
bw
2
1 61
223 0
end_mutex_group
begin_mutex_group
bw
2
1 61
225 0
end_mutex_group
begin_mutex_group
bw
2
1 61
227 0
end_mutex_group
begin_mutex_group
bw
2
1 61
229 0
end_mutex_group
begin_mutex_group
bw
2
1 61
231 0
end_mutex_group
begin_mutex_group
bw
2
1 61
233 0
end_mutex_group
begin_mutex_group
bw
2
1 61
235 0
end_mutex_group
begin_mutex_group
bw
2
1 61
237 0
end_mutex_group
begin_mutex_group
bw
2
1 61
239 0
end_mutex_group
begin_mutex_group
bw
2
1 61
241 0
end_mutex_group
begin_mutex_group
bw
2
1 61
243 0
end_mutex_group
begin_mutex_group
bw
2
1 61
245 0
end_mutex_group
begin_mutex_group
bw
2
1 61
247 0
end_mutex_group
begin_mutex_group
bw
2
1 61
249 0
end_mutex_group
begin_mutex_group
bw
2
1 61
251 0
end_mutex_group
begin_mutex_group
bw
2
1 61
253 0
end_mutex_group
begin_mutex_group
bw
2
1 61
255 0
end_mutex_group
begin_mutex_group
bw
2
1 61
257 0
end_mutex_group
begin_mutex_group
bw
2
1 61
259 0
end_mutex_group
begin_mutex_group
bw
2
1 62
3 0
end_mutex_group
begin_mutex_group
bw
2
1 62
5 0
end_mutex_group
begin_mutex_group
bw
2
1 62
7 0
end_mutex_group
begin_mutex_group
bw
2
1 62
9 0
end_mutex_group
begin_mutex_group
bw
2
1 62
11 0
end_mutex_group
begin_mutex_group
bw
2
1 62
13 0
end_mutex_group
begin_mutex_group
bw
2
1 62
15 0
end_mutex_group
begin_mutex_group
bw
2
1 62
17 0
end_mutex_group
begin_mutex_group
bw
2
1 62
19 0
end_mutex_group
begin_mutex_group
bw
2
1 62
21 0
end_mutex_group
begin_mutex_group
bw
2
1 62
23 0
end_mutex_group
begin_mutex_group
bw
2
1 62
25 0
end_mutex_group
begin_mutex_group
bw
2
1 62
27 0
end_mutex_group
begin_mutex_group
bw
2
1 62
29 0
end_mutex_group
begin_mutex_group
bw
2
1 62
31 0
end_mutex_group
begin_mutex_group
bw
2
1 62
33 0
end_mutex_group
begin_mutex_group
bw
2
1 62
35 0
end_mutex_group
begin_mutex_group
bw
2
1 62
37 0
end_mutex_group
begin_mutex_group
bw
2
1 62
39 0
end_mutex_group
begin_mutex_group
bw
2
1 62
41 0
end_mutex_group
begin_mutex_group
bw
2
1 62
43 0
end_mutex_group
begin_mutex_group
bw
2
1 62
45 0
end_mutex_group
begin_mutex_group
bw
2
1 62
47 0
end_mutex_group
begin_mutex_group
bw
2
1 62
49 0
end_mutex_group
begin_mutex_group
bw
2
1 62
51 0
end_mutex_group
begin_mutex_group
bw
2
1 62
53 0
end_mutex_group
begin_mutex_group
bw
2
1 62
55 0
end_mutex_group
begin_mutex_group
bw
2
1 62
57 0
end_mutex_group
begin_mutex_group
bw
2
1 62
59 0
end_mutex_group
begin_mutex_group
bw
2
1 62
61 0
end_mutex_group
begin_mutex_group
bw
2
1 62
63 0
end_mutex_group
begin_mutex_group
bw
2
1 62
65 0
end_mutex_group
begin_mutex_group
bw
2
1 62
67 0
end_mutex_group
begin_mutex_group
bw
2
1 62
69 0
end_mutex_group
begin_mutex_group
bw
2
1 62
71 0
end_mutex_group
begin_mutex_group
bw
2
1 62
73 0
end_mutex_group
begin_mutex_group
bw
2
1 62
75 0
end_mutex_group
begin_mutex_group
bw
2
1 62
77 0
end_mutex_group
begin_mutex_group
bw
2
1 62
79 0
end_mutex_group
begin_mutex_group
bw
2
1 62
81 0
end_mutex_group
begin_mutex_group
bw
2
1 62
83 0
end_mutex_group
begin_mutex_group
bw
2
1 62
85 0
end_mutex_group
begin_mutex_group
bw
2
1 62
87 0
end_mutex_group
begin_mutex_group
bw
2
1 62
89 0
end_mutex_group
begin_mutex_group
bw
2
1 62
91 0
end_mutex_group
begin_mutex_group
bw
2
1 62
93 0
end_mutex_group
begin_mutex_group
bw
2
1 62
95 0
end_mutex_group
begin_mutex_group
bw
2
1 62
97 0
end_mutex_group
begin_mutex_group
bw
2
1 62
99 0
end_mutex_group
begin_mutex_group
bw
2
1 62
101 0
end_mutex_group
begin_mutex_group
bw
2
1 62
103 0
end_mutex_group
begin_mutex_group
bw
2
1 62
105 0
end_mutex_group
begin_mutex_group
bw
2
1 62
107 0
end_mutex_group
begin_mutex_group
bw
2
1 62
109 0
end_mutex_group
begin_mutex_group
bw
2
1 62
111 0
end_mutex_group
begin_mutex_group
bw
2
1 62
113 0
end_mutex_group
begin_mutex_group
bw
2
1 62
115 0
end_mutex_group
begin_mutex_group
bw
2
1 62
117 0
end_mutex_group
begin_mutex_group
bw
2
1 62
119 0
end_mutex_group
begin_mutex_group
bw
2
1 62
121 0
end_mutex_group
begin_mutex_group
bw
2
1 62
123 0
end_mutex_group
begin_mutex_group
bw
2
1 62
125 0
end_mutex_group
begin_mutex_group
bw
2
1 62
127 0
end_mutex_group
begin_mutex_group
bw
2
1 62
129 0
end_mutex_group
begin_mutex_group
bw
2
1 62
131 0
end_mutex_group
begin_mutex_group
bw
2
1 62
133 0
end_mutex_group
begin_mutex_group
bw
2
1 62
135 0
end_mutex_group
begin_mutex_group
bw
2
1 62
137 0
end_mutex_group
begin_mutex_group
bw
2
1 62
139 0
end_mutex_group
begin_mutex_group
bw
2
1 62
141 0
end_mutex_group
begin_mutex_group
bw
2
1 62
143 0
end_mutex_group
begin_mutex_group
bw
2
1 62
145 0
end_mutex_group
begin_mutex_group
bw
2
1 62
147 0
end_mutex_group
begin_mutex_group
bw
2
1 62
149 0
end_mutex_group
begin_mutex_group
bw
2
1 62
151 0
end_mutex_group
begin_mutex_group
bw
2
1 62
153 0
end_mutex_group
begin_mutex_group
bw
2
1 62
155 0
end_mutex_group
begin_mutex_group
bw
2
1 62
157 0
end_mutex_group
begin_mutex_group
bw
2
1 62
159 0
end_mutex_group
begin_mutex_group
bw
2
1 62
161 0
end_mutex_group
begin_mutex_group
bw
2
1 62
163 0
end_mutex_group
begin_mutex_group
bw
2
1 62
165 0
end_mutex_group
begin_mutex_group
bw
2
1 62
167 0
end_mutex_group
begin_mutex_group
bw
2
1 62
169 0
end_mutex_group
begin_mutex_group
bw
2
1 62
171 0
end_mutex_group
begin_mutex_group
bw
2
1 62
173 0
end_mutex_group
begin_mutex_group
bw
2
1 62
175 0
end_mutex_group
begin_mutex_group
bw
2
1 62
177 0
end_mutex_group
begin_mutex_group
bw
2
1 62
179 0
end_mutex_group
begin_mutex_group
bw
2
1 62
181 0
end_mutex_group
begin_mutex_group
bw
2
1 62
183 0
end_mutex_group
begin_mutex_group
bw
2
1 62
185 0
end_mutex_group
begin_mutex_group
bw
2
1 62
187 0
end_mutex_group
begin_mutex_group
bw
2
1 62
189 0
end_mutex_group
begin_mutex_group
bw
2
1 62
191 0
end_mutex_group
begin_mutex_group
bw
2
1 62
193 0
end_mutex_group
begin_mutex_group
bw
2
1 62
195 0
end_mutex_group
begin_mutex_group
bw
2
1 62
197 0
end_mutex_group
begin_mutex_group
bw
2
1 62
199 0
end_mutex_group
begin_mutex_group
bw
2
1 62
201 0
end_mutex_group
begin_mutex_group
bw
2
1 62
203 0
end_mutex_group
begin_mutex_group
bw
2
1 62
205 0
end_mutex_group
begin_mutex_group
bw
2
1 62
207 0
end_mutex_group
begin_mutex_group
bw
2
1 62
209 0
end_mutex_group
begin_mutex_group
bw
2
1 62
211 0
end_mutex_group
begin_mutex_group
bw
2
1 62
213 0
end_mutex_group
begin_mutex_group
bw
2
1 62
215 0
end_mutex_group
begin_mutex_group
bw
2
1 62
217 0
end_mutex_group
begin_mutex_group
bw
2
1 62
219 0
end_mutex_group
begin_mutex_group
bw
2
1 62
221 0
end_mutex_group
begin_mutex_group
bw
2
1 62
223 0
end_mutex_group
begin_mutex_group
bw
2
1 62
225 0
end_mutex_group
begin_mutex_group
bw
2
1 62
227 0
end_mutex_group
begin_mutex_group
bw
2
1 62
229 0
end_mutex_group
begin_mutex_group
bw
2
1 62
231 0
end_mutex_group
begin_mutex_group
bw
2
1 62
233 0
end_mutex_group
begin_mutex_group
bw
2
1 62
235 0
end_mutex_group
begin_mutex_group
bw
2
1 62
237 0
end_mutex_group
begin_mutex_group
bw
2
1 62
239 0
end_mutex_group
begin_mutex_group
bw
2
1 62
241 0
end_mutex_group
begin_mutex_group
bw
2
1 62
243 0
end_mutex_group
begin_mutex_group
bw
2
1 62
245 0
end_mutex_group
begin_mutex_group
bw
2
1 62
247 0
end_mutex_group
begin_mutex_group
bw
2
1 62
249 0
end_mutex_group
begin_mutex_group
bw
2
1 62
251 0
end_mutex_group
begin_mutex_group
bw
2
1 62
253 0
end_mutex_group
begin_mutex_group
bw
2
1 62
255 0
end_mutex_group
begin_mutex_group
bw
2
1 62
257 0
end_mutex_group
begin_mutex_group
bw
2
1 62
259 0
end_mutex_group
begin_mutex_group
bw
2
1 63
3 0
end_mutex_group
begin_mutex_group
bw
2
1 63
5 0
end_mutex_group
begin_mutex_group
bw
2
1 63
7 0
end_mutex_group
begin_mutex_group
bw
2
1 63
9 0
end_mutex_group
begin_mutex_group
bw
2
1 63
11 0
end_mutex_group
begin_mutex_group
bw
2
1 63
13 0
end_mutex_group
begin_mutex_group
bw
2
1 63
15 0
end_mutex_group
begin_mutex_group
bw
2
1 63
17 0
end_mutex_group
begin_mutex_group
bw
2
1 63
19 0
end_mutex_group
begin_mutex_group
bw
2
1 63
21 0
end_mutex_group
begin_mutex_group
bw
2
1 63
23 0
end_mutex_group
begin_mutex_group
bw
2
1 63
25 0
end_mutex_group
begin_mutex_group
bw
2
1 63
27 0
end_mutex_group
begin_mutex_group
bw
2
1 63
29 0
end_mutex_group
begin_mutex_group
bw
2
1 63
31 0
end_mutex_group
begin_mutex_group
bw
2
1 63
33 0
end_mutex_group
begin_mutex_group
bw
2
1 63
35 0
end_mutex_group
begin_mutex_group
bw
2
1 63
37 0
end_mutex_group
begin_mutex_group
bw
2
1 63
39 0
end_mutex_group
begin_mutex_group
bw
2
1 63
41 0
end_mutex_group
begin_mutex_group
bw
2
1 63
43 0
end_mutex_group
begin_mutex_group
bw
2
1 63
45 0
end_mutex_group
begin_mutex_group
bw
2
1 63
47 0
end_mutex_group
begin_mutex_group
bw
2
1 63
49 0
end_mutex_group
begin_mutex_group
bw
2
1 63
51 0
end_mutex_group
begin_mutex_group
bw
2
1 63
53 0
end_mutex_group
begin_mutex_group
bw
2
1 63
55 0
end_mutex_group
begin_mutex_group
bw
2
1 63
57 0
end_mutex_group
begin_mutex_group
bw
2
1 63
59 0
end_mutex_group
begin_mutex_group
bw
2
1 63
61 0
end_mutex_group
begin_mutex_group
bw
2
1 63
63 0
end_mutex_group
begin_mutex_group
bw
2
1 63
65 0
end_mutex_group
begin_mutex_group
bw
2
1 63
67 0
end_mutex_group
begin_mutex_group
bw
2
1 63
69 0
end_mutex_group
begin_mutex_group
bw
2
1 63
71 0
end_mutex_group
begin_mutex_group
bw
2
1 63
73 0
end_mutex_group
begin_mutex_group
bw
2
1 63
75 0
end_mutex_group
begin_mutex_group
bw
2
1 63
77 0
end_mutex_group
begin_mutex_group
bw
2
1 63
79 0
end_mutex_group
begin_mutex_group
bw
2
1 63
81 0
end_mutex_group
begin_mutex_group
bw
2
1 63
83 0
end_mutex_group
begin_mutex_group
bw
2
1 63
85 0
end_mutex_group
begin_mutex_group
bw
2
1 63
87 0
end_mutex_group
begin_mutex_group
bw
2
1 63
89 0
end_mutex_group
begin_mutex_group
bw
2
1 63
91 0
end_mutex_group
begin_mutex_group
bw
2
1 63
93 0
end_mutex_group
begin_mutex_group
bw
2
1 63
95 0
end_mutex_group
begin_mutex_group
bw
2
1 63
97 0
end_mutex_group
begin_mutex_group
bw
2
1 63
99 0
end_mutex_group
begin_mutex_group
bw
2
1 63
101 0
end_mutex_group
begin_mutex_group
bw
2
1 63
103 0
end_mutex_group
begin_mutex_group
bw
2
1 63
105 0
end_mutex_group
begin_mutex_group
bw
2
1 63
107 0
end_mutex_group
begin_mutex_group
bw
2
1 63
109 0
end_mutex_group
begin_mutex_group
bw
2
1 63
111 0
end_mutex_group
begin_mutex_group
bw
2
1 63
113 0
end_mutex_group
begin_mutex_group
bw
2
1 63
115 0
end_mutex_group
begin_mutex_group
bw
2
1 63
117 0
end_mutex_group
begin_mutex_group
bw
2
1 63
119 0
end_mutex_group
begin_mutex_group
bw
2
1 63
121 0
end_mutex_group
begin_mutex_group
bw
2
1 63
123 0
end_mutex_group
begin_mutex_group
bw
2
1 63
125 0
end_mutex_group
begin_mutex_group
bw
2
1 63
127 0
end_mutex_group
begin_mutex_group
bw
2
1 63
129 0
end_mutex_group
begin_mutex_group
bw
2
1 63
131 0
end_mutex_group
begin_mutex_group
bw
2
1 63
133 0
end_mutex_group
begin_mutex_group
bw
2
1 63
135 0
end_mutex_group
begin_mutex_group
bw
2
1 63
137 0
end_mutex_group
begin_mutex_group
bw
2
1 63
139 0
end_mutex_group
begin_mutex_group
bw
2
1 63
141 0
end_mutex_group
begin_mutex_group
bw
2
1 63
143 0
end_mutex_group
begin_mutex_group
bw
2
1 63
145 0
end_mutex_group
begin_mutex_group
bw
2
1 63
147 0
end_mutex_group
begin_mutex_group
bw
2
1 63
149 0
end_mutex_group
begin_mutex_group
bw
2
1 63
151 0
end_mutex_group
begin_mutex_group
bw
2
1 63
153 0
end_mutex_group
begin_mutex_group
bw
2
1 63
155 0
end_mutex_group
begin_mutex_group
bw
2
1 63
157 0
end_mutex_group
begin_mutex_group
bw
2
1 63
159 0
end_mutex_group
begin_mutex_group
bw
2
1 63
161 0
end_mutex_group
begin_mutex_group
bw
2
1 63
163 0
end_mutex_group
begin_mutex_group
bw
2
1 63
165 0
end_mutex_group
begin_mutex_group
bw
2
1 63
167 0
end_mutex_group
begin_mutex_group
bw
2
1 63
169 0
end_mutex_group
begin_mutex_group
bw
2
1 63
171 0
end_mutex_group
begin_mutex_group
bw
2
1 63
173 0
end_mutex_group
begin_mutex_group
bw
2
1 63
175 0
end_mutex_group
begin_mutex_group
bw
2
1 63
177 0
end_mutex_group
begin_mutex_group
bw
2
1 63
179 0
end_mutex_group
begin_mutex_group
bw
2
1 63
181 0
end_mutex_group
begin_mutex_group
bw
2
1 63
183 0
end_mutex_group
begin_mutex_group
bw
2
1 63
185 0
end_mutex_group
begin_mutex_group
bw
2
1 63
187 0
end_mutex_group
begin_mutex_group
bw
2
1 63
189 0
end_mutex_group
begin_mutex_group
bw
2
1 63
191 0
end_mutex_group
begin_mutex_group
bw
2
1 63
193 0
end_mutex_group
begin_mutex_group
bw
2
1 63
195 0
end_mutex_group
begin_mutex_group
bw
2
1 63
197 0
end_mutex_group
begin_mutex_group
bw
2
1 63
199 0
end_mutex_group
begin_mutex_group
bw
2
1 63
201 0
end_mutex_group
begin_mutex_group
bw
2
1 63
203 0
end_mutex_group
begin_mutex_group
bw
2
1 63
205 0
end_mutex_group
begin_mutex_group
bw
2
1 63
207 0
end_mutex_group
begin_mutex_group
bw
2
1 63
209 0
end_mutex_group
begin_mutex_group
bw
2
1 63
211 0
end_mutex_group
begin_mutex_group
bw
2
1 63
213 0
end_mutex_group
begin_mutex_group
bw
2
1 63
215 0
end_mutex_group
begin_mutex_group
bw
2
1 63
217 0
end_mutex_group
begin_mutex_group
bw
2
1 63
219 0
end_mutex_group
begin_mutex_group
bw
2
1 63
221 0
end_mutex_group
begin_mutex_group
bw
2
1 63
223 0
end_mutex_group
begin_mutex_group
bw
2
1 63
225 0
end_mutex_group
begin_mutex_group
bw
2
1 63
227 0
end_mutex_group
begin_mutex_group
bw
2
1 63
229 0
end_mutex_group
begin_mutex_group
bw
2
1 63
231 0
end_mutex_group
begin_mutex_group
bw
2
1 63
233 0
end_mutex_group
begin_mutex_group
bw
2
1 63
235 0
end_mutex_group
begin_mutex_group
bw
2
1 63
237 0
end_mutex_group
begin_mutex_group
bw
2
1 63
239 0
end_mutex_group
begin_mutex_group
bw
2
1 63
241 0
end_mutex_group
begin_mutex_group
bw
2
1 63
243 0
end_mutex_group
begin_mutex_group
bw
2
1 63
245 0
end_mutex_group
begin_mutex_group
bw
2
1 63
247 0
end_mutex_group
begin_mutex_group
bw
2
1 63
249 0
end_mutex_group
begin_mutex_group
bw
2
1 63
251 0
end_mutex_group
begin_mutex_group
bw
2
1 63
253 0
end_mutex_group
begin_mutex_group
bw
2
1 63
255 0
end_mutex_group
begin_mutex_group
bw
2
1 63
257 0
end_mutex_group
begin_mutex_group
bw
2
1 63
259 0
end_mutex_group
begin_mutex_group
bw
2
1 64
3 0
end_mutex_group
begin_mutex_group
bw
2
1 64
5 0
end_mutex_group
begin_mutex_group
bw
2
1 64
7 0
end_mutex_group
begin_mutex_group
bw
2
1 64
9 0
end_mutex_group
begin_mutex_group
bw
2
1 64
11 0
end_mutex_group
begin_mutex_group
bw
2
1 64
13 0
end_mutex_group
begin_mutex_group
bw
2
1 64
15 0
end_mutex_group
begin_mutex_group
bw
2
1 64
17 0
end_mutex_group
begin_mutex_group
bw
2
1 64
19 0
end_mutex_group
begin_mutex_group
bw
2
1 64
21 0
end_mutex_group
begin_mutex_group
bw
2
1 64
23 0
end_mutex_group
begin_mutex_group
bw
2
1 64
25 0
end_mutex_group
begin_mutex_group
bw
2
1 64
27 0
end_mutex_group
begin_mutex_group
bw
2
1 64
29 0
end_mutex_group
begin_mutex_group
bw
2
1 64
31 0
end_mutex_group
begin_mutex_group
bw
2
1 64
33 0
end_mutex_group
begin_mutex_group
bw
2
1 64
35 0
end_mutex_group
begin_mutex_group
bw
2
1 64
37 0
end_mutex_group
begin_mutex_group
bw
2
1 64
39 0
end_mutex_group
begin_mutex_group
bw
2
1 64
41 0
end_mutex_group
begin_mutex_group
bw
2
1 64
43 0
end_mutex_group
begin_mutex_group
bw
2
1 64
45 0
end_mutex_group
begin_mutex_group
bw
2
1 64
47 0
end_mutex_group
begin_mutex_group
bw
2
1 64
49 0
end_mutex_group
begin_mutex_group
bw
2
1 64
51 0
end_mutex_group
begin_mutex_group
bw
2
1 64
53 0
end_mutex_group
begin_mutex_group
bw
2
1 64
55 0
end_mutex_group
begin_mutex_group
bw
2
1 64
57 0
end_mutex_group
begin_mutex_group
bw
2
1 64
59 0
end_mutex_group
begin_mutex_group
bw
2
1 64
61 0
end_mutex_group
begin_mutex_group
bw
2
1 64
63 0
end_mutex_group
begin_mutex_group
bw
2
1 64
65 0
end_mutex_group
begin_mutex_group
bw
2
1 64
67 0
end_mutex_group
begin_mutex_group
bw
2
1 64
69 0
end_mutex_group
begin_mutex_group
bw
2
1 64
71 0
end_mutex_group
begin_mutex_group
bw
2
1 64
73 0
end_mutex_group
begin_mutex_group
bw
2
1 64
75 0
end_mutex_group
begin_mutex_group
bw
2
1 64
77 0
end_mutex_group
begin_mutex_group
bw
2
1 64
79 0
end_mutex_group
begin_mutex_group
bw
2
1 64
81 0
end_mutex_group
begin_mutex_group
bw
2
1 64
83 0
end_mutex_group
begin_mutex_group
bw
2
1 64
85 0
end_mutex_group
begin_mutex_group
bw
2
1 64
87 0
end_mutex_group
begin_mutex_group
bw
2
1 64
89 0
end_mutex_group
begin_mutex_group
bw
2
1 64
91 0
end_mutex_group
begin_mutex_group
bw
2
1 64
93 0
end_mutex_group
begin_mutex_group
bw
2
1 64
95 0
end_mutex_group
begin_mutex_group
bw
2
1 64
97 0
end_mutex_group
begin_mutex_group
bw
2
1 64
99 0
end_mutex_group
begin_mutex_group
bw
2
1 64
101 0
end_mutex_group
begin_mutex_group
bw
2
1 64
103 0
end_mutex_group
begin_mutex_group
bw
2
1 64
105 0
end_mutex_group
begin_mutex_group
bw
2
1 64
107 0
end_mutex_group
begin_mutex_group
bw
2
1 64
109 0
end_mutex_group
begin_mutex_group
bw
2
1 64
111 0
end_mutex_group
begin_mutex_group
bw
2
1 64
113 0
end_mutex_group
begin_mutex_group
bw
2
1 64
115 0
end_mutex_group
begin_mutex_group
bw
2
1 64
117 0
end_mutex_group
begin_mutex_group
bw
2
1 64
119 0
end_mutex_group
begin_mutex_group
bw
2
1 64
121 0
end_mutex_group
begin_mutex_group
bw
2
1 64
123 0
end_mutex_group
begin_mutex_group
bw
2
1 64
125 0
end_mutex_group
begin_mutex_group
bw
2
1 64
127 0
end_mutex_group
begin_mutex_group
bw
2
1 64
129 0
end_mutex_group
begin_mutex_group
bw
2
1 64
131 0
end_mutex_group
begin_mutex_group
bw
2
1 64
133 0
end_mutex_group
begin_mutex_group
bw
2
1 64
135 0
end_mutex_group
begin_mutex_group
bw
2
1 64
137 0
end_mutex_group
begin_mutex_group
bw
2
1 64
139 0
end_mutex_group
begin_mutex_group
bw
2
1 64
141 0
end_mutex_group
begin_mutex_group
bw
2
1 64
143 0
end_mutex_group
begin_mutex_group
bw
2
1 64
145 0
end_mutex_group
begin_mutex_group
bw
2
1 64
147 0
end_mutex_group
begin_mutex_group
bw
2
1 64
149 0
end_mutex_group
begin_mutex_group
bw
2
1 64
151 0
end_mutex_group
begin_mutex_group
bw
2
1 64
153 0
end_mutex_group
begin_mutex_group
bw
2
1 64
155 0
end_mutex_group
begin_mutex_group
bw
2
1 64
157 0
end_mutex_group
begin_mutex_group
bw
2
1 64
159 0
end_mutex_group
begin_mutex_group
bw
2
1 64
161 0
end_mutex_group
begin_mutex_group
bw
2
1 64
163 0
end_mutex_group
begin_mutex_group
bw
2
1 64
165 0
end_mutex_group
begin_mutex_group
bw
2
1 64
167 0
end_mutex_group
begin_mutex_group
bw
2
1 64
169 0
end_mutex_group
begin_mutex_group
bw
2
1 64
171 0
end_mutex_group
begin_mutex_group
bw
2
1 64
173 0
end_mutex_group
begin_mutex_group
bw
2
1 64
175 0
end_mutex_group
begin_mutex_group
bw
2
1 64
177 0
end_mutex_group
begin_mutex_group
bw
2
1 64
179 0
end_mutex_group
begin_mutex_group
bw
2
1 64
181 0
end_mutex_group
begin_mutex_group
bw
2
1 64
183 0
end_mutex_group
begin_mutex_group
bw
2
1 64
185 0
end_mutex_group
begin_mutex_group
bw
2
1 64
187 0
end_mutex_group
begin_mutex_group
bw
2
1 64
189 0
end_mutex_group
begin_mutex_group
bw
2
1 64
191 0
end_mutex_group
begin_mutex_group
bw
2
1 64
193 0
end_mutex_group
begin_mutex_group
bw
2
1 64
195 0
end_mutex_group
begin_mutex_group
bw
2
1 64
197 0
end_mutex_group
begin_mutex_group
bw
2
1 64
199 0
end_mutex_group
begin_mutex_group
bw
2
1 64
201 0
end_mutex_group
begin_mutex_group
bw
2
1 64
203 0
end_mutex_group
begin_mutex_group
bw
2
1 64
205 0
end_mutex_group
begin_mutex_group
bw
2
1 64
207 0
end_mutex_group
begin_mutex_group
bw
2
1 64
209 0
end_mutex_group
begin_mutex_group
bw
2
1 64
211 0
end_mutex_group
begin_mutex_group
bw
2
1 64
213 0
end_mutex_group
begin_mutex_group
bw
2
1 64
215 0
end_mutex_group
begin_mutex_group
bw
2
1 64
217 0
end_mutex_group
begin_mutex_group
bw
2
1 64
219 0
end_mutex_group
begin_mutex_group
bw
2
1 64
221 0
end_mutex_group
begin_mutex_group
bw
2
1 64
223 0
end_mutex_group
begin_mutex_group
bw
2
1 64
225 0
end_mutex_group
begin_mutex_group
bw
2
1 64
227 0
end_mutex_group
begin_mutex_group
bw
2
1 64
229 0
end_mutex_group
begin_mutex_group
bw
2
1 64
231 0
end_mutex_group
begin_mutex_group
bw
2
1 64
233 0
end_mutex_group
begin_mutex_group
bw
2
1 64
235 0
end_mutex_group
begin_mutex_group
bw
2
1 64
237 0
end_mutex_group
begin_mutex_group
bw
2
1 64
239 0
end_mutex_group
begin_mutex_group
bw
2
1 64
241 0
end_mutex_group
begin_mutex_group
bw
2
1 64
243 0
end_mutex_group
begin_mutex_group
bw
2
1 64
245 0
end_mutex_group
begin_mutex_group
bw
2
1 64
247 0
end_mutex_group
begin_mutex_group
bw
2
1 64
249 0
end_mutex_group
begin_mutex_group
bw
2
1 64
251 0
end_mutex_group
begin_mutex_group
bw
2
1 64
253 0
end_mutex_group
begin_mutex_group
bw
2
1 64
255 0
end_mutex_group
begin_mutex_group
bw
2
1 64
257 0
end_mutex_group
begin_mutex_group
bw
2
1 64
259 0
end_mutex_group
begin_mutex_group
bw
2
1 65
3 0
end_mutex_group
begin_mutex_group
bw
2
1 65
5 0
end_mutex_group
begin_mutex_group
bw
2
1 65
7 0
end_mutex_group
begin_mutex_group
bw
2
1 65
9 0
end_mutex_group
begin_mutex_group
bw
2
1 65
11 0
end_mutex_group
begin_mutex_group
bw
2
1 65
13 0
end_mutex_group
begin_mutex_group
bw
2
1 65
15 0
end_mutex_group
begin_mutex_group
bw
2
1 65
17 0
end_mutex_group
begin_mutex_group
bw
2
1 65
19 0
end_mutex_group
begin_mutex_group
bw
2
1 65
21 0
end_mutex_group
begin_mutex_group
bw
2
1 65
23 0
end_mutex_group
begin_mutex_group
bw
2
1 65
25 0
end_mutex_group
begin_mutex_group
bw
2
1 65
27 0
end_mutex_group
begin_mutex_group
bw
2
1 65
29 0
end_mutex_group
begin_mutex_group
bw
2
1 65
31 0
end_mutex_group
begin_mutex_group
bw
2
1 65
33 0
end_mutex_group
begin_mutex_group
bw
2
1 65
35 0
end_mutex_group
begin_mutex_group
bw
2
1 65
37 0
end_mutex_group
begin_mutex_group
bw
2
1 65
39 0
end_mutex_group
begin_mutex_group
bw
2
1 65
41 0
end_mutex_group
begin_mutex_group
bw
2
1 65
43 0
end_mutex_group
begin_mutex_group
bw
2
1 65
45 0
end_mutex_group
begin_mutex_group
bw
2
1 65
47 0
end_mutex_group
begin_mutex_group
bw
2
1 65
49 0
end_mutex_group
begin_mutex_group
bw
2
1 65
51 0
end_mutex_group
begin_mutex_group
bw
2
1 65
53 0
end_mutex_group
begin_mutex_group
bw
2
1 65
55 0
end_mutex_group
begin_mutex_group
bw
2
1 65
57 0
end_mutex_group
begin_mutex_group
bw
2
1 65
59 0
end_mutex_group
begin_mutex_group
bw
2
1 65
61 0
end_mutex_group
begin_mutex_group
bw
2
1 65
63 0
end_mutex_group
begin_mutex_group
bw
2
1 65
65 0
end_mutex_group
begin_mutex_group
bw
2
1 65
67 0
end_mutex_group
begin_mutex_group
bw
2
1 65
69 0
end_mutex_group
begin_mutex_group
bw
2
1 65
71 0
end_mutex_group
begin_mutex_group
bw
2
1 65
73 0
end_mutex_group
begin_mutex_group
bw
2
1 65
75 0
end_mutex_group
begin_mutex_group
bw
2
1 65
77 0
end_mutex_group
begin_mutex_group
bw
2
1 65
79 0
end_mutex_group
begin_mutex_group
bw
2
1 65
81 0
end_mutex_group
begin_mutex_group
bw
2
1 65
83 0
end_mutex_group
begin_mutex_group
bw
2
1 65
85 0
end_mutex_group
begin_mutex_group
bw
2
1 65
87 0
end_mutex_group
begin_mutex_group
bw
2
1 65
89 0
end_mutex_group
begin_mutex_group
bw
2
1 65
91 0
end_mutex_group
begin_mutex_group
bw
2
1 65
93 0
end_mutex_group
begin_mutex_group
bw
2
1 65
95 0
end_mutex_group
begin_mutex_group
bw
2
1 65
97 0
end_mutex_group
begin_mutex_group
bw
2
1 65
99 0
end_mutex_group
begin_mutex_group
bw
2
1 65
101 0
end_mutex_group
begin_mutex_group
bw
2
1 65
103 0
end_mutex_group
begin_mutex_group
bw
2
1 65
105 0
end_mutex_group
begin_mutex_group
bw
2
1 65
107 0
end_mutex_group
begin_mutex_group
bw
2
1 65
109 0
end_mutex_group
begin_mutex_group
bw
2
1 65
111 0
end_mutex_group
begin_mutex_group
bw
2
1 65
113 0
end_mutex_group
begin_mutex_group
bw
2
1 65
115 0
end_mutex_group
begin_mutex_group
bw
2
1 65
117 0
end_mutex_group
begin_mutex_group
bw
2
1 65
119 0
end_mutex_group
begin_mutex_group
bw
2
1 65
121 0
end_mutex_group
begin_mutex_group
bw
2
1 65
123 0
end_mutex_group
begin_mutex_group
bw
2
1 65
125 0
end_mutex_group
begin_mutex_group
bw
2
1 65
127 0
end_mutex_group
begin_mutex_group
bw
2
1 65
129 0
end_mutex_group
begin_mutex_group
bw
2
1 65
131 0
end_mutex_group
begin_mutex_group
bw
2
1 65
133 0
end_mutex_group
begin_mutex_group
bw
2
1 65
135 0
end_mutex_group
begin_mutex_group
bw
2
1 65
137 0
end_mutex_group
begin_mutex_group
bw
2
1 65
139 0
end_mutex_group
begin_mutex_group
bw
2
1 65
141 0
end_mutex_group
begin_mutex_group
bw
2
1 65
143 0
end_mutex_group
begin_mutex_group
bw
2
1 65
145 0
end_mutex_group
begin_mutex_group
bw
2
1 65
147 0
end_mutex_group
begin_mutex_group
bw
2
1 65
149 0
end_mutex_group
begin_mutex_group
bw
2
1 65
151 0
end_mutex_group
begin_mutex_group
bw
2
1 65
153 0
end_mutex_group
begin_mutex_group
bw
2
1 65
155 0
end_mutex_group
begin_mutex_group
bw
2
1 65
157 0
end_mutex_group
begin_mutex_group
bw
2
1 65
159 0
end_mutex_group
begin_mutex_group
bw
2
1 65
161 0
end_mutex_group
begin_mutex_group
bw
2
1 65
163 0
end_mutex_group
begin_mutex_group
bw
2
1 65
165 0
end_mutex_group
begin_mutex_group
bw
2
1 65
167 0
end_mutex_group
begin_mutex_group
bw
2
1 65
169 0
end_mutex_group
begin_mutex_group
bw
2
1 65
171 0
end_mutex_group
begin_mutex_group
bw
2
1 65
173 0
end_mutex_group
begin_mutex_group
bw
2
1 65
175 0
end_mutex_group
begin_mutex_group
bw
2
1 65
177 0
end_mutex_group
begin_mutex_group
bw
2
1 65
179 0
end_mutex_group
begin_mutex_group
bw
2
1 65
181 0
end_mutex_group
begin_mutex_group
bw
2
1 65
183 0
end_mutex_group
begin_mutex_group
bw
2
1 65
185 0
end_mutex_group
begin_mutex_group
bw
2
1 65
187 0
end_mutex_group
begin_mutex_group
bw
2
1 65
189 0
end_mutex_group
begin_mutex_group
bw
2
1 65
191 0
end_mutex_group
begin_mutex_group
bw
2
1 65
193 0
end_mutex_group
begin_mutex_group
bw
2
1 65
195 0
end_mutex_group
begin_mutex_group
bw
2
1 65
197 0
end_mutex_group
begin_mutex_group
bw
2
1 65
199 0
end_mutex_group
begin_mutex_group
bw
2
1 65
201 0
end_mutex_group
begin_mutex_group
bw
2
1 65
203 0
end_mutex_group
begin_mutex_group
bw
2
1 65
205 0
end_mutex_group
begin_mutex_group
bw
2
1 65
207 0
end_mutex_group
begin_mutex_group
bw
2
1 65
209 0
end_mutex_group
begin_mutex_group
bw
2
1 65
211 0
end_mutex_group
begin_mutex_group
bw
2
1 65
213 0
end_mutex_group
begin_mutex_group
bw
2
1 65
215 0
end_mutex_group
begin_mutex_group
bw
2
1 65
217 0
end_mutex_group
begin_mutex_group
bw
2
1 65
219 0
end_mutex_group
begin_mutex_group
bw
2
1 65
221 0
end_mutex_group
begin_mutex_group
bw
2
1 65
223 0
end_mutex_group
begin_mutex_group
bw
2
1 65
225 0
end_mutex_group
begin_mutex_group
bw
2
1 65
227 0
end_mutex_group
begin_mutex_group
bw
2
1 65
229 0
end_mutex_group
begin_mutex_group
bw
2
1 65
231 0
end_mutex_group
begin_mutex_group
bw
2
1 65
233 0
end_mutex_group
begin_mutex_group
bw
2
1 65
235 0
end_mutex_group
begin_mutex_group
bw
2
1 65
237 0
end_mutex_group
begin_mutex_group
bw
2
1 65
239 0
end_mutex_group
begin_mutex_group
bw
2
1 65
241 0
end_mutex_group
begin_mutex_group
bw
2
1 65
243 0
end_mutex_group
begin_mutex_group
bw
2
1 65
245 0
end_mutex_group
begin_mutex_group
bw
2
1 65
247 0
end_mutex_group
begin_mutex_group
bw
2
1 65
249 0
end_mutex_group
begin_mutex_group
bw
2
1 65
251 0
end_mutex_group
begin_mutex_group
bw
2
1 65
253 0
end_mutex_group
begin_mutex_group
bw
2
1 65
255 0
end_mutex_group
begin_mutex_group
bw
2
1 65
257 0
end_mutex_group
begin_mutex_group
bw
2
1 65
259 0
end_mutex_group
begin_mutex_group
bw
2
1 66
3 0
end_mutex_group
begin_mutex_group
bw
2
1 66
5 0
end_mutex_group
begin_mutex_group
bw
2
1 66
7 0
end_mutex_group
begin_mutex_group
bw
2
1 66
9 0
end_mutex_group
begin_mutex_group
bw
2
1 66
11 0
end_mutex_group
begin_mutex_group
bw
2
1 66
13 0
end_mutex_group
begin_mutex_group
bw
2
1 66
15 0
end_mutex_group
begin_mutex_group
bw
2
1 66
17 0
end_mutex_group
begin_mutex_group
bw
2
1 66
19 0
end_mutex_group
begin_mutex_group
bw
2
1 66
21 0
end_mutex_group
begin_mutex_group
bw
2
1 66
23 0
end_mutex_group
begin_mutex_group
bw
2
1 66
25 0
end_mutex_group
begin_mutex_group
bw
2
1 66
27 0
end_mutex_group
begin_mutex_group
bw
2
1 66
29 0
end_mutex_group
begin_mutex_group
bw
2
1 66
31 0
end_mutex_group
begin_mutex_group
bw
2
1 66
33 0
end_mutex_group
begin_mutex_group
bw
2
1 66
35 0
end_mutex_group
begin_mutex_group
bw
2
1 66
37 0
end_mutex_group
begin_mutex_group
bw
2
1 66
39 0
end_mutex_group
begin_mutex_group
bw
2
1 66
41 0
end_mutex_group
begin_mutex_group
bw
2
1 66
43 0
end_mutex_group
begin_mutex_group
bw
2
1 66
45 0
end_mutex_group
begin_mutex_group
bw
2
1 66
47 0
end_mutex_group
begin_mutex_group
bw
2
1 66
49 0
end_mutex_group
begin_mutex_group
bw
2
1 66
51 0
end_mutex_group
begin_mutex_group
bw
2
1 66
53 0
end_mutex_group
begin_mutex_group
bw
2
1 66
55 0
end_mutex_group
begin_mutex_group
bw
2
1 66
57 0
end_mutex_group
begin_mutex_group
bw
2
1 66
59 0
end_mutex_group
begin_mutex_group
bw
2
1 66
61 0
end_mutex_group
begin_mutex_group
bw
2
1 66
63 0
end_mutex_group
begin_mutex_group
bw
2
1 66
65 0
end_mutex_group
begin_mutex_group
bw
2
1 66
67 0
end_mutex_group
begin_mutex_group
bw
2
1 66
69 0
end_mutex_group
begin_mutex_group
bw
2
1 66
71 0
end_mutex_group
begin_mutex_group
bw
2
1 66
73 0
end_mutex_group
begin_mutex_group
bw
2
1 66
75 0
end_mutex_group
begin_mutex_group
bw
2
1 66
77 0
end_mutex_group
begin_mutex_group
bw
2
1 66
79 0
end_mutex_group
begin_mutex_group
bw
2
1 66
81 0
end_mutex_group
begin_mutex_group
bw
2
1 66
83 0
end_mutex_group
begin_mutex_group
bw
2
1 66
85 0
end_mutex_group
begin_mutex_group
bw
2
1 66
87 0
end_mutex_group
begin_mutex_group
bw
2
1 66
89 0
end_mutex_group
begin_mutex_group
bw
2
1 66
91 0
end_mutex_group
begin_mutex_group
bw
2
1 66
93 0
end_mutex_group
begin_mutex_group
bw
2
1 66
95 0
end_mutex_group
begin_mutex_group
bw
2
1 66
97 0
end_mutex_group
begin_mutex_group
bw
2
1 66
99 0
end_mutex_group
begin_mutex_group
bw
2
1 66
101 0
end_mutex_group
begin_mutex_group
bw
2
1 66
103 0
end_mutex_group
begin_mutex_group
bw
2
1 66
105 0
end_mutex_group
begin_mutex_group
bw
2
1 66
107 0
end_mutex_group
begin_mutex_group
bw
2
1 66
109 0
end_mutex_group
begin_mutex_group
bw
2
1 66
111 0
end_mutex_group
begin_mutex_group
bw
2
1 66
113 0
end_mutex_group
begin_mutex_group
bw
2
1 66
115 0
end_mutex_group
begin_mutex_group
bw
2
1 66
117 0
end_mutex_group
begin_mutex_group
bw
2
1 66
119 0
end_mutex_group
begin_mutex_group
bw
2
1 66
121 0
end_mutex_group
begin_mutex_group
bw
2
1 66
123 0
end_mutex_group
begin_mutex_group
bw
2
1 66
125 0
end_mutex_group
begin_mutex_group
bw
2
1 66
127 0
end_mutex_group
begin_mutex_group
bw
2
1 66
129 0
end_mutex_group
begin_mutex_group
bw
2
1 66
131 0
end_mutex_group
begin_mutex_group
bw
2
1 66
133 0
end_mutex_group
begin_mutex_group
bw
2
1 66
135 0
end_mutex_group
begin_mutex_group
bw
2
1 66
137 0
end_mutex_group
begin_mutex_group
bw
2
1 66
139 0
end_mutex_group
begin_mutex_group
bw
2
1 66
141 0
end_mutex_group
begin_mutex_group
bw
2
1 66
143 0
end_mutex_group
begin_mutex_group
bw
2
1 66
145 0
end_mutex_group
begin_mutex_group
bw
2
1 66
147 0
end_mutex_group
begin_mutex_group
bw
2
1 66
149 0
end_mutex_group
begin_mutex_group
bw
2
1 66
151 0
end_mutex_group
begin_mutex_group
bw
2
1 66
153 0
end_mutex_group
begin_mutex_group
bw
2
1 66
155 0
end_mutex_group
begin_mutex_group
bw
2
1 66
157 0
end_mutex_group
begin_mutex_group
bw
2
1 66
159 0
end_mutex_group
begin_mutex_group
bw
2
1 66
161 0
end_mutex_group
begin_mutex_group
bw
2
1 66
163 0
end_mutex_group
begin_mutex_group
bw
2
1 66
165 0
end_mutex_group
begin_mutex_group
bw
2
1 66
167 0
end_mutex_group
begin_mutex_group
bw
2
1 66
169 0
end_mutex_group
begin_mutex_group
bw
2
1 66
171 0
end_mutex_group
begin_mutex_group
bw
2
1 66
173 0
end_mutex_group
begin_mutex_group
bw
2
1 66
175 0
end_mutex_group
begin_mutex_group
bw
2
1 66
177 0
end_mutex_group
begin_mutex_group
bw
2
1 66
179 0
end_mutex_group
begin_mutex_group
bw
2
1 66
181 0
end_mutex_group
begin_mutex_group
bw
2
1 66
183 0
end_mutex_group
begin_mutex_group
bw
2
1 66
185 0
end_mutex_group
begin_mutex_group
bw
2
1 66
187 0
end_mutex_group
begin_mutex_group
bw
2
1 66
189 0
end_mutex_group
begin_mutex_group
bw
2
1 66
191 0
end_mutex_group
begin_mutex_group
bw
2
1 66
193 0
end_mutex_group
begin_mutex_group
bw
2
1 66
195 0
end_mutex_group
begin_mutex_group
bw
2
1 66
197 0
end_mutex_group
begin_mutex_group
bw
2
1 66
199 0
end_mutex_group
begin_mutex_group
bw
2
1 66
201 0
end_mutex_group
begin_mutex_group
bw
2
1 66
203 0
end_mutex_group
begin_mutex_group
bw
2
1 66
205 0
end_mutex_group
begin_mutex_group
bw
2
1 66
207 0
end_mutex_group
begin_mutex_group
bw
2
1 66
209 0
end_mutex_group
begin_mutex_group
bw
2
1 66
211 0
end_mutex_group
begin_mutex_group
bw
2
1 66
213 0
end_mutex_group
begin_mutex_group
bw
2
1 66
215 0
end_mutex_group
begin_mutex_group
bw
2
1 66
217 0
end_mutex_group
begin_mutex_group
bw
2
1 66
219 0
end_mutex_group
begin_mutex_group
bw
2
1 66
221 0
end_mutex_group
begin_mutex_group
bw
2
1 66
223 0
end_mutex_group
begin_mutex_group
bw
2
1 66
225 0
end_mutex_group
begin_mutex_group
bw
2
1 66
227 0
end_mutex_group
begin_mutex_group
bw
2
1 66
229 0
end_mutex_group
begin_mutex_group
bw
2
1 66
231 0
end_mutex_group
begin_mutex_group
bw
2
1 66
233 0
end_mutex_group
begin_mutex_group
bw
2
1 66
235 0
end_mutex_group
begin_mutex_group
bw
2
1 66
237 0
end_mutex_group
begin_mutex_group
bw
2
1 66
239 0
end_mutex_group
begin_mutex_group
bw
2
1 66
241 0
end_mutex_group
begin_mutex_group
bw
2
1 66
243 0
end_mutex_group
begin_mutex_group
bw
2
1 66
245 0
end_mutex_group
begin_mutex_group
bw
2
1 66
247 0
end_mutex_group
begin_mutex_group
bw
2
1 66
249 0
end_mutex_group
begin_mutex_group
bw
2
1 66
251 0
end_mutex_group
begin_mutex_group
bw
2
1 66
253 0
end_mutex_group
begin_mutex_group
bw
2
1 66
255 0
end_mutex_group
begin_mutex_group
bw
2
1 66
257 0
end_mutex_group
begin_mutex_group
bw
2
1 66
259 0
end_mutex_group
begin_mutex_group
bw
2
1 67
3 0
end_mutex_group
begin_mutex_group
bw
2
1 67
5 0
end_mutex_group
begin_mutex_group
bw
2
1 67
7 0
end_mutex_group
begin_mutex_group
bw
2
1 67
9 0
end_mutex_group
begin_mutex_group
bw
2
1 67
11 0
end_mutex_group
begin_mutex_group
bw
2
1 67
13 0
end_mutex_group
begin_mutex_group
bw
2
1 67
15 0
end_mutex_group
begin_mutex_group
bw
2
1 67
17 0
end_mutex_group
begin_mutex_group
bw
2
1 67
19 0
end_mutex_group
begin_mutex_group
bw
2
1 67
21 0
end_mutex_group
begin_mutex_group
bw
2
1 67
23 0
end_mutex_group
begin_mutex_group
bw
2
1 67
25 0
end_mutex_group
begin_mutex_group
bw
2
1 67
27 0
end_mutex_group
begin_mutex_group
bw
2
1 67
29 0
end_mutex_group
begin_mutex_group
bw
2
1 67
31 0
end_mutex_group
begin_mutex_group
bw
2
1 67
33 0
end_mutex_group
begin_mutex_group
bw
2
1 67
35 0
end_mutex_group
begin_mutex_group
bw
2
1 67
37 0
end_mutex_group
begin_mutex_group
bw
2
1 67
39 0
end_mutex_group
begin_mutex_group
bw
2
1 67
41 0
end_mutex_group
begin_mutex_group
bw
2
1 67
43 0
end_mutex_group
begin_mutex_group
bw
2
1 67
45 0
end_mutex_group
begin_mutex_group
bw
2
1 67
47 0
end_mutex_group
begin_mutex_group
bw
2
1 67
49 0
end_mutex_group
begin_mutex_group
bw
2
1 67
51 0
end_mutex_group
begin_mutex_group
bw
2
1 67
53 0
end_mutex_group
begin_mutex_group
bw
2
1 67
55 0
end_mutex_group
begin_mutex_group
bw
2
1 67
57 0
end_mutex_group
begin_mutex_group
bw
2
1 67
59 0
end_mutex_group
begin_mutex_group
bw
2
1 67
61 0
end_mutex_group
begin_mutex_group
bw
2
1 67
63 0
end_mutex_group
begin_mutex_group
bw
2
1 67
65 0
end_mutex_group
begin_mutex_group
bw
2
1 67
67 0
end_mutex_group
begin_mutex_group
bw
2
1 67
69 0
end_mutex_group
begin_mutex_group
bw
2
1 67
71 0
end_mutex_group
begin_mutex_group
bw
2
1 67
73 0
end_mutex_group
begin_mutex_group
bw
2
1 67
75 0
end_mutex_group
begin_mutex_group
bw
2
1 67
77 0
end_mutex_group
begin_mutex_group
bw
2
1 67
79 0
end_mutex_group
begin_mutex_group
bw
2
1 67
81 0
end_mutex_group
begin_mutex_group
bw
2
1 67
83 0
end_mutex_group
begin_mutex_group
bw
2
1 67
85 0
end_mutex_group
begin_mutex_group
bw
2
1 67
87 0
end_mutex_group
begin_mutex_group
bw
2
1 67
89 0
end_mutex_group
begin_mutex_group
bw
2
1 67
91 0
end_mutex_group
begin_mutex_group
bw
2
1 67
93 0
end_mutex_group
begin_mutex_group
bw
2
1 67
95 0
end_mutex_group
begin_mutex_group
bw
2
1 67
97 0
end_mutex_group
begin_mutex_group
bw
2
1 67
99 0
end_mutex_group
begin_mutex_group
bw
2
1 67
101 0
end_mutex_group
begin_mutex_group
bw
2
1 67
103 0
end_mutex_group
begin_mutex_group
bw
2
1 67
105 0
end_mutex_group
begin_mutex_group
bw
2
1 67
107 0
end_mutex_group
begin_mutex_group
bw
2
1 67
109 0
end_mutex_group
begin_mutex_group
bw
2
1 67
111 0
end_mutex_group
begin_mutex_group
bw
2
1 67
113 0
end_mutex_group
begin_mutex_group
bw
2
1 67
115 0
end_mutex_group
begin_mutex_group
bw
2
1 67
117 0
end_mutex_group
begin_mutex_group
bw
2
1 67
119 0
end_mutex_group
begin_mutex_group
bw
2
1 67
121 0
end_mutex_group
begin_mutex_group
bw
2
1 67
123 0
end_mutex_group
begin_mutex_group
bw
2
1 67
125 0
end_mutex_group
begin_mutex_group
bw
2
1 67
127 0
end_mutex_group
begin_mutex_group
bw
2
1 67
129 0
end_mutex_group
begin_mutex_group
bw
2
1 67
131 0
end_mutex_group
begin_mutex_group
bw
2
1 67
133 0
end_mutex_group
begin_mutex_group
bw
2
1 67
135 0
end_mutex_group
begin_mutex_group
bw
2
1 67
137 0
end_mutex_group
begin_mutex_group
bw
2
1 67
139 0
end_mutex_group
begin_mutex_group
bw
2
1 67
141 0
end_mutex_group
begin_mutex_group
bw
2
1 67
143 0
end_mutex_group
begin_mutex_group
bw
2
1 67
145 0
end_mutex_group
begin_mutex_group
bw
2
1 67
147 0
end_mutex_group
begin_mutex_group
bw
2
1 67
149 0
end_mutex_group
begin_mutex_group
bw
2
1 67
151 0
end_mutex_group
begin_mutex_group
bw
2
1 67
153 0
end_mutex_group
begin_mutex_group
bw
2
1 67
155 0
end_mutex_group
begin_mutex_group
bw
2
1 67
157 0
end_mutex_group
begin_mutex_group
bw
2
1 67
159 0
end_mutex_group
begin_mutex_group
bw
2
1 67
161 0
end_mutex_group
begin_mutex_group
bw
2
1 67
163 0
end_mutex_group
begin_mutex_group
bw
2
1 67
165 0
end_mutex_group
begin_mutex_group
bw
2
1 67
167 0
end_mutex_group
begin_mutex_group
bw
2
1 67
169 0
end_mutex_group
begin_mutex_group
bw
2
1 67
171 0
end_mutex_group
begin_mutex_group
bw
2
1 67
173 0
end_mutex_group
begin_mutex_group
bw
2
1 67
175 0
end_mutex_group
begin_mutex_group
bw
2
1 67
177 0
end_mutex_group
begin_mutex_group
bw
2
1 67
179 0
end_mutex_group
begin_mutex_group
bw
2
1 67
181 0
end_mutex_group
begin_mutex_group
bw
2
1 67
183 0
end_mutex_group
begin_mutex_group
bw
2
1 67
185 0
end_mutex_group
begin_mutex_group
bw
2
1 67
187 0
end_mutex_group
begin_mutex_group
bw
2
1 67
189 0
end_mutex_group
begin_mutex_group
bw
2
1 67
191 0
end_mutex_group
begin_mutex_group
bw
2
1 67
193 0
end_mutex_group
begin_mutex_group
bw
2
1 67
195 0
end_mutex_group
begin_mutex_group
bw
2
1 67
197 0
end_mutex_group
begin_mutex_group
bw
2
1 67
199 0
end_mutex_group
begin_mutex_group
bw
2
1 67
201 0
end_mutex_group
begin_mutex_group
bw
2
1 67
203 0
end_mutex_group
begin_mutex_group
bw
2
1 67
205 0
end_mutex_group
begin_mutex_group
bw
2
1 67
207 0
end_mutex_group
begin_mutex_group
bw
2
1 67
209 0
end_mutex_group
begin_mutex_group
bw
2
1 67
211 0
end_mutex_group
begin_mutex_group
bw
2
1 67
213 0
end_mutex_group
begin_mutex_group
bw
2
1 67
215 0
end_mutex_group
begin_mutex_group
bw
2
1 67
217 0
end_mutex_group
begin_mutex_group
bw
2
1 67
219 0
end_mutex_group
begin_mutex_group
bw
2
1 67
221 0
end_mutex_group
begin_mutex_group
bw
2
1 67
223 0
end_mutex_group
begin_mutex_group
bw
2
1 67
225 0
end_mutex_group
begin_mutex_group
bw
2
1 67
227 0
end_mutex_group
begin_mutex_group
bw
2
1 67
229 0
end_mutex_group
begin_mutex_group
bw
2
1 67
231 0
end_mutex_group
begin_mutex_group
bw
2
1 67
233 0
end_mutex_group
begin_mutex_group
bw
2
1 67
235 0
end_mutex_group
begin_mutex_group
bw
2
1 67
237 0
end_mutex_group
begin_mutex_group
bw
2
1 67
239 0
end_mutex_group
begin_mutex_group
bw
2
1 67
241 0
end_mutex_group
begin_mutex_group
bw
2
1 67
243 0
end_mutex_group
begin_mutex_group
bw
2
1 67
245 0
end_mutex_group
begin_mutex_group
bw
2
1 67
247 0
end_mutex_group
begin_mutex_group
bw
2
1 67
249 0
end_mutex_group
begin_mutex_group
bw
2
1 67
251 0
end_mutex_group
begin_mutex_group
bw
2
1 67
253 0
end_mutex_group
begin_mutex_group
bw
2
1 67
255 0
end_mutex_group
begin_mutex_group
bw
2
1 67
257 0
end_mutex_group
begin_mutex_group
bw
2
1 67
259 0
end_mutex_group
begin_mutex_group
bw
2
1 68
3 0
end_mutex_group
begin_mutex_group
bw
2
1 68
5 0
end_mutex_group
begin_mutex_group
bw
2
1 68
7 0
end_mutex_group
begin_mutex_group
bw
2
1 68
9 0
end_mutex_group
begin_mutex_group
bw
2
1 68
11 0
end_mutex_group
begin_mutex_group
bw
2
1 68
13 0
end_mutex_group
begin_mutex_group
bw
2
1 68
15 0
end_mutex_group
begin_mutex_group
bw
2
1 68
17 0
end_mutex_group
begin_mutex_group
bw
2
1 68
19 0
end_mutex_group
begin_mutex_group
bw
2
1 68
21 0
end_mutex_group
begin_mutex_group
bw
2
1 68
23 0
end_mutex_group
begin_mutex_group
bw
2
1 68
25 0
end_mutex_group
begin_mutex_group
bw
2
1 68
27 0
end_mutex_group
begin_mutex_group
bw
2
1 68
29 0
end_mutex_group
begin_mutex_group
bw
2
1 68
31 0
end_mutex_group
begin_mutex_group
bw
2
1 68
33 0
end_mutex_group
begin_mutex_group
bw
2
1 68
35 0
end_mutex_group
begin_mutex_group
bw
2
1 68
37 0
end_mutex_group
begin_mutex_group
bw
2
1 68
39 0
end_mutex_group
begin_mutex_group
bw
2
1 68
41 0
end_mutex_group
begin_mutex_group
bw
2
1 68
43 0
end_mutex_group
begin_mutex_group
bw
2
1 68
45 0
end_mutex_group
begin_mutex_group
bw
2
1 68
47 0
end_mutex_group
begin_mutex_group
bw
2
1 68
49 0
end_mutex_group
begin_mutex_group
bw
2
1 68
51 0
end_mutex_group
begin_mutex_group
bw
2
1 68
53 0
end_mutex_group
begin_mutex_group
bw
2
1 68
55 0
end_mutex_group
begin_mutex_group
bw
2
1 68
57 0
end_mutex_group
begin_mutex_group
bw
2
1 68
59 0
end_mutex_group
begin_mutex_group
bw
2
1 68
61 0
end_mutex_group
begin_mutex_group
bw
2
1 68
63 0
end_mutex_group
begin_mutex_group
bw
2
1 68
65 0
end_mutex_group
begin_mutex_group
bw
2
1 68
67 0
end_mutex_group
begin_mutex_group
bw
2
1 68
69 0
end_mutex_group
begin_mutex_group
bw
2
1 68
71 0
end_mutex_group
begin_mutex_group
bw
2
1 68
73 0
end_mutex_group
begin_mutex_group
bw
2
1 68
75 0
end_mutex_group
begin_mutex_group
bw
2
1 68
77 0
end_mutex_group
begin_mutex_group
bw
2
1 68
79 0
end_mutex_group
begin_mutex_group
bw
2
1 68
81 0
end_mutex_group
begin_mutex_group
bw
2
1 68
83 0
end_mutex_group
begin_mutex_group
bw
2
1 68
85 0
end_mutex_group
begin_mutex_group
bw
2
1 68
87 0
end_mutex_group
begin_mutex_group
bw
2
1 68
89 0
end_mutex_group
begin_mutex_group
bw
2
1 68
91 0
end_mutex_group
begin_mutex_group
bw
2
1 68
93 0
end_mutex_group
begin_mutex_group
bw
2
1 68
95 0
end_mutex_group
begin_mutex_group
bw
2
1 68
97 0
end_mutex_group
begin_mutex_group
bw
2
1 68
99 0
end_mutex_group
begin_mutex_group
bw
2
1 68
101 0
end_mutex_group
begin_mutex_group
bw
2
1 68
103 0
end_mutex_group
begin_mutex_group
bw
2
1 68
105 0
end_mutex_group
begin_mutex_group
bw
2
1 68
107 0
end_mutex_group
begin_mutex_group
bw
2
1 68
109 0
end_mutex_group
begin_mutex_group
bw
2
1 68
111 0
end_mutex_group
begin_mutex_group
bw
2
1 68
113 0
end_mutex_group
begin_mutex_group
bw
2
1 68
115 0
end_mutex_group
begin_mutex_group
bw
2
1 68
117 0
end_mutex_group
begin_mutex_group
bw
2
1 68
119 0
end_mutex_group
begin_mutex_group
bw
2
1 68
121 0
end_mutex_group
begin_mutex_group
bw
2
1 68
123 0
end_mutex_group
begin_mutex_group
bw
2
1 68
125 0
end_mutex_group
begin_mutex_group
bw
2
1 68
127 0
end_mutex_group
begin_mutex_group
bw
2
1 68
129 0
end_mutex_group
begin_mutex_group
bw
2
1 68
131 0
end_mutex_group
begin_mutex_group
bw
2
1 68
133 0
end_mutex_group
begin_mutex_group
bw
2
1 68
135 0
end_mutex_group
begin_mutex_group
bw
2
1 68
137 0
end_mutex_group
begin_mutex_group
bw
2
1 68
139 0
end_mutex_group
begin_mutex_group
bw
2
1 68
141 0
end_mutex_group
begin_mutex_group
bw
2
1 68
143 0
end_mutex_group
begin_mutex_group
bw
2
1 68
145 0
end_mutex_group
begin_mutex_group
bw
2
1 68
147 0
end_mutex_group
begin_mutex_group
bw
2
1 68
149 0
end_mutex_group
begin_mutex_group
bw
2
1 68
151 0
end_mutex_group
begin_mutex_group
bw
2
1 68
153 0
end_mutex_group
begin_mutex_group
bw
2
1 68
155 0
end_mutex_group
begin_mutex_group
bw
2
1 68
157 0
end_mutex_group
begin_mutex_group
bw
2
1 68
159 0
end_mutex_group
begin_mutex_group
bw
2
1 68
161 0
end_mutex_group
begin_mutex_group
bw
2
1 68
163 0
end_mutex_group
begin_mutex_group
bw
2
1 68
165 0
end_mutex_group
begin_mutex_group
bw
2
1 68
167 0
end_mutex_group
begin_mutex_group
bw
2
1 68
169 0
end_mutex_group
begin_mutex_group
bw
2
1 68
171 0
end_mutex_group
begin_mutex_group
bw
2
1 68
173 0
end_mutex_group
begin_mutex_group
bw
2
1 68
175 0
end_mutex_group
begin_mutex_group
bw
2
1 68
177 0
end_mutex_group
begin_mutex_group
bw
2
1 68
179 0
end_mutex_group
begin_mutex_group
bw
2
1 68
181 0
end_mutex_group
begin_mutex_group
bw
2
1 68
183 0
end_mutex_group
begin_mutex_group
bw
2
1 68
185 0
end_mutex_group
begin_mutex_group
bw
2
1 68
187 0
end_mutex_group
begin_mutex_group
bw
2
1 68
189 0
end_mutex_group
begin_mutex_group
bw
2
1 68
191 0
end_mutex_group
begin_mutex_group
bw
2
1 68
193 0
end_mutex_group
begin_mutex_group
bw
2
1 68
195 0
end_mutex_group
begin_mutex_group
bw
2
1 68
197 0
end_mutex_group
begin_mutex_group
bw
2
1 68
199 0
end_mutex_group
begin_mutex_group
bw
2
1 68
201 0
end_mutex_group
begin_mutex_group
bw
2
1 68
203 0
end_mutex_group
begin_mutex_group
bw
2
1 68
205 0
end_mutex_group
begin_mutex_group
bw
2
1 68
207 0
end_mutex_group
begin_mutex_group
bw
2
1 68
209 0
end_mutex_group
begin_mutex_group
bw
2
1 68
211 0
end_mutex_group
begin_mutex_group
bw
2
1 68
213 0
end_mutex_group
begin_mutex_group
bw
2
1 68
215 0
end_mutex_group
begin_mutex_group
bw
2
1 68
217 0
end_mutex_group
begin_mutex_group
bw
2
1 68
219 0
end_mutex_group
begin_mutex_group
bw
2
1 68
221 0
end_mutex_group
begin_mutex_group
bw
2
1 68
223 0
end_mutex_group
begin_mutex_group
bw
2
1 68
225 0
end_mutex_group
begin_mutex_group
bw
2
1 68
227 0
end_mutex_group
begin_mutex_group
bw
2
1 68
229 0
end_mutex_group
begin_mutex_group
bw
2
1 68
231 0
end_mutex_group
begin_mutex_group
bw
2
1 68
233 0
end_mutex_group
begin_mutex_group
bw
2
1 68
235 0
end_mutex_group
begin_mutex_group
bw
2
1 68
237 0
end_mutex_group
begin_mutex_group
bw
2
1 68
239 0
end_mutex_group
begin_mutex_group
bw
2
1 68
241 0
end_mutex_group
begin_mutex_group
bw
2
1 68
243 0
end_mutex_group
begin_mutex_group
bw
2
1 68
245 0
end_mutex_group
begin_mutex_group
bw
2
1 68
247 0
end_mutex_group
begin_mutex_group
bw
2
1 68
249 0
end_mutex_group
begin_mutex_group
bw
2
1 68
251 0
end_mutex_group
begin_mutex_group
bw
2
1 68
253 0
end_mutex_group
begin_mutex_group
bw
2
1 68
255 0
end_mutex_group
begin_mutex_group
bw
2
1 68
257 0
end_mutex_group
begin_mutex_group
bw
2
1 68
259 0
end_mutex_group
begin_mutex_group
bw
2
1 69
3 0
end_mutex_group
begin_mutex_group
bw
2
1 69
5 0
end_mutex_group
begin_mutex_group
bw
2
1 69
7 0
end_mutex_group
begin_mutex_group
bw
2
1 69
9 0
end_mutex_group
begin_mutex_group
bw
2
1 69
11 0
end_mutex_group
begin_mutex_group
bw
2
1 69
13 0
end_mutex_group
begin_mutex_group
bw
2
1 69
15 0
end_mutex_group
begin_mutex_group
bw
2
1 69
17 0
end_mutex_group
begin_mutex_group
bw
2
1 69
19 0
end_mutex_group
begin_mutex_group
bw
2
1 69
21 0
end_mutex_group
begin_mutex_group
bw
2
1 69
23 0
end_mutex_group
begin_mutex_group
bw
2
1 69
25 0
end_mutex_group
begin_mutex_group
bw
2
1 69
27 0
end_mutex_group
begin_mutex_group
bw
2
1 69
29 0
end_mutex_group
begin_mutex_group
bw
2
1 69
31 0
end_mutex_group
begin_mutex_group
bw
2
1 69
33 0
end_mutex_group
begin_mutex_group
bw
2
1 69
35 0
end_mutex_group
begin_mutex_group
bw
2
1 69
37 0
end_mutex_group
begin_mutex_group
bw
2
1 69
39 0
end_mutex_group
begin_mutex_group
bw
2
1 69
41 0
end_mutex_group
begin_mutex_group
bw
2
1 69
43 0
end_mutex_group
begin_mutex_group
bw
2
1 69
45 0
end_mutex_group
begin_mutex_group
bw
2
1 69
47 0
end_mutex_group
begin_mutex_group
bw
2
1 69
49 0
end_mutex_group
begin_mutex_group
bw
2
1 69
51 0
end_mutex_group
begin_mutex_group
bw
2
1 69
53 0
end_mutex_group
begin_mutex_group
bw
2
1 69
55 0
end_mutex_group
begin_mutex_group
bw
2
1 69
57 0
end_mutex_group
begin_mutex_group
bw
2
1 69
59 0
end_mutex_group
begin_mutex_group
bw
2
1 69
61 0
end_mutex_group
begin_mutex_group
bw
2
1 69
63 0
end_mutex_group
begin_mutex_group
bw
2
1 69
65 0
end_mutex_group
begin_mutex_group
bw
2
1 69
67 0
end_mutex_group
begin_mutex_group
bw
2
1 69
69 0
end_mutex_group
begin_mutex_group
bw
2
1 69
71 0
end_mutex_group
begin_mutex_group
bw
2
1 69
73 0
end_mutex_group
begin_mutex_group
bw
2
1 69
75 0
end_mutex_group
begin_mutex_group
bw
2
1 69
77 0
end_mutex_group
begin_mutex_group
bw
2
1 69
79 0
end_mutex_group
begin_mutex_group
bw
2
1 69
81 0
end_mutex_group
begin_mutex_group
bw
2
1 69
83 0
end_mutex_group
begin_mutex_group
bw
2
1 69
85 0
end_mutex_group
begin_mutex_group
bw
2
1 69
87 0
end_mutex_group
begin_mutex_group
bw
2
1 69
89 0
end_mutex_group
begin_mutex_group
bw
2
1 69
91 0
end_mutex_group
begin_mutex_group
bw
2
1 69
93 0
end_mutex_group
begin_mutex_group
bw
2
1 69
95 0
end_mutex_group
begin_mutex_group
bw
2
1 69
97 0
end_mutex_group
begin_mutex_group
bw
2
1 69
99 0
end_mutex_group
begin_mutex_group
bw
2
1 69
101 0
end_mutex_group
begin_mutex_group
bw
2
1 69
103 0
end_mutex_group
begin_mutex_group
bw
2
1 69
105 0
end_mutex_group
begin_mutex_group
bw
2
1 69
107 0
end_mutex_group
begin_mutex_group
bw
2
1 69
109 0
end_mutex_group
begin_mutex_group
bw
2
1 69
111 0
end_mutex_group
begin_mutex_group
bw
2
1 69
113 0
end_mutex_group
begin_mutex_group
bw
2
1 69
115 0
end_mutex_group
begin_mutex_group
bw
2
1 69
117 0
end_mutex_group
begin_mutex_group
bw
2
1 69
119 0
end_mutex_group
begin_mutex_group
bw
2
1 69
121 0
end_mutex_group
begin_mutex_group
bw
2
1 69
123 0
end_mutex_group
begin_mutex_group
bw
2
1 69
125 0
end_mutex_group
begin_mutex_group
bw
2
1 69
127 0
end_mutex_group
begin_mutex_group
bw
2
1 69
129 0
end_mutex_group
begin_mutex_group
bw
2
1 69
131 0
end_mutex_group
begin_mutex_group
bw
2
1 69
133 0
end_mutex_group
begin_mutex_group
bw
2
1 69
135 0
end_mutex_group
begin_mutex_group
bw
2
1 69
137 0
end_mutex_group
begin_mutex_group
bw
2
1 69
139 0
end_mutex_group
begin_mutex_group
bw
2
1 69
141 0
end_mutex_group
begin_mutex_group
bw
2
1 69
143 0
end_mutex_group
begin_mutex_group
bw
2
1 69
145 0
end_mutex_group
begin_mutex_group
bw
2
1 69
147 0
end_mutex_group
begin_mutex_group
bw
2
1 69
149 0
end_mutex_group
begin_mutex_group
bw
2
1 69
151 0
end_mutex_group
begin_mutex_group
bw
2
1 69
153 0
end_mutex_group
begin_mutex_group
bw
2
1 69
155 0
end_mutex_group
begin_mutex_group
bw
2
1 69
157 0
end_mutex_group
begin_mutex_group
bw
2
1 69
159 0
end_mutex_group
begin_mutex_group
bw
2
1 69
161 0
end_mutex_group
begin_mutex_group
bw
2
1 69
163 0
end_mutex_group
begin_mutex_group
bw
2
1 69
165 0
end_mutex_group
begin_mutex_group
bw
2
1 69
167 0
end_mutex_group
begin_mutex_group
bw
2
1 69
169 0
end_mutex_group
begin_mutex_group
bw
2
1 69
171 0
end_mutex_group
begin_mutex_group
bw
2
1 69
173 0
end_mutex_group
begin_mutex_group
bw
2
1 69
175 0
end_mutex_group
begin_mutex_group
bw
2
1 69
177 0
end_mutex_group
begin_mutex_group
bw
2
1 69
179 0
end_mutex_group
begin_mutex_group
bw
2
1 69
181 0
end_mutex_group
begin_mutex_group
bw
2
1 69
183 0
end_mutex_group
begin_mutex_group
bw
2
1 69
185 0
end_mutex_group
begin_mutex_group
bw
2
1 69
187 0
end_mutex_group
begin_mutex_group
bw
2
1 69
189 0
end_mutex_group
begin_mutex_group
bw
2
1 69
191 0
end_mutex_group
begin_mutex_group
bw
2
1 69
193 0
end_mutex_group
begin_mutex_group
bw
2
1 69
195 0
end_mutex_group
begin_mutex_group
bw
2
1 69
197 0
end_mutex_group
begin_mutex_group
bw
2
1 69
199 0
end_mutex_group
begin_mutex_group
bw
2
1 69
201 0
end_mutex_group
begin_mutex_group
bw
2
1 69
203 0
end_mutex_group
begin_mutex_group
bw
2
1 69
205 0
end_mutex_group
begin_mutex_group
bw
2
1 69
207 0
end_mutex_group
begin_mutex_group
bw
2
1 69
209 0
end_mutex_group
begin_mutex_group
bw
2
1 69
211 0
end_mutex_group
begin_mutex_group
bw
2
1 69
213 0
end_mutex_group
begin_mutex_group
bw
2
1 69
215 0
end_mutex_group
begin_mutex_group
bw
2
1 69
217 0
end_mutex_group
begin_mutex_group
bw
2
1 69
219 0
end_mutex_group
begin_mutex_group
bw
2
1 69
221 0
end_mutex_group
begin_mutex_group
bw
2
1 69
223 0
end_mutex_group
begin_mutex_group
bw
2
1 69
225 0
end_mutex_group
begin_mutex_group
bw
2
1 69
227 0
end_mutex_group
begin_mutex_group
bw
2
1 69
229 0
end_mutex_group
begin_mutex_group
bw
2
1 69
231 0
end_mutex_group
begin_mutex_group
bw
2
1 69
233 0
end_mutex_group
begin_mutex_group
bw
2
1 69
235 0
end_mutex_group
begin_mutex_group
bw
2
1 69
237 0
end_mutex_group
begin_mutex_group
bw
2
1 69
239 0
end_mutex_group
begin_mutex_group
bw
2
1 69
241 0
end_mutex_group
begin_mutex_group
bw
2
1 69
243 0
end_mutex_group
begin_mutex_group
bw
2
1 69
245 0
end_mutex_group
begin_mutex_group
bw
2
1 69
247 0
end_mutex_group
begin_mutex_group
bw
2
1 69
249 0
end_mutex_group
begin_mutex_group
bw
2
1 69
251 0
end_mutex_group
begin_mutex_group
bw
2
1 69
253 0
end_mutex_group
begin_mutex_group
bw
2
1 69
255 0
end_mutex_group
begin_mutex_group
bw
2
1 69
257 0
end_mutex_group
begin_mutex_group
bw
2
1 69
259 0
end_mutex_group
begin_mutex_group
bw
2
1 70
3 0
end_mutex_group
begin_mutex_group
bw
2
1 70
5 0
end_mutex_group
begin_mutex_group
bw
2
1 70
7 0
end_mutex_group
begin_mutex_group
bw
2
1 70
9 0
end_mutex_group
begin_mutex_group
bw
2
1 70
11 0
end_mutex_group
begin_mutex_group
bw
2
1 70
13 0
end_mutex_group
begin_mutex_group
bw
2
1 70
15 0
end_mutex_group
begin_mutex_group
bw
2
1 70
17 0
end_mutex_group
begin_mutex_group
bw
2
1 70
19 0
end_mutex_group
begin_mutex_group
bw
2
1 70
21 0
end_mutex_group
begin_mutex_group
bw
2
1 70
23 0
end_mutex_group
begin_mutex_group
bw
2
1 70
25 0
end_mutex_group
begin_mutex_group
bw
2
1 70
27 0
end_mutex_group
begin_mutex_group
bw
2
1 70
29 0
end_mutex_group
begin_mutex_group
bw
2
1 70
31 0
end_mutex_group
begin_mutex_group
bw
2
1 70
33 0
end_mutex_group
begin_mutex_group
bw
2
1 70
35 0
end_mutex_group
begin_mutex_group
bw
2
1 70
37 0
end_mutex_group
begin_mutex_group
bw
2
1 70
39 0
end_mutex_group
begin_mutex_group
bw
2
1 70
41 0
end_mutex_group
begin_mutex_group
bw
2
1 70
43 0
end_mutex_group
begin_mutex_group
bw
2
1 70
45 0
end_mutex_group
begin_mutex_group
bw
2
1 70
47 0
end_mutex_group
begin_mutex_group
bw
2
1 70
49 0
end_mutex_group
begin_mutex_group
bw
2
1 70
51 0
end_mutex_group
begin_mutex_group
bw
2
1 70
53 0
end_mutex_group
begin_mutex_group
bw
2
1 70
55 0
end_mutex_group
begin_mutex_group
bw
2
1 70
57 0
end_mutex_group
begin_mutex_group
bw
2
1 70
59 0
end_mutex_group
begin_mutex_group
bw
2
1 70
61 0
end_mutex_group
begin_mutex_group
bw
2
1 70
63 0
end_mutex_group
begin_mutex_group
bw
2
1 70
65 0
end_mutex_group
begin_mutex_group
bw
2
1 70
67 0
end_mutex_group
begin_mutex_group
bw
2
1 70
69 0
end_mutex_group
begin_mutex_group
bw
2
1 70
71 0
end_mutex_group
begin_mutex_group
bw
2
1 70
73 0
end_mutex_group
begin_mutex_group
bw
2
1 70
75 0
end_mutex_group
begin_mutex_group
bw
2
1 70
77 0
end_mutex_group
begin_mutex_group
bw
2
1 70
79 0
end_mutex_group
begin_mutex_group
bw
2
1 70
81 0
end_mutex_group
begin_mutex_group
bw
2
1 70
83 0
end_mutex_group
begin_mutex_group
bw
2
1 70
85 0
end_mutex_group
begin_mutex_group
bw
2
1 70
87 0
end_mutex_group
begin_mutex_group
bw
2
1 70
89 0
end_mutex_group
begin_mutex_group
bw
2
1 70
91 0
end_mutex_group
begin_mutex_group
bw
2
1 70
93 0
end_mutex_group
begin_mutex_group
bw
2
1 70
95 0
end_mutex_group
begin_mutex_group
bw
2
1 70
97 0
end_mutex_group
begin_mutex_group
bw
2
1 70
99 0
end_mutex_group
begin_mutex_group
bw
2
1 70
101 0
end_mutex_group
begin_mutex_group
bw
2
1 70
103 0
end_mutex_group
begin_mutex_group
bw
2
1 70
105 0
end_mutex_group
begin_mutex_group
bw
2
1 70
107 0
end_mutex_group
begin_mutex_group
bw
2
1 70
109 0
end_mutex_group
begin_mutex_group
bw
2
1 70
111 0
end_mutex_group
begin_mutex_group
bw
2
1 70
113 0
end_mutex_group
begin_mutex_group
bw
2
1 70
115 0
end_mutex_group
begin_mutex_group
bw
2
1 70
117 0
end_mutex_group
begin_mutex_group
bw
2
1 70
119 0
end_mutex_group
begin_mutex_group
bw
2
1 70
121 0
end_mutex_group
begin_mutex_group
bw
2
1 70
123 0
end_mutex_group
begin_mutex_group
bw
2
1 70
125 0
end_mutex_group
begin_mutex_group
bw
2
1 70
127 0
end_mutex_group
begin_mutex_group
bw
2
1 70
129 0
end_mutex_group
begin_mutex_group
bw
2
1 70
131 0
end_mutex_group
begin_mutex_group
bw
2
1 70
133 0
end_mutex_group
begin_mutex_group
bw
2
1 70
135 0
end_mutex_group
begin_mutex_group
bw
2
1 70
137 0
end_mutex_group
begin_mutex_group
bw
2
1 70
139 0
end_mutex_group
begin_mutex_group
bw
2
1 70
141 0
end_mutex_group
begin_mutex_group
bw
2
1 70
143 0
end_mutex_group
begin_mutex_group
bw
2
1 70
145 0
end_mutex_group
begin_mutex_group
bw
2
1 70
147 0
end_mutex_group
begin_mutex_group
bw
2
1 70
149 0
end_mutex_group
begin_mutex_group
bw
2
1 70
151 0
end_mutex_group
begin_mutex_group
bw
2
1 70
153 0
end_mutex_group
begin_mutex_group
bw
2
1 70
155 0
end_mutex_group
begin_mutex_group
bw
2
1 70
157 0
end_mutex_group
begin_mutex_group
bw
2
1 70
159 0
end_mutex_group
begin_mutex_group
bw
2
1 70
161 0
end_mutex_group
begin_mutex_group
bw
2
1 70
163 0
end_mutex_group
begin_mutex_group
bw
2
1 70
165 0
end_mutex_group
begin_mutex_group
bw
2
1 70
167 0
end_mutex_group
begin_mutex_group
bw
2
1 70
169 0
end_mutex_group
begin_mutex_group
bw
2
1 70
171 0
end_mutex_group
begin_mutex_group
bw
2
1 70
173 0
end_mutex_group
begin_mutex_group
bw
2
1 70
175 0
end_mutex_group
begin_mutex_group
bw
2
1 70
177 0
end_mutex_group
begin_mutex_group
bw
2
1 70
179 0
end_mutex_group
begin_mutex_group
bw
2
1 70
181 0
end_mutex_group
begin_mutex_group
bw
2
1 70
183 0
end_mutex_group
begin_mutex_group
bw
2
1 70
185 0
end_mutex_group
begin_mutex_group
bw
2
1 70
187 0
end_mutex_group
begin_mutex_group
bw
2
1 70
189 0
end_mutex_group
begin_mutex_group
bw
2
1 70
191 0
end_mutex_group
begin_mutex_group
bw
2
1 70
193 0
end_mutex_group
begin_mutex_group
bw
2
1 70
195 0
end_mutex_group
begin_mutex_group
bw
2
1 70
197 0
end_mutex_group
begin_mutex_group
bw
2
1 70
199 0
end_mutex_group
begin_mutex_group
bw
2
1 70
201 0
end_mutex_group
begin_mutex_group
bw
2
1 70
203 0
end_mutex_group
begin_mutex_group
bw
2
1 70
205 0
end_mutex_group
begin_mutex_group
bw
2
1 70
207 0
end_mutex_group
begin_mutex_group
bw
2
1 70
209 0
end_mutex_group
begin_mutex_group
bw
2
1 70
211 0
end_mutex_group
begin_mutex_group
bw
2
1 70
213 0
end_mutex_group
begin_mutex_group
bw
2
1 70
215 0
end_mutex_group
begin_mutex_group
bw
2
1 70
217 0
end_mutex_group
begin_mutex_group
bw
2
1 70
219 0
end_mutex_group
begin_mutex_group
bw
2
1 70
221 0
end_mutex_group
begin_mutex_group
bw
2
1 70
223 0
end_mutex_group
begin_mutex_group
bw
2
1 70
225 0
end_mutex_group
begin_mutex_group
bw
2
1 70
227 0
end_mutex_group
begin_mutex_group
bw
2
1 70
229 0
end_mutex_group
begin_mutex_group
bw
2
1 70
231 0
end_mutex_group
begin_mutex_group
bw
2
1 70
233 0
end_mutex_group
begin_mutex_group
bw
2
1 70
235 0
end_mutex_group
begin_mutex_group
bw
2
1 70
237 0
end_mutex_group
begin_mutex_group
bw
2
1 70
239 0
end_mutex_group
begin_mutex_group
bw
2
1 70
241 0
end_mutex_group
begin_mutex_group
bw
2
1 70
243 0
end_mutex_group
begin_mutex_group
bw
2
1 70
245 0
end_mutex_group
begin_mutex_group
bw
2
1 70
247 0
end_mutex_group
begin_mutex_group
bw
2
1 70
249 0
end_mutex_group
begin_mutex_group
bw
2
1 70
251 0
end_mutex_group
begin_mutex_group
bw
2
1 70
253 0
end_mutex_group
begin_mutex_group
bw
2
1 70
255 0
end_mutex_group
begin_mutex_group
bw
2
1 70
257 0
end_mutex_group
begin_mutex_group
bw
2
1 70
259 0
end_mutex_group
begin_mutex_group
bw
2
1 71
3 0
end_mutex_group
begin_mutex_group
bw
2
1 71
5 0
end_mutex_group
begin_mutex_group
bw
2
1 71
7 0
end_mutex_group
begin_mutex_group
bw
2
1 71
9 0
end_mutex_group
begin_mutex_group
bw
2
1 71
11 0
end_mutex_group
begin_mutex_group
bw
2
1 71
13 0
end_mutex_group
begin_mutex_group
bw
2
1 71
15 0
end_mutex_group
begin_mutex_group
bw
2
1 71
17 0
end_mutex_group
begin_mutex_group
bw
2
1 71
19 0
end_mutex_group
begin_mutex_group
bw
2
1 71
21 0
end_mutex_group
begin_mutex_group
bw
2
1 71
23 0
end_mutex_group
begin_mutex_group
bw
2
1 71
25 0
end_mutex_group
begin_mutex_group
bw
2
1 71
27 0
end_mutex_group
begin_mutex_group
bw
2
1 71
29 0
end_mutex_group
begin_mutex_group
bw
2
1 71
31 0
end_mutex_group
begin_mutex_group
bw
2
1 71
33 0
end_mutex_group
begin_mutex_group
bw
2
1 71
35 0
end_mutex_group
begin_mutex_group
bw
2
1 71
37 0
end_mutex_group
begin_mutex_group
bw
2
1 71
39 0
end_mutex_group
begin_mutex_group
bw
2
1 71
41 0
end_mutex_group
begin_mutex_group
bw
2
1 71
43 0
end_mutex_group
begin_mutex_group
bw
2
1 71
45 0
end_mutex_group
begin_mutex_group
bw
2
1 71
47 0
end_mutex_group
begin_mutex_group
bw
2
1 71
49 0
end_mutex_group
begin_mutex_group
bw
2
1 71
51 0
end_mutex_group
begin_mutex_group
bw
2
1 71
53 0
end_mutex_group
begin_mutex_group
bw
2
1 71
55 0
end_mutex_group
begin_mutex_group
bw
2
1 71
57 0
end_mutex_group
begin_mutex_group
bw
2
1 71
59 0
end_mutex_group
begin_mutex_group
bw
2
1 71
61 0
end_mutex_group
begin_mutex_group
bw
2
1 71
63 0
end_mutex_group
begin_mutex_group
bw
2
1 71
65 0
end_mutex_group
begin_mutex_group
bw
2
1 71
67 0
end_mutex_group
begin_mutex_group
bw
2
1 71
69 0
end_mutex_group
begin_mutex_group
bw
2
1 71
71 0
end_mutex_group
begin_mutex_group
bw
2
1 71
73 0
end_mutex_group
begin_mutex_group
bw
2
1 71
75 0
end_mutex_group
begin_mutex_group
bw
2
1 71
77 0
end_mutex_group
begin_mutex_group
bw
2
1 71
79 0
end_mutex_group
begin_mutex_group
bw
2
1 71
81 0
end_mutex_group
begin_mutex_group
bw
2
1 71
83 0
end_mutex_group
begin_mutex_group
bw
2
1 71
85 0
end_mutex_group
begin_mutex_group
bw
2
1 71
87 0
end_mutex_group
begin_mutex_group
bw
2
1 71
89 0
end_mutex_group
begin_mutex_group
bw
2
1 71
91 0
end_mutex_group
begin_mutex_group
bw
2
1 71
93 0
end_mutex_group
begin_mutex_group
bw
2
1 71
95 0
end_mutex_group
begin_mutex_group
bw
2
1 71
97 0
end_mutex_group
begin_mutex_group
bw
2
1 71
99 0
end_mutex_group
begin_mutex_group
bw
2
1 71
101 0
end_mutex_group
begin_mutex_group
bw
2
1 71
103 0
end_mutex_group
begin_mutex_group
bw
2
1 71
105 0
end_mutex_group
begin_mutex_group
bw
2
1 71
107 0
end_mutex_group
begin_mutex_group
bw
2
1 71
109 0
end_mutex_group
begin_mutex_group
bw
2
1 71
111 0
end_mutex_group
begin_mutex_group
bw
2
1 71
113 0
end_mutex_group
begin_mutex_group
bw
2
1 71
115 0
end_mutex_group
begin_mutex_group
bw
2
1 71
117 0
end_mutex_group
begin_mutex_group
bw
2
1 71
119 0
end_mutex_group
begin_mutex_group
bw
2
1 71
121 0
end_mutex_group
begin_mutex_group
bw
2
1 71
123 0
end_mutex_group
begin_mutex_group
bw
2
1 71
125 0
end_mutex_group
begin_mutex_group
bw
2
1 71
127 0
end_mutex_group
begin_mutex_group
bw
2
1 71
129 0
end_mutex_group
begin_mutex_group
bw
2
1 71
131 0
end_mutex_group
begin_mutex_group
bw
2
1 71
133 0
end_mutex_group
begin_mutex_group
bw
2
1 71
135 0
end_mutex_group
begin_mutex_group
bw
2
1 71
137 0
end_mutex_group
begin_mutex_group
bw
2
1 71
139 0
end_mutex_group
begin_mutex_group
bw
2
1 71
141 0
end_mutex_group
begin_mutex_group
bw
2
1 71
143 0
end_mutex_group
begin_mutex_group
bw
2
1 71
145 0
end_mutex_group
begin_mutex_group
bw
2
1 71
147 0
end_mutex_group
begin_mutex_group
bw
2
1 71
149 0
end_mutex_group
begin_mutex_group
bw
2
1 71
151 0
end_mutex_group
begin_mutex_group
bw
2
1 71
153 0
end_mutex_group
begin_mutex_group
bw
2
1 71
155 0
end_mutex_group
begin_mutex_group
bw
2
1 71
157 0
end_mutex_group
begin_mutex_group
bw
2
1 71
159 0
end_mutex_group
begin_mutex_group
bw
2
1 71
161 0
end_mutex_group
begin_mutex_group
bw
2
1 71
163 0
end_mutex_group
begin_mutex_group
bw
2
1 71
165 0
end_mutex_group
begin_mutex_group
bw
2
1 71
167 0
end_mutex_group
begin_mutex_group
bw
2
1 71
169 0
end_mutex_group
begin_mutex_group
bw
2
1 71
171 0
end_mutex_group
begin_mutex_group
bw
2
1 71
173 0
end_mutex_group
begin_mutex_group
bw
2
1 71
175 0
end_mutex_group
begin_mutex_group
bw
2
1 71
177 0
end_mutex_group
begin_mutex_group
bw
2
1 71
179 0
end_mutex_group
begin_mutex_group
bw
2
1 71
181 0
end_mutex_group
begin_mutex_group
bw
2
1 71
183 0
end_mutex_group
begin_mutex_group
bw
2
1 71
185 0
end_mutex_group
begin_mutex_group
bw
2
1 71
187 0
end_mutex_group
begin_mutex_group
bw
2
1 71
189 0
end_mutex_group
begin_mutex_group
bw
2
1 71
191 0
end_mutex_group
begin_mutex_group
bw
2
1 71
193 0
end_mutex_group
begin_mutex_group
bw
2
1 71
195 0
end_mutex_group
begin_mutex_group
bw
2
1 71
197 0
end_mutex_group
begin_mutex_group
bw
2
1 71
199 0
end_mutex_group
begin_mutex_group
bw
2
1 71
201 0
end_mutex_group
begin_mutex_group
bw
2
1 71
203 0
end_mutex_group
begin_mutex_group
bw
2
1 71
205 0
end_mutex_group
begin_mutex_group
bw
2
1 71
207 0
end_mutex_group
begin_mutex_group
bw
2
1 71
209 0
end_mutex_group
begin_mutex_group
bw
2
1 71
211 0
end_mutex_group
begin_mutex_group
bw
2
1 71
213 0
end_mutex_group
begin_mutex_group
bw
2
1 71
215 0
end_mutex_group
begin_mutex_group
bw
2
1 71
217 0
end_mutex_group
begin_mutex_group
bw
2
1 71
219 0
end_mutex_group
begin_mutex_group
bw
2
1 71
221 0
end_mutex_group
begin_mutex_group
bw
2
1 71
223 0
end_mutex_group
begin_mutex_group
bw
2
1 71
225 0
end_mutex_group
begin_mutex_group
bw
2
1 71
227 0
end_mutex_group
begin_mutex_group
bw
2
1 71
229 0
end_mutex_group
begin_mutex_group
bw
2
1 71
231 0
end_mutex_group
begin_mutex_group
bw
2
1 71
233 0
end_mutex_group
begin_mutex_group
bw
2
1 71
235 0
end_mutex_group
begin_mutex_group
bw
2
1 71
237 0
end_mutex_group
begin_mutex_group
bw
2
1 71
239 0
end_mutex_group
begin_mutex_group
bw
2
1 71
241 0
end_mutex_group
begin_mutex_group
bw
2
1 71
243 0
end_mutex_group
begin_mutex_group
bw
2
1 71
245 0
end_mutex_group
begin_mutex_group
bw
2
1 71
247 0
end_mutex_group
begin_mutex_group
bw
2
1 71
249 0
end_mutex_group
begin_mutex_group
bw
2
1 71
251 0
end_mutex_group
begin_mutex_group
bw
2
1 71
253 0
end_mutex_group
begin_mutex_group
bw
2
1 71
255 0
end_mutex_group
begin_mutex_group
bw
2
1 71
257 0
end_mutex_group
begin_mutex_group
bw
2
1 71
259 0
end_mutex_group
begin_mutex_group
bw
2
1 72
3 0
end_mutex_group
begin_mutex_group
bw
2
1 72
5 0
end_mutex_group
begin_mutex_group
bw
2
1 72
7 0
end_mutex_group
begin_mutex_group
bw
2
1 72
9 0
end_mutex_group
begin_mutex_group
bw
2
1 72
11 0
end_mutex_group
begin_mutex_group
bw
2
1 72
13 0
end_mutex_group
begin_mutex_group
bw
2
1 72
15 0
end_mutex_group
begin_mutex_group
bw
2
1 72
17 0
end_mutex_group
begin_mutex_group
bw
2
1 72
19 0
end_mutex_group
begin_mutex_group
bw
2
1 72
21 0
end_mutex_group
begin_mutex_group
bw
2
1 72
23 0
end_mutex_group
begin_mutex_group
bw
2
1 72
25 0
end_mutex_group
begin_mutex_group
bw
2
1 72
27 0
end_mutex_group
begin_mutex_group
bw
2
1 72
29 0
end_mutex_group
begin_mutex_group
bw
2
1 72
31 0
end_mutex_group
begin_mutex_group
bw
2
1 72
33 0
end_mutex_group
begin_mutex_group
bw
2
1 72
35 0
end_mutex_group
begin_mutex_group
bw
2
1 72
37 0
end_mutex_group
begin_mutex_group
bw
2
1 72
39 0
end_mutex_group
begin_mutex_group
bw
2
1 72
41 0
end_mutex_group
begin_mutex_group
bw
2
1 72
43 0
end_mutex_group
begin_mutex_group
bw
2
1 72
45 0
end_mutex_group
begin_mutex_group
bw
2
1 72
47 0
end_mutex_group
begin_mutex_group
bw
2
1 72
49 0
end_mutex_group
begin_mutex_group
bw
2
1 72
51 0
end_mutex_group
begin_mutex_group
bw
2
1 72
53 0
end_mutex_group
begin_mutex_group
bw
2
1 72
55 0
end_mutex_group
begin_mutex_group
bw
2
1 72
57 0
end_mutex_group
begin_mutex_group
bw
2
1 72
59 0
end_mutex_group
begin_mutex_group
bw
2
1 72
61 0
end_mutex_group
begin_mutex_group
bw
2
1 72
63 0
end_mutex_group
begin_mutex_group
bw
2
1 72
65 0
end_mutex_group
begin_mutex_group
bw
2
1 72
67 0
end_mutex_group
begin_mutex_group
bw
2
1 72
69 0
end_mutex_group
begin_mutex_group
bw
2
1 72
71 0
end_mutex_group
begin_mutex_group
bw
2
1 72
73 0
end_mutex_group
begin_mutex_group
bw
2
1 72
75 0
end_mutex_group
begin_mutex_group
bw
2
1 72
77 0
end_mutex_group
begin_mutex_group
bw
2
1 72
79 0
end_mutex_group
begin_mutex_group
bw
2
1 72
81 0
end_mutex_group
begin_mutex_group
bw
2
1 72
83 0
end_mutex_group
begin_mutex_group
bw
2
1 72
85 0
end_mutex_group
begin_mutex_group
bw
2
1 72
87 0
end_mutex_group
begin_mutex_group
bw
2
1 72
89 0
end_mutex_group
begin_mutex_group
bw
2
1 72
91 0
end_mutex_group
begin_mutex_group
bw
2
1 72
93 0
end_mutex_group
begin_mutex_group
bw
2
1 72
95 0
end_mutex_group
begin_mutex_group
bw
2
1 72
97 0
end_mutex_group
begin_mutex_group
bw
2
1 72
99 0
end_mutex_group
begin_mutex_group
bw
2
1 72
101 0
end_mutex_group
begin_mutex_group
bw
2
1 72
103 0
end_mutex_group
begin_mutex_group
bw
2
1 72
105 0
end_mutex_group
begin_mutex_group
bw
2
1 72
107 0
end_mutex_group
begin_mutex_group
bw
2
1 72
109 0
end_mutex_group
begin_mutex_group
bw
2
1 72
111 0
end_mutex_group
begin_mutex_group
bw
2
1 72
113 0
end_mutex_group
begin_mutex_group
bw
2
1 72
115 0
end_mutex_group
begin_mutex_group
bw
2
1 72
117 0
end_mutex_group
begin_mutex_group
bw
2
1 72
119 0
end_mutex_group
begin_mutex_group
bw
2
1 72
121 0
end_mutex_group
begin_mutex_group
bw
2
1 72
123 0
end_mutex_group
begin_mutex_group
bw
2
1 72
125 0
end_mutex_group
begin_mutex_group
bw
2
1 72
127 0
end_mutex_group
begin_mutex_group
bw
2
1 72
129 0
end_mutex_group
begin_mutex_group
bw
2
1 72
131 0
end_mutex_group
begin_mutex_group
bw
2
1 72
133 0
end_mutex_group
begin_mutex_group
bw
2
1 72
135 0
end_mutex_group
begin_mutex_group
bw
2
1 72
137 0
end_mutex_group
begin_mutex_group
bw
2
1 72
139 0
end_mutex_group
begin_mutex_group
bw
2
1 72
141 0
end_mutex_group
begin_mutex_group
bw
2
1 72
143 0
end_mutex_group
begin_mutex_group
bw
2
1 72
145 0
end_mutex_group
begin_mutex_group
bw
2
1 72
147 0
end_mutex_group
begin_mutex_group
bw
2
1 72
149 0
end_mutex_group
begin_mutex_group
bw
2
1 72
151 0
end_mutex_group
begin_mutex_group
bw
2
1 72
153 0
end_mutex_group
begin_mutex_group
bw
2
1 72
155 0
end_mutex_group
begin_mutex_group
bw
2
1 72
157 0
end_mutex_group
begin_mutex_group
bw
2
1 72
159 0
end_mutex_group
begin_mutex_group
bw
2
1 72
161 0
end_mutex_group
begin_mutex_group
bw
2
1 72
163 0
end_mutex_group
begin_mutex_group
bw
2
1 72
165 0
end_mutex_group
begin_mutex_group
bw
2
1 72
167 0
end_mutex_group
begin_mutex_group
bw
2
1 72
169 0
end_mutex_group
begin_mutex_group
bw
2
1 72
171 0
end_mutex_group
begin_mutex_group
bw
2
1 72
173 0
end_mutex_group
begin_mutex_group
bw
2
1 72
175 0
end_mutex_group
begin_mutex_group
bw
2
1 72
177 0
end_mutex_group
begin_mutex_group
bw
2
1 72
179 0
end_mutex_group
begin_mutex_group
bw
2
1 72
181 0
end_mutex_group
begin_mutex_group
bw
2
1 72
183 0
end_mutex_group
begin_mutex_group
bw
2
1 72
185 0
end_mutex_group
begin_mutex_group
bw
2
1 72
187 0
end_mutex_group
begin_mutex_group
bw
2
1 72
189 0
end_mutex_group
begin_mutex_group
bw
2
1 72
191 0
end_mutex_group
begin_mutex_group
bw
2
1 72
193 0
end_mutex_group
begin_mutex_group
bw
2
1 72
195 0
end_mutex_group
begin_mutex_group
bw
2
1 72
197 0
end_mutex_group
begin_mutex_group
bw
2
1 72
199 0
end_mutex_group
begin_mutex_group
bw
2
1 72
201 0
end_mutex_group
begin_mutex_group
bw
2
1 72
203 0
end_mutex_group
begin_mutex_group
bw
2
1 72
205 0
end_mutex_group
begin_mutex_group
bw
2
1 72
207 0
end_mutex_group
begin_mutex_group
bw
2
1 72
209 0
end_mutex_group
begin_mutex_group
bw
2
1 72
211 0
end_mutex_group
begin_mutex_group
bw
2
1 72
213 0
end_mutex_group
begin_mutex_group
bw
2
1 72
215 0
end_mutex_group
begin_mutex_group
bw
2
1 72
217 0
end_mutex_group
begin_mutex_group
bw
2
1 72
219 0
end_mutex_group
begin_mutex_group
bw
2
1 72
221 0
end_mutex_group
begin_mutex_group
bw
2
1 72
223 0
end_mutex_group
begin_mutex_group
bw
2
1 72
225 0
end_mutex_group
begin_mutex_group
bw
2
1 72
227 0
end_mutex_group
begin_mutex_group
bw
2
1 72
229 0
end_mutex_group
begin_mutex_group
bw
2
1 72
231 0
end_mutex_group
begin_mutex_group
bw
2
1 72
233 0
end_mutex_group
begin_mutex_group
bw
2
1 72
235 0
end_mutex_group
begin_mutex_group
bw
2
1 72
237 0
end_mutex_group
begin_mutex_group
bw
2
1 72
239 0
end_mutex_group
begin_mutex_group
bw
2
1 72
241 0
end_mutex_group
begin_mutex_group
bw
2
1 72
243 0
end_mutex_group
begin_mutex_group
bw
2
1 72
245 0
end_mutex_group
begin_mutex_group
bw
2
1 72
247 0
end_mutex_group
begin_mutex_group
bw
2
1 72
249 0
end_mutex_group
begin_mutex_group
bw
2
1 72
251 0
end_mutex_group
begin_mutex_group
bw
2
1 72
253 0
end_mutex_group
begin_mutex_group
bw
2
1 72
255 0
end_mutex_group
begin_mutex_group
bw
2
1 72
257 0
end_mutex_group
begin_mutex_group
bw
2
1 72
259 0
end_mutex_group
begin_mutex_group
bw
2
1 73
3 0
end_mutex_group
begin_mutex_group
bw
2
1 73
5 0
end_mutex_group
begin_mutex_group
bw
2
1 73
7 0
end_mutex_group
begin_mutex_group
bw
2
1 73
9 0
end_mutex_group
begin_mutex_group
bw
2
1 73
11 0
end_mutex_group
begin_mutex_group
bw
2
1 73
13 0
end_mutex_group
begin_mutex_group
bw
2
1 73
15 0
end_mutex_group
begin_mutex_group
bw
2
1 73
17 0
end_mutex_group
begin_mutex_group
bw
2
1 73
19 0
end_mutex_group
begin_mutex_group
bw
2
1 73
21 0
end_mutex_group
begin_mutex_group
bw
2
1 73
23 0
end_mutex_group
begin_mutex_group
bw
2
1 73
25 0
end_mutex_group
begin_mutex_group
bw
2
1 73
27 0
end_mutex_group
begin_mutex_group
bw
2
1 73
29 0
end_mutex_group
begin_mutex_group
bw
2
1 73
31 0
end_mutex_group
begin_mutex_group
bw
2
1 73
33 0
end_mutex_group
begin_mutex_group
bw
2
1 73
35 0
end_mutex_group
begin_mutex_group
bw
2
1 73
37 0
end_mutex_group
begin_mutex_group
bw
2
1 73
39 0
end_mutex_group
begin_mutex_group
bw
2
1 73
41 0
end_mutex_group
begin_mutex_group
bw
2
1 73
43 0
end_mutex_group
begin_mutex_group
bw
2
1 73
45 0
end_mutex_group
begin_mutex_group
bw
2
1 73
47 0
end_mutex_group
begin_mutex_group
bw
2
1 73
49 0
end_mutex_group
begin_mutex_group
bw
2
1 73
51 0
end_mutex_group
begin_mutex_group
bw
2
1 73
53 0
end_mutex_group
begin_mutex_group
bw
2
1 73
55 0
end_mutex_group
begin_mutex_group
bw
2
1 73
57 0
end_mutex_group
begin_mutex_group
bw
2
1 73
59 0
end_mutex_group
begin_mutex_group
bw
2
1 73
61 0
end_mutex_group
begin_mutex_group
bw
2
1 73
63 0
end_mutex_group
begin_mutex_group
bw
2
1 73
65 0
end_mutex_group
begin_mutex_group
bw
2
1 73
67 0
end_mutex_group
begin_mutex_group
bw
2
1 73
69 0
end_mutex_group
begin_mutex_group
bw
2
1 73
71 0
end_mutex_group
begin_mutex_group
bw
2
1 73
73 0
end_mutex_group
begin_mutex_group
bw
2
1 73
75 0
end_mutex_group
begin_mutex_group
bw
2
1 73
77 0
end_mutex_group
begin_mutex_group
bw
2
1 73
79 0
end_mutex_group
begin_mutex_group
bw
2
1 73
81 0
end_mutex_group
begin_mutex_group
bw
2
1 73
83 0
end_mutex_group
begin_mutex_group
bw
2
1 73
85 0
end_mutex_group
begin_mutex_group
bw
2
1 73
87 0
end_mutex_group
begin_mutex_group
bw
2
1 73
89 0
end_mutex_group
begin_mutex_group
bw
2
1 73
91 0
end_mutex_group
begin_mutex_group
bw
2
1 73
93 0
end_mutex_group
begin_mutex_group
bw
2
1 73
95 0
end_mutex_group
begin_mutex_group
bw
2
1 73
97 0
end_mutex_group
begin_mutex_group
bw
2
1 73
99 0
end_mutex_group
begin_mutex_group
bw
2
1 73
101 0
end_mutex_group
begin_mutex_group
bw
2
1 73
103 0
end_mutex_group
begin_mutex_group
bw
2
1 73
105 0
end_mutex_group
begin_mutex_group
bw
2
1 73
107 0
end_mutex_group
begin_mutex_group
bw
2
1 73
109 0
end_mutex_group
begin_mutex_group
bw
2
1 73
111 0
end_mutex_group
begin_mutex_group
bw
2
1 73
113 0
end_mutex_group
begin_mutex_group
bw
2
1 73
115 0
end_mutex_group
begin_mutex_group
bw
2
1 73
117 0
end_mutex_group
begin_mutex_group
bw
2
1 73
119 0
end_mutex_group
begin_mutex_group
bw
2
1 73
121 0
end_mutex_group
begin_mutex_group
bw
2
1 73
123 0
end_mutex_group
begin_mutex_group
bw
2
1 73
125 0
end_mutex_group
begin_mutex_group
bw
2
1 73
127 0
end_mutex_group
begin_mutex_group
bw
2
1 73
129 0
end_mutex_group
begin_mutex_group
bw
2
1 73
131 0
end_mutex_group
begin_mutex_group
bw
2
1 73
133 0
end_mutex_group
begin_mutex_group
bw
2
1 73
135 0
end_mutex_group
begin_mutex_group
bw
2
1 73
137 0
end_mutex_group
begin_mutex_group
bw
2
1 73
139 0
end_mutex_group
begin_mutex_group
bw
2
1 73
141 0
end_mutex_group
begin_mutex_group
bw
2
1 73
143 0
end_mutex_group
begin_mutex_group
bw
2
1 73
145 0
end_mutex_group
begin_mutex_group
bw
2
1 73
147 0
end_mutex_group
begin_mutex_group
bw
2
1 73
149 0
end_mutex_group
begin_mutex_group
bw
2
1 73
151 0
end_mutex_group
begin_mutex_group
bw
2
1 73
153 0
end_mutex_group
begin_mutex_group
bw
2
1 73
155 0
end_mutex_group
begin_mutex_group
bw
2
1 73
157 0
end_mutex_group
begin_mutex_group
bw
2
1 73
159 0
end_mutex_group
begin_mutex_group
bw
2
1 73
161 0
end_mutex_group
begin_mutex_group
bw
2
1 73
163 0
end_mutex_group
begin_mutex_group
bw
2
1 73
165 0
end_mutex_group
begin_mutex_group
bw
2
1 73
167 0
end_mutex_group
begin_mutex_group
bw
2
1 73
169 0
end_mutex_group
begin_mutex_group
bw
2
1 73
171 0
end_mutex_group
begin_mutex_group
bw
2
1 73
173 0
end_mutex_group
begin_mutex_group
bw
2
1 73
175 0
end_mutex_group
begin_mutex_group
bw
2
1 73
177 0
end_mutex_group
begin_mutex_group
bw
2
1 73
179 0
end_mutex_group
begin_mutex_group
bw
2
1 73
181 0
end_mutex_group
begin_mutex_group
bw
2
1 73
183 0
end_mutex_group
begin_mutex_group
bw
2
1 73
185 0
end_mutex_group
begin_mutex_group
bw
2
1 73
187 0
end_mutex_group
begin_mutex_group
bw
2
1 73
189 0
end_mutex_group
begin_mutex_group
bw
2
1 73
191 0
end_mutex_group
begin_mutex_group
bw
2
1 73
193 0
end_mutex_group
begin_mutex_group
bw
2
1 73
195 0
end_mutex_group
begin_mutex_group
bw
2
1 73
197 0
end_mutex_group
begin_mutex_group
bw
2
1 73
199 0
end_mutex_group
begin_mutex_group
bw
2
1 73
201 0
end_mutex_group
begin_mutex_group
bw
2
1 73
203 0
end_mutex_group
begin_mutex_group
bw
2
1 73
205 0
end_mutex_group
begin_mutex_group
bw
2
1 73
207 0
end_mutex_group
begin_mutex_group
bw
2
1 73
209 0
end_mutex_group
begin_mutex_group
bw
2
1 73
211 0
end_mutex_group
begin_mutex_group
bw
2
1 73
213 0
end_mutex_group
begin_mutex_group
bw
2
1 73
215 0
end_mutex_group
begin_mutex_group
bw
2
1 73
217 0
end_mutex_group
begin_mutex_group
bw
2
1 73
219 0
end_mutex_group
begin_mutex_group
bw
2
1 73
221 0
end_mutex_group
begin_mutex_group
bw
2
1 73
223 0
end_mutex_group
begin_mutex_group
bw
2
1 73
225 0
end_mutex_group
begin_mutex_group
bw
2
1 73
227 0
end_mutex_group
begin_mutex_group
bw
2
1 73
229 0
end_mutex_group
begin_mutex_group
bw
2
1 73
231 0
end_mutex_group
begin_mutex_group
bw
2
1 73
233 0
end_mutex_group
begin_mutex_group
bw
2
1 73
235 0
end_mutex_group
begin_mutex_group
bw
2
1 73
237 0
end_mutex_group
begin_mutex_group
bw
2
1 73
239 0
end_mutex_group
begin_mutex_group
bw
2
1 73
241 0
end_mutex_group
begin_mutex_group
bw
2
1 73
243 0
end_mutex_group
begin_mutex_group
bw
2
1 73
245 0
end_mutex_group
begin_mutex_group
bw
2
1 73
247 0
end_mutex_group
begin_mutex_group
bw
2
1 73
249 0
end_mutex_group
begin_mutex_group
bw
2
1 73
251 0
end_mutex_group
begin_mutex_group
bw
2
1 73
253 0
end_mutex_group
begin_mutex_group
bw
2
1 73
255 0
end_mutex_group
begin_mutex_group
bw
2
1 73
257 0
end_mutex_group
begin_mutex_group
bw
2
1 73
259 0
end_mutex_group
begin_mutex_group
bw
2
1 74
3 0
end_mutex_group
begin_mutex_group
bw
2
1 74
5 0
end_mutex_group
begin_mutex_group
bw
2
1 74
7 0
end_mutex_group
begin_mutex_group
bw
2
1 74
9 0
end_mutex_group
begin_mutex_group
bw
2
1 74
11 0
end_mutex_group
begin_mutex_group
bw
2
1 74
13 0
end_mutex_group
begin_mutex_group
bw
2
1 74
15 0
end_mutex_group
begin_mutex_group
bw
2
1 74
17 0
end_mutex_group
begin_mutex_group
bw
2
1 74
19 0
end_mutex_group
begin_mutex_group
bw
2
1 74
21 0
end_mutex_group
begin_mutex_group
bw
2
1 74
23 0
end_mutex_group
begin_mutex_group
bw
2
1 74
25 0
end_mutex_group
begin_mutex_group
bw
2
1 74
27 0
end_mutex_group
begin_mutex_group
bw
2
1 74
29 0
end_mutex_group
begin_mutex_group
bw
2
1 74
31 0
end_mutex_group
begin_mutex_group
bw
2
1 74
33 0
end_mutex_group
begin_mutex_group
bw
2
1 74
35 0
end_mutex_group
begin_mutex_group
bw
2
1 74
37 0
end_mutex_group
begin_mutex_group
bw
2
1 74
39 0
end_mutex_group
begin_mutex_group
bw
2
1 74
41 0
end_mutex_group
begin_mutex_group
bw
2
1 74
43 0
end_mutex_group
begin_mutex_group
bw
2
1 74
45 0
end_mutex_group
begin_mutex_group
bw
2
1 74
47 0
end_mutex_group
begin_mutex_group
bw
2
1 74
49 0
end_mutex_group
begin_mutex_group
bw
2
1 74
51 0
end_mutex_group
begin_mutex_group
bw
2
1 74
53 0
end_mutex_group
begin_mutex_group
bw
2
1 74
55 0
end_mutex_group
begin_mutex_group
bw
2
1 74
57 0
end_mutex_group
begin_mutex_group
bw
2
1 74
59 0
end_mutex_group
begin_mutex_group
bw
2
1 74
61 0
end_mutex_group
begin_mutex_group
bw
2
1 74
63 0
end_mutex_group
begin_mutex_group
bw
2
1 74
65 0
end_mutex_group
begin_mutex_group
bw
2
1 74
67 0
end_mutex_group
begin_mutex_group
bw
2
1 74
69 0
end_mutex_group
begin_mutex_group
bw
2
1 74
71 0
end_mutex_group
begin_mutex_group
bw
2
1 74
73 0
end_mutex_group
begin_mutex_group
bw
2
1 74
75 0
end_mutex_group
begin_mutex_group
bw
2
1 74
77 0
end_mutex_group
begin_mutex_group
bw
2
1 74
79 0
end_mutex_group
begin_mutex_group
bw
2
1 74
81 0
end_mutex_group
begin_mutex_group
bw
2
1 74
83 0
end_mutex_group
begin_mutex_group
bw
2
1 74
85 0
end_mutex_group
begin_mutex_group
bw
2
1 74
87 0
end_mutex_group
begin_mutex_group
bw
2
1 74
89 0
end_mutex_group
begin_mutex_group
bw
2
1 74
91 0
end_mutex_group
begin_mutex_group
bw
2
1 74
93 0
end_mutex_group
begin_mutex_group
bw
2
1 74
95 0
end_mutex_group
begin_mutex_group
bw
2
1 74
97 0
end_mutex_group
begin_mutex_group
bw
2
1 74
99 0
end_mutex_group
begin_mutex_group
bw
2
1 74
101 0
end_mutex_group
begin_mutex_group
bw
2
1 74
103 0
end_mutex_group
begin_mutex_group
bw
2
1 74
105 0
end_mutex_group
begin_mutex_group
bw
2
1 74
107 0
end_mutex_group
begin_mutex_group
bw
2
1 74
109 0
end_mutex_group
begin_mutex_group
bw
2
1 74
111 0
end_mutex_group
begin_mutex_group
bw
2
1 74
113 0
end_mutex_group
begin_mutex_group
bw
2
1 74
115 0
end_mutex_group
begin_mutex_group
bw
2
1 74
117 0
end_mutex_group
begin_mutex_group
bw
2
1 74
119 0
end_mutex_group
begin_mutex_group
bw
2
1 74
121 0
end_mutex_group
begin_mutex_group
bw
2
1 74
123 0
end_mutex_group
begin_mutex_group
bw
2
1 74
125 0
end_mutex_group
begin_mutex_group
bw
2
1 74
127 0
end_mutex_group
begin_mutex_group
bw
2
1 74
129 0
end_mutex_group
begin_mutex_group
bw
2
1 74
131 0
end_mutex_group
begin_mutex_group
bw
2
1 74
133 0
end_mutex_group
begin_mutex_group
bw
2
1 74
135 0
end_mutex_group
begin_mutex_group
bw
2
1 74
137 0
end_mutex_group
begin_mutex_group
bw
2
1 74
139 0
end_mutex_group
begin_mutex_group
bw
2
1 74
141 0
end_mutex_group
begin_mutex_group
bw
2
1 74
143 0
end_mutex_group
begin_mutex_group
bw
2
1 74
145 0
end_mutex_group
begin_mutex_group
bw
2
1 74
147 0
end_mutex_group
begin_mutex_group
bw
2
1 74
149 0
end_mutex_group
begin_mutex_group
bw
2
1 74
151 0
end_mutex_group
begin_mutex_group
bw
2
1 74
153 0
end_mutex_group
begin_mutex_group
bw
2
1 74
155 0
end_mutex_group
begin_mutex_group
bw
2
1 74
157 0
end_mutex_group
begin_mutex_group
bw
2
1 74
159 0
end_mutex_group
begin_mutex_group
bw
2
1 74
161 0
end_mutex_group
begin_mutex_group
bw
2
1 74
163 0
end_mutex_group
begin_mutex_group
bw
2
1 74
165 0
end_mutex_group
begin_mutex_group
bw
2
1 74
167 0
end_mutex_group
begin_mutex_group
bw
2
1 74
169 0
end_mutex_group
begin_mutex_group
bw
2
1 74
171 0
end_mutex_group
begin_mutex_group
bw
2
1 74
173 0
end_mutex_group
begin_mutex_group
bw
2
1 74
175 0
end_mutex_group
begin_mutex_group
bw
2
1 74
177 0
end_mutex_group
begin_mutex_group
bw
2
1 74
179 0
end_mutex_group
begin_mutex_group
bw
2
1 74
181 0
end_mutex_group
begin_mutex_group
bw
2
1 74
183 0
end_mutex_group
begin_mutex_group
bw
2
1 74
185 0
end_mutex_group
begin_mutex_group
bw
2
1 74
187 0
end_mutex_group
begin_mutex_group
bw
2
1 74
189 0
end_mutex_group
begin_mutex_group
bw
2
1 74
191 0
end_mutex_group
begin_mutex_group
bw
2
1 74
193 0
end_mutex_group
begin_mutex_group
bw
2
1 74
195 0
end_mutex_group
begin_mutex_group
bw
2
1 74
197 0
end_mutex_group
begin_mutex_group
bw
2
1 74
199 0
end_mutex_group
begin_mutex_group
bw
2
1 74
201 0
end_mutex_group
begin_mutex_group
bw
2
1 74
203 0
end_mutex_group
begin_mutex_group
bw
2
1 74
205 0
end_mutex_group
begin_mutex_group
bw
2
1 74
207 0
end_mutex_group
begin_mutex_group
bw
2
1 74
209 0
end_mutex_group
begin_mutex_group
bw
2
1 74
211 0
end_mutex_group
begin_mutex_group
bw
2
1 74
213 0
end_mutex_group
begin_mutex_group
bw
2
1 74
215 0
end_mutex_group
begin_mutex_group
bw
2
1 74
217 0
end_mutex_group
begin_mutex_group
bw
2
1 74
219 0
end_mutex_group
begin_mutex_group
bw
2
1 74
221 0
end_mutex_group
begin_mutex_group
bw
2
1 74
223 0
end_mutex_group
begin_mutex_group
bw
2
1 74
225 0
end_mutex_group
begin_mutex_group
bw
2
1 74
227 0
end_mutex_group
begin_mutex_group
bw
2
1 74
229 0
end_mutex_group
begin_mutex_group
bw
2
1 74
231 0
end_mutex_group
begin_mutex_group
bw
2
1 74
233 0
end_mutex_group
begin_mutex_group
bw
2
1 74
235 0
end_mutex_group
begin_mutex_group
bw
2
1 74
237 0
end_mutex_group
begin_mutex_group
bw
2
1 74
239 0
end_mutex_group
begin_mutex_group
bw
2
1 74
241 0
end_mutex_group
begin_mutex_group
bw
2
1 74
243 0
end_mutex_group
begin_mutex_group
bw
2
1 74
245 0
end_mutex_group
begin_mutex_group
bw
2
1 74
247 0
end_mutex_group
begin_mutex_group
bw
2
1 74
249 0
end_mutex_group
begin_mutex_group
bw
2
1 74
251 0
end_mutex_group
begin_mutex_group
bw
2
1 74
253 0
end_mutex_group
begin_mutex_group
bw
2
1 74
255 0
end_mutex_group
begin_mutex_group
bw
2
1 74
257 0
end_mutex_group
begin_mutex_group
bw
2
1 74
259 0
end_mutex_group
begin_mutex_group
bw
2
1 75
3 0
end_mutex_group
begin_mutex_group
bw
2
1 75
5 0
end_mutex_group
begin_mutex_group
bw
2
1 75
7 0
end_mutex_group
begin_mutex_group
bw
2
1 75
9 0
end_mutex_group
begin_mutex_group
bw
2
1 75
11 0
end_mutex_group
begin_mutex_group
bw
2
1 75
13 0
end_mutex_group
begin_mutex_group
bw
2
1 75
15 0
end_mutex_group
begin_mutex_group
bw
2
1 75
17 0
end_mutex_group
begin_mutex_group
bw
2
1 75
19 0
end_mutex_group
begin_mutex_group
bw
2
1 75
21 0
end_mutex_group
begin_mutex_group
bw
2
1 75
23 0
end_mutex_group
begin_mutex_group
bw
2
1 75
25 0
end_mutex_group
begin_mutex_group
bw
2
1 75
27 0
end_mutex_group
begin_mutex_group
bw
2
1 75
29 0
end_mutex_group
begin_mutex_group
bw
2
1 75
31 0
end_mutex_group
begin_mutex_group
bw
2
1 75
33 0
end_mutex_group
begin_mutex_group
bw
2
1 75
35 0
end_mutex_group
begin_mutex_group
bw
2
1 75
37 0
end_mutex_group
begin_mutex_group
bw
2
1 75
39 0
end_mutex_group
begin_mutex_group
bw
2
1 75
41 0
end_mutex_group
begin_mutex_group
bw
2
1 75
43 0
end_mutex_group
begin_mutex_group
bw
2
1 75
45 0
end_mutex_group
begin_mutex_group
bw
2
1 75
47 0
end_mutex_group
begin_mutex_group
bw
2
1 75
49 0
end_mutex_group
begin_mutex_group
bw
2
1 75
51 0
end_mutex_group
begin_mutex_group
bw
2
1 75
53 0
end_mutex_group
begin_mutex_group
bw
2
1 75
55 0
end_mutex_group
begin_mutex_group
bw
2
1 75
57 0
end_mutex_group
begin_mutex_group
bw
2
1 75
59 0
end_mutex_group
begin_mutex_group
bw
2
1 75
61 0
end_mutex_group
begin_mutex_group
bw
2
1 75
63 0
end_mutex_group
begin_mutex_group
bw
2
1 75
65 0
end_mutex_group
begin_mutex_group
bw
2
1 75
67 0
end_mutex_group
begin_mutex_group
bw
2
1 75
69 0
end_mutex_group
begin_mutex_group
bw
2
1 75
71 0
end_mutex_group
begin_mutex_group
bw
2
1 75
73 0
end_mutex_group
begin_mutex_group
bw
2
1 75
75 0
end_mutex_group
begin_mutex_group
bw
2
1 75
77 0
end_mutex_group
begin_mutex_group
bw
2
1 75
79 0
end_mutex_group
begin_mutex_group
bw
2
1 75
81 0
end_mutex_group
begin_mutex_group
bw
2
1 75
83 0
end_mutex_group
begin_mutex_group
bw
2
1 75
85 0
end_mutex_group
begin_mutex_group
bw
2
1 75
87 0
end_mutex_group
begin_mutex_group
bw
2
1 75
89 0
end_mutex_group
begin_mutex_group
bw
2
1 75
91 0
end_mutex_group
begin_mutex_group
bw
2
1 75
93 0
end_mutex_group
begin_mutex_group
bw
2
1 75
95 0
end_mutex_group
begin_mutex_group
bw
2
1 75
97 0
end_mutex_group
begin_mutex_group
bw
2
1 75
99 0
end_mutex_group
begin_mutex_group
bw
2
1 75
101 0
end_mutex_group
begin_mutex_group
bw
2
1 75
103 0
end_mutex_group
begin_mutex_group
bw
2
1 75
105 0
end_mutex_group
begin_mutex_group
bw
2
1 75
107 0
end_mutex_group
begin_mutex_group
bw
2
1 75
109 0
end_mutex_group
begin_mutex_group
bw
2
1 75
111 0
end_mutex_group
begin_mutex_group
bw
2
1 75
113 0
end_mutex_group
begin_mutex_group
bw
2
1 75
115 0
end_mutex_group
begin_mutex_group
bw
2
1 75
117 0
end_mutex_group
begin_mutex_group
bw
2
1 75
119 0
end_mutex_group
begin_mutex_group
bw
2
1 75
121 0
end_mutex_group
begin_mutex_group
bw
2
1 75
123 0
end_mutex_group
begin_mutex_group
bw
2
1 75
125 0
end_mutex_group
begin_mutex_group
bw
2
1 75
127 0
end_mutex_group
begin_mutex_group
bw
2
1 75
129 0
end_mutex_group
begin_mutex_group
bw
2
1 75
131 0
end_mutex_group
begin_mutex_group
bw
2
1 75
133 0
end_mutex_group
begin_mutex_group
bw
2
1 75
135 0
end_mutex_group
begin_mutex_group
bw
2
1 75
137 0
end_mutex_group
begin_mutex_group
bw
2
1 75
139 0
end_mutex_group
begin_mutex_group
bw
2
1 75
141 0
end_mutex_group
begin_mutex_group
bw
2
1 75
143 0
end_mutex_group
begin_mutex_group
bw
2
1 75
145 0
end_mutex_group
begin_mutex_group
bw
2
1 75
147 0
end_mutex_group
begin_mutex_group
bw
2
1 75
149 0
end_mutex_group
begin_mutex_group
bw
2
1 75
151 0
end_mutex_group
begin_mutex_group
bw
2
1 75
153 0
end_mutex_group
begin_mutex_group
bw
2
1 75
155 0
end_mutex_group
begin_mutex_group
bw
2
1 75
157 0
end_mutex_group
begin_mutex_group
bw
2
1 75
159 0
end_mutex_group
begin_mutex_group
bw
2
1 75
161 0
end_mutex_group
begin_mutex_group
bw
2
1 75
163 0
end_mutex_group
begin_mutex_group
bw
2
1 75
165 0
end_mutex_group
begin_mutex_group
bw
2
1 75
167 0
end_mutex_group
begin_mutex_group
bw
2
1 75
169 0
end_mutex_group
begin_mutex_group
bw
2
1 75
171 0
end_mutex_group
begin_mutex_group
bw
2
1 75
173 0
end_mutex_group
begin_mutex_group
bw
2
1 75
175 0
end_mutex_group
begin_mutex_group
bw
2
1 75
177 0
end_mutex_group
begin_mutex_group
bw
2
1 75
179 0
end_mutex_group
begin_mutex_group
bw
2
1 75
181 0
end_mutex_group
begin_mutex_group
bw
2
1 75
183 0
end_mutex_group
begin_mutex_group
bw
2
1 75
185 0
end_mutex_group
begin_mutex_group
bw
2
1 75
187 0
end_mutex_group
begin_mutex_group
bw
2
1 75
189 0
end_mutex_group
begin_mutex_group
bw
2
1 75
191 0
end_mutex_group
begin_mutex_group
bw
2
1 75
193 0
end_mutex_group
begin_mutex_group
bw
2
1 75
195 0
end_mutex_group
begin_mutex_group
bw
2
1 75
197 0
end_mutex_group
begin_mutex_group
bw
2
1 75
199 0
end_mutex_group
begin_mutex_group
bw
2
1 75
201 0
end_mutex_group
begin_mutex_group
bw
2
1 75
203 0
end_mutex_group
begin_mutex_group
bw
2
1 75
205 0
end_mutex_group
begin_mutex_group
bw
2
1 75
207 0
end_mutex_group
begin_mutex_group
bw
2
1 75
209 0
end_mutex_group
begin_mutex_group
bw
2
1 75
211 0
end_mutex_group
begin_mutex_group
bw
2
1 75
213 0
end_mutex_group
begin_mutex_group
bw
2
1 75
215 0
end_mutex_group
begin_mutex_group
bw
2
1 75
217 0
end_mutex_group
begin_mutex_group
bw
2
1 75
219 0
end_mutex_group
begin_mutex_group
bw
2
1 75
221 0
end_mutex_group
begin_mutex_group
bw
2
1 75
223 0
end_mutex_group
begin_mutex_group
bw
2
1 75
225 0
end_mutex_group
begin_mutex_group
bw
2
1 75
227 0
end_mutex_group
begin_mutex_group
bw
2
1 75
229 0
end_mutex_group
begin_mutex_group
bw
2
1 75
231 0
end_mutex_group
begin_mutex_group
bw
2
1 75
233 0
end_mutex_group
begin_mutex_group
bw
2
1 75
235 0
end_mutex_group
begin_mutex_group
bw
2
1 75
237 0
end_mutex_group
begin_mutex_group
bw
2
1 75
239 0
end_mutex_group
begin_mutex_group
bw
2
1 75
241 0
end_mutex_group
begin_mutex_group
bw
2
1 75
243 0
end_mutex_group
begin_mutex_group
bw
2
1 75
245 0
end_mutex_group
begin_mutex_group
bw
2
1 75
247 0
end_mutex_group
begin_mutex_group
bw
2
1 75
249 0
end_mutex_group
begin_mutex_group
bw
2
1 75
251 0
end_mutex_group
begin_mutex_group
bw
2
1 75
253 0
end_mutex_group
begin_mutex_group
bw
2
1 75
255 0
end_mutex_group
begin_mutex_group
bw
2
1 75
257 0
end_mutex_group
begin_mutex_group
bw
2
1 75
259 0
end_mutex_group
begin_mutex_group
bw
2
1 76
3 0
end_mutex_group
begin_mutex_group
bw
2
1 76
5 0
end_mutex_group
begin_mutex_group
bw
2
1 76
7 0
end_mutex_group
begin_mutex_group
bw
2
1 76
9 0
end_mutex_group
begin_mutex_group
bw
2
1 76
11 0
end_mutex_group
begin_mutex_group
bw
2
1 76
13 0
end_mutex_group
begin_mutex_group
bw
2
1 76
15 0
end_mutex_group
begin_mutex_group
bw
2
1 76
17 0
end_mutex_group
begin_mutex_group
bw
2
1 76
19 0
end_mutex_group
begin_mutex_group
bw
2
1 76
21 0
end_mutex_group
begin_mutex_group
bw
2
1 76
23 0
end_mutex_group
begin_mutex_group
bw
2
1 76
25 0
end_mutex_group
begin_mutex_group
bw
2
1 76
27 0
end_mutex_group
begin_mutex_group
bw
2
1 76
29 0
end_mutex_group
begin_mutex_group
bw
2
1 76
31 0
end_mutex_group
begin_mutex_group
bw
2
1 76
33 0
end_mutex_group
begin_mutex_group
bw
2
1 76
35 0
end_mutex_group
begin_mutex_group
bw
2
1 76
37 0
end_mutex_group
begin_mutex_group
bw
2
1 76
39 0
end_mutex_group
begin_mutex_group
bw
2
1 76
41 0
end_mutex_group
begin_mutex_group
bw
2
1 76
43 0
end_mutex_group
begin_mutex_group
bw
2
1 76
45 0
end_mutex_group
begin_mutex_group
bw
2
1 76
47 0
end_mutex_group
begin_mutex_group
bw
2
1 76
49 0
end_mutex_group
begin_mutex_group
bw
2
1 76
51 0
end_mutex_group
begin_mutex_group
bw
2
1 76
53 0
end_mutex_group
begin_mutex_group
bw
2
1 76
55 0
end_mutex_group
begin_mutex_group
bw
2
1 76
57 0
end_mutex_group
begin_mutex_group
bw
2
1 76
59 0
end_mutex_group
begin_mutex_group
bw
2
1 76
61 0
end_mutex_group
begin_mutex_group
bw
2
1 76
63 0
end_mutex_group
begin_mutex_group
bw
2
1 76
65 0
end_mutex_group
begin_mutex_group
bw
2
1 76
67 0
end_mutex_group
begin_mutex_group
bw
2
1 76
69 0
end_mutex_group
begin_mutex_group
bw
2
1 76
71 0
end_mutex_group
begin_mutex_group
bw
2
1 76
73 0
end_mutex_group
begin_mutex_group
bw
2
1 76
75 0
end_mutex_group
begin_mutex_group
bw
2
1 76
77 0
end_mutex_group
begin_mutex_group
bw
2
1 76
79 0
end_mutex_group
begin_mutex_group
bw
2
1 76
81 0
end_mutex_group
begin_mutex_group
bw
2
1 76
83 0
end_mutex_group
begin_mutex_group
bw
2
1 76
85 0
end_mutex_group
begin_mutex_group
bw
2
1 76
87 0
end_mutex_group
begin_mutex_group
bw
2
1 76
89 0
end_mutex_group
begin_mutex_group
bw
2
1 76
91 0
end_mutex_group
begin_mutex_group
bw
2
1 76
93 0
end_mutex_group
begin_mutex_group
bw
2
1 76
95 0
end_mutex_group
begin_mutex_group
bw
2
1 76
97 0
end_mutex_group
begin_mutex_group
bw
2
1 76
99 0
end_mutex_group
begin_mutex_group
bw
2
1 76
101 0
end_mutex_group
begin_mutex_group
bw
2
1 76
103 0
end_mutex_group
begin_mutex_group
bw
2
1 76
105 0
end_mutex_group
begin_mutex_group
bw
2
1 76
107 0
end_mutex_group
begin_mutex_group
bw
2
1 76
109 0
end_mutex_group
begin_mutex_group
bw
2
1 76
111 0
end_mutex_group
begin_mutex_group
bw
2
1 76
113 0
end_mutex_group
begin_mutex_group
bw
2
1 76
115 0
end_mutex_group
begin_mutex_group
bw
2
1 76
117 0
end_mutex_group
begin_mutex_group
bw
2
1 76
119 0
end_mutex_group
begin_mutex_group
bw
2
1 76
121 0
end_mutex_group
begin_mutex_group
bw
2
1 76
123 0
end_mutex_group
begin_mutex_group
bw
2
1 76
125 0
end_mutex_group
begin_mutex_group
bw
2
1 76
127 0
end_mutex_group
begin_mutex_group
bw
2
1 76
129 0
end_mutex_group
begin_mutex_group
bw
2
1 76
131 0
end_mutex_group
begin_mutex_group
bw
2
1 76
133 0
end_mutex_group
begin_mutex_group
bw
2
1 76
135 0
end_mutex_group
begin_mutex_group
bw
2
1 76
137 0
end_mutex_group
begin_mutex_group
bw
2
1 76
139 0
end_mutex_group
begin_mutex_group
bw
2
1 76
141 0
end_mutex_group
begin_mutex_group
bw
2
1 76
143 0
end_mutex_group
begin_mutex_group
bw
2
1 76
145 0
end_mutex_group
begin_mutex_group
bw
2
1 76
147 0
end_mutex_group
begin_mutex_group
bw
2
1 76
149 0
end_mutex_group
begin_mutex_group
bw
2
1 76
151 0
end_mutex_group
begin_mutex_group
bw
2
1 76
153 0
end_mutex_group
begin_mutex_group
bw
2
1 76
155 0
end_mutex_group
begin_mutex_group
bw
2
1 76
157 0
end_mutex_group
begin_mutex_group
bw
2
1 76
159 0
end_mutex_group
begin_mutex_group
bw
2
1 76
161 0
end_mutex_group
begin_mutex_group
bw
2
1 76
163 0
end_mutex_group
begin_mutex_group
bw
2
1 76
165 0
end_mutex_group
begin_mutex_group
bw
2
1 76
167 0
end_mutex_group
begin_mutex_group
bw
2
1 76
169 0
end_mutex_group
begin_mutex_group
bw
2
1 76
171 0
end_mutex_group
begin_mutex_group
bw
2
1 76
173 0
end_mutex_group
begin_mutex_group
bw
2
1 76
175 0
end_mutex_group
begin_mutex_group
bw
2
1 76
177 0
end_mutex_group
begin_mutex_group
bw
2
1 76
179 0
end_mutex_group
begin_mutex_group
bw
2
1 76
181 0
end_mutex_group
begin_mutex_group
bw
2
1 76
183 0
end_mutex_group
begin_mutex_group
bw
2
1 76
185 0
end_mutex_group
begin_mutex_group
bw
2
1 76
187 0
end_mutex_group
begin_mutex_group
bw
2
1 76
189 0
end_mutex_group
begin_mutex_group
bw
2
1 76
191 0
end_mutex_group
begin_mutex_group
bw
2
1 76
193 0
end_mutex_group
begin_mutex_group
bw
2
1 76
195 0
end_mutex_group
begin_mutex_group
bw
2
1 76
197 0
end_mutex_group
begin_mutex_group
bw
2
1 76
199 0
end_mutex_group
begin_mutex_group
bw
2
1 76
201 0
end_mutex_group
begin_mutex_group
bw
2
1 76
203 0
end_mutex_group
begin_mutex_group
bw
2
1 76
205 0
end_mutex_group
begin_mutex_group
bw
2
1 76
207 0
end_mutex_group
begin_mutex_group
bw
2
1 76
209 0
end_mutex_group
begin_mutex_group
bw
2
1 76
211 0
end_mutex_group
begin_mutex_group
bw
2
1 76
213 0
end_mutex_group
begin_mutex_group
bw
2
1 76
215 0
end_mutex_group
begin_mutex_group
bw
2
1 76
217 0
end_mutex_group
begin_mutex_group
bw
2
1 76
219 0
end_mutex_group
begin_mutex_group
bw
2
1 76
221 0
end_mutex_group
begin_mutex_group
bw
2
1 76
223 0
end_mutex_group
begin_mutex_group
bw
2
1 76
225 0
end_mutex_group
begin_mutex_group
bw
2
1 76
227 0
end_mutex_group
begin_mutex_group
bw
2
1 76
229 0
end_mutex_group
begin_mutex_group
bw
2
1 76
231 0
end_mutex_group
begin_mutex_group
bw
2
1 76
233 0
end_mutex_group
begin_mutex_group
bw
2
1 76
235 0
end_mutex_group
begin_mutex_group
bw
2
1 76
237 0
end_mutex_group
begin_mutex_group
bw
2
1 76
239 0
end_mutex_group
begin_mutex_group
bw
2
1 76
241 0
end_mutex_group
begin_mutex_group
bw
2
1 76
243 0
end_mutex_group
begin_mutex_group
bw
2
1 76
245 0
end_mutex_group
begin_mutex_group
bw
2
1 76
247 0
end_mutex_group
begin_mutex_group
bw
2
1 76
249 0
end_mutex_group
begin_mutex_group
bw
2
1 76
251 0
end_mutex_group
begin_mutex_group
bw
2
1 76
253 0
end_mutex_group
begin_mutex_group
bw
2
1 76
255 0
end_mutex_group
begin_mutex_group
bw
2
1 76
257 0
end_mutex_group
begin_mutex_group
bw
2
1 76
259 0
end_mutex_group
begin_mutex_group
bw
2
1 77
3 0
end_mutex_group
begin_mutex_group
bw
2
1 77
5 0
end_mutex_group
begin_mutex_group
bw
2
1 77
7 0
end_mutex_group
begin_mutex_group
bw
2
1 77
9 0
end_mutex_group
begin_mutex_group
bw
2
1 77
11 0
end_mutex_group
begin_mutex_group
bw
2
1 77
13 0
end_mutex_group
begin_mutex_group
bw
2
1 77
15 0
end_mutex_group
begin_mutex_group
bw
2
1 77
17 0
end_mutex_group
begin_mutex_group
bw
2
1 77
19 0
end_mutex_group
begin_mutex_group
bw
2
1 77
21 0
end_mutex_group
begin_mutex_group
bw
2
1 77
23 0
end_mutex_group
begin_mutex_group
bw
2
1 77
25 0
end_mutex_group
begin_mutex_group
bw
2
1 77
27 0
end_mutex_group
begin_mutex_group
bw
2
1 77
29 0
end_mutex_group
begin_mutex_group
bw
2
1 77
31 0
end_mutex_group
begin_mutex_group
bw
2
1 77
33 0
end_mutex_group
begin_mutex_group
bw
2
1 77
35 0
end_mutex_group
begin_mutex_group
bw
2
1 77
37 0
end_mutex_group
begin_mutex_group
bw
2
1 77
39 0
end_mutex_group
begin_mutex_group
bw
2
1 77
41 0
end_mutex_group
begin_mutex_group
bw
2
1 77
43 0
end_mutex_group
begin_mutex_group
bw
2
1 77
45 0
end_mutex_group
begin_mutex_group
bw
2
1 77
47 0
end_mutex_group
begin_mutex_group
bw
2
1 77
49 0
end_mutex_group
begin_mutex_group
bw
2
1 77
51 0
end_mutex_group
begin_mutex_group
bw
2
1 77
53 0
end_mutex_group
begin_mutex_group
bw
2
1 77
55 0
end_mutex_group
begin_mutex_group
bw
2
1 77
57 0
end_mutex_group
begin_mutex_group
bw
2
1 77
59 0
end_mutex_group
begin_mutex_group
bw
2
1 77
61 0
end_mutex_group
begin_mutex_group
bw
2
1 77
63 0
end_mutex_group
begin_mutex_group
bw
2
1 77
65 0
end_mutex_group
begin_mutex_group
bw
2
1 77
67 0
end_mutex_group
begin_mutex_group
bw
2
1 77
69 0
end_mutex_group
begin_mutex_group
bw
2
1 77
71 0
end_mutex_group
begin_mutex_group
bw
2
1 77
73 0
end_mutex_group
begin_mutex_group
bw
2
1 77
75 0
end_mutex_group
begin_mutex_group
bw
2
1 77
77 0
end_mutex_group
begin_mutex_group
bw
2
1 77
79 0
end_mutex_group
begin_mutex_group
bw
2
1 77
81 0
end_mutex_group
begin_mutex_group
bw
2
1 77
83 0
end_mutex_group
begin_mutex_group
bw
2
1 77
85 0
end_mutex_group
begin_mutex_group
bw
2
1 77
87 0
end_mutex_group
begin_mutex_group
bw
2
1 77
89 0
end_mutex_group
begin_mutex_group
bw
2
1 77
91 0
end_mutex_group
begin_mutex_group
bw
2
1 77
93 0
end_mutex_group
begin_mutex_group
bw
2
1 77
95 0
end_mutex_group
begin_mutex_group
bw
2
1 77
97 0
end_mutex_group
begin_mutex_group
bw
2
1 77
99 0
end_mutex_group
begin_mutex_group
bw
2
1 77
101 0
end_mutex_group
begin_mutex_group
bw
2
1 77
103 0
end_mutex_group
begin_mutex_group
bw
2
1 77
105 0
end_mutex_group
begin_mutex_group
bw
2
1 77
107 0
end_mutex_group
begin_mutex_group
bw
2
1 77
109 0
end_mutex_group
begin_mutex_group
bw
2
1 77
111 0
end_mutex_group
begin_mutex_group
bw
2
1 77
113 0
end_mutex_group
begin_mutex_group
bw
2
1 77
115 0
end_mutex_group
begin_mutex_group
bw
2
1 77
117 0
end_mutex_group
begin_mutex_group
bw
2
1 77
119 0
end_mutex_group
begin_mutex_group
bw
2
1 77
121 0
end_mutex_group
begin_mutex_group
bw
2
1 77
123 0
end_mutex_group
begin_mutex_group
bw
2
1 77
125 0
end_mutex_group
begin_mutex_group
bw
2
1 77
127 0
end_mutex_group
begin_mutex_group
bw
2
1 77
129 0
end_mutex_group
begin_mutex_group
bw
2
1 77
131 0
end_mutex_group
begin_mutex_group
bw
2
1 77
133 0
end_mutex_group
begin_mutex_group
bw
2
1 77
135 0
end_mutex_group
begin_mutex_group
bw
2
1 77
137 0
end_mutex_group
begin_mutex_group
bw
2
1 77
139 0
end_mutex_group
begin_mutex_group
bw
2
1 77
141 0
end_mutex_group
begin_mutex_group
bw
2
1 77
143 0
end_mutex_group
begin_mutex_group
bw
2
1 77
145 0
end_mutex_group
begin_mutex_group
bw
2
1 77
147 0
end_mutex_group
begin_mutex_group
bw
2
1 77
149 0
end_mutex_group
begin_mutex_group
bw
2
1 77
151 0
end_mutex_group
begin_mutex_group
bw
2
1 77
153 0
end_mutex_group
begin_mutex_group
bw
2
1 77
155 0
end_mutex_group
begin_mutex_group
bw
2
1 77
157 0
end_mutex_group
begin_mutex_group
bw
2
1 77
159 0
end_mutex_group
begin_mutex_group
bw
2
1 77
161 0
end_mutex_group
begin_mutex_group
bw
2
1 77
163 0
end_mutex_group
begin_mutex_group
bw
2
1 77
165 0
end_mutex_group
begin_mutex_group
bw
2
1 77
167 0
end_mutex_group
begin_mutex_group
bw
2
1 77
169 0
end_mutex_group
begin_mutex_group
bw
2
1 77
171 0
end_mutex_group
begin_mutex_group
bw
2
1 77
173 0
end_mutex_group
begin_mutex_group
bw
2
1 77
175 0
end_mutex_group
begin_mutex_group
bw
2
1 77
177 0
end_mutex_group
begin_mutex_group
bw
2
1 77
179 0
end_mutex_group
begin_mutex_group
bw
2
1 77
181 0
end_mutex_group
begin_mutex_group
bw
2
1 77
183 0
end_mutex_group
begin_mutex_group
bw
2
1 77
185 0
end_mutex_group
begin_mutex_group
bw
2
1 77
187 0
end_mutex_group
begin_mutex_group
bw
2
1 77
189 0
end_mutex_group
begin_mutex_group
bw
2
1 77
191 0
end_mutex_group
begin_mutex_group
bw
2
1 77
193 0
end_mutex_group
begin_mutex_group
bw
2
1 77
195 0
end_mutex_group
begin_mutex_group
bw
2
1 77
197 0
end_mutex_group
begin_mutex_group
bw
2
1 77
199 0
end_mutex_group
begin_mutex_group
bw
2
1 77
201 0
end_mutex_group
begin_mutex_group
bw
2
1 77
203 0
end_mutex_group
begin_mutex_group
bw
2
1 77
205 0
end_mutex_group
begin_mutex_group
bw
2
1 77
207 0
end_mutex_group
begin_mutex_group
bw
2
1 77
209 0
end_mutex_group
begin_mutex_group
bw
2
1 77
211 0
end_mutex_group
begin_mutex_group
bw
2
1 77
213 0
end_mutex_group
begin_mutex_group
bw
2
1 77
215 0
end_mutex_group
begin_mutex_group
bw
2
1 77
217 0
end_mutex_group
begin_mutex_group
bw
2
1 77
219 0
end_mutex_group
begin_mutex_group
bw
2
1 77
221 0
end_mutex_group
begin_mutex_group
bw
2
1 77
223 0
end_mutex_group
begin_mutex_group
bw
2
1 77
225 0
end_mutex_group
begin_mutex_group
bw
2
1 77
227 0
end_mutex_group
begin_mutex_group
bw
2
1 77
229 0
end_mutex_group
begin_mutex_group
bw
2
1 77
231 0
end_mutex_group
begin_mutex_group
bw
2
1 77
233 0
end_mutex_group
begin_mutex_group
bw
2
1 77
235 0
end_mutex_group
begin_mutex_group
bw
2
1 77
237 0
end_mutex_group
begin_mutex_group
bw
2
1 77
239 0
end_mutex_group
begin_mutex_group
bw
2
1 77
241 0
end_mutex_group
begin_mutex_group
bw
2
1 77
243 0
end_mutex_group
begin_mutex_group
bw
2
1 77
245 0
end_mutex_group
begin_mutex_group
bw
2
1 77
247 0
end_mutex_group
begin_mutex_group
bw
2
1 77
249 0
end_mutex_group
begin_mutex_group
bw
2
1 77
251 0
end_mutex_group
begin_mutex_group
bw
2
1 77
253 0
end_mutex_group
begin_mutex_group
bw
2
1 77
255 0
end_mutex_group
begin_mutex_group
bw
2
1 77
257 0
end_mutex_group
begin_mutex_group
bw
2
1 77
259 0
end_mutex_group
begin_mutex_group
bw
2
1 78
3 0
end_mutex_group
begin_mutex_group
bw
2
1 78
5 0
end_mutex_group
begin_mutex_group
bw
2
1 78
7 0
end_mutex_group
begin_mutex_group
bw
2
1 78
9 0
end_mutex_group
begin_mutex_group
bw
2
1 78
11 0
end_mutex_group
begin_mutex_group
bw
2
1 78
13 0
end_mutex_group
begin_mutex_group
bw
2
1 78
15 0
end_mutex_group
begin_mutex_group
bw
2
1 78
17 0
end_mutex_group
begin_mutex_group
bw
2
1 78
19 0
end_mutex_group
begin_mutex_group
bw
2
1 78
21 0
end_mutex_group
begin_mutex_group
bw
2
1 78
23 0
end_mutex_group
begin_mutex_group
bw
2
1 78
25 0
end_mutex_group
begin_mutex_group
bw
2
1 78
27 0
end_mutex_group
begin_mutex_group
bw
2
1 78
29 0
end_mutex_group
begin_mutex_group
bw
2
1 78
31 0
end_mutex_group
begin_mutex_group
bw
2
1 78
33 0
end_mutex_group
begin_mutex_group
bw
2
1 78
35 0
end_mutex_group
begin_mutex_group
bw
2
1 78
37 0
end_mutex_group
begin_mutex_group
bw
2
1 78
39 0
end_mutex_group
begin_mutex_group
bw
2
1 78
41 0
end_mutex_group
begin_mutex_group
bw
2
1 78
43 0
end_mutex_group
begin_mutex_group
bw
2
1 78
45 0
end_mutex_group
begin_mutex_group
bw
2
1 78
47 0
end_mutex_group
begin_mutex_group
bw
2
1 78
49 0
end_mutex_group
begin_mutex_group
bw
2
1 78
51 0
end_mutex_group
begin_mutex_group
bw
2
1 78
53 0
end_mutex_group
begin_mutex_group
bw
2
1 78
55 0
end_mutex_group
begin_mutex_group
bw
2
1 78
57 0
end_mutex_group
begin_mutex_group
bw
2
1 78
59 0
end_mutex_group
begin_mutex_group
bw
2
1 78
61 0
end_mutex_group
begin_mutex_group
bw
2
1 78
63 0
end_mutex_group
begin_mutex_group
bw
2
1 78
65 0
end_mutex_group
begin_mutex_group
bw
2
1 78
67 0
end_mutex_group
begin_mutex_group
bw
2
1 78
69 0
end_mutex_group
begin_mutex_group
bw
2
1 78
71 0
end_mutex_group
begin_mutex_group
bw
2
1 78
73 0
end_mutex_group
begin_mutex_group
bw
2
1 78
75 0
end_mutex_group
begin_mutex_group
bw
2
1 78
77 0
end_mutex_group
begin_mutex_group
bw
2
1 78
79 0
end_mutex_group
begin_mutex_group
bw
2
1 78
81 0
end_mutex_group
begin_mutex_group
bw
2
1 78
83 0
end_mutex_group
begin_mutex_group
bw
2
1 78
85 0
end_mutex_group
begin_mutex_group
bw
2
1 78
87 0
end_mutex_group
begin_mutex_group
bw
2
1 78
89 0
end_mutex_group
begin_mutex_group
bw
2
1 78
91 0
end_mutex_group
begin_mutex_group
bw
2
1 78
93 0
end_mutex_group
begin_mutex_group
bw
2
1 78
95 0
end_mutex_group
begin_mutex_group
bw
2
1 78
97 0
end_mutex_group
begin_mutex_group
bw
2
1 78
99 0
end_mutex_group
begin_mutex_group
bw
2
1 78
101 0
end_mutex_group
begin_mutex_group
bw
2
1 78
103 0
end_mutex_group
begin_mutex_group
bw
2
1 78
105 0
end_mutex_group
begin_mutex_group
bw
2
1 78
107 0
end_mutex_group
begin_mutex_group
bw
2
1 78
109 0
end_mutex_group
begin_mutex_group
bw
2
1 78
111 0
end_mutex_group
begin_mutex_group
bw
2
1 78
113 0
end_mutex_group
begin_mutex_group
bw
2
1 78
115 0
end_mutex_group
begin_mutex_group
bw
2
1 78
117 0
end_mutex_group
begin_mutex_group
bw
2
1 78
119 0
end_mutex_group
begin_mutex_group
bw
2
1 78
121 0
end_mutex_group
begin_mutex_group
bw
2
1 78
123 0
end_mutex_group
begin_mutex_group
bw
2
1 78
125 0
end_mutex_group
begin_mutex_group
bw
2
1 78
127 0
end_mutex_group
begin_mutex_group
bw
2
1 78
129 0
end_mutex_group
begin_mutex_group
bw
2
1 78
131 0
end_mutex_group
begin_mutex_group
bw
2
1 78
133 0
end_mutex_group
begin_mutex_group
bw
2
1 78
135 0
end_mutex_group
begin_mutex_group
bw
2
1 78
137 0
end_mutex_group
begin_mutex_group
bw
2
1 78
139 0
end_mutex_group
begin_mutex_group
bw
2
1 78
141 0
end_mutex_group
begin_mutex_group
bw
2
1 78
143 0
end_mutex_group
begin_mutex_group
bw
2
1 78
145 0
end_mutex_group
begin_mutex_group
bw
2
1 78
147 0
end_mutex_group
begin_mutex_group
bw
2
1 78
149 0
end_mutex_group
begin_mutex_group
bw
2
1 78
151 0
end_mutex_group
begin_mutex_group
bw
2
1 78
153 0
end_mutex_group
begin_mutex_group
bw
2
1 78
155 0
end_mutex_group
begin_mutex_group
bw
2
1 78
157 0
end_mutex_group
begin_mutex_group
bw
2
1 78
159 0
end_mutex_group
begin_mutex_group
bw
2
1 78
161 0
end_mutex_group
begin_mutex_group
bw
2
1 78
163 0
end_mutex_group
begin_mutex_group
bw
2
1 78
165 0
end_mutex_group
begin_mutex_group
bw
2
1 78
167 0
end_mutex_group
begin_mutex_group
bw
2
1 78
169 0
end_mutex_group
begin_mutex_group
bw
2
1 78
171 0
end_mutex_group
begin_mutex_group
bw
2
1 78
173 0
end_mutex_group
begin_mutex_group
bw
2
1 78
175 0
end_mutex_group
begin_mutex_group
bw
2
1 78
177 0
end_mutex_group
begin_mutex_group
bw
2
1 78
179 0
end_mutex_group
begin_mutex_group
bw
2
1 78
181 0
end_mutex_group
begin_mutex_group
bw
2
1 78
183 0
end_mutex_group
begin_mutex_group
bw
2
1 78
185 0
end_mutex_group
begin_mutex_group
bw
2
1 78
187 0
end_mutex_group
begin_mutex_group
bw
2
1 78
189 0
end_mutex_group
begin_mutex_group
bw
2
1 78
191 0
end_mutex_group
begin_mutex_group
bw
2
1 78
193 0
end_mutex_group
begin_mutex_group
bw
2
1 78
195 0
end_mutex_group
begin_mutex_group
bw
2
1 78
197 0
end_mutex_group
begin_mutex_group
bw
2
1 78
199 0
end_mutex_group
begin_mutex_group
bw
2
1 78
201 0
end_mutex_group
begin_mutex_group
bw
2
1 78
203 0
end_mutex_group
begin_mutex_group
bw
2
1 78
205 0
end_mutex_group
begin_mutex_group
bw
2
1 78
207 0
end_mutex_group
begin_mutex_group
bw
2
1 78
209 0
end_mutex_group
begin_mutex_group
bw
2
1 78
211 0
end_mutex_group
begin_mutex_group
bw
2
1 78
213 0
end_mutex_group
begin_mutex_group
bw
2
1 78
215 0
end_mutex_group
begin_mutex_group
bw
2
1 78
217 0
end_mutex_group
begin_mutex_group
bw
2
1 78
219 0
end_mutex_group
begin_mutex_group
bw
2
1 78
221 0
end_mutex_group
begin_mutex_group
bw
2
1 78
223 0
end_mutex_group
begin_mutex_group
bw
2
1 78
225 0
end_mutex_group
begin_mutex_group
bw
2
1 78
227 0
end_mutex_group
begin_mutex_group
bw
2
1 78
229 0
end_mutex_group
begin_mutex_group
bw
2
1 78
231 0
end_mutex_group
begin_mutex_group
bw
2
1 78
233 0
end_mutex_group
begin_mutex_group
bw
2
1 78
235 0
end_mutex_group
begin_mutex_group
bw
2
1 78
237 0
end_mutex_group
begin_mutex_group
bw
2
1 78
239 0
end_mutex_group
begin_mutex_group
bw
2
1 78
241 0
end_mutex_group
begin_mutex_group
bw
2
1 78
243 0
end_mutex_group
begin_mutex_group
bw
2
1 78
245 0
end_mutex_group
begin_mutex_group
bw
2
1 78
247 0
end_mutex_group
begin_mutex_group
bw
2
1 78
249 0
end_mutex_group
begin_mutex_group
bw
2
1 78
251 0
end_mutex_group
begin_mutex_group
bw
2
1 78
253 0
end_mutex_group
begin_mutex_group
bw
2
1 78
255 0
end_mutex_group
begin_mutex_group
bw
2
1 78
257 0
end_mutex_group
begin_mutex_group
bw
2
1 78
259 0
end_mutex_group
begin_mutex_group
bw
2
1 79
3 0
end_mutex_group
begin_mutex_group
bw
2
1 79
5 0
end_mutex_group
begin_mutex_group
bw
2
1 79
7 0
end_mutex_group
begin_mutex_group
bw
2
1 79
9 0
end_mutex_group
begin_mutex_group
bw
2
1 79
11 0
end_mutex_group
begin_mutex_group
bw
2
1 79
13 0
end_mutex_group
begin_mutex_group
bw
2
1 79
15 0
end_mutex_group
begin_mutex_group
bw
2
1 79
17 0
end_mutex_group
begin_mutex_group
bw
2
1 79
19 0
end_mutex_group
begin_mutex_group
bw
2
1 79
21 0
end_mutex_group
begin_mutex_group
bw
2
1 79
23 0
end_mutex_group
begin_mutex_group
bw
2
1 79
25 0
end_mutex_group
begin_mutex_group
bw
2
1 79
27 0
end_mutex_group
begin_mutex_group
bw
2
1 79
29 0
end_mutex_group
begin_mutex_group
bw
2
1 79
31 0
end_mutex_group
begin_mutex_group
bw
2
1 79
33 0
end_mutex_group
begin_mutex_group
bw
2
1 79
35 0
end_mutex_group
begin_mutex_group
bw
2
1 79
37 0
end_mutex_group
begin_mutex_group
bw
2
1 79
39 0
end_mutex_group
begin_mutex_group
bw
2
1 79
41 0
end_mutex_group
begin_mutex_group
bw
2
1 79
43 0
end_mutex_group
begin_mutex_group
bw
2
1 79
45 0
end_mutex_group
begin_mutex_group
bw
2
1 79
47 0
end_mutex_group
begin_mutex_group
bw
2
1 79
49 0
end_mutex_group
begin_mutex_group
bw
2
1 79
51 0
end_mutex_group
begin_mutex_group
bw
2
1 79
53 0
end_mutex_group
begin_mutex_group
bw
2
1 79
55 0
end_mutex_group
begin_mutex_group
bw
2
1 79
57 0
end_mutex_group
begin_mutex_group
bw
2
1 79
59 0
end_mutex_group
begin_mutex_group
bw
2
1 79
61 0
end_mutex_group
begin_mutex_group
bw
2
1 79
63 0
end_mutex_group
begin_mutex_group
bw
2
1 79
65 0
end_mutex_group
begin_mutex_group
bw
2
1 79
67 0
end_mutex_group
begin_mutex_group
bw
2
1 79
69 0
end_mutex_group
begin_mutex_group
bw
2
1 79
71 0
end_mutex_group
begin_mutex_group
bw
2
1 79
73 0
end_mutex_group
begin_mutex_group
bw
2
1 79
75 0
end_mutex_group
begin_mutex_group
bw
2
1 79
77 0
end_mutex_group
begin_mutex_group
bw
2
1 79
79 0
end_mutex_group
begin_mutex_group
bw
2
1 79
81 0
end_mutex_group
begin_mutex_group
bw
2
1 79
83 0
end_mutex_group
begin_mutex_group
bw
2
1 79
85 0
end_mutex_group
begin_mutex_group
bw
2
1 79
87 0
end_mutex_group
begin_mutex_group
bw
2
1 79
89 0
end_mutex_group
begin_mutex_group
bw
2
1 79
91 0
end_mutex_group
begin_mutex_group
bw
2
1 79
93 0
end_mutex_group
begin_mutex_group
bw
2
1 79
95 0
end_mutex_group
begin_mutex_group
bw
2
1 79
97 0
end_mutex_group
begin_mutex_group
bw
2
1 79
99 0
end_mutex_group
begin_mutex_group
bw
2
1 79
101 0
end_mutex_group
begin_mutex_group
bw
2
1 79
103 0
end_mutex_group
begin_mutex_group
bw
2
1 79
105 0
end_mutex_group
begin_mutex_group
bw
2
1 79
107 0
end_mutex_group
begin_mutex_group
bw
2
1 79
109 0
end_mutex_group
begin_mutex_group
bw
2
1 79
111 0
end_mutex_group
begin_mutex_group
bw
2
1 79
113 0
end_mutex_group
begin_mutex_group
bw
2
1 79
115 0
end_mutex_group
begin_mutex_group
bw
2
1 79
117 0
end_mutex_group
begin_mutex_group
bw
2
1 79
119 0
end_mutex_group
begin_mutex_group
bw
2
1 79
121 0
end_mutex_group
begin_mutex_group
bw
2
1 79
123 0
end_mutex_group
begin_mutex_group
bw
2
1 79
125 0
end_mutex_group
begin_mutex_group
bw
2
1 79
127 0
end_mutex_group
begin_mutex_group
bw
2
1 79
129 0
end_mutex_group
begin_mutex_group
bw
2
1 79
131 0
end_mutex_group
begin_mutex_group
bw
2
1 79
133 0
end_mutex_group
begin_mutex_group
bw
2
1 79
135 0
end_mutex_group
begin_mutex_group
bw
2
1 79
137 0
end_mutex_group
begin_mutex_group
bw
2
1 79
139 0
end_mutex_group
begin_mutex_group
bw
2
1 79
141 0
end_mutex_group
begin_mutex_group
bw
2
1 79
143 0
end_mutex_group
begin_mutex_group
bw
2
1 79
145 0
end_mutex_group
begin_mutex_group
bw
2
1 79
147 0
end_mutex_group
begin_mutex_group
bw
2
1 79
149 0
end_mutex_group
begin_mutex_group
bw
2
1 79
151 0
end_mutex_group
begin_mutex_group
bw
2
1 79
153 0
end_mutex_group
begin_mutex_group
bw
2
1 79
155 0
end_mutex_group
begin_mutex_group
bw
2
1 79
157 0
end_mutex_group
begin_mutex_group
bw
2
1 79
159 0
end_mutex_group
begin_mutex_group
bw
2
1 79
161 0
end_mutex_group
begin_mutex_group
bw
2
1 79
163 0
end_mutex_group
begin_mutex_group
bw
2
1 79
165 0
end_mutex_group
begin_mutex_group
bw
2
1 79
167 0
end_mutex_group
begin_mutex_group
bw
2
1 79
169 0
end_mutex_group
begin_mutex_group
bw
2
1 79
171 0
end_mutex_group
begin_mutex_group
bw
2
1 79
173 0
end_mutex_group
begin_mutex_group
bw
2
1 79
175 0
end_mutex_group
begin_mutex_group
bw
2
1 79
177 0
end_mutex_group
begin_mutex_group
bw
2
1 79
179 0
end_mutex_group
begin_mutex_group
bw
2
1 79
181 0
end_mutex_group
begin_mutex_group
bw
2
1 79
183 0
end_mutex_group
begin_mutex_group
bw
2
1 79
185 0
end_mutex_group
begin_mutex_group
bw
2
1 79
187 0
end_mutex_group
begin_mutex_group
bw
2
1 79
189 0
end_mutex_group
begin_mutex_group
bw
2
1 79
191 0
end_mutex_group
begin_mutex_group
bw
2
1 79
193 0
end_mutex_group
begin_mutex_group
bw
2
1 79
195 0
end_mutex_group
begin_mutex_group
bw
2
1 79
197 0
end_mutex_group
begin_mutex_group
bw
2
1 79
199 0
end_mutex_group
begin_mutex_group
bw
2
1 79
201 0
end_mutex_group
begin_mutex_group
bw
2
1 79
203 0
end_mutex_group
begin_mutex_group
bw
2
1 79
205 0
end_mutex_group
begin_mutex_group
bw
2
1 79
207 0
end_mutex_group
begin_mutex_group
bw
2
1 79
209 0
end_mutex_group
begin_mutex_group
bw
2
1 79
211 0
end_mutex_group
begin_mutex_group
bw
2
1 79
213 0
end_mutex_group
begin_mutex_group
bw
2
1 79
215 0
end_mutex_group
begin_mutex_group
bw
2
1 79
217 0
end_mutex_group
begin_mutex_group
bw
2
1 79
219 0
end_mutex_group
begin_mutex_group
bw
2
1 79
221 0
end_mutex_group
begin_mutex_group
bw
2
1 79
223 0
end_mutex_group
begin_mutex_group
bw
2
1 79
225 0
end_mutex_group
begin_mutex_group
bw
2
1 79
227 0
end_mutex_group
begin_mutex_group
bw
2
1 79
229 0
end_mutex_group
begin_mutex_group
bw
2
1 79
231 0
end_mutex_group
begin_mutex_group
bw
2
1 79
233 0
end_mutex_group
begin_mutex_group
bw
2
1 79
235 0
end_mutex_group
begin_mutex_group
bw
2
1 79
237 0
end_mutex_group
begin_mutex_group
bw
2
1 79
239 0
end_mutex_group
begin_mutex_group
bw
2
1 79
241 0
end_mutex_group
begin_mutex_group
bw
2
1 79
243 0
end_mutex_group
begin_mutex_group
bw
2
1 79
245 0
end_mutex_group
begin_mutex_group
bw
2
1 79
247 0
end_mutex_group
begin_mutex_group
bw
2
1 79
249 0
end_mutex_group
begin_mutex_group
bw
2
1 79
251 0
end_mutex_group
begin_mutex_group
bw
2
1 79
253 0
end_mutex_group
begin_mutex_group
bw
2
1 79
255 0
end_mutex_group
begin_mutex_group
bw
2
1 79
257 0
end_mutex_group
begin_mutex_group
bw
2
1 79
259 0
end_mutex_group
begin_mutex_group
bw
2
1 80
3 0
end_mutex_group
begin_mutex_group
bw
2
1 80
5 0
end_mutex_group
begin_mutex_group
bw
2
1 80
7 0
end_mutex_group
begin_mutex_group
bw
2
1 80
9 0
end_mutex_group
begin_mutex_group
bw
2
1 80
11 0
end_mutex_group
begin_mutex_group
bw
2
1 80
13 0
end_mutex_group
begin_mutex_group
bw
2
1 80
15 0
end_mutex_group
begin_mutex_group
bw
2
1 80
17 0
end_mutex_group
begin_mutex_group
bw
2
1 80
19 0
end_mutex_group
begin_mutex_group
bw
2
1 80
21 0
end_mutex_group
begin_mutex_group
bw
2
1 80
23 0
end_mutex_group
begin_mutex_group
bw
2
1 80
25 0
end_mutex_group
begin_mutex_group
bw
2
1 80
27 0
end_mutex_group
begin_mutex_group
bw
2
1 80
29 0
end_mutex_group
begin_mutex_group
bw
2
1 80
31 0
end_mutex_group
begin_mutex_group
bw
2
1 80
33 0
end_mutex_group
begin_mutex_group
bw
2
1 80
35 0
end_mutex_group
begin_mutex_group
bw
2
1 80
37 0
end_mutex_group
begin_mutex_group
bw
2
1 80
39 0
end_mutex_group
begin_mutex_group
bw
2
1 80
41 0
end_mutex_group
begin_mutex_group
bw
2
1 80
43 0
end_mutex_group
begin_mutex_group
bw
2
1 80
45 0
end_mutex_group
begin_mutex_group
bw
2
1 80
47 0
end_mutex_group
begin_mutex_group
bw
2
1 80
49 0
end_mutex_group
begin_mutex_group
bw
2
1 80
51 0
end_mutex_group
begin_mutex_group
bw
2
1 80
53 0
end_mutex_group
begin_mutex_group
bw
2
1 80
55 0
end_mutex_group
begin_mutex_group
bw
2
1 80
57 0
end_mutex_group
begin_mutex_group
bw
2
1 80
59 0
end_mutex_group
begin_mutex_group
bw
2
1 80
61 0
end_mutex_group
begin_mutex_group
bw
2
1 80
63 0
end_mutex_group
begin_mutex_group
bw
2
1 80
65 0
end_mutex_group
begin_mutex_group
bw
2
1 80
67 0
end_mutex_group
begin_mutex_group
bw
2
1 80
69 0
end_mutex_group
begin_mutex_group
bw
2
1 80
71 0
end_mutex_group
begin_mutex_group
bw
2
1 80
73 0
end_mutex_group
begin_mutex_group
bw
2
1 80
75 0
end_mutex_group
begin_mutex_group
bw
2
1 80
77 0
end_mutex_group
begin_mutex_group
bw
2
1 80
79 0
end_mutex_group
begin_mutex_group
bw
2
1 80
81 0
end_mutex_group
begin_mutex_group
bw
2
1 80
83 0
end_mutex_group
begin_mutex_group
bw
2
1 80
85 0
end_mutex_group
begin_mutex_group
bw
2
1 80
87 0
end_mutex_group
begin_mutex_group
bw
2
1 80
89 0
end_mutex_group
begin_mutex_group
bw
2
1 80
91 0
end_mutex_group
begin_mutex_group
bw
2
1 80
93 0
end_mutex_group
begin_mutex_group
bw
2
1 80
95 0
end_mutex_group
begin_mutex_group
bw
2
1 80
97 0
end_mutex_group
begin_mutex_group
bw
2
1 80
99 0
end_mutex_group
begin_mutex_group
bw
2
1 80
101 0
end_mutex_group
begin_mutex_group
bw
2
1 80
103 0
end_mutex_group
begin_mutex_group
bw
2
1 80
105 0
end_mutex_group
begin_mutex_group
bw
2
1 80
107 0
end_mutex_group
begin_mutex_group
bw
2
1 80
109 0
end_mutex_group
begin_mutex_group
bw
2
1 80
111 0
end_mutex_group
begin_mutex_group
bw
2
1 80
113 0
end_mutex_group
begin_mutex_group
bw
2
1 80
115 0
end_mutex_group
begin_mutex_group
bw
2
1 80
117 0
end_mutex_group
begin_mutex_group
bw
2
1 80
119 0
end_mutex_group
begin_mutex_group
bw
2
1 80
121 0
end_mutex_group
begin_mutex_group
bw
2
1 80
123 0
end_mutex_group
begin_mutex_group
bw
2
1 80
125 0
end_mutex_group
begin_mutex_group
bw
2
1 80
127 0
end_mutex_group
begin_mutex_group
bw
2
1 80
129 0
end_mutex_group
begin_mutex_group
bw
2
1 80
131 0
end_mutex_group
begin_mutex_group
bw
2
1 80
133 0
end_mutex_group
begin_mutex_group
bw
2
1 80
135 0
end_mutex_group
begin_mutex_group
bw
2
1 80
137 0
end_mutex_group
begin_mutex_group
bw
2
1 80
139 0
end_mutex_group
begin_mutex_group
bw
2
1 80
141 0
end_mutex_group
begin_mutex_group
bw
2
1 80
143 0
end_mutex_group
begin_mutex_group
bw
2
1 80
145 0
end_mutex_group
begin_mutex_group
bw
2
1 80
147 0
end_mutex_group
begin_mutex_group
bw
2
1 80
149 0
end_mutex_group
begin_mutex_group
bw
2
1 80
151 0
end_mutex_group
begin_mutex_group
bw
2
1 80
153 0
end_mutex_group
begin_mutex_group
bw
2
1 80
155 0
end_mutex_group
begin_mutex_group
bw
2
1 80
157 0
end_mutex_group
begin_mutex_group
bw
2
1 80
159 0
end_mutex_group
begin_mutex_group
bw
2
1 80
161 0
end_mutex_group
begin_mutex_group
bw
2
1 80
163 0
end_mutex_group
begin_mutex_group
bw
2
1 80
165 0
end_mutex_group
begin_mutex_group
bw
2
1 80
167 0
end_mutex_group
begin_mutex_group
bw
2
1 80
169 0
end_mutex_group
begin_mutex_group
bw
2
1 80
171 0
end_mutex_group
begin_mutex_group
bw
2
1 80
173 0
end_mutex_group
begin_mutex_group
bw
2
1 80
175 0
end_mutex_group
begin_mutex_group
bw
2
1 80
177 0
end_mutex_group
begin_mutex_group
bw
2
1 80
179 0
end_mutex_group
begin_mutex_group
bw
2
1 80
181 0
end_mutex_group
begin_mutex_group
bw
2
1 80
183 0
end_mutex_group
begin_mutex_group
bw
2
1 80
185 0
end_mutex_group
begin_mutex_group
bw
2
1 80
187 0
end_mutex_group
begin_mutex_group
bw
2
1 80
189 0
end_mutex_group
begin_mutex_group
bw
2
1 80
191 0
end_mutex_group
begin_mutex_group
bw
2
1 80
193 0
end_mutex_group
begin_mutex_group
bw
2
1 80
195 0
end_mutex_group
begin_mutex_group
bw
2
1 80
197 0
end_mutex_group
begin_mutex_group
bw
2
1 80
199 0
end_mutex_group
begin_mutex_group
bw
2
1 80
201 0
end_mutex_group
begin_mutex_group
bw
2
1 80
203 0
end_mutex_group
begin_mutex_group
bw
2
1 80
205 0
end_mutex_group
begin_mutex_group
bw
2
1 80
207 0
end_mutex_group
begin_mutex_group
bw
2
1 80
209 0
end_mutex_group
begin_mutex_group
bw
2
1 80
211 0
end_mutex_group
begin_mutex_group
bw
2
1 80
213 0
end_mutex_group
begin_mutex_group
bw
2
1 80
215 0
end_mutex_group
begin_mutex_group
bw
2
1 80
217 0
end_mutex_group
begin_mutex_group
bw
2
1 80
219 0
end_mutex_group
begin_mutex_group
bw
2
1 80
221 0
end_mutex_group
begin_mutex_group
bw
2
1 80
223 0
end_mutex_group
begin_mutex_group
bw
2
1 80
225 0
end_mutex_group
begin_mutex_group
bw
2
1 80
227 0
end_mutex_group
begin_mutex_group
bw
2
1 80
229 0
end_mutex_group
begin_mutex_group
bw
2
1 80
231 0
end_mutex_group
begin_mutex_group
bw
2
1 80
233 0
end_mutex_group
begin_mutex_group
bw
2
1 80
235 0
end_mutex_group
begin_mutex_group
bw
2
1 80
237 0
end_mutex_group
begin_mutex_group
bw
2
1 80
239 0
end_mutex_group
begin_mutex_group
bw
2
1 80
241 0
end_mutex_group
begin_mutex_group
bw
2
1 80
243 0
end_mutex_group
begin_mutex_group
bw
2
1 80
245 0
end_mutex_group
begin_mutex_group
bw
2
1 80
247 0
end_mutex_group
begin_mutex_group
bw
2
1 80
249 0
end_mutex_group
begin_mutex_group
bw
2
1 80
251 0
end_mutex_group
begin_mutex_group
bw
2
1 80
253 0
end_mutex_group
begin_mutex_group
bw
2
1 80
255 0
end_mutex_group
begin_mutex_group
bw
2
1 80
257 0
end_mutex_group
begin_mutex_group
bw
2
1 80
259 0
end_mutex_group
begin_mutex_group
bw
2
1 81
3 0
end_mutex_group
begin_mutex_group
bw
2
1 81
5 0
end_mutex_group
begin_mutex_group
bw
2
1 81
7 0
end_mutex_group
begin_mutex_group
bw
2
1 81
9 0
end_mutex_group
begin_mutex_group
bw
2
1 81
11 0
end_mutex_group
begin_mutex_group
bw
2
1 81
13 0
end_mutex_group
begin_mutex_group
bw
2
1 81
15 0
end_mutex_group
begin_mutex_group
bw
2
1 81
17 0
end_mutex_group
begin_mutex_group
bw
2
1 81
19 0
end_mutex_group
begin_mutex_group
bw
2
1 81
21 0
end_mutex_group
begin_mutex_group
bw
2
1 81
23 0
end_mutex_group
begin_mutex_group
bw
2
1 81
25 0
end_mutex_group
begin_mutex_group
bw
2
1 81
27 0
end_mutex_group
begin_mutex_group
bw
2
1 81
29 0
end_mutex_group
begin_mutex_group
bw
2
1 81
31 0
end_mutex_group
begin_mutex_group
bw
2
1 81
33 0
end_mutex_group
begin_mutex_group
bw
2
1 81
35 0
end_mutex_group
begin_mutex_group
bw
2
1 81
37 0
end_mutex_group
begin_mutex_group
bw
2
1 81
39 0
end_mutex_group
begin_mutex_group
bw
2
1 81
41 0
end_mutex_group
begin_mutex_group
bw
2
1 81
43 0
end_mutex_group
begin_mutex_group
bw
2
1 81
45 0
end_mutex_group
begin_mutex_group
bw
2
1 81
47 0
end_mutex_group
begin_mutex_group
bw
2
1 81
49 0
end_mutex_group
begin_mutex_group
bw
2
1 81
51 0
end_mutex_group
begin_mutex_group
bw
2
1 81
53 0
end_mutex_group
begin_mutex_group
bw
2
1 81
55 0
end_mutex_group
begin_mutex_group
bw
2
1 81
57 0
end_mutex_group
begin_mutex_group
bw
2
1 81
59 0
end_mutex_group
begin_mutex_group
bw
2
1 81
61 0
end_mutex_group
begin_mutex_group
bw
2
1 81
63 0
end_mutex_group
begin_mutex_group
bw
2
1 81
65 0
end_mutex_group
begin_mutex_group
bw
2
1 81
67 0
end_mutex_group
begin_mutex_group
bw
2
1 81
69 0
end_mutex_group
begin_mutex_group
bw
2
1 81
71 0
end_mutex_group
begin_mutex_group
bw
2
1 81
73 0
end_mutex_group
begin_mutex_group
bw
2
1 81
75 0
end_mutex_group
begin_mutex_group
bw
2
1 81
77 0
end_mutex_group
begin_mutex_group
bw
2
1 81
79 0
end_mutex_group
begin_mutex_group
bw
2
1 81
81 0
end_mutex_group
begin_mutex_group
bw
2
1 81
83 0
end_mutex_group
begin_mutex_group
bw
2
1 81
85 0
end_mutex_group
begin_mutex_group
bw
2
1 81
87 0
end_mutex_group
begin_mutex_group
bw
2
1 81
89 0
end_mutex_group
begin_mutex_group
bw
2
1 81
91 0
end_mutex_group
begin_mutex_group
bw
2
1 81
93 0
end_mutex_group
begin_mutex_group
bw
2
1 81
95 0
end_mutex_group
begin_mutex_group
bw
2
1 81
97 0
end_mutex_group
begin_mutex_group
bw
2
1 81
99 0
end_mutex_group
begin_mutex_group
bw
2
1 81
101 0
end_mutex_group
begin_mutex_group
bw
2
1 81
103 0
end_mutex_group
begin_mutex_group
bw
2
1 81
105 0
end_mutex_group
begin_mutex_group
bw
2
1 81
107 0
end_mutex_group
begin_mutex_group
bw
2
1 81
109 0
end_mutex_group
begin_mutex_group
bw
2
1 81
111 0
end_mutex_group
begin_mutex_group
bw
2
1 81
113 0
end_mutex_group
begin_mutex_group
bw
2
1 81
115 0
end_mutex_group
begin_mutex_group
bw
2
1 81
117 0
end_mutex_group
begin_mutex_group
bw
2
1 81
119 0
end_mutex_group
begin_mutex_group
bw
2
1 81
121 0
end_mutex_group
begin_mutex_group
bw
2
1 81
123 0
end_mutex_group
begin_mutex_group
bw
2
1 81
125 0
end_mutex_group
begin_mutex_group
bw
2
1 81
127 0
end_mutex_group
begin_mutex_group
bw
2
1 81
129 0
end_mutex_group
begin_mutex_group
bw
2
1 81
131 0
end_mutex_group
begin_mutex_group
bw
2
1 81
133 0
end_mutex_group
begin_mutex_group
bw
2
1 81
135 0
end_mutex_group
begin_mutex_group
bw
2
1 81
137 0
end_mutex_group
begin_mutex_group
bw
2
1 81
139 0
end_mutex_group
begin_mutex_group
bw
2
1 81
141 0
end_mutex_group
begin_mutex_group
bw
2
1 81
143 0
end_mutex_group
begin_mutex_group
bw
2
1 81
145 0
end_mutex_group
begin_mutex_group
bw
2
1 81
147 0
end_mutex_group
begin_mutex_group
bw
2
1 81
149 0
end_mutex_group
begin_mutex_group
bw
2
1 81
151 0
end_mutex_group
begin_mutex_group
bw
2
1 81
153 0
end_mutex_group
begin_mutex_group
bw
2
1 81
155 0
end_mutex_group
begin_mutex_group
bw
2
1 81
157 0
end_mutex_group
begin_mutex_group
bw
2
1 81
159 0
end_mutex_group
begin_mutex_group
bw
2
1 81
161 0
end_mutex_group
begin_mutex_group
bw
2
1 81
163 0
end_mutex_group
begin_mutex_group
bw
2
1 81
165 0
end_mutex_group
begin_mutex_group
bw
2
1 81
167 0
end_mutex_group
begin_mutex_group
bw
2
1 81
169 0
end_mutex_group
begin_mutex_group
bw
2
1 81
171 0
end_mutex_group
begin_mutex_group
bw
2
1 81
173 0
end_mutex_group
begin_mutex_group
bw
2
1 81
175 0
end_mutex_group
begin_mutex_group
bw
2
1 81
177 0
end_mutex_group
begin_mutex_group
bw
2
1 81
179 0
end_mutex_group
begin_mutex_group
bw
2
1 81
181 0
end_mutex_group
begin_mutex_group
bw
2
1 81
183 0
end_mutex_group
begin_mutex_group
bw
2
1 81
185 0
end_mutex_group
begin_mutex_group
bw
2
1 81
187 0
end_mutex_group
begin_mutex_group
bw
2
1 81
189 0
end_mutex_group
begin_mutex_group
bw
2
1 81
191 0
end_mutex_group
begin_mutex_group
bw
2
1 81
193 0
end_mutex_group
begin_mutex_group
bw
2
1 81
195 0
end_mutex_group
begin_mutex_group
bw
2
1 81
197 0
end_mutex_group
begin_mutex_group
bw
2
1 81
199 0
end_mutex_group
begin_mutex_group
bw
2
1 81
201 0
end_mutex_group
begin_mutex_group
bw
2
1 81
203 0
end_mutex_group
begin_mutex_group
bw
2
1 81
205 0
end_mutex_group
begin_mutex_group
bw
2
1 81
207 0
end_mutex_group
begin_mutex_group
bw
2
1 81
209 0
end_mutex_group
begin_mutex_group
bw
2
1 81
211 0
end_mutex_group
begin_mutex_group
bw
2
1 81
213 0
end_mutex_group
begin_mutex_group
bw
2
1 81
215 0
end_mutex_group
begin_mutex_group
bw
2
1 81
217 0
end_mutex_group
begin_mutex_group
bw
2
1 81
219 0
end_mutex_group
begin_mutex_group
bw
2
1 81
221 0
end_mutex_group
begin_mutex_group
bw
2
1 81
223 0
end_mutex_group
begin_mutex_group
bw
2
1 81
225 0
end_mutex_group
begin_mutex_group
bw
2
1 81
227 0
end_mutex_group
begin_mutex_group
bw
2
1 81
229 0
end_mutex_group
begin_mutex_group
bw
2
1 81
231 0
end_mutex_group
begin_mutex_group
bw
2
1 81
233 0
end_mutex_group
begin_mutex_group
bw
2
1 81
235 0
end_mutex_group
begin_mutex_group
bw
2
1 81
237 0
end_mutex_group
begin_mutex_group
bw
2
1 81
239 0
end_mutex_group
begin_mutex_group
bw
2
1 81
241 0
end_mutex_group
begin_mutex_group
bw
2
1 81
243 0
end_mutex_group
begin_mutex_group
bw
2
1 81
245 0
end_mutex_group
begin_mutex_group
bw
2
1 81
247 0
end_mutex_group
begin_mutex_group
bw
2
1 81
249 0
end_mutex_group
begin_mutex_group
bw
2
1 81
251 0
end_mutex_group
begin_mutex_group
bw
2
1 81
253 0
end_mutex_group
begin_mutex_group
bw
2
1 81
255 0
end_mutex_group
begin_mutex_group
bw
2
1 81
257 0
end_mutex_group
begin_mutex_group
bw
2
1 81
259 0
end_mutex_group
begin_mutex_group
bw
2
1 82
3 0
end_mutex_group
begin_mutex_group
bw
2
1 82
5 0
end_mutex_group
begin_mutex_group
bw
2
1 82
7 0
end_mutex_group
begin_mutex_group
bw
2
1 82
9 0
end_mutex_group
begin_mutex_group
bw
2
1 82
11 0
end_mutex_group
begin_mutex_group
bw
2
1 82
13 0
end_mutex_group
begin_mutex_group
bw
2
1 82
15 0
end_mutex_group
begin_mutex_group
bw
2
1 82
17 0
end_mutex_group
begin_mutex_group
bw
2
1 82
19 0
end_mutex_group
begin_mutex_group
bw
2
1 82
21 0
end_mutex_group
begin_mutex_group
bw
2
1 82
23 0
end_mutex_group
begin_mutex_group
bw
2
1 82
25 0
end_mutex_group
begin_mutex_group
bw
2
1 82
27 0
end_mutex_group
begin_mutex_group
bw
2
1 82
29 0
end_mutex_group
begin_mutex_group
bw
2
1 82
31 0
end_mutex_group
begin_mutex_group
bw
2
1 82
33 0
end_mutex_group
begin_mutex_group
bw
2
1 82
35 0
end_mutex_group
begin_mutex_group
bw
2
1 82
37 0
end_mutex_group
begin_mutex_group
bw
2
1 82
39 0
end_mutex_group
begin_mutex_group
bw
2
1 82
41 0
end_mutex_group
begin_mutex_group
bw
2
1 82
43 0
end_mutex_group
begin_mutex_group
bw
2
1 82
45 0
end_mutex_group
begin_mutex_group
bw
2
1 82
47 0
end_mutex_group
begin_mutex_group
bw
2
1 82
49 0
end_mutex_group
begin_mutex_group
bw
2
1 82
51 0
end_mutex_group
begin_mutex_group
bw
2
1 82
53 0
end_mutex_group
begin_mutex_group
bw
2
1 82
55 0
end_mutex_group
begin_mutex_group
bw
2
1 82
57 0
end_mutex_group
begin_mutex_group
bw
2
1 82
59 0
end_mutex_group
begin_mutex_group
bw
2
1 82
61 0
end_mutex_group
begin_mutex_group
bw
2
1 82
63 0
end_mutex_group
begin_mutex_group
bw
2
1 82
65 0
end_mutex_group
begin_mutex_group
bw
2
1 82
67 0
end_mutex_group
begin_mutex_group
bw
2
1 82
69 0
end_mutex_group
begin_mutex_group
bw
2
1 82
71 0
end_mutex_group
begin_mutex_group
bw
2
1 82
73 0
end_mutex_group
begin_mutex_group
bw
2
1 82
75 0
end_mutex_group
begin_mutex_group
bw
2
1 82
77 0
end_mutex_group
begin_mutex_group
bw
2
1 82
79 0
end_mutex_group
begin_mutex_group
bw
2
1 82
81 0
end_mutex_group
begin_mutex_group
bw
2
1 82
83 0
end_mutex_group
begin_mutex_group
bw
2
1 82
85 0
end_mutex_group
begin_mutex_group
bw
2
1 82
87 0
end_mutex_group
begin_mutex_group
bw
2
1 82
89 0
end_mutex_group
begin_mutex_group
bw
2
1 82
91 0
end_mutex_group
begin_mutex_group
bw
2
1 82
93 0
end_mutex_group
begin_mutex_group
bw
2
1 82
95 0
end_mutex_group
begin_mutex_group
bw
2
1 82
97 0
end_mutex_group
begin_mutex_group
bw
2
1 82
99 0
end_mutex_group
begin_mutex_group
bw
2
1 82
101 0
end_mutex_group
begin_mutex_group
bw
2
1 82
103 0
end_mutex_group
begin_mutex_group
bw
2
1 82
105 0
end_mutex_group
begin_mutex_group
bw
2
1 82
107 0
end_mutex_group
begin_mutex_group
bw
2
1 82
109 0
end_mutex_group
begin_mutex_group
bw
2
1 82
111 0
end_mutex_group
begin_mutex_group
bw
2
1 82
113 0
end_mutex_group
begin_mutex_group
bw
2
1 82
115 0
end_mutex_group
begin_mutex_group
bw
2
1 82
117 0
end_mutex_group
begin_mutex_group
bw
2
1 82
119 0
end_mutex_group
begin_mutex_group
bw
2
1 82
121 0
end_mutex_group
begin_mutex_group
bw
2
1 82
123 0
end_mutex_group
begin_mutex_group
bw
2
1 82
125 0
end_mutex_group
begin_mutex_group
bw
2
1 82
127 0
end_mutex_group
begin_mutex_group
bw
2
1 82
129 0
end_mutex_group
begin_mutex_group
bw
2
1 82
131 0
end_mutex_group
begin_mutex_group
bw
2
1 82
133 0
end_mutex_group
begin_mutex_group
bw
2
1 82
135 0
end_mutex_group
begin_mutex_group
bw
2
1 82
137 0
end_mutex_group
begin_mutex_group
bw
2
1 82
139 0
end_mutex_group
begin_mutex_group
bw
2
1 82
141 0
end_mutex_group
begin_mutex_group
bw
2
1 82
143 0
end_mutex_group
begin_mutex_group
bw
2
1 82
145 0
end_mutex_group
begin_mutex_group
bw
2
1 82
147 0
end_mutex_group
begin_mutex_group
bw
2
1 82
149 0
end_mutex_group
begin_mutex_group
bw
2
1 82
151 0
end_mutex_group
begin_mutex_group
bw
2
1 82
153 0
end_mutex_group
begin_mutex_group
bw
2
1 82
155 0
end_mutex_group
begin_mutex_group
bw
2
1 82
157 0
end_mutex_group
begin_mutex_group
bw
2
1 82
159 0
end_mutex_group
begin_mutex_group
bw
2
1 82
161 0
end_mutex_group
begin_mutex_group
bw
2
1 82
163 0
end_mutex_group
begin_mutex_group
bw
2
1 82
165 0
end_mutex_group
begin_mutex_group
bw
2
1 82
167 0
end_mutex_group
begin_mutex_group
bw
2
1 82
169 0
end_mutex_group
begin_mutex_group
bw
2
1 82
171 0
end_mutex_group
begin_mutex_group
bw
2
1 82
173 0
end_mutex_group
begin_mutex_group
bw
2
1 82
175 0
end_mutex_group
begin_mutex_group
bw
2
1 82
177 0
end_mutex_group
begin_mutex_group
bw
2
1 82
179 0
end_mutex_group
begin_mutex_group
bw
2
1 82
181 0
end_mutex_group
begin_mutex_group
bw
2
1 82
183 0
end_mutex_group
begin_mutex_group
bw
2
1 82
185 0
end_mutex_group
begin_mutex_group
bw
2
1 82
187 0
end_mutex_group
begin_mutex_group
bw
2
1 82
189 0
end_mutex_group
begin_mutex_group
bw
2
1 82
191 0
end_mutex_group
begin_mutex_group
bw
2
1 82
193 0
end_mutex_group
begin_mutex_group
bw
2
1 82
195 0
end_mutex_group
begin_mutex_group
bw
2
1 82
197 0
end_mutex_group
begin_mutex_group
bw
2
1 82
199 0
end_mutex_group
begin_mutex_group
bw
2
1 82
201 0
end_mutex_group
begin_mutex_group
bw
2
1 82
203 0
end_mutex_group
begin_mutex_group
bw
2
1 82
205 0
end_mutex_group
begin_mutex_group
bw
2
1 82
207 0
end_mutex_group
begin_mutex_group
bw
2
1 82
209 0
end_mutex_group
begin_mutex_group
bw
2
1 82
211 0
end_mutex_group
begin_mutex_group
bw
2
1 82
213 0
end_mutex_group
begin_mutex_group
bw
2
1 82
215 0
end_mutex_group
begin_mutex_group
bw
2
1 82
217 0
end_mutex_group
begin_mutex_group
bw
2
1 82
219 0
end_mutex_group
begin_mutex_group
bw
2
1 82
221 0
end_mutex_group
begin_mutex_group
bw
2
1 82
223 0
end_mutex_group
begin_mutex_group
bw
2
1 82
225 0
end_mutex_group
begin_mutex_group
bw
2
1 82
227 0
end_mutex_group
begin_mutex_group
bw
2
1 82
229 0
end_mutex_group
begin_mutex_group
bw
2
1 82
231 0
end_mutex_group
begin_mutex_group
bw
2
1 82
233 0
end_mutex_group
begin_mutex_group
bw
2
1 82
235 0
end_mutex_group
begin_mutex_group
bw
2
1 82
237 0
end_mutex_group
begin_mutex_group
bw
2
1 82
239 0
end_mutex_group
begin_mutex_group
bw
2
1 82
241 0
end_mutex_group
begin_mutex_group
bw
2
1 82
243 0
end_mutex_group
begin_mutex_group
bw
2
1 82
245 0
end_mutex_group
begin_mutex_group
bw
2
1 82
247 0
end_mutex_group
begin_mutex_group
bw
2
1 82
249 0
end_mutex_group
begin_mutex_group
bw
2
1 82
251 0
end_mutex_group
begin_mutex_group
bw
2
1 82
253 0
end_mutex_group
begin_mutex_group
bw
2
1 82
255 0
end_mutex_group
begin_mutex_group
bw
2
1 82
257 0
end_mutex_group
begin_mutex_group
bw
2
1 82
259 0
end_mutex_group
begin_mutex_group
bw
2
1 83
3 0
end_mutex_group
begin_mutex_group
bw
2
1 83
5 0
end_mutex_group
begin_mutex_group
bw
2
1 83
7 0
end_mutex_group
begin_mutex_group
bw
2
1 83
9 0
end_mutex_group
begin_mutex_group
bw
2
1 83
11 0
end_mutex_group
begin_mutex_group
bw
2
1 83
13 0
end_mutex_group
begin_mutex_group
bw
2
1 83
15 0
end_mutex_group
begin_mutex_group
bw
2
1 83
17 0
end_mutex_group
begin_mutex_group
bw
2
1 83
19 0
end_mutex_group
begin_mutex_group
bw
2
1 83
21 0
end_mutex_group
begin_mutex_group
bw
2
1 83
23 0
end_mutex_group
begin_mutex_group
bw
2
1 83
25 0
end_mutex_group
begin_mutex_group
bw
2
1 83
27 0
end_mutex_group
begin_mutex_group
bw
2
1 83
29 0
end_mutex_group
begin_mutex_group
bw
2
1 83
31 0
end_mutex_group
begin_mutex_group
bw
2
1 83
33 0
end_mutex_group
begin_mutex_group
bw
2
1 83
35 0
end_mutex_group
begin_mutex_group
bw
2
1 83
37 0
end_mutex_group
begin_mutex_group
bw
2
1 83
39 0
end_mutex_group
begin_mutex_group
bw
2
1 83
41 0
end_mutex_group
begin_mutex_group
bw
2
1 83
43 0
end_mutex_group
begin_mutex_group
bw
2
1 83
45 0
end_mutex_group
begin_mutex_group
bw
2
1 83
47 0
end_mutex_group
begin_mutex_group
bw
2
1 83
49 0
end_mutex_group
begin_mutex_group
bw
2
1 83
51 0
end_mutex_group
begin_mutex_group
bw
2
1 83
53 0
end_mutex_group
begin_mutex_group
bw
2
1 83
55 0
end_mutex_group
begin_mutex_group
bw
2
1 83
57 0
end_mutex_group
begin_mutex_group
bw
2
1 83
59 0
end_mutex_group
begin_mutex_group
bw
2
1 83
61 0
end_mutex_group
begin_mutex_group
bw
2
1 83
63 0
end_mutex_group
begin_mutex_group
bw
2
1 83
65 0
end_mutex_group
begin_mutex_group
bw
2
1 83
67 0
end_mutex_group
begin_mutex_group
bw
2
1 83
69 0
end_mutex_group
begin_mutex_group
bw
2
1 83
71 0
end_mutex_group
begin_mutex_group
bw
2
1 83
73 0
end_mutex_group
begin_mutex_group
bw
2
1 83
75 0
end_mutex_group
begin_mutex_group
bw
2
1 83
77 0
end_mutex_group
begin_mutex_group
bw
2
1 83
79 0
end_mutex_group
begin_mutex_group
bw
2
1 83
81 0
end_mutex_group
begin_mutex_group
bw
2
1 83
83 0
end_mutex_group
begin_mutex_group
bw
2
1 83
85 0
end_mutex_group
begin_mutex_group
bw
2
1 83
87 0
end_mutex_group
begin_mutex_group
bw
2
1 83
89 0
end_mutex_group
begin_mutex_group
bw
2
1 83
91 0
end_mutex_group
begin_mutex_group
bw
2
1 83
93 0
end_mutex_group
begin_mutex_group
bw
2
1 83
95 0
end_mutex_group
begin_mutex_group
bw
2
1 83
97 0
end_mutex_group
begin_mutex_group
bw
2
1 83
99 0
end_mutex_group
begin_mutex_group
bw
2
1 83
101 0
end_mutex_group
begin_mutex_group
bw
2
1 83
103 0
end_mutex_group
begin_mutex_group
bw
2
1 83
105 0
end_mutex_group
begin_mutex_group
bw
2
1 83
107 0
end_mutex_group
begin_mutex_group
bw
2
1 83
109 0
end_mutex_group
begin_mutex_group
bw
2
1 83
111 0
end_mutex_group
begin_mutex_group
bw
2
1 83
113 0
end_mutex_group
begin_mutex_group
bw
2
1 83
115 0
end_mutex_group
begin_mutex_group
bw
2
1 83
117 0
end_mutex_group
begin_mutex_group
bw
2
1 83
119 0
end_mutex_group
begin_mutex_group
bw
2
1 83
121 0
end_mutex_group
begin_mutex_group
bw
2
1 83
123 0
end_mutex_group
begin_mutex_group
bw
2
1 83
125 0
end_mutex_group
begin_mutex_group
bw
2
1 83
127 0
end_mutex_group
begin_mutex_group
bw
2
1 83
129 0
end_mutex_group
begin_mutex_group
bw
2
1 83
131 0
end_mutex_group
begin_mutex_group
bw
2
1 83
133 0
end_mutex_group
begin_mutex_group
bw
2
1 83
135 0
end_mutex_group
begin_mutex_group
bw
2
1 83
137 0
end_mutex_group
begin_mutex_group
bw
2
1 83
139 0
end_mutex_group
begin_mutex_group
bw
2
1 83
141 0
end_mutex_group
begin_mutex_group
bw
2
1 83
143 0
end_mutex_group
begin_mutex_group
bw
2
1 83
145 0
end_mutex_group
begin_mutex_group
bw
2
1 83
147 0
end_mutex_group
begin_mutex_group
bw
2
1 83
149 0
end_mutex_group
begin_mutex_group
bw
2
1 83
151 0
end_mutex_group
begin_mutex_group
bw
2
1 83
153 0
end_mutex_group
begin_mutex_group
bw
2
1 83
155 0
end_mutex_group
begin_mutex_group
bw
2
1 83
157 0
end_mutex_group
begin_mutex_group
bw
2
1 83
159 0
end_mutex_group
begin_mutex_group
bw
2
1 83
161 0
end_mutex_group
begin_mutex_group
bw
2
1 83
163 0
end_mutex_group
begin_mutex_group
bw
2
1 83
165 0
end_mutex_group
begin_mutex_group
bw
2
1 83
167 0
end_mutex_group
begin_mutex_group
bw
2
1 83
169 0
end_mutex_group
begin_mutex_group
bw
2
1 83
171 0
end_mutex_group
begin_mutex_group
bw
2
1 83
173 0
end_mutex_group
begin_mutex_group
bw
2
1 83
175 0
end_mutex_group
begin_mutex_group
bw
2
1 83
177 0
end_mutex_group
begin_mutex_group
bw
2
1 83
179 0
end_mutex_group
begin_mutex_group
bw
2
1 83
181 0
end_mutex_group
begin_mutex_group
bw
2
1 83
183 0
end_mutex_group
begin_mutex_group
bw
2
1 83
185 0
end_mutex_group
begin_mutex_group
bw
2
1 83
187 0
end_mutex_group
begin_mutex_group
bw
2
1 83
189 0
end_mutex_group
begin_mutex_group
bw
2
1 83
191 0
end_mutex_group
begin_mutex_group
bw
2
1 83
193 0
end_mutex_group
begin_mutex_group
bw
2
1 83
195 0
end_mutex_group
begin_mutex_group
bw
2
1 83
197 0
end_mutex_group
begin_mutex_group
bw
2
1 83
199 0
end_mutex_group
begin_mutex_group
bw
2
1 83
201 0
end_mutex_group
begin_mutex_group
bw
2
1 83
203 0
end_mutex_group
begin_mutex_group
bw
2
1 83
205 0
end_mutex_group
begin_mutex_group
bw
2
1 83
207 0
end_mutex_group
begin_mutex_group
bw
2
1 83
209 0
end_mutex_group
begin_mutex_group
bw
2
1 83
211 0
end_mutex_group
begin_mutex_group
bw
2
1 83
213 0
end_mutex_group
begin_mutex_group
bw
2
1 83
215 0
end_mutex_group
begin_mutex_group
bw
2
1 83
217 0
end_mutex_group
begin_mutex_group
bw
2
1 83
219 0
end_mutex_group
begin_mutex_group
bw
2
1 83
221 0
end_mutex_group
begin_mutex_group
bw
2
1 83
223 0
end_mutex_group
begin_mutex_group
bw
2
1 83
225 0
end_mutex_group
begin_mutex_group
bw
2
1 83
227 0
end_mutex_group
begin_mutex_group
bw
2
1 83
229 0
end_mutex_group
begin_mutex_group
bw
2
1 83
231 0
end_mutex_group
begin_mutex_group
bw
2
1 83
233 0
end_mutex_group
begin_mutex_group
bw
2
1 83
235 0
end_mutex_group
begin_mutex_group
bw
2
1 83
237 0
end_mutex_group
begin_mutex_group
bw
2
1 83
239 0
end_mutex_group
begin_mutex_group
bw
2
1 83
241 0
end_mutex_group
begin_mutex_group
bw
2
1 83
243 0
end_mutex_group
begin_mutex_group
bw
2
1 83
245 0
end_mutex_group
begin_mutex_group
bw
2
1 83
247 0
end_mutex_group
begin_mutex_group
bw
2
1 83
249 0
end_mutex_group
begin_mutex_group
bw
2
1 83
251 0
end_mutex_group
begin_mutex_group
bw
2
1 83
253 0
end_mutex_group
begin_mutex_group
bw
2
1 83
255 0
end_mutex_group
begin_mutex_group
bw
2
1 83
257 0
end_mutex_group
begin_mutex_group
bw
2
1 83
259 0
end_mutex_group
begin_mutex_group
bw
2
1 84
3 0
end_mutex_group
begin_mutex_group
bw
2
1 84
5 0
end_mutex_group
begin_mutex_group
bw
2
1 84
7 0
end_mutex_group
begin_mutex_group
bw
2
1 84
9 0
end_mutex_group
begin_mutex_group
bw
2
1 84
11 0
end_mutex_group
begin_mutex_group
bw
2
1 84
13 0
end_mutex_group
begin_mutex_group
bw
2
1 84
15 0
end_mutex_group
begin_mutex_group
bw
2
1 84
17 0
end_mutex_group
begin_mutex_group
bw
2
1 84
19 0
end_mutex_group
begin_mutex_group
bw
2
1 84
21 0
end_mutex_group
begin_mutex_group
bw
2
1 84
23 0
end_mutex_group
begin_mutex_group
bw
2
1 84
25 0
end_mutex_group
begin_mutex_group
bw
2
1 84
27 0
end_mutex_group
begin_mutex_group
bw
2
1 84
29 0
end_mutex_group
begin_mutex_group
bw
2
1 84
31 0
end_mutex_group
begin_mutex_group
bw
2
1 84
33 0
end_mutex_group
begin_mutex_group
bw
2
1 84
35 0
end_mutex_group
begin_mutex_group
bw
2
1 84
37 0
end_mutex_group
begin_mutex_group
bw
2
1 84
39 0
end_mutex_group
begin_mutex_group
bw
2
1 84
41 0
end_mutex_group
begin_mutex_group
bw
2
1 84
43 0
end_mutex_group
begin_mutex_group
bw
2
1 84
45 0
end_mutex_group
begin_mutex_group
bw
2
1 84
47 0
end_mutex_group
begin_mutex_group
bw
2
1 84
49 0
end_mutex_group
begin_mutex_group
bw
2
1 84
51 0
end_mutex_group
begin_mutex_group
bw
2
1 84
53 0
end_mutex_group
begin_mutex_group
bw
2
1 84
55 0
end_mutex_group
begin_mutex_group
bw
2
1 84
57 0
end_mutex_group
begin_mutex_group
bw
2
1 84
59 0
end_mutex_group
begin_mutex_group
bw
2
1 84
61 0
end_mutex_group
begin_mutex_group
bw
2
1 84
63 0
end_mutex_group
begin_mutex_group
bw
2
1 84
65 0
end_mutex_group
begin_mutex_group
bw
2
1 84
67 0
end_mutex_group
begin_mutex_group
bw
2
1 84
69 0
end_mutex_group
begin_mutex_group
bw
2
1 84
71 0
end_mutex_group
begin_mutex_group
bw
2
1 84
73 0
end_mutex_group
begin_mutex_group
bw
2
1 84
75 0
end_mutex_group
begin_mutex_group
bw
2
1 84
77 0
end_mutex_group
begin_mutex_group
bw
2
1 84
79 0
end_mutex_group
begin_mutex_group
bw
2
1 84
81 0
end_mutex_group
begin_mutex_group
bw
2
1 84
83 0
end_mutex_group
begin_mutex_group
bw
2
1 84
85 0
end_mutex_group
begin_mutex_group
bw
2
1 84
87 0
end_mutex_group
begin_mutex_group
bw
2
1 84
89 0
end_mutex_group
begin_mutex_group
bw
2
1 84
91 0
end_mutex_group
begin_mutex_group
bw
2
1 84
93 0
end_mutex_group
begin_mutex_group
bw
2
1 84
95 0
end_mutex_group
begin_mutex_group
bw
2
1 84
97 0
end_mutex_group
begin_mutex_group
bw
2
1 84
99 0
end_mutex_group
begin_mutex_group
bw
2
1 84
101 0
end_mutex_group
begin_mutex_group
bw
2
1 84
103 0
end_mutex_group
begin_mutex_group
bw
2
1 84
105 0
end_mutex_group
begin_mutex_group
bw
2
1 84
107 0
end_mutex_group
begin_mutex_group
bw
2
1 84
109 0
end_mutex_group
begin_mutex_group
bw
2
1 84
111 0
end_mutex_group
begin_mutex_group
bw
2
1 84
113 0
end_mutex_group
begin_mutex_group
bw
2
1 84
115 0
end_mutex_group
begin_mutex_group
bw
2
1 84
117 0
end_mutex_group
begin_mutex_group
bw
2
1 84
119 0
end_mutex_group
begin_mutex_group
bw
2
1 84
121 0
end_mutex_group
begin_mutex_group
bw
2
1 84
123 0
end_mutex_group
begin_mutex_group
bw
2
1 84
125 0
end_mutex_group
begin_mutex_group
bw
2
1 84
127 0
end_mutex_group
begin_mutex_group
bw
2
1 84
129 0
end_mutex_group
begin_mutex_group
bw
2
1 84
131 0
end_mutex_group
begin_mutex_group
bw
2
1 84
133 0
end_mutex_group
begin_mutex_group
bw
2
1 84
135 0
end_mutex_group
begin_mutex_group
bw
2
1 84
137 0
end_mutex_group
begin_mutex_group
bw
2
1 84
139 0
end_mutex_group
begin_mutex_group
bw
2
1 84
141 0
end_mutex_group
begin_mutex_group
bw
2
1 84
143 0
end_mutex_group
begin_mutex_group
bw
2
1 84
145 0
end_mutex_group
begin_mutex_group
bw
2
1 84
147 0
end_mutex_group
begin_mutex_group
bw
2
1 84
149 0
end_mutex_group
begin_mutex_group
bw
2
1 84
151 0
end_mutex_group
begin_mutex_group
bw
2
1 84
153 0
end_mutex_group
begin_mutex_group
bw
2
1 84
155 0
end_mutex_group
begin_mutex_group
bw
2
1 84
157 0
end_mutex_group
begin_mutex_group
bw
2
1 84
159 0
end_mutex_group
begin_mutex_group
bw
2
1 84
161 0
end_mutex_group
begin_mutex_group
bw
2
1 84
163 0
end_mutex_group
begin_mutex_group
bw
2
1 84
165 0
end_mutex_group
begin_mutex_group
bw
2
1 84
167 0
end_mutex_group
begin_mutex_group
bw
2
1 84
169 0
end_mutex_group
begin_mutex_group
bw
2
1 84
171 0
end_mutex_group
begin_mutex_group
bw
2
1 84
173 0
end_mutex_group
begin_mutex_group
bw
2
1 84
175 0
end_mutex_group
begin_mutex_group
bw
2
1 84
177 0
end_mutex_group
begin_mutex_group
bw
2
1 84
179 0
end_mutex_group
begin_mutex_group
bw
2
1 84
181 0
end_mutex_group
begin_mutex_group
bw
2
1 84
183 0
end_mutex_group
begin_mutex_group
bw
2
1 84
185 0
end_mutex_group
begin_mutex_group
bw
2
1 84
187 0
end_mutex_group
begin_mutex_group
bw
2
1 84
189 0
end_mutex_group
begin_mutex_group
bw
2
1 84
191 0
end_mutex_group
begin_mutex_group
bw
2
1 84
193 0
end_mutex_group
begin_mutex_group
bw
2
1 84
195 0
end_mutex_group
begin_mutex_group
bw
2
1 84
197 0
end_mutex_group
begin_mutex_group
bw
2
1 84
199 0
end_mutex_group
begin_mutex_group
bw
2
1 84
201 0
end_mutex_group
begin_mutex_group
bw
2
1 84
203 0
end_mutex_group
begin_mutex_group
bw
2
1 84
205 0
end_mutex_group
begin_mutex_group
bw
2
1 84
207 0
end_mutex_group
begin_mutex_group
bw
2
1 84
209 0
end_mutex_group
begin_mutex_group
bw
2
1 84
211 0
end_mutex_group
begin_mutex_group
bw
2
1 84
213 0
end_mutex_group
begin_mutex_group
bw
2
1 84
215 0
end_mutex_group
begin_mutex_group
bw
2
1 84
217 0
end_mutex_group
begin_mutex_group
bw
2
1 84
219 0
end_mutex_group
begin_mutex_group
bw
2
1 84
221 0
end_mutex_group
begin_mutex_group
bw
2
1 84
223 0
end_mutex_group
begin_mutex_group
bw
2
1 84
225 0
end_mutex_group
begin_mutex_group
bw
2
1 84
227 0
end_mutex_group
begin_mutex_group
bw
2
1 84
229 0
end_mutex_group
begin_mutex_group
bw
2
1 84
231 0
end_mutex_group
begin_mutex_group
bw
2
1 84
233 0
end_mutex_group
begin_mutex_group
bw
2
1 84
235 0
end_mutex_group
begin_mutex_group
bw
2
1 84
237 0
end_mutex_group
begin_mutex_group
bw
2
1 84
239 0
end_mutex_group
begin_mutex_group
bw
2
1 84
241 0
end_mutex_group
begin_mutex_group
bw
2
1 84
243 0
end_mutex_group
begin_mutex_group
bw
2
1 84
245 0
end_mutex_group
begin_mutex_group
bw
2
1 84
247 0
end_mutex_group
begin_mutex_group
bw
2
1 84
249 0
end_mutex_group
begin_mutex_group
bw
2
1 84
251 0
end_mutex_group
begin_mutex_group
bw
2
1 84
253 0
end_mutex_group
begin_mutex_group
bw
2
1 84
255 0
end_mutex_group
begin_mutex_group
bw
2
1 84
257 0
end_mutex_group
begin_mutex_group
bw
2
1 84
259 0
end_mutex_group
begin_mutex_group
bw
2
1 85
3 0
end_mutex_group
begin_mutex_group
bw
2
1 85
5 0
end_mutex_group
begin_mutex_group
bw
2
1 85
7 0
end_mutex_group
begin_mutex_group
bw
2
1 85
9 0
end_mutex_group
begin_mutex_group
bw
2
1 85
11 0
end_mutex_group
begin_mutex_group
bw
2
1 85
13 0
end_mutex_group
begin_mutex_group
bw
2
1 85
15 0
end_mutex_group
begin_mutex_group
bw
2
1 85
17 0
end_mutex_group
begin_mutex_group
bw
2
1 85
19 0
end_mutex_group
begin_mutex_group
bw
2
1 85
21 0
end_mutex_group
begin_mutex_group
bw
2
1 85
23 0
end_mutex_group
begin_mutex_group
bw
2
1 85
25 0
end_mutex_group
begin_mutex_group
bw
2
1 85
27 0
end_mutex_group
begin_mutex_group
bw
2
1 85
29 0
end_mutex_group
begin_mutex_group
bw
2
1 85
31 0
end_mutex_group
begin_mutex_group
bw
2
1 85
33 0
end_mutex_group
begin_mutex_group
bw
2
1 85
35 0
end_mutex_group
begin_mutex_group
bw
2
1 85
37 0
end_mutex_group
begin_mutex_group
bw
2
1 85
39 0
end_mutex_group
begin_mutex_group
bw
2
1 85
41 0
end_mutex_group
begin_mutex_group
bw
2
1 85
43 0
end_mutex_group
begin_mutex_group
bw
2
1 85
45 0
end_mutex_group
begin_mutex_group
bw
2
1 85
47 0
end_mutex_group
begin_mutex_group
bw
2
1 85
49 0
end_mutex_group
begin_mutex_group
bw
2
1 85
51 0
end_mutex_group
begin_mutex_group
bw
2
1 85
53 0
end_mutex_group
begin_mutex_group
bw
2
1 85
55 0
end_mutex_group
begin_mutex_group
bw
2
1 85
57 0
end_mutex_group
begin_mutex_group
bw
2
1 85
59 0
end_mutex_group
begin_mutex_group
bw
2
1 85
61 0
end_mutex_group
begin_mutex_group
bw
2
1 85
63 0
end_mutex_group
begin_mutex_group
bw
2
1 85
65 0
end_mutex_group
begin_mutex_group
bw
2
1 85
67 0
end_mutex_group
begin_mutex_group
bw
2
1 85
69 0
end_mutex_group
begin_mutex_group
bw
2
1 85
71 0
end_mutex_group
begin_mutex_group
bw
2
1 85
73 0
end_mutex_group
begin_mutex_group
bw
2
1 85
75 0
end_mutex_group
begin_mutex_group
bw
2
1 85
77 0
end_mutex_group
begin_mutex_group
bw
2
1 85
79 0
end_mutex_group
begin_mutex_group
bw
2
1 85
81 0
end_mutex_group
begin_mutex_group
bw
2
1 85
83 0
end_mutex_group
begin_mutex_group
bw
2
1 85
85 0
end_mutex_group
begin_mutex_group
bw
2
1 85
87 0
end_mutex_group
begin_mutex_group
bw
2
1 85
89 0
end_mutex_group
begin_mutex_group
bw
2
1 85
91 0
end_mutex_group
begin_mutex_group
bw
2
1 85
93 0
end_mutex_group
begin_mutex_group
bw
2
1 85
95 0
end_mutex_group
begin_mutex_group
bw
2
1 85
97 0
end_mutex_group
begin_mutex_group
bw
2
1 85
99 0
end_mutex_group
begin_mutex_group
bw
2
1 85
101 0
end_mutex_group
begin_mutex_group
bw
2
1 85
103 0
end_mutex_group
begin_mutex_group
bw
2
1 85
105 0
end_mutex_group
begin_mutex_group
bw
2
1 85
107 0
end_mutex_group
begin_mutex_group
bw
2
1 85
109 0
end_mutex_group
begin_mutex_group
bw
2
1 85
111 0
end_mutex_group
begin_mutex_group
bw
2
1 85
113 0
end_mutex_group
begin_mutex_group
bw
2
1 85
115 0
end_mutex_group
begin_mutex_group
bw
2
1 85
117 0
end_mutex_group
begin_mutex_group
bw
2
1 85
119 0
end_mutex_group
begin_mutex_group
bw
2
1 85
121 0
end_mutex_group
begin_mutex_group
bw
2
1 85
123 0
end_mutex_group
begin_mutex_group
bw
2
1 85
125 0
end_mutex_group
begin_mutex_group
bw
2
1 85
127 0
end_mutex_group
begin_mutex_group
bw
2
1 85
129 0
end_mutex_group
begin_mutex_group
bw
2
1 85
131 0
end_mutex_group
begin_mutex_group
bw
2
1 85
133 0
end_mutex_group
begin_mutex_group
bw
2
1 85
135 0
end_mutex_group
begin_mutex_group
bw
2
1 85
137 0
end_mutex_group
begin_mutex_group
bw
2
1 85
139 0
end_mutex_group
begin_mutex_group
bw
2
1 85
141 0
end_mutex_group
begin_mutex_group
bw
2
1 85
143 0
end_mutex_group
begin_mutex_group
bw
2
1 85
145 0
end_mutex_group
begin_mutex_group
bw
2
1 85
147 0
end_mutex_group
begin_mutex_group
bw
2
1 85
149 0
end_mutex_group
begin_mutex_group
bw
2
1 85
151 0
end_mutex_group
begin_mutex_group
bw
2
1 85
153 0
end_mutex_group
begin_mutex_group
bw
2
1 85
155 0
end_mutex_group
begin_mutex_group
bw
2
1 85
157 0
end_mutex_group
begin_mutex_group
bw
2
1 85
159 0
end_mutex_group
begin_mutex_group
bw
2
1 85
161 0
end_mutex_group
begin_mutex_group
bw
2
1 85
163 0
end_mutex_group
begin_mutex_group
bw
2
1 85
165 0
end_mutex_group
begin_mutex_group
bw
2
1 85
167 0
end_mutex_group
begin_mutex_group
bw
2
1 85
169 0
end_mutex_group
begin_mutex_group
bw
2
1 85
171 0
end_mutex_group
begin_mutex_group
bw
2
1 85
173 0
end_mutex_group
begin_mutex_group
bw
2
1 85
175 0
end_mutex_group
begin_mutex_group
bw
2
1 85
177 0
end_mutex_group
begin_mutex_group
bw
2
1 85
179 0
end_mutex_group
begin_mutex_group
bw
2
1 85
181 0
end_mutex_group
begin_mutex_group
bw
2
1 85
183 0
end_mutex_group
begin_mutex_group
bw
2
1 85
185 0
end_mutex_group
begin_mutex_group
bw
2
1 85
187 0
end_mutex_group
begin_mutex_group
bw
2
1 85
189 0
end_mutex_group
begin_mutex_group
bw
2
1 85
191 0
end_mutex_group
begin_mutex_group
bw
2
1 85
193 0
end_mutex_group
begin_mutex_group
bw
2
1 85
195 0
end_mutex_group
begin_mutex_group
bw
2
1 85
197 0
end_mutex_group
begin_mutex_group
bw
2
1 85
199 0
end_mutex_group
begin_mutex_group
bw
2
1 85
201 0
end_mutex_group
begin_mutex_group
bw
2
1 85
203 0
end_mutex_group
begin_mutex_group
bw
2
1 85
205 0
end_mutex_group
begin_mutex_group
bw
2
1 85
207 0
end_mutex_group
begin_mutex_group
bw
2
1 85
209 0
end_mutex_group
begin_mutex_group
bw
2
1 85
211 0
end_mutex_group
begin_mutex_group
bw
2
1 85
213 0
end_mutex_group
begin_mutex_group
bw
2
1 85
215 0
end_mutex_group
begin_mutex_group
bw
2
1 85
217 0
end_mutex_group
begin_mutex_group
bw
2
1 85
219 0
end_mutex_group
begin_mutex_group
bw
2
1 85
221 0
end_mutex_group
begin_mutex_group
bw
2
1 85
223 0
end_mutex_group
begin_mutex_group
bw
2
1 85
225 0
end_mutex_group
begin_mutex_group
bw
2
1 85
227 0
end_mutex_group
begin_mutex_group
bw
2
1 85
229 0
end_mutex_group
begin_mutex_group
bw
2
1 85
231 0
end_mutex_group
begin_mutex_group
bw
2
1 85
233 0
end_mutex_group
begin_mutex_group
bw
2
1 85
235 0
end_mutex_group
begin_mutex_group
bw
2
1 85
237 0
end_mutex_group
begin_mutex_group
bw
2
1 85
239 0
end_mutex_group
begin_mutex_group
bw
2
1 85
241 0
end_mutex_group
begin_mutex_group
bw
2
1 85
243 0
end_mutex_group
begin_mutex_group
bw
2
1 85
245 0
end_mutex_group
begin_mutex_group
bw
2
1 85
247 0
end_mutex_group
begin_mutex_group
bw
2
1 85
249 0
end_mutex_group
begin_mutex_group
bw
2
1 85
251 0
end_mutex_group
begin_mutex_group
bw
2
1 85
253 0
end_mutex_group
begin_mutex_group
bw
2
1 85
255 0
end_mutex_group
begin_mutex_group
bw
2
1 85
257 0
end_mutex_group
begin_mutex_group
bw
2
1 85
259 0
end_mutex_group
begin_mutex_group
bw
2
1 86
3 0
end_mutex_group
begin_mutex_group
bw
2
1 86
5 0
end_mutex_group
begin_mutex_group
bw
2
1 86
7 0
end_mutex_group
begin_mutex_group
bw
2
1 86
9 0
end_mutex_group
begin_mutex_group
bw
2
1 86
11 0
end_mutex_group
begin_mutex_group
bw
2
1 86
13 0
end_mutex_group
begin_mutex_group
bw
2
1 86
15 0
end_mutex_group
begin_mutex_group
bw
2
1 86
17 0
end_mutex_group
begin_mutex_group
bw
2
1 86
19 0
end_mutex_group
begin_mutex_group
bw
2
1 86
21 0
end_mutex_group
begin_mutex_group
bw
2
1 86
23 0
end_mutex_group
begin_mutex_group
bw
2
1 86
25 0
end_mutex_group
begin_mutex_group
bw
2
1 86
27 0
end_mutex_group
begin_mutex_group
bw
2
1 86
29 0
end_mutex_group
begin_mutex_group
bw
2
1 86
31 0
end_mutex_group
begin_mutex_group
bw
2
1 86
33 0
end_mutex_group
begin_mutex_group
bw
2
1 86
35 0
end_mutex_group
begin_mutex_group
bw
2
1 86
37 0
end_mutex_group
begin_mutex_group
bw
2
1 86
39 0
end_mutex_group
begin_mutex_group
bw
2
1 86
41 0
end_mutex_group
begin_mutex_group
bw
2
1 86
43 0
end_mutex_group
begin_mutex_group
bw
2
1 86
45 0
end_mutex_group
begin_mutex_group
bw
2
1 86
47 0
end_mutex_group
begin_mutex_group
bw
2
1 86
49 0
end_mutex_group
begin_mutex_group
bw
2
1 86
51 0
end_mutex_group
begin_mutex_group
bw
2
1 86
53 0
end_mutex_group
begin_mutex_group
bw
2
1 86
55 0
end_mutex_group
begin_mutex_group
bw
2
1 86
57 0
end_mutex_group
begin_mutex_group
bw
2
1 86
59 0
end_mutex_group
begin_mutex_group
bw
2
1 86
61 0
end_mutex_group
begin_mutex_group
bw
2
1 86
63 0
end_mutex_group
begin_mutex_group
bw
2
1 86
65 0
end_mutex_group
begin_mutex_group
bw
2
1 86
67 0
end_mutex_group
begin_mutex_group
bw
2
1 86
69 0
end_mutex_group
begin_mutex_group
bw
2
1 86
71 0
end_mutex_group
begin_mutex_group
bw
2
1 86
73 0
end_mutex_group
begin_mutex_group
bw
2
1 86
75 0
end_mutex_group
begin_mutex_group
bw
2
1 86
77 0
end_mutex_group
begin_mutex_group
bw
2
1 86
79 0
end_mutex_group
begin_mutex_group
bw
2
1 86
81 0
end_mutex_group
begin_mutex_group
bw
2
1 86
83 0
end_mutex_group
begin_mutex_group
bw
2
1 86
85 0
end_mutex_group
begin_mutex_group
bw
2
1 86
87 0
end_mutex_group
begin_mutex_group
bw
2
1 86
89 0
end_mutex_group
begin_mutex_group
bw
2
1 86
91 0
end_mutex_group
begin_mutex_group
bw
2
1 86
93 0
end_mutex_group
begin_mutex_group
bw
2
1 86
95 0
end_mutex_group
begin_mutex_group
bw
2
1 86
97 0
end_mutex_group
begin_mutex_group
bw
2
1 86
99 0
end_mutex_group
begin_mutex_group
bw
2
1 86
101 0
end_mutex_group
begin_mutex_group
bw
2
1 86
103 0
end_mutex_group
begin_mutex_group
bw
2
1 86
105 0
end_mutex_group
begin_mutex_group
bw
2
1 86
107 0
end_mutex_group
begin_mutex_group
bw
2
1 86
109 0
end_mutex_group
begin_mutex_group
bw
2
1 86
111 0
end_mutex_group
begin_mutex_group
bw
2
1 86
113 0
end_mutex_group
begin_mutex_group
bw
2
1 86
115 0
end_mutex_group
begin_mutex_group
bw
2
1 86
117 0
end_mutex_group
begin_mutex_group
bw
2
1 86
119 0
end_mutex_group
begin_mutex_group
bw
2
1 86
121 0
end_mutex_group
begin_mutex_group
bw
2
1 86
123 0
end_mutex_group
begin_mutex_group
bw
2
1 86
125 0
end_mutex_group
begin_mutex_group
bw
2
1 86
127 0
end_mutex_group
begin_mutex_group
bw
2
1 86
129 0
end_mutex_group
begin_mutex_group
bw
2
1 86
131 0
end_mutex_group
begin_mutex_group
bw
2
1 86
133 0
end_mutex_group
begin_mutex_group
bw
2
1 86
135 0
end_mutex_group
begin_mutex_group
bw
2
1 86
137 0
end_mutex_group
begin_mutex_group
bw
2
1 86
139 0
end_mutex_group
begin_mutex_group
bw
2
1 86
141 0
end_mutex_group
begin_mutex_group
bw
2
1 86
143 0
end_mutex_group
begin_mutex_group
bw
2
1 86
145 0
end_mutex_group
begin_mutex_group
bw
2
1 86
147 0
end_mutex_group
begin_mutex_group
bw
2
1 86
149 0
end_mutex_group
begin_mutex_group
bw
2
1 86
151 0
end_mutex_group
begin_mutex_group
bw
2
1 86
153 0
end_mutex_group
begin_mutex_group
bw
2
1 86
155 0
end_mutex_group
begin_mutex_group
bw
2
1 86
157 0
end_mutex_group
begin_mutex_group
bw
2
1 86
159 0
end_mutex_group
begin_mutex_group
bw
2
1 86
161 0
end_mutex_group
begin_mutex_group
bw
2
1 86
163 0
end_mutex_group
begin_mutex_group
bw
2
1 86
165 0
end_mutex_group
begin_mutex_group
bw
2
1 86
167 0
end_mutex_group
begin_mutex_group
bw
2
1 86
169 0
end_mutex_group
begin_mutex_group
bw
2
1 86
171 0
end_mutex_group
begin_mutex_group
bw
2
1 86
173 0
end_mutex_group
begin_mutex_group
bw
2
1 86
175 0
end_mutex_group
begin_mutex_group
bw
2
1 86
177 0
end_mutex_group
begin_mutex_group
bw
2
1 86
179 0
end_mutex_group
begin_mutex_group
bw
2
1 86
181 0
end_mutex_group
begin_mutex_group
bw
2
1 86
183 0
end_mutex_group
begin_mutex_group
bw
2
1 86
185 0
end_mutex_group
begin_mutex_group
bw
2
1 86
187 0
end_mutex_group
begin_mutex_group
bw
2
1 86
189 0
end_mutex_group
begin_mutex_group
bw
2
1 86
191 0
end_mutex_group
begin_mutex_group
bw
2
1 86
193 0
end_mutex_group
begin_mutex_group
bw
2
1 86
195 0
end_mutex_group
begin_mutex_group
bw
2
1 86
197 0
end_mutex_group
begin_mutex_group
bw
2
1 86
199 0
end_mutex_group
begin_mutex_group
bw
2
1 86
201 0
end_mutex_group
begin_mutex_group
bw
2
1 86
203 0
end_mutex_group
begin_mutex_group
bw
2
1 86
205 0
end_mutex_group
begin_mutex_group
bw
2
1 86
207 0
end_mutex_group
begin_mutex_group
bw
2
1 86
209 0
end_mutex_group
begin_mutex_group
bw
2
1 86
211 0
end_mutex_group
begin_mutex_group
bw
2
1 86
213 0
end_mutex_group
begin_mutex_group
bw
2
1 86
215 0
end_mutex_group
begin_mutex_group
bw
2
1 86
217 0
end_mutex_group
begin_mutex_group
bw
2
1 86
219 0
end_mutex_group
begin_mutex_group
bw
2
1 86
221 0
end_mutex_group
begin_mutex_group
bw
2
1 86
223 0
end_mutex_group
begin_mutex_group
bw
2
1 86
225 0
end_mutex_group
begin_mutex_group
bw
2
1 86
227 0
end_mutex_group
begin_mutex_group
bw
2
1 86
229 0
end_mutex_group
begin_mutex_group
bw
2
1 86
231 0
end_mutex_group
begin_mutex_group
bw
2
1 86
233 0
end_mutex_group
begin_mutex_group
bw
2
1 86
235 0
end_mutex_group
begin_mutex_group
bw
2
1 86
237 0
end_mutex_group
begin_mutex_group
bw
2
1 86
239 0
end_mutex_group
begin_mutex_group
bw
2
1 86
241 0
end_mutex_group
begin_mutex_group
bw
2
1 86
243 0
end_mutex_group
begin_mutex_group
bw
2
1 86
245 0
end_mutex_group
begin_mutex_group
bw
2
1 86
247 0
end_mutex_group
begin_mutex_group
bw
2
1 86
249 0
end_mutex_group
begin_mutex_group
bw
2
1 86
251 0
end_mutex_group
begin_mutex_group
bw
2
1 86
253 0
end_mutex_group
begin_mutex_group
bw
2
1 86
255 0
end_mutex_group
begin_mutex_group
bw
2
1 86
257 0
end_mutex_group
begin_mutex_group
bw
2
1 86
259 0
end_mutex_group
begin_mutex_group
bw
2
1 87
3 0
end_mutex_group
begin_mutex_group
bw
2
1 87
5 0
end_mutex_group
begin_mutex_group
bw
2
1 87
7 0
end_mutex_group
begin_mutex_group
bw
2
1 87
9 0
end_mutex_group
begin_mutex_group
bw
2
1 87
11 0
end_mutex_group
begin_mutex_group
bw
2
1 87
13 0
end_mutex_group
begin_mutex_group
bw
2
1 87
15 0
end_mutex_group
begin_mutex_group
bw
2
1 87
17 0
end_mutex_group
begin_mutex_group
bw
2
1 87
19 0
end_mutex_group
begin_mutex_group
bw
2
1 87
21 0
end_mutex_group
begin_mutex_group
bw
2
1 87
23 0
end_mutex_group
begin_mutex_group
bw
2
1 87
25 0
end_mutex_group
begin_mutex_group
bw
2
1 87
27 0
end_mutex_group
begin_mutex_group
bw
2
1 87
29 0
end_mutex_group
begin_mutex_group
bw
2
1 87
31 0
end_mutex_group
begin_mutex_group
bw
2
1 87
33 0
end_mutex_group
begin_mutex_group
bw
2
1 87
35 0
end_mutex_group
begin_mutex_group
bw
2
1 87
37 0
end_mutex_group
begin_mutex_group
bw
2
1 87
39 0
end_mutex_group
begin_mutex_group
bw
2
1 87
41 0
end_mutex_group
begin_mutex_group
bw
2
1 87
43 0
end_mutex_group
begin_mutex_group
bw
2
1 87
45 0
end_mutex_group
begin_mutex_group
bw
2
1 87
47 0
end_mutex_group
begin_mutex_group
bw
2
1 87
49 0
end_mutex_group
begin_mutex_group
bw
2
1 87
51 0
end_mutex_group
begin_mutex_group
bw
2
1 87
53 0
end_mutex_group
begin_mutex_group
bw
2
1 87
55 0
end_mutex_group
begin_mutex_group
bw
2
1 87
57 0
end_mutex_group
begin_mutex_group
bw
2
1 87
59 0
end_mutex_group
begin_mutex_group
bw
2
1 87
61 0
end_mutex_group
begin_mutex_group
bw
2
1 87
63 0
end_mutex_group
begin_mutex_group
bw
2
1 87
65 0
end_mutex_group
begin_mutex_group
bw
2
1 87
67 0
end_mutex_group
begin_mutex_group
bw
2
1 87
69 0
end_mutex_group
begin_mutex_group
bw
2
1 87
71 0
end_mutex_group
begin_mutex_group
bw
2
1 87
73 0
end_mutex_group
begin_mutex_group
bw
2
1 87
75 0
end_mutex_group
begin_mutex_group
bw
2
1 87
77 0
end_mutex_group
begin_mutex_group
bw
2
1 87
79 0
end_mutex_group
begin_mutex_group
bw
2
1 87
81 0
end_mutex_group
begin_mutex_group
bw
2
1 87
83 0
end_mutex_group
begin_mutex_group
bw
2
1 87
85 0
end_mutex_group
begin_mutex_group
bw
2
1 87
87 0
end_mutex_group
begin_mutex_group
bw
2
1 87
89 0
end_mutex_group
begin_mutex_group
bw
2
1 87
91 0
end_mutex_group
begin_mutex_group
bw
2
1 87
93 0
end_mutex_group
begin_mutex_group
bw
2
1 87
95 0
end_mutex_group
begin_mutex_group
bw
2
1 87
97 0
end_mutex_group
begin_mutex_group
bw
2
1 87
99 0
end_mutex_group
begin_mutex_group
bw
2
1 87
101 0
end_mutex_group
begin_mutex_group
bw
2
1 87
103 0
end_mutex_group
begin_mutex_group
bw
2
1 87
105 0
end_mutex_group
begin_mutex_group
bw
2
1 87
107 0
end_mutex_group
begin_mutex_group
bw
2
1 87
109 0
end_mutex_group
begin_mutex_group
bw
2
1 87
111 0
end_mutex_group
begin_mutex_group
bw
2
1 87
113 0
end_mutex_group
begin_mutex_group
bw
2
1 87
115 0
end_mutex_group
begin_mutex_group
bw
2
1 87
117 0
end_mutex_group
begin_mutex_group
bw
2
1 87
119 0
end_mutex_group
begin_mutex_group
bw
2
1 87
121 0
end_mutex_group
begin_mutex_group
bw
2
1 87
123 0
end_mutex_group
begin_mutex_group
bw
2
1 87
125 0
end_mutex_group
begin_mutex_group
bw
2
1 87
127 0
end_mutex_group
begin_mutex_group
bw
2
1 87
129 0
end_mutex_group
begin_mutex_group
bw
2
1 87
131 0
end_mutex_group
begin_mutex_group
bw
2
1 87
133 0
end_mutex_group
begin_mutex_group
bw
2
1 87
135 0
end_mutex_group
begin_mutex_group
bw
2
1 87
137 0
end_mutex_group
begin_mutex_group
bw
2
1 87
139 0
end_mutex_group
begin_mutex_group
bw
2
1 87
141 0
end_mutex_group
begin_mutex_group
bw
2
1 87
143 0
end_mutex_group
begin_mutex_group
bw
2
1 87
145 0
end_mutex_group
begin_mutex_group
bw
2
1 87
147 0
end_mutex_group
begin_mutex_group
bw
2
1 87
149 0
end_mutex_group
begin_mutex_group
bw
2
1 87
151 0
end_mutex_group
begin_mutex_group
bw
2
1 87
153 0
end_mutex_group
begin_mutex_group
bw
2
1 87
155 0
end_mutex_group
begin_mutex_group
bw
2
1 87
157 0
end_mutex_group
begin_mutex_group
bw
2
1 87
159 0
end_mutex_group
begin_mutex_group
bw
2
1 87
161 0
end_mutex_group
begin_mutex_group
bw
2
1 87
163 0
end_mutex_group
begin_mutex_group
bw
2
1 87
165 0
end_mutex_group
begin_mutex_group
bw
2
1 87
167 0
end_mutex_group
begin_mutex_group
bw
2
1 87
169 0
end_mutex_group
begin_mutex_group
bw
2
1 87
171 0
end_mutex_group
begin_mutex_group
bw
2
1 87
173 0
end_mutex_group
begin_mutex_group
bw
2
1 87
175 0
end_mutex_group
begin_mutex_group
bw
2
1 87
177 0
end_mutex_group
begin_mutex_group
bw
2
1 87
179 0
end_mutex_group
begin_mutex_group
bw
2
1 87
181 0
end_mutex_group
begin_mutex_group
bw
2
1 87
183 0
end_mutex_group
begin_mutex_group
bw
2
1 87
185 0
end_mutex_group
begin_mutex_group
bw
2
1 87
187 0
end_mutex_group
begin_mutex_group
bw
2
1 87
189 0
end_mutex_group
begin_mutex_group
bw
2
1 87
191 0
end_mutex_group
begin_mutex_group
bw
2
1 87
193 0
end_mutex_group
begin_mutex_group
bw
2
1 87
195 0
end_mutex_group
begin_mutex_group
bw
2
1 87
197 0
end_mutex_group
begin_mutex_group
bw
2
1 87
199 0
end_mutex_group
begin_mutex_group
bw
2
1 87
201 0
end_mutex_group
begin_mutex_group
bw
2
1 87
203 0
end_mutex_group
begin_mutex_group
bw
2
1 87
205 0
end_mutex_group
begin_mutex_group
bw
2
1 87
207 0
end_mutex_group
begin_mutex_group
bw
2
1 87
209 0
end_mutex_group
begin_mutex_group
bw
2
1 87
211 0
end_mutex_group
begin_mutex_group
bw
2
1 87
213 0
end_mutex_group
begin_mutex_group
bw
2
1 87
215 0
end_mutex_group
begin_mutex_group
bw
2
1 87
217 0
end_mutex_group
begin_mutex_group
bw
2
1 87
219 0
end_mutex_group
begin_mutex_group
bw
2
1 87
221 0
end_mutex_group
begin_mutex_group
bw
2
1 87
223 0
end_mutex_group
begin_mutex_group
bw
2
1 87
225 0
end_mutex_group
begin_mutex_group
bw
2
1 87
227 0
end_mutex_group
begin_mutex_group
bw
2
1 87
229 0
end_mutex_group
begin_mutex_group
bw
2
1 87
231 0
end_mutex_group
begin_mutex_group
bw
2
1 87
233 0
end_mutex_group
begin_mutex_group
bw
2
1 87
235 0
end_mutex_group
begin_mutex_group
bw
2
1 87
237 0
end_mutex_group
begin_mutex_group
bw
2
1 87
239 0
end_mutex_group
begin_mutex_group
bw
2
1 87
241 0
end_mutex_group
begin_mutex_group
bw
2
1 87
243 0
end_mutex_group
begin_mutex_group
bw
2
1 87
245 0
end_mutex_group
begin_mutex_group
bw
2
1 87
247 0
end_mutex_group
begin_mutex_group
bw
2
1 87
249 0
end_mutex_group
begin_mutex_group
bw
2
1 87
251 0
end_mutex_group
begin_mutex_group
bw
2
1 87
253 0
end_mutex_group
begin_mutex_group
bw
2
1 87
255 0
end_mutex_group
begin_mutex_group
bw
2
1 87
257 0
end_mutex_group
begin_mutex_group
bw
2
1 87
259 0
end_mutex_group
begin_mutex_group
bw
2
1 88
3 0
end_mutex_group
begin_mutex_group
bw
2
1 88
5 0
end_mutex_group
begin_mutex_group
bw
2
1 88
7 0
end_mutex_group
begin_mutex_group
bw
2
1 88
9 0
end_mutex_group
begin_mutex_group
bw
2
1 88
11 0
end_mutex_group
begin_mutex_group
bw
2
1 88
13 0
end_mutex_group
begin_mutex_group
bw
2
1 88
15 0
end_mutex_group
begin_mutex_group
bw
2
1 88
17 0
end_mutex_group
begin_mutex_group
bw
2
1 88
19 0
end_mutex_group
begin_mutex_group
bw
2
1 88
21 0
end_mutex_group
begin_mutex_group
bw
2
1 88
23 0
end_mutex_group
begin_mutex_group
bw
2
1 88
25 0
end_mutex_group
begin_mutex_group
bw
2
1 88
27 0
end_mutex_group
begin_mutex_group
bw
2
1 88
29 0
end_mutex_group
begin_mutex_group
bw
2
1 88
31 0
end_mutex_group
begin_mutex_group
bw
2
1 88
33 0
end_mutex_group
begin_mutex_group
bw
2
1 88
35 0
end_mutex_group
begin_mutex_group
bw
2
1 88
37 0
end_mutex_group
begin_mutex_group
bw
2
1 88
39 0
end_mutex_group
begin_mutex_group
bw
2
1 88
41 0
end_mutex_group
begin_mutex_group
bw
2
1 88
43 0
end_mutex_group
begin_mutex_group
bw
2
1 88
45 0
end_mutex_group
begin_mutex_group
bw
2
1 88
47 0
end_mutex_group
begin_mutex_group
bw
2
1 88
49 0
end_mutex_group
begin_mutex_group
bw
2
1 88
51 0
end_mutex_group
begin_mutex_group
bw
2
1 88
53 0
end_mutex_group
begin_mutex_group
bw
2
1 88
55 0
end_mutex_group
begin_mutex_group
bw
2
1 88
57 0
end_mutex_group
begin_mutex_group
bw
2
1 88
59 0
end_mutex_group
begin_mutex_group
bw
2
1 88
61 0
end_mutex_group
begin_mutex_group
bw
2
1 88
63 0
end_mutex_group
begin_mutex_group
bw
2
1 88
65 0
end_mutex_group
begin_mutex_group
bw
2
1 88
67 0
end_mutex_group
begin_mutex_group
bw
2
1 88
69 0
end_mutex_group
begin_mutex_group
bw
2
1 88
71 0
end_mutex_group
begin_mutex_group
bw
2
1 88
73 0
end_mutex_group
begin_mutex_group
bw
2
1 88
75 0
end_mutex_group
begin_mutex_group
bw
2
1 88
77 0
end_mutex_group
begin_mutex_group
bw
2
1 88
79 0
end_mutex_group
begin_mutex_group
bw
2
1 88
81 0
end_mutex_group
begin_mutex_group
bw
2
1 88
83 0
end_mutex_group
begin_mutex_group
bw
2
1 88
85 0
end_mutex_group
begin_mutex_group
bw
2
1 88
87 0
end_mutex_group
begin_mutex_group
bw
2
1 88
89 0
end_mutex_group
begin_mutex_group
bw
2
1 88
91 0
end_mutex_group
begin_mutex_group
bw
2
1 88
93 0
end_mutex_group
begin_mutex_group
bw
2
1 88
95 0
end_mutex_group
begin_mutex_group
bw
2
1 88
97 0
end_mutex_group
begin_mutex_group
bw
2
1 88
99 0
end_mutex_group
begin_mutex_group
bw
2
1 88
101 0
end_mutex_group
begin_mutex_group
bw
2
1 88
103 0
end_mutex_group
begin_mutex_group
bw
2
1 88
105 0
end_mutex_group
begin_mutex_group
bw
2
1 88
107 0
end_mutex_group
begin_mutex_group
bw
2
1 88
109 0
end_mutex_group
begin_mutex_group
bw
2
1 88
111 0
end_mutex_group
begin_mutex_group
bw
2
1 88
113 0
end_mutex_group
begin_mutex_group
bw
2
1 88
115 0
end_mutex_group
begin_mutex_group
bw
2
1 88
117 0
end_mutex_group
begin_mutex_group
bw
2
1 88
119 0
end_mutex_group
begin_mutex_group
bw
2
1 88
121 0
end_mutex_group
begin_mutex_group
bw
2
1 88
123 0
end_mutex_group
begin_mutex_group
bw
2
1 88
125 0
end_mutex_group
begin_mutex_group
bw
2
1 88
127 0
end_mutex_group
begin_mutex_group
bw
2
1 88
129 0
end_mutex_group
begin_mutex_group
bw
2
1 88
131 0
end_mutex_group
begin_mutex_group
bw
2
1 88
133 0
end_mutex_group
begin_mutex_group
bw
2
1 88
135 0
end_mutex_group
begin_mutex_group
bw
2
1 88
137 0
end_mutex_group
begin_mutex_group
bw
2
1 88
139 0
end_mutex_group
begin_mutex_group
bw
2
1 88
141 0
end_mutex_group
begin_mutex_group
bw
2
1 88
143 0
end_mutex_group
begin_mutex_group
bw
2
1 88
145 0
end_mutex_group
begin_mutex_group
bw
2
1 88
147 0
end_mutex_group
begin_mutex_group
bw
2
1 88
149 0
end_mutex_group
begin_mutex_group
bw
2
1 88
151 0
end_mutex_group
begin_mutex_group
bw
2
1 88
153 0
end_mutex_group
begin_mutex_group
bw
2
1 88
155 0
end_mutex_group
begin_mutex_group
bw
2
1 88
157 0
end_mutex_group
begin_mutex_group
bw
2
1 88
159 0
end_mutex_group
begin_mutex_group
bw
2
1 88
161 0
end_mutex_group
begin_mutex_group
bw
2
1 88
163 0
end_mutex_group
begin_mutex_group
bw
2
1 88
165 0
end_mutex_group
begin_mutex_group
bw
2
1 88
167 0
end_mutex_group
begin_mutex_group
bw
2
1 88
169 0
end_mutex_group
begin_mutex_group
bw
2
1 88
171 0
end_mutex_group
begin_mutex_group
bw
2
1 88
173 0
end_mutex_group
begin_mutex_group
bw
2
1 88
175 0
end_mutex_group
begin_mutex_group
bw
2
1 88
177 0
end_mutex_group
begin_mutex_group
bw
2
1 88
179 0
end_mutex_group
begin_mutex_group
bw
2
1 88
181 0
end_mutex_group
begin_mutex_group
bw
2
1 88
183 0
end_mutex_group
begin_mutex_group
bw
2
1 88
185 0
end_mutex_group
begin_mutex_group
bw
2
1 88
187 0
end_mutex_group
begin_mutex_group
bw
2
1 88
189 0
end_mutex_group
begin_mutex_group
bw
2
1 88
191 0
end_mutex_group
begin_mutex_group
bw
2
1 88
193 0
end_mutex_group
begin_mutex_group
bw
2
1 88
195 0
end_mutex_group
begin_mutex_group
bw
2
1 88
197 0
end_mutex_group
begin_mutex_group
bw
2
1 88
199 0
end_mutex_group
begin_mutex_group
bw
2
1 88
201 0
end_mutex_group
begin_mutex_group
bw
2
1 88
203 0
end_mutex_group
begin_mutex_group
bw
2
1 88
205 0
end_mutex_group
begin_mutex_group
bw
2
1 88
207 0
end_mutex_group
begin_mutex_group
bw
2
1 88
209 0
end_mutex_group
begin_mutex_group
bw
2
1 88
211 0
end_mutex_group
begin_mutex_group
bw
2
1 88
213 0
end_mutex_group
begin_mutex_group
bw
2
1 88
215 0
end_mutex_group
begin_mutex_group
bw
2
1 88
217 0
end_mutex_group
begin_mutex_group
bw
2
1 88
219 0
end_mutex_group
begin_mutex_group
bw
2
1 88
221 0
end_mutex_group
begin_mutex_group
bw
2
1 88
223 0
end_mutex_group
begin_mutex_group
bw
2
1 88
225 0
end_mutex_group
begin_mutex_group
bw
2
1 88
227 0
end_mutex_group
begin_mutex_group
bw
2
1 88
229 0
end_mutex_group
begin_mutex_group
bw
2
1 88
231 0
end_mutex_group
begin_mutex_group
bw
2
1 88
233 0
end_mutex_group
begin_mutex_group
bw
2
1 88
235 0
end_mutex_group
begin_mutex_group
bw
2
1 88
237 0
end_mutex_group
begin_mutex_group
bw
2
1 88
239 0
end_mutex_group
begin_mutex_group
bw
2
1 88
241 0
end_mutex_group
begin_mutex_group
bw
2
1 88
243 0
end_mutex_group
begin_mutex_group
bw
2
1 88
245 0
end_mutex_group
begin_mutex_group
bw
2
1 88
247 0
end_mutex_group
begin_mutex_group
bw
2
1 88
249 0
end_mutex_group
begin_mutex_group
bw
2
1 88
251 0
end_mutex_group
begin_mutex_group
bw
2
1 88
253 0
end_mutex_group
begin_mutex_group
bw
2
1 88
255 0
end_mutex_group
begin_mutex_group
bw
2
1 88
257 0
end_mutex_group
begin_mutex_group
bw
2
1 88
259 0
end_mutex_group
begin_mutex_group
bw
2
1 89
3 0
end_mutex_group
begin_mutex_group
bw
2
1 89
5 0
end_mutex_group
begin_mutex_group
bw
2
1 89
7 0
end_mutex_group
begin_mutex_group
bw
2
1 89
9 0
end_mutex_group
begin_mutex_group
bw
2
1 89
11 0
end_mutex_group
begin_mutex_group
bw
2
1 89
13 0
end_mutex_group
begin_mutex_group
bw
2
1 89
15 0
end_mutex_group
begin_mutex_group
bw
2
1 89
17 0
end_mutex_group
begin_mutex_group
bw
2
1 89
19 0
end_mutex_group
begin_mutex_group
bw
2
1 89
21 0
end_mutex_group
begin_mutex_group
bw
2
1 89
23 0
end_mutex_group
begin_mutex_group
bw
2
1 89
25 0
end_mutex_group
begin_mutex_group
bw
2
1 89
27 0
end_mutex_group
begin_mutex_group
bw
2
1 89
29 0
end_mutex_group
begin_mutex_group
bw
2
1 89
31 0
end_mutex_group
begin_mutex_group
bw
2
1 89
33 0
end_mutex_group
begin_mutex_group
bw
2
1 89
35 0
end_mutex_group
begin_mutex_group
bw
2
1 89
37 0
end_mutex_group
begin_mutex_group
bw
2
1 89
39 0
end_mutex_group
begin_mutex_group
bw
2
1 89
41 0
end_mutex_group
begin_mutex_group
bw
2
1 89
43 0
end_mutex_group
begin_mutex_group
bw
2
1 89
45 0
end_mutex_group
begin_mutex_group
bw
2
1 89
47 0
end_mutex_group
begin_mutex_group
bw
2
1 89
49 0
end_mutex_group
begin_mutex_group
bw
2
1 89
51 0
end_mutex_group
begin_mutex_group
bw
2
1 89
53 0
end_mutex_group
begin_mutex_group
bw
2
1 89
55 0
end_mutex_group
begin_mutex_group
bw
2
1 89
57 0
end_mutex_group
begin_mutex_group
bw
2
1 89
59 0
end_mutex_group
begin_mutex_group
bw
2
1 89
61 0
end_mutex_group
begin_mutex_group
bw
2
1 89
63 0
end_mutex_group
begin_mutex_group
bw
2
1 89
65 0
end_mutex_group
begin_mutex_group
bw
2
1 89
67 0
end_mutex_group
begin_mutex_group
bw
2
1 89
69 0
end_mutex_group
begin_mutex_group
bw
2
1 89
71 0
end_mutex_group
begin_mutex_group
bw
2
1 89
73 0
end_mutex_group
begin_mutex_group
bw
2
1 89
75 0
end_mutex_group
begin_mutex_group
bw
2
1 89
77 0
end_mutex_group
begin_mutex_group
bw
2
1 89
79 0
end_mutex_group
begin_mutex_group
bw
2
1 89
81 0
end_mutex_group
begin_mutex_group
bw
2
1 89
83 0
end_mutex_group
begin_mutex_group
bw
2
1 89
85 0
end_mutex_group
begin_mutex_group
bw
2
1 89
87 0
end_mutex_group
begin_mutex_group
bw
2
1 89
89 0
end_mutex_group
begin_mutex_group
bw
2
1 89
91 0
end_mutex_group
begin_mutex_group
bw
2
1 89
93 0
end_mutex_group
begin_mutex_group
bw
2
1 89
95 0
end_mutex_group
begin_mutex_group
bw
2
1 89
97 0
end_mutex_group
begin_mutex_group
bw
2
1 89
99 0
end_mutex_group
begin_mutex_group
bw
2
1 89
101 0
end_mutex_group
begin_mutex_group
bw
2
1 89
103 0
end_mutex_group
begin_mutex_group
bw
2
1 89
105 0
end_mutex_group
begin_mutex_group
bw
2
1 89
107 0
end_mutex_group
begin_mutex_group
bw
2
1 89
109 0
end_mutex_group
begin_mutex_group
bw
2
1 89
111 0
end_mutex_group
begin_mutex_group
bw
2
1 89
113 0
end_mutex_group
begin_mutex_group
bw
2
1 89
115 0
end_mutex_group
begin_mutex_group
bw
2
1 89
117 0
end_mutex_group
begin_mutex_group
bw
2
1 89
119 0
end_mutex_group
begin_mutex_group
bw
2
1 89
121 0
end_mutex_group
begin_mutex_group
bw
2
1 89
123 0
end_mutex_group
begin_mutex_group
bw
2
1 89
125 0
end_mutex_group
begin_mutex_group
bw
2
1 89
127 0
end_mutex_group
begin_mutex_group
bw
2
1 89
129 0
end_mutex_group
begin_mutex_group
bw
2
1 89
131 0
end_mutex_group
begin_mutex_group
bw
2
1 89
133 0
end_mutex_group
begin_mutex_group
bw
2
1 89
135 0
end_mutex_group
begin_mutex_group
bw
2
1 89
137 0
end_mutex_group
begin_mutex_group
bw
2
1 89
139 0
end_mutex_group
begin_mutex_group
bw
2
1 89
141 0
end_mutex_group
begin_mutex_group
bw
2
1 89
143 0
end_mutex_group
begin_mutex_group
bw
2
1 89
145 0
end_mutex_group
begin_mutex_group
bw
2
1 89
147 0
end_mutex_group
begin_mutex_group
bw
2
1 89
149 0
end_mutex_group
begin_mutex_group
bw
2
1 89
151 0
end_mutex_group
begin_mutex_group
bw
2
1 89
153 0
end_mutex_group
begin_mutex_group
bw
2
1 89
155 0
end_mutex_group
begin_mutex_group
bw
2
1 89
157 0
end_mutex_group
begin_mutex_group
bw
2
1 89
159 0
end_mutex_group
begin_mutex_group
bw
2
1 89
161 0
end_mutex_group
begin_mutex_group
bw
2
1 89
163 0
end_mutex_group
begin_mutex_group
bw
2
1 89
165 0
end_mutex_group
begin_mutex_group
bw
2
1 89
167 0
end_mutex_group
begin_mutex_group
bw
2
1 89
169 0
end_mutex_group
begin_mutex_group
bw
2
1 89
171 0
end_mutex_group
begin_mutex_group
bw
2
1 89
173 0
end_mutex_group
begin_mutex_group
bw
2
1 89
175 0
end_mutex_group
begin_mutex_group
bw
2
1 89
177 0
end_mutex_group
begin_mutex_group
bw
2
1 89
179 0
end_mutex_group
begin_mutex_group
bw
2
1 89
181 0
end_mutex_group
begin_mutex_group
bw
2
1 89
183 0
end_mutex_group
begin_mutex_group
bw
2
1 89
185 0
end_mutex_group
begin_mutex_group
bw
2
1 89
187 0
end_mutex_group
begin_mutex_group
bw
2
1 89
189 0
end_mutex_group
begin_mutex_group
bw
2
1 89
191 0
end_mutex_group
begin_mutex_group
bw
2
1 89
193 0
end_mutex_group
begin_mutex_group
bw
2
1 89
195 0
end_mutex_group
begin_mutex_group
bw
2
1 89
197 0
end_mutex_group
begin_mutex_group
bw
2
1 89
199 0
end_mutex_group
begin_mutex_group
bw
2
1 89
201 0
end_mutex_group
begin_mutex_group
bw
2
1 89
203 0
end_mutex_group
begin_mutex_group
bw
2
1 89
205 0
end_mutex_group
begin_mutex_group
bw
2
1 89
207 0
end_mutex_group
begin_mutex_group
bw
2
1 89
209 0
end_mutex_group
begin_mutex_group
bw
2
1 89
211 0
end_mutex_group
begin_mutex_group
bw
2
1 89
213 0
end_mutex_group
begin_mutex_group
bw
2
1 89
215 0
end_mutex_group
begin_mutex_group
bw
2
1 89
217 0
end_mutex_group
begin_mutex_group
bw
2
1 89
219 0
end_mutex_group
begin_mutex_group
bw
2
1 89
221 0
end_mutex_group
begin_mutex_group
bw
2
1 89
223 0
end_mutex_group
begin_mutex_group
bw
2
1 89
225 0
end_mutex_group
begin_mutex_group
bw
2
1 89
227 0
end_mutex_group
begin_mutex_group
bw
2
1 89
229 0
end_mutex_group
begin_mutex_group
bw
2
1 89
231 0
end_mutex_group
begin_mutex_group
bw
2
1 89
233 0
end_mutex_group
begin_mutex_group
bw
2
1 89
235 0
end_mutex_group
begin_mutex_group
bw
2
1 89
237 0
end_mutex_group
begin_mutex_group
bw
2
1 89
239 0
end_mutex_group
begin_mutex_group
bw
2
1 89
241 0
end_mutex_group
begin_mutex_group
bw
2
1 89
243 0
end_mutex_group
begin_mutex_group
bw
2
1 89
245 0
end_mutex_group
begin_mutex_group
bw
2
1 89
247 0
end_mutex_group
begin_mutex_group
bw
2
1 89
249 0
end_mutex_group
begin_mutex_group
bw
2
1 89
251 0
end_mutex_group
begin_mutex_group
bw
2
1 89
253 0
end_mutex_group
begin_mutex_group
bw
2
1 89
255 0
end_mutex_group
begin_mutex_group
bw
2
1 89
257 0
end_mutex_group
begin_mutex_group
bw
2
1 89
259 0
end_mutex_group
begin_mutex_group
bw
2
1 90
3 0
end_mutex_group
begin_mutex_group
bw
2
1 90
5 0
end_mutex_group
begin_mutex_group
bw
2
1 90
7 0
end_mutex_group
begin_mutex_group
bw
2
1 90
9 0
end_mutex_group
begin_mutex_group
bw
2
1 90
11 0
end_mutex_group
begin_mutex_group
bw
2
1 90
13 0
end_mutex_group
begin_mutex_group
bw
2
1 90
15 0
end_mutex_group
begin_mutex_group
bw
2
1 90
17 0
end_mutex_group
begin_mutex_group
bw
2
1 90
19 0
end_mutex_group
begin_mutex_group
bw
2
1 90
21 0
end_mutex_group
begin_mutex_group
bw
2
1 90
23 0
end_mutex_group
begin_mutex_group
bw
2
1 90
25 0
end_mutex_group
begin_mutex_group
bw
2
1 90
27 0
end_mutex_group
begin_mutex_group
bw
2
1 90
29 0
end_mutex_group
begin_mutex_group
bw
2
1 90
31 0
end_mutex_group
begin_mutex_group
bw
2
1 90
33 0
end_mutex_group
begin_mutex_group
bw
2
1 90
35 0
end_mutex_group
begin_mutex_group
bw
2
1 90
37 0
end_mutex_group
begin_mutex_group
bw
2
1 90
39 0
end_mutex_group
begin_mutex_group
bw
2
1 90
41 0
end_mutex_group
begin_mutex_group
bw
2
1 90
43 0
end_mutex_group
begin_mutex_group
bw
2
1 90
45 0
end_mutex_group
begin_mutex_group
bw
2
1 90
47 0
end_mutex_group
begin_mutex_group
bw
2
1 90
49 0
end_mutex_group
begin_mutex_group
bw
2
1 90
51 0
end_mutex_group
begin_mutex_group
bw
2
1 90
53 0
end_mutex_group
begin_mutex_group
bw
2
1 90
55 0
end_mutex_group
begin_mutex_group
bw
2
1 90
57 0
end_mutex_group
begin_mutex_group
bw
2
1 90
59 0
end_mutex_group
begin_mutex_group
bw
2
1 90
61 0
end_mutex_group
begin_mutex_group
bw
2
1 90
63 0
end_mutex_group
begin_mutex_group
bw
2
1 90
65 0
end_mutex_group
begin_mutex_group
bw
2
1 90
67 0
end_mutex_group
begin_mutex_group
bw
2
1 90
69 0
end_mutex_group
begin_mutex_group
bw
2
1 90
71 0
end_mutex_group
begin_mutex_group
bw
2
1 90
73 0
end_mutex_group
begin_mutex_group
bw
2
1 90
75 0
end_mutex_group
begin_mutex_group
bw
2
1 90
77 0
end_mutex_group
begin_mutex_group
bw
2
1 90
79 0
end_mutex_group
begin_mutex_group
bw
2
1 90
81 0
end_mutex_group
begin_mutex_group
bw
2
1 90
83 0
end_mutex_group
begin_mutex_group
bw
2
1 90
85 0
end_mutex_group
begin_mutex_group
bw
2
1 90
87 0
end_mutex_group
begin_mutex_group
bw
2
1 90
89 0
end_mutex_group
begin_mutex_group
bw
2
1 90
91 0
end_mutex_group
begin_mutex_group
bw
2
1 90
93 0
end_mutex_group
begin_mutex_group
bw
2
1 90
95 0
end_mutex_group
begin_mutex_group
bw
2
1 90
97 0
end_mutex_group
begin_mutex_group
bw
2
1 90
99 0
end_mutex_group
begin_mutex_group
bw
2
1 90
101 0
end_mutex_group
begin_mutex_group
bw
2
1 90
103 0
end_mutex_group
begin_mutex_group
bw
2
1 90
105 0
end_mutex_group
begin_mutex_group
bw
2
1 90
107 0
end_mutex_group
begin_mutex_group
bw
2
1 90
109 0
end_mutex_group
begin_mutex_group
bw
2
1 90
111 0
end_mutex_group
begin_mutex_group
bw
2
1 90
113 0
end_mutex_group
begin_mutex_group
bw
2
1 90
115 0
end_mutex_group
begin_mutex_group
bw
2
1 90
117 0
end_mutex_group
begin_mutex_group
bw
2
1 90
119 0
end_mutex_group
begin_mutex_group
bw
2
1 90
121 0
end_mutex_group
begin_mutex_group
bw
2
1 90
123 0
end_mutex_group
begin_mutex_group
bw
2
1 90
125 0
end_mutex_group
begin_mutex_group
bw
2
1 90
127 0
end_mutex_group
begin_mutex_group
bw
2
1 90
129 0
end_mutex_group
begin_mutex_group
bw
2
1 90
131 0
end_mutex_group
begin_mutex_group
bw
2
1 90
133 0
end_mutex_group
begin_mutex_group
bw
2
1 90
135 0
end_mutex_group
begin_mutex_group
bw
2
1 90
137 0
end_mutex_group
begin_mutex_group
bw
2
1 90
139 0
end_mutex_group
begin_mutex_group
bw
2
1 90
141 0
end_mutex_group
begin_mutex_group
bw
2
1 90
143 0
end_mutex_group
begin_mutex_group
bw
2
1 90
145 0
end_mutex_group
begin_mutex_group
bw
2
1 90
147 0
end_mutex_group
begin_mutex_group
bw
2
1 90
149 0
end_mutex_group
begin_mutex_group
bw
2
1 90
151 0
end_mutex_group
begin_mutex_group
bw
2
1 90
153 0
end_mutex_group
begin_mutex_group
bw
2
1 90
155 0
end_mutex_group
begin_mutex_group
bw
2
1 90
157 0
end_mutex_group
begin_mutex_group
bw
2
1 90
159 0
end_mutex_group
begin_mutex_group
bw
2
1 90
161 0
end_mutex_group
begin_mutex_group
bw
2
1 90
163 0
end_mutex_group
begin_mutex_group
bw
2
1 90
165 0
end_mutex_group
begin_mutex_group
bw
2
1 90
167 0
end_mutex_group
begin_mutex_group
bw
2
1 90
169 0
end_mutex_group
begin_mutex_group
bw
2
1 90
171 0
end_mutex_group
begin_mutex_group
bw
2
1 90
173 0
end_mutex_group
begin_mutex_group
bw
2
1 90
175 0
end_mutex_group
begin_mutex_group
bw
2
1 90
177 0
end_mutex_group
begin_mutex_group
bw
2
1 90
179 0
end_mutex_group
begin_mutex_group
bw
2
1 90
181 0
end_mutex_group
begin_mutex_group
bw
2
1 90
183 0
end_mutex_group
begin_mutex_group
bw
2
1 90
185 0
end_mutex_group
begin_mutex_group
bw
2
1 90
187 0
end_mutex_group
begin_mutex_group
bw
2
1 90
189 0
end_mutex_group
begin_mutex_group
bw
2
1 90
191 0
end_mutex_group
begin_mutex_group
bw
2
1 90
193 0
end_mutex_group
begin_mutex_group
bw
2
1 90
195 0
end_mutex_group
begin_mutex_group
bw
2
1 90
197 0
end_mutex_group
begin_mutex_group
bw
2
1 90
199 0
end_mutex_group
begin_mutex_group
bw
2
1 90
201 0
end_mutex_group
begin_mutex_group
bw
2
1 90
203 0
end_mutex_group
begin_mutex_group
bw
2
1 90
205 0
end_mutex_group
begin_mutex_group
bw
2
1 90
207 0
end_mutex_group
begin_mutex_group
bw
2
1 90
209 0
end_mutex_group
begin_mutex_group
bw
2
1 90
211 0
end_mutex_group
begin_mutex_group
bw
2
1 90
213 0
end_mutex_group
begin_mutex_group
bw
2
1 90
215 0
end_mutex_group
begin_mutex_group
bw
2
1 90
217 0
end_mutex_group
begin_mutex_group
bw
2
1 90
219 0
end_mutex_group
begin_mutex_group
bw
2
1 90
221 0
end_mutex_group
begin_mutex_group
bw
2
1 90
223 0
end_mutex_group
begin_mutex_group
bw
2
1 90
225 0
end_mutex_group
begin_mutex_group
bw
2
1 90
227 0
end_mutex_group
begin_mutex_group
bw
2
1 90
229 0
end_mutex_group
begin_mutex_group
bw
2
1 90
231 0
end_mutex_group
begin_mutex_group
bw
2
1 90
233 0
end_mutex_group
begin_mutex_group
bw
2
1 90
235 0
end_mutex_group
begin_mutex_group
bw
2
1 90
237 0
end_mutex_group
begin_mutex_group
bw
2
1 90
239 0
end_mutex_group
begin_mutex_group
bw
2
1 90
241 0
end_mutex_group
begin_mutex_group
bw
2
1 90
243 0
end_mutex_group
begin_mutex_group
bw
2
1 90
245 0
end_mutex_group
begin_mutex_group
bw
2
1 90
247 0
end_mutex_group
begin_mutex_group
bw
2
1 90
249 0
end_mutex_group
begin_mutex_group
bw
2
1 90
251 0
end_mutex_group
begin_mutex_group
bw
2
1 90
253 0
end_mutex_group
begin_mutex_group
bw
2
1 90
255 0
end_mutex_group
begin_mutex_group
bw
2
1 90
257 0
end_mutex_group
begin_mutex_group
bw
2
1 90
259 0
end_mutex_group
begin_mutex_group
bw
2
1 91
3 0
end_mutex_group
begin_mutex_group
bw
2
1 91
5 0
end_mutex_group
begin_mutex_group
bw
2
1 91
7 0
end_mutex_group
begin_mutex_group
bw
2
1 91
9 0
end_mutex_group
begin_mutex_group
bw
2
1 91
11 0
end_mutex_group
begin_mutex_group
bw
2
1 91
13 0
end_mutex_group
begin_mutex_group
bw
2
1 91
15 0
end_mutex_group
begin_mutex_group
bw
2
1 91
17 0
end_mutex_group
begin_mutex_group
bw
2
1 91
19 0
end_mutex_group
begin_mutex_group
bw
2
1 91
21 0
end_mutex_group
begin_mutex_group
bw
2
1 91
23 0
end_mutex_group
begin_mutex_group
bw
2
1 91
25 0
end_mutex_group
begin_mutex_group
bw
2
1 91
27 0
end_mutex_group
begin_mutex_group
bw
2
1 91
29 0
end_mutex_group
begin_mutex_group
bw
2
1 91
31 0
end_mutex_group
begin_mutex_group
bw
2
1 91
33 0
end_mutex_group
begin_mutex_group
bw
2
1 91
35 0
end_mutex_group
begin_mutex_group
bw
2
1 91
37 0
end_mutex_group
begin_mutex_group
bw
2
1 91
39 0
end_mutex_group
begin_mutex_group
bw
2
1 91
41 0
end_mutex_group
begin_mutex_group
bw
2
1 91
43 0
end_mutex_group
begin_mutex_group
bw
2
1 91
45 0
end_mutex_group
begin_mutex_group
bw
2
1 91
47 0
end_mutex_group
begin_mutex_group
bw
2
1 91
49 0
end_mutex_group
begin_mutex_group
bw
2
1 91
51 0
end_mutex_group
begin_mutex_group
bw
2
1 91
53 0
end_mutex_group
begin_mutex_group
bw
2
1 91
55 0
end_mutex_group
begin_mutex_group
bw
2
1 91
57 0
end_mutex_group
begin_mutex_group
bw
2
1 91
59 0
end_mutex_group
begin_mutex_group
bw
2
1 91
61 0
end_mutex_group
begin_mutex_group
bw
2
1 91
63 0
end_mutex_group
begin_mutex_group
bw
2
1 91
65 0
end_mutex_group
begin_mutex_group
bw
2
1 91
67 0
end_mutex_group
begin_mutex_group
bw
2
1 91
69 0
end_mutex_group
begin_mutex_group
bw
2
1 91
71 0
end_mutex_group
begin_mutex_group
bw
2
1 91
73 0
end_mutex_group
begin_mutex_group
bw
2
1 91
75 0
end_mutex_group
begin_mutex_group
bw
2
1 91
77 0
end_mutex_group
begin_mutex_group
bw
2
1 91
79 0
end_mutex_group
begin_mutex_group
bw
2
1 91
81 0
end_mutex_group
begin_mutex_group
bw
2
1 91
83 0
end_mutex_group
begin_mutex_group
bw
2
1 91
85 0
end_mutex_group
begin_mutex_group
bw
2
1 91
87 0
end_mutex_group
begin_mutex_group
bw
2
1 91
89 0
end_mutex_group
begin_mutex_group
bw
2
1 91
91 0
end_mutex_group
begin_mutex_group
bw
2
1 91
93 0
end_mutex_group
begin_mutex_group
bw
2
1 91
95 0
end_mutex_group
begin_mutex_group
bw
2
1 91
97 0
end_mutex_group
begin_mutex_group
bw
2
1 91
99 0
end_mutex_group
begin_mutex_group
bw
2
1 91
101 0
end_mutex_group
begin_mutex_group
bw
2
1 91
103 0
end_mutex_group
begin_mutex_group
bw
2
1 91
105 0
end_mutex_group
begin_mutex_group
bw
2
1 91
107 0
end_mutex_group
begin_mutex_group
bw
2
1 91
109 0
end_mutex_group
begin_mutex_group
bw
2
1 91
111 0
end_mutex_group
begin_mutex_group
bw
2
1 91
113 0
end_mutex_group
begin_mutex_group
bw
2
1 91
115 0
end_mutex_group
begin_mutex_group
bw
2
1 91
117 0
end_mutex_group
begin_mutex_group
bw
2
1 91
119 0
end_mutex_group
begin_mutex_group
bw
2
1 91
121 0
end_mutex_group
begin_mutex_group
bw
2
1 91
123 0
end_mutex_group
begin_mutex_group
bw
2
1 91
125 0
end_mutex_group
begin_mutex_group
bw
2
1 91
127 0
end_mutex_group
begin_mutex_group
bw
2
1 91
129 0
end_mutex_group
begin_mutex_group
bw
2
1 91
131 0
end_mutex_group
begin_mutex_group
bw
2
1 91
133 0
end_mutex_group
begin_mutex_group
bw
2
1 91
135 0
end_mutex_group
begin_mutex_group
bw
2
1 91
137 0
end_mutex_group
begin_mutex_group
bw
2
1 91
139 0
end_mutex_group
begin_mutex_group
bw
2
1 91
141 0
end_mutex_group
begin_mutex_group
bw
2
1 91
143 0
end_mutex_group
begin_mutex_group
bw
2
1 91
145 0
end_mutex_group
begin_mutex_group
bw
2
1 91
147 0
end_mutex_group
begin_mutex_group
bw
2
1 91
149 0
end_mutex_group
begin_mutex_group
bw
2
1 91
151 0
end_mutex_group
begin_mutex_group
bw
2
1 91
153 0
end_mutex_group
begin_mutex_group
bw
2
1 91
155 0
end_mutex_group
begin_mutex_group
bw
2
1 91
157 0
end_mutex_group
begin_mutex_group
bw
2
1 91
159 0
end_mutex_group
begin_mutex_group
bw
2
1 91
161 0
end_mutex_group
begin_mutex_group
bw
2
1 91
163 0
end_mutex_group
begin_mutex_group
bw
2
1 91
165 0
end_mutex_group
begin_mutex_group
bw
2
1 91
167 0
end_mutex_group
begin_mutex_group
bw
2
1 91
169 0
end_mutex_group
begin_mutex_group
bw
2
1 91
171 0
end_mutex_group
begin_mutex_group
bw
2
1 91
173 0
end_mutex_group
begin_mutex_group
bw
2
1 91
175 0
end_mutex_group
begin_mutex_group
bw
2
1 91
177 0
end_mutex_group
begin_mutex_group
bw
2
1 91
179 0
end_mutex_group
begin_mutex_group
bw
2
1 91
181 0
end_mutex_group
begin_mutex_group
bw
2
1 91
183 0
end_mutex_group
begin_mutex_group
bw
2
1 91
185 0
end_mutex_group
begin_mutex_group
bw
2
1 91
187 0
end_mutex_group
begin_mutex_group
bw
2
1 91
189 0
end_mutex_group
begin_mutex_group
bw
2
1 91
191 0
end_mutex_group
begin_mutex_group
bw
2
1 91
193 0
end_mutex_group
begin_mutex_group
bw
2
1 91
195 0
end_mutex_group
begin_mutex_group
bw
2
1 91
197 0
end_mutex_group
begin_mutex_group
bw
2
1 91
199 0
end_mutex_group
begin_mutex_group
bw
2
1 91
201 0
end_mutex_group
begin_mutex_group
bw
2
1 91
203 0
end_mutex_group
begin_mutex_group
bw
2
1 91
205 0
end_mutex_group
begin_mutex_group
bw
2
1 91
207 0
end_mutex_group
begin_mutex_group
bw
2
1 91
209 0
end_mutex_group
begin_mutex_group
bw
2
1 91
211 0
end_mutex_group
begin_mutex_group
bw
2
1 91
213 0
end_mutex_group
begin_mutex_group
bw
2
1 91
215 0
end_mutex_group
begin_mutex_group
bw
2
1 91
217 0
end_mutex_group
begin_mutex_group
bw
2
1 91
219 0
end_mutex_group
begin_mutex_group
bw
2
1 91
221 0
end_mutex_group
begin_mutex_group
bw
2
1 91
223 0
end_mutex_group
begin_mutex_group
bw
2
1 91
225 0
end_mutex_group
begin_mutex_group
bw
2
1 91
227 0
end_mutex_group
begin_mutex_group
bw
2
1 91
229 0
end_mutex_group
begin_mutex_group
bw
2
1 91
231 0
end_mutex_group
begin_mutex_group
bw
2
1 91
233 0
end_mutex_group
begin_mutex_group
bw
2
1 91
235 0
end_mutex_group
begin_mutex_group
bw
2
1 91
237 0
end_mutex_group
begin_mutex_group
bw
2
1 91
239 0
end_mutex_group
begin_mutex_group
bw
2
1 91
241 0
end_mutex_group
begin_mutex_group
bw
2
1 91
243 0
end_mutex_group
begin_mutex_group
bw
2
1 91
245 0
end_mutex_group
begin_mutex_group
bw
2
1 91
247 0
end_mutex_group
begin_mutex_group
bw
2
1 91
249 0
end_mutex_group
begin_mutex_group
bw
2
1 91
251 0
end_mutex_group
begin_mutex_group
bw
2
1 91
253 0
end_mutex_group
begin_mutex_group
bw
2
1 91
255 0
end_mutex_group
begin_mutex_group
bw
2
1 91
257 0
end_mutex_group
begin_mutex_group
bw
2
1 91
259 0
end_mutex_group
begin_mutex_group
bw
2
1 92
3 0
end_mutex_group
begin_mutex_group
bw
2
1 92
5 0
end_mutex_group
begin_mutex_group
bw
2
1 92
7 0
end_mutex_group
begin_mutex_group
bw
2
1 92
9 0
end_mutex_group
begin_mutex_group
bw
2
1 92
11 0
end_mutex_group
begin_mutex_group
bw
2
1 92
13 0
end_mutex_group
begin_mutex_group
bw
2
1 92
15 0
end_mutex_group
begin_mutex_group
bw
2
1 92
17 0
end_mutex_group
begin_mutex_group
bw
2
1 92
19 0
end_mutex_group
begin_mutex_group
bw
2
1 92
21 0
end_mutex_group
begin_mutex_group
bw
2
1 92
23 0
end_mutex_group
begin_mutex_group
bw
2
1 92
25 0
end_mutex_group
begin_mutex_group
bw
2
1 92
27 0
end_mutex_group
begin_mutex_group
bw
2
1 92
29 0
end_mutex_group
begin_mutex_group
bw
2
1 92
31 0
end_mutex_group
begin_mutex_group
bw
2
1 92
33 0
end_mutex_group
begin_mutex_group
bw
2
1 92
35 0
end_mutex_group
begin_mutex_group
bw
2
1 92
37 0
end_mutex_group
begin_mutex_group
bw
2
1 92
39 0
end_mutex_group
begin_mutex_group
bw
2
1 92
41 0
end_mutex_group
begin_mutex_group
bw
2
1 92
43 0
end_mutex_group
begin_mutex_group
bw
2
1 92
45 0
end_mutex_group
begin_mutex_group
bw
2
1 92
47 0
end_mutex_group
begin_mutex_group
bw
2
1 92
49 0
end_mutex_group
begin_mutex_group
bw
2
1 92
51 0
end_mutex_group
begin_mutex_group
bw
2
1 92
53 0
end_mutex_group
begin_mutex_group
bw
2
1 92
55 0
end_mutex_group
begin_mutex_group
bw
2
1 92
57 0
end_mutex_group
begin_mutex_group
bw
2
1 92
59 0
end_mutex_group
begin_mutex_group
bw
2
1 92
61 0
end_mutex_group
begin_mutex_group
bw
2
1 92
63 0
end_mutex_group
begin_mutex_group
bw
2
1 92
65 0
end_mutex_group
begin_mutex_group
bw
2
1 92
67 0
end_mutex_group
begin_mutex_group
bw
2
1 92
69 0
end_mutex_group
begin_mutex_group
bw
2
1 92
71 0
end_mutex_group
begin_mutex_group
bw
2
1 92
73 0
end_mutex_group
begin_mutex_group
bw
2
1 92
75 0
end_mutex_group
begin_mutex_group
bw
2
1 92
77 0
end_mutex_group
begin_mutex_group
bw
2
1 92
79 0
end_mutex_group
begin_mutex_group
bw
2
1 92
81 0
end_mutex_group
begin_mutex_group
bw
2
1 92
83 0
end_mutex_group
begin_mutex_group
bw
2
1 92
85 0
end_mutex_group
begin_mutex_group
bw
2
1 92
87 0
end_mutex_group
begin_mutex_group
bw
2
1 92
89 0
end_mutex_group
begin_mutex_group
bw
2
1 92
91 0
end_mutex_group
begin_mutex_group
bw
2
1 92
93 0
end_mutex_group
begin_mutex_group
bw
2
1 92
95 0
end_mutex_group
begin_mutex_group
bw
2
1 92
97 0
end_mutex_group
begin_mutex_group
bw
2
1 92
99 0
end_mutex_group
begin_mutex_group
bw
2
1 92
101 0
end_mutex_group
begin_mutex_group
bw
2
1 92
103 0
end_mutex_group
begin_mutex_group
bw
2
1 92
105 0
end_mutex_group
begin_mutex_group
bw
2
1 92
107 0
end_mutex_group
begin_mutex_group
bw
2
1 92
109 0
end_mutex_group
begin_mutex_group
bw
2
1 92
111 0
end_mutex_group
begin_mutex_group
bw
2
1 92
113 0
end_mutex_group
begin_mutex_group
bw
2
1 92
115 0
end_mutex_group
begin_mutex_group
bw
2
1 92
117 0
end_mutex_group
begin_mutex_group
bw
2
1 92
119 0
end_mutex_group
begin_mutex_group
bw
2
1 92
121 0
end_mutex_group
begin_mutex_group
bw
2
1 92
123 0
end_mutex_group
begin_mutex_group
bw
2
1 92
125 0
end_mutex_group
begin_mutex_group
bw
2
1 92
127 0
end_mutex_group
begin_mutex_group
bw
2
1 92
129 0
end_mutex_group
begin_mutex_group
bw
2
1 92
131 0
end_mutex_group
begin_mutex_group
bw
2
1 92
133 0
end_mutex_group
begin_mutex_group
bw
2
1 92
135 0
end_mutex_group
begin_mutex_group
bw
2
1 92
137 0
end_mutex_group
begin_mutex_group
bw
2
1 92
139 0
end_mutex_group
begin_mutex_group
bw
2
1 92
141 0
end_mutex_group
begin_mutex_group
bw
2
1 92
143 0
end_mutex_group
begin_mutex_group
bw
2
1 92
145 0
end_mutex_group
begin_mutex_group
bw
2
1 92
147 0
end_mutex_group
begin_mutex_group
bw
2
1 92
149 0
end_mutex_group
begin_mutex_group
bw
2
1 92
151 0
end_mutex_group
begin_mutex_group
bw
2
1 92
153 0
end_mutex_group
begin_mutex_group
bw
2
1 92
155 0
end_mutex_group
begin_mutex_group
bw
2
1 92
157 0
end_mutex_group
begin_mutex_group
bw
2
1 92
159 0
end_mutex_group
begin_mutex_group
bw
2
1 92
161 0
end_mutex_group
begin_mutex_group
bw
2
1 92
163 0
end_mutex_group
begin_mutex_group
bw
2
1 92
165 0
end_mutex_group
begin_mutex_group
bw
2
1 92
167 0
end_mutex_group
begin_mutex_group
bw
2
1 92
169 0
end_mutex_group
begin_mutex_group
bw
2
1 92
171 0
end_mutex_group
begin_mutex_group
bw
2
1 92
173 0
end_mutex_group
begin_mutex_group
bw
2
1 92
175 0
end_mutex_group
begin_mutex_group
bw
2
1 92
177 0
end_mutex_group
begin_mutex_group
bw
2
1 92
179 0
end_mutex_group
begin_mutex_group
bw
2
1 92
181 0
end_mutex_group
begin_mutex_group
bw
2
1 92
183 0
end_mutex_group
begin_mutex_group
bw
2
1 92
185 0
end_mutex_group
begin_mutex_group
bw
2
1 92
187 0
end_mutex_group
begin_mutex_group
bw
2
1 92
189 0
end_mutex_group
begin_mutex_group
bw
2
1 92
191 0
end_mutex_group
begin_mutex_group
bw
2
1 92
193 0
end_mutex_group
begin_mutex_group
bw
2
1 92
195 0
end_mutex_group
begin_mutex_group
bw
2
1 92
197 0
end_mutex_group
begin_mutex_group
bw
2
1 92
199 0
end_mutex_group
begin_mutex_group
bw
2
1 92
201 0
end_mutex_group
begin_mutex_group
bw
2
1 92
203 0
end_mutex_group
begin_mutex_group
bw
2
1 92
205 0
end_mutex_group
begin_mutex_group
bw
2
1 92
207 0
end_mutex_group
begin_mutex_group
bw
2
1 92
209 0
end_mutex_group
begin_mutex_group
bw
2
1 92
211 0
end_mutex_group
begin_mutex_group
bw
2
1 92
213 0
end_mutex_group
begin_mutex_group
bw
2
1 92
215 0
end_mutex_group
begin_mutex_group
bw
2
1 92
217 0
end_mutex_group
begin_mutex_group
bw
2
1 92
219 0
end_mutex_group
begin_mutex_group
bw
2
1 92
221 0
end_mutex_group
begin_mutex_group
bw
2
1 92
223 0
end_mutex_group
begin_mutex_group
bw
2
1 92
225 0
end_mutex_group
begin_mutex_group
bw
2
1 92
227 0
end_mutex_group
begin_mutex_group
bw
2
1 92
229 0
end_mutex_group
begin_mutex_group
bw
2
1 92
231 0
end_mutex_group
begin_mutex_group
bw
2
1 92
233 0
end_mutex_group
begin_mutex_group
bw
2
1 92
235 0
end_mutex_group
begin_mutex_group
bw
2
1 92
237 0
end_mutex_group
begin_mutex_group
bw
2
1 92
239 0
end_mutex_group
begin_mutex_group
bw
2
1 92
241 0
end_mutex_group
begin_mutex_group
bw
2
1 92
243 0
end_mutex_group
begin_mutex_group
bw
2
1 92
245 0
end_mutex_group
begin_mutex_group
bw
2
1 92
247 0
end_mutex_group
begin_mutex_group
bw
2
1 92
249 0
end_mutex_group
begin_mutex_group
bw
2
1 92
251 0
end_mutex_group
begin_mutex_group
bw
2
1 92
253 0
end_mutex_group
begin_mutex_group
bw
2
1 92
255 0
end_mutex_group
begin_mutex_group
bw
2
1 92
257 0
end_mutex_group
begin_mutex_group
bw
2
1 92
259 0
end_mutex_group
begin_mutex_group
bw
2
1 93
3 0
end_mutex_group
begin_mutex_group
bw
2
1 93
5 0
end_mutex_group
begin_mutex_group
bw
2
1 93
7 0
end_mutex_group
begin_mutex_group
bw
2
1 93
9 0
end_mutex_group
begin_mutex_group
bw
2
1 93
11 0
end_mutex_group
begin_mutex_group
bw
2
1 93
13 0
end_mutex_group
begin_mutex_group
bw
2
1 93
15 0
end_mutex_group
begin_mutex_group
bw
2
1 93
17 0
end_mutex_group
begin_mutex_group
bw
2
1 93
19 0
end_mutex_group
begin_mutex_group
bw
2
1 93
21 0
end_mutex_group
begin_mutex_group
bw
2
1 93
23 0
end_mutex_group
begin_mutex_group
bw
2
1 93
25 0
end_mutex_group
begin_mutex_group
bw
2
1 93
27 0
end_mutex_group
begin_mutex_group
bw
2
1 93
29 0
end_mutex_group
begin_mutex_group
bw
2
1 93
31 0
end_mutex_group
begin_mutex_group
bw
2
1 93
33 0
end_mutex_group
begin_mutex_group
bw
2
1 93
35 0
end_mutex_group
begin_mutex_group
bw
2
1 93
37 0
end_mutex_group
begin_mutex_group
bw
2
1 93
39 0
end_mutex_group
begin_mutex_group
bw
2
1 93
41 0
end_mutex_group
begin_mutex_group
bw
2
1 93
43 0
end_mutex_group
begin_mutex_group
bw
2
1 93
45 0
end_mutex_group
begin_mutex_group
bw
2
1 93
47 0
end_mutex_group
begin_mutex_group
bw
2
1 93
49 0
end_mutex_group
begin_mutex_group
bw
2
1 93
51 0
end_mutex_group
begin_mutex_group
bw
2
1 93
53 0
end_mutex_group
begin_mutex_group
bw
2
1 93
55 0
end_mutex_group
begin_mutex_group
bw
2
1 93
57 0
end_mutex_group
begin_mutex_group
bw
2
1 93
59 0
end_mutex_group
begin_mutex_group
bw
2
1 93
61 0
end_mutex_group
begin_mutex_group
bw
2
1 93
63 0
end_mutex_group
begin_mutex_group
bw
2
1 93
65 0
end_mutex_group
begin_mutex_group
bw
2
1 93
67 0
end_mutex_group
begin_mutex_group
bw
2
1 93
69 0
end_mutex_group
begin_mutex_group
bw
2
1 93
71 0
end_mutex_group
begin_mutex_group
bw
2
1 93
73 0
end_mutex_group
begin_mutex_group
bw
2
1 93
75 0
end_mutex_group
begin_mutex_group
bw
2
1 93
77 0
end_mutex_group
begin_mutex_group
bw
2
1 93
79 0
end_mutex_group
begin_mutex_group
bw
2
1 93
81 0
end_mutex_group
begin_mutex_group
bw
2
1 93
83 0
end_mutex_group
begin_mutex_group
bw
2
1 93
85 0
end_mutex_group
begin_mutex_group
bw
2
1 93
87 0
end_mutex_group
begin_mutex_group
bw
2
1 93
89 0
end_mutex_group
begin_mutex_group
bw
2
1 93
91 0
end_mutex_group
begin_mutex_group
bw
2
1 93
93 0
end_mutex_group
begin_mutex_group
bw
2
1 93
95 0
end_mutex_group
begin_mutex_group
bw
2
1 93
97 0
end_mutex_group
begin_mutex_group
bw
2
1 93
99 0
end_mutex_group
begin_mutex_group
bw
2
1 93
101 0
end_mutex_group
begin_mutex_group
bw
2
1 93
103 0
end_mutex_group
begin_mutex_group
bw
2
1 93
105 0
end_mutex_group
begin_mutex_group
bw
2
1 93
107 0
end_mutex_group
begin_mutex_group
bw
2
1 93
109 0
end_mutex_group
begin_mutex_group
bw
2
1 93
111 0
end_mutex_group
begin_mutex_group
bw
2
1 93
113 0
end_mutex_group
begin_mutex_group
bw
2
1 93
115 0
end_mutex_group
begin_mutex_group
bw
2
1 93
117 0
end_mutex_group
begin_mutex_group
bw
2
1 93
119 0
end_mutex_group
begin_mutex_group
bw
2
1 93
121 0
end_mutex_group
begin_mutex_group
bw
2
1 93
123 0
end_mutex_group
begin_mutex_group
bw
2
1 93
125 0
end_mutex_group
begin_mutex_group
bw
2
1 93
127 0
end_mutex_group
begin_mutex_group
bw
2
1 93
129 0
end_mutex_group
begin_mutex_group
bw
2
1 93
131 0
end_mutex_group
begin_mutex_group
bw
2
1 93
133 0
end_mutex_group
begin_mutex_group
bw
2
1 93
135 0
end_mutex_group
begin_mutex_group
bw
2
1 93
137 0
end_mutex_group
begin_mutex_group
bw
2
1 93
139 0
end_mutex_group
begin_mutex_group
bw
2
1 93
141 0
end_mutex_group
begin_mutex_group
bw
2
1 93
143 0
end_mutex_group
begin_mutex_group
bw
2
1 93
145 0
end_mutex_group
begin_mutex_group
bw
2
1 93
147 0
end_mutex_group
begin_mutex_group
bw
2
1 93
149 0
end_mutex_group
begin_mutex_group
bw
2
1 93
151 0
end_mutex_group
begin_mutex_group
bw
2
1 93
153 0
end_mutex_group
begin_mutex_group
bw
2
1 93
155 0
end_mutex_group
begin_mutex_group
bw
2
1 93
157 0
end_mutex_group
begin_mutex_group
bw
2
1 93
159 0
end_mutex_group
begin_mutex_group
bw
2
1 93
161 0
end_mutex_group
begin_mutex_group
bw
2
1 93
163 0
end_mutex_group
begin_mutex_group
bw
2
1 93
165 0
end_mutex_group
begin_mutex_group
bw
2
1 93
167 0
end_mutex_group
begin_mutex_group
bw
2
1 93
169 0
end_mutex_group
begin_mutex_group
bw
2
1 93
171 0
end_mutex_group
begin_mutex_group
bw
2
1 93
173 0
end_mutex_group
begin_mutex_group
bw
2
1 93
175 0
end_mutex_group
begin_mutex_group
bw
2
1 93
177 0
end_mutex_group
begin_mutex_group
bw
2
1 93
179 0
end_mutex_group
begin_mutex_group
bw
2
1 93
181 0
end_mutex_group
begin_mutex_group
bw
2
1 93
183 0
end_mutex_group
begin_mutex_group
bw
2
1 93
185 0
end_mutex_group
begin_mutex_group
bw
2
1 93
187 0
end_mutex_group
begin_mutex_group
bw
2
1 93
189 0
end_mutex_group
begin_mutex_group
bw
2
1 93
191 0
end_mutex_group
begin_mutex_group
bw
2
1 93
193 0
end_mutex_group
begin_mutex_group
bw
2
1 93
195 0
end_mutex_group
begin_mutex_group
bw
2
1 93
197 0
end_mutex_group
begin_mutex_group
bw
2
1 93
199 0
end_mutex_group
begin_mutex_group
bw
2
1 93
201 0
end_mutex_group
begin_mutex_group
bw
2
1 93
203 0
end_mutex_group
begin_mutex_group
bw
2
1 93
205 0
end_mutex_group
begin_mutex_group
bw
2
1 93
207 0
end_mutex_group
begin_mutex_group
bw
2
1 93
209 0
end_mutex_group
begin_mutex_group
bw
2
1 93
211 0
end_mutex_group
begin_mutex_group
bw
2
1 93
213 0
end_mutex_group
begin_mutex_group
bw
2
1 93
215 0
end_mutex_group
begin_mutex_group
bw
2
1 93
217 0
end_mutex_group
begin_mutex_group
bw
2
1 93
219 0
end_mutex_group
begin_mutex_group
bw
2
1 93
221 0
end_mutex_group
begin_mutex_group
bw
2
1 93
223 0
end_mutex_group
begin_mutex_group
bw
2
1 93
225 0
end_mutex_group
begin_mutex_group
bw
2
1 93
227 0
end_mutex_group
begin_mutex_group
bw
2
1 93
229 0
end_mutex_group
begin_mutex_group
bw
2
1 93
231 0
end_mutex_group
begin_mutex_group
bw
2
1 93
233 0
end_mutex_group
begin_mutex_group
bw
2
1 93
235 0
end_mutex_group
begin_mutex_group
bw
2
1 93
237 0
end_mutex_group
begin_mutex_group
bw
2
1 93
239 0
end_mutex_group
begin_mutex_group
bw
2
1 93
241 0
end_mutex_group
begin_mutex_group
bw
2
1 93
243 0
end_mutex_group
begin_mutex_group
bw
2
1 93
245 0
end_mutex_group
begin_mutex_group
bw
2
1 93
247 0
end_mutex_group
begin_mutex_group
bw
2
1 93
249 0
end_mutex_group
begin_mutex_group
bw
2
1 93
251 0
end_mutex_group
begin_mutex_group
bw
2
1 93
253 0
end_mutex_group
begin_mutex_group
bw
2
1 93
255 0
end_mutex_group
begin_mutex_group
bw
2
1 93
257 0
end_mutex_group
begin_mutex_group
bw
2
1 93
259 0
end_mutex_group
begin_mutex_group
bw
2
1 94
3 0
end_mutex_group
begin_mutex_group
bw
2
1 94
5 0
end_mutex_group
begin_mutex_group
bw
2
1 94
7 0
end_mutex_group
begin_mutex_group
bw
2
1 94
9 0
end_mutex_group
begin_mutex_group
bw
2
1 94
11 0
end_mutex_group
begin_mutex_group
bw
2
1 94
13 0
end_mutex_group
begin_mutex_group
bw
2
1 94
15 0
end_mutex_group
begin_mutex_group
bw
2
1 94
17 0
end_mutex_group
begin_mutex_group
bw
2
1 94
19 0
end_mutex_group
begin_mutex_group
bw
2
1 94
21 0
end_mutex_group
begin_mutex_group
bw
2
1 94
23 0
end_mutex_group
begin_mutex_group
bw
2
1 94
25 0
end_mutex_group
begin_mutex_group
bw
2
1 94
27 0
end_mutex_group
begin_mutex_group
bw
2
1 94
29 0
end_mutex_group
begin_mutex_group
bw
2
1 94
31 0
end_mutex_group
begin_mutex_group
bw
2
1 94
33 0
end_mutex_group
begin_mutex_group
bw
2
1 94
35 0
end_mutex_group
begin_mutex_group
bw
2
1 94
37 0
end_mutex_group
begin_mutex_group
bw
2
1 94
39 0
end_mutex_group
begin_mutex_group
bw
2
1 94
41 0
end_mutex_group
begin_mutex_group
bw
2
1 94
43 0
end_mutex_group
begin_mutex_group
bw
2
1 94
45 0
end_mutex_group
begin_mutex_group
bw
2
1 94
47 0
end_mutex_group
begin_mutex_group
bw
2
1 94
49 0
end_mutex_group
begin_mutex_group
bw
2
1 94
51 0
end_mutex_group
begin_mutex_group
bw
2
1 94
53 0
end_mutex_group
begin_mutex_group
bw
2
1 94
55 0
end_mutex_group
begin_mutex_group
bw
2
1 94
57 0
end_mutex_group
begin_mutex_group
bw
2
1 94
59 0
end_mutex_group
begin_mutex_group
bw
2
1 94
61 0
end_mutex_group
begin_mutex_group
bw
2
1 94
63 0
end_mutex_group
begin_mutex_group
bw
2
1 94
65 0
end_mutex_group
begin_mutex_group
bw
2
1 94
67 0
end_mutex_group
begin_mutex_group
bw
2
1 94
69 0
end_mutex_group
begin_mutex_group
bw
2
1 94
71 0
end_mutex_group
begin_mutex_group
bw
2
1 94
73 0
end_mutex_group
begin_mutex_group
bw
2
1 94
75 0
end_mutex_group
begin_mutex_group
bw
2
1 94
77 0
end_mutex_group
begin_mutex_group
bw
2
1 94
79 0
end_mutex_group
begin_mutex_group
bw
2
1 94
81 0
end_mutex_group
begin_mutex_group
bw
2
1 94
83 0
end_mutex_group
begin_mutex_group
bw
2
1 94
85 0
end_mutex_group
begin_mutex_group
bw
2
1 94
87 0
end_mutex_group
begin_mutex_group
bw
2
1 94
89 0
end_mutex_group
begin_mutex_group
bw
2
1 94
91 0
end_mutex_group
begin_mutex_group
bw
2
1 94
93 0
end_mutex_group
begin_mutex_group
bw
2
1 94
95 0
end_mutex_group
begin_mutex_group
bw
2
1 94
97 0
end_mutex_group
begin_mutex_group
bw
2
1 94
99 0
end_mutex_group
begin_mutex_group
bw
2
1 94
101 0
end_mutex_group
begin_mutex_group
bw
2
1 94
103 0
end_mutex_group
begin_mutex_group
bw
2
1 94
105 0
end_mutex_group
begin_mutex_group
bw
2
1 94
107 0
end_mutex_group
begin_mutex_group
bw
2
1 94
109 0
end_mutex_group
begin_mutex_group
bw
2
1 94
111 0
end_mutex_group
begin_mutex_group
bw
2
1 94
113 0
end_mutex_group
begin_mutex_group
bw
2
1 94
115 0
end_mutex_group
begin_mutex_group
bw
2
1 94
117 0
end_mutex_group
begin_mutex_group
bw
2
1 94
119 0
end_mutex_group
begin_mutex_group
bw
2
1 94
121 0
end_mutex_group
begin_mutex_group
bw
2
1 94
123 0
end_mutex_group
begin_mutex_group
bw
2
1 94
125 0
end_mutex_group
begin_mutex_group
bw
2
1 94
127 0
end_mutex_group
begin_mutex_group
bw
2
1 94
129 0
end_mutex_group
begin_mutex_group
bw
2
1 94
131 0
end_mutex_group
begin_mutex_group
bw
2
1 94
133 0
end_mutex_group
begin_mutex_group
bw
2
1 94
135 0
end_mutex_group
begin_mutex_group
bw
2
1 94
137 0
end_mutex_group
begin_mutex_group
bw
2
1 94
139 0
end_mutex_group
begin_mutex_group
bw
2
1 94
141 0
end_mutex_group
begin_mutex_group
bw
2
1 94
143 0
end_mutex_group
begin_mutex_group
bw
2
1 94
145 0
end_mutex_group
begin_mutex_group
bw
2
1 94
147 0
end_mutex_group
begin_mutex_group
bw
2
1 94
149 0
end_mutex_group
begin_mutex_group
bw
2
1 94
151 0
end_mutex_group
begin_mutex_group
bw
2
1 94
153 0
end_mutex_group
begin_mutex_group
bw
2
1 94
155 0
end_mutex_group
begin_mutex_group
bw
2
1 94
157 0
end_mutex_group
begin_mutex_group
bw
2
1 94
159 0
end_mutex_group
begin_mutex_group
bw
2
1 94
161 0
end_mutex_group
begin_mutex_group
bw
2
1 94
163 0
end_mutex_group
begin_mutex_group
bw
2
1 94
165 0
end_mutex_group
begin_mutex_group
bw
2
1 94
167 0
end_mutex_group
begin_mutex_group
bw
2
1 94
169 0
end_mutex_group
begin_mutex_group
bw
2
1 94
171 0
end_mutex_group
begin_mutex_group
bw
2
1 94
173 0
end_mutex_group
begin_mutex_group
bw
2
1 94
175 0
end_mutex_group
begin_mutex_group
bw
2
1 94
177 0
end_mutex_group
begin_mutex_group
bw
2
1 94
179 0
end_mutex_group
begin_mutex_group
bw
2
1 94
181 0
end_mutex_group
begin_mutex_group
bw
2
1 94
183 0
end_mutex_group
begin_mutex_group
bw
2
1 94
185 0
end_mutex_group
begin_mutex_group
bw
2
1 94
187 0
end_mutex_group
begin_mutex_group
bw
2
1 94
189 0
end_mutex_group
begin_mutex_group
bw
2
1 94
191 0
end_mutex_group
begin_mutex_group
bw
2
1 94
193 0
end_mutex_group
begin_mutex_group
bw
2
1 94
195 0
end_mutex_group
begin_mutex_group
bw
2
1 94
197 0
end_mutex_group
begin_mutex_group
bw
2
1 94
199 0
end_mutex_group
begin_mutex_group
bw
2
1 94
201 0
end_mutex_group
begin_mutex_group
bw
2
1 94
203 0
end_mutex_group
begin_mutex_group
bw
2
1 94
205 0
end_mutex_group
begin_mutex_group
bw
2
1 94
207 0
end_mutex_group
begin_mutex_group
bw
2
1 94
209 0
end_mutex_group
begin_mutex_group
bw
2
1 94
211 0
end_mutex_group
begin_mutex_group
bw
2
1 94
213 0
end_mutex_group
begin_mutex_group
bw
2
1 94
215 0
end_mutex_group
begin_mutex_group
bw
2
1 94
217 0
end_mutex_group
begin_mutex_group
bw
2
1 94
219 0
end_mutex_group
begin_mutex_group
bw
2
1 94
221 0
end_mutex_group
begin_mutex_group
bw
2
1 94
223 0
end_mutex_group
begin_mutex_group
bw
2
1 94
225 0
end_mutex_group
begin_mutex_group
bw
2
1 94
227 0
end_mutex_group
begin_mutex_group
bw
2
1 94
229 0
end_mutex_group
begin_mutex_group
bw
2
1 94
231 0
end_mutex_group
begin_mutex_group
bw
2
1 94
233 0
end_mutex_group
begin_mutex_group
bw
2
1 94
235 0
end_mutex_group
begin_mutex_group
bw
2
1 94
237 0
end_mutex_group
begin_mutex_group
bw
2
1 94
239 0
end_mutex_group
begin_mutex_group
bw
2
1 94
241 0
end_mutex_group
begin_mutex_group
bw
2
1 94
243 0
end_mutex_group
begin_mutex_group
bw
2
1 94
245 0
end_mutex_group
begin_mutex_group
bw
2
1 94
247 0
end_mutex_group
begin_mutex_group
bw
2
1 94
249 0
end_mutex_group
begin_mutex_group
bw
2
1 94
251 0
end_mutex_group
begin_mutex_group
bw
2
1 94
253 0
end_mutex_group
begin_mutex_group
bw
2
1 94
255 0
end_mutex_group
begin_mutex_group
bw
2
1 94
257 0
end_mutex_group
begin_mutex_group
bw
2
1 94
259 0
end_mutex_group
begin_mutex_group
bw
2
1 95
3 0
end_mutex_group
begin_mutex_group
bw
2
1 95
5 0
end_mutex_group
begin_mutex_group
bw
2
1 95
7 0
end_mutex_group
begin_mutex_group
bw
2
1 95
9 0
end_mutex_group
begin_mutex_group
bw
2
1 95
11 0
end_mutex_group
begin_mutex_group
bw
2
1 95
13 0
end_mutex_group
begin_mutex_group
bw
2
1 95
15 0
end_mutex_group
begin_mutex_group
bw
2
1 95
17 0
end_mutex_group
begin_mutex_group
bw
2
1 95
19 0
end_mutex_group
begin_mutex_group
bw
2
1 95
21 0
end_mutex_group
begin_mutex_group
bw
2
1 95
23 0
end_mutex_group
begin_mutex_group
bw
2
1 95
25 0
end_mutex_group
begin_mutex_group
bw
2
1 95
27 0
end_mutex_group
begin_mutex_group
bw
2
1 95
29 0
end_mutex_group
begin_mutex_group
bw
2
1 95
31 0
end_mutex_group
begin_mutex_group
bw
2
1 95
33 0
end_mutex_group
begin_mutex_group
bw
2
1 95
35 0
end_mutex_group
begin_mutex_group
bw
2
1 95
37 0
end_mutex_group
begin_mutex_group
bw
2
1 95
39 0
end_mutex_group
begin_mutex_group
bw
2
1 95
41 0
end_mutex_group
begin_mutex_group
bw
2
1 95
43 0
end_mutex_group
begin_mutex_group
bw
2
1 95
45 0
end_mutex_group
begin_mutex_group
bw
2
1 95
47 0
end_mutex_group
begin_mutex_group
bw
2
1 95
49 0
end_mutex_group
begin_mutex_group
bw
2
1 95
51 0
end_mutex_group
begin_mutex_group
bw
2
1 95
53 0
end_mutex_group
begin_mutex_group
bw
2
1 95
55 0
end_mutex_group
begin_mutex_group
bw
2
1 95
57 0
end_mutex_group
begin_mutex_group
bw
2
1 95
59 0
end_mutex_group
begin_mutex_group
bw
2
1 95
61 0
end_mutex_group
begin_mutex_group
bw
2
1 95
63 0
end_mutex_group
begin_mutex_group
bw
2
1 95
65 0
end_mutex_group
begin_mutex_group
bw
2
1 95
67 0
end_mutex_group
begin_mutex_group
bw
2
1 95
69 0
end_mutex_group
begin_mutex_group
bw
2
1 95
71 0
end_mutex_group
begin_mutex_group
bw
2
1 95
73 0
end_mutex_group
begin_mutex_group
bw
2
1 95
75 0
end_mutex_group
begin_mutex_group
bw
2
1 95
77 0
end_mutex_group
begin_mutex_group
bw
2
1 95
79 0
end_mutex_group
begin_mutex_group
bw
2
1 95
81 0
end_mutex_group
begin_mutex_group
bw
2
1 95
83 0
end_mutex_group
begin_mutex_group
bw
2
1 95
85 0
end_mutex_group
begin_mutex_group
bw
2
1 95
87 0
end_mutex_group
begin_mutex_group
bw
2
1 95
89 0
end_mutex_group
begin_mutex_group
bw
2
1 95
91 0
end_mutex_group
begin_mutex_group
bw
2
1 95
93 0
end_mutex_group
begin_mutex_group
bw
2
1 95
95 0
end_mutex_group
begin_mutex_group
bw
2
1 95
97 0
end_mutex_group
begin_mutex_group
bw
2
1 95
99 0
end_mutex_group
begin_mutex_group
bw
2
1 95
101 0
end_mutex_group
begin_mutex_group
bw
2
1 95
103 0
end_mutex_group
begin_mutex_group
bw
2
1 95
105 0
end_mutex_group
begin_mutex_group
bw
2
1 95
107 0
end_mutex_group
begin_mutex_group
bw
2
1 95
109 0
end_mutex_group
begin_mutex_group
bw
2
1 95
111 0
end_mutex_group
begin_mutex_group
bw
2
1 95
113 0
end_mutex_group
begin_mutex_group
bw
2
1 95
115 0
end_mutex_group
begin_mutex_group
bw
2
1 95
117 0
end_mutex_group
begin_mutex_group
bw
2
1 95
119 0
end_mutex_group
begin_mutex_group
bw
2
1 95
121 0
end_mutex_group
begin_mutex_group
bw
2
1 95
123 0
end_mutex_group
begin_mutex_group
bw
2
1 95
125 0
end_mutex_group
begin_mutex_group
bw
2
1 95
127 0
end_mutex_group
begin_mutex_group
bw
2
1 95
129 0
end_mutex_group
begin_mutex_group
bw
2
1 95
131 0
end_mutex_group
begin_mutex_group
bw
2
1 95
133 0
end_mutex_group
begin_mutex_group
bw
2
1 95
135 0
end_mutex_group
begin_mutex_group
bw
2
1 95
137 0
end_mutex_group
begin_mutex_group
bw
2
1 95
139 0
end_mutex_group
begin_mutex_group
bw
2
1 95
141 0
end_mutex_group
begin_mutex_group
bw
2
1 95
143 0
end_mutex_group
begin_mutex_group
bw
2
1 95
145 0
end_mutex_group
begin_mutex_group
bw
2
1 95
147 0
end_mutex_group
begin_mutex_group
bw
2
1 95
149 0
end_mutex_group
begin_mutex_group
bw
2
1 95
151 0
end_mutex_group
begin_mutex_group
bw
2
1 95
153 0
end_mutex_group
begin_mutex_group
bw
2
1 95
155 0
end_mutex_group
begin_mutex_group
bw
2
1 95
157 0
end_mutex_group
begin_mutex_group
bw
2
1 95
159 0
end_mutex_group
begin_mutex_group
bw
2
1 95
161 0
end_mutex_group
begin_mutex_group
bw
2
1 95
163 0
end_mutex_group
begin_mutex_group
bw
2
1 95
165 0
end_mutex_group
begin_mutex_group
bw
2
1 95
167 0
end_mutex_group
begin_mutex_group
bw
2
1 95
169 0
end_mutex_group
begin_mutex_group
bw
2
1 95
171 0
end_mutex_group
begin_mutex_group
bw
2
1 95
173 0
end_mutex_group
begin_mutex_group
bw
2
1 95
175 0
end_mutex_group
begin_mutex_group
bw
2
1 95
177 0
end_mutex_group
begin_mutex_group
bw
2
1 95
179 0
end_mutex_group
begin_mutex_group
bw
2
1 95
181 0
end_mutex_group
begin_mutex_group
bw
2
1 95
183 0
end_mutex_group
begin_mutex_group
bw
2
1 95
185 0
end_mutex_group
begin_mutex_group
bw
2
1 95
187 0
end_mutex_group
begin_mutex_group
bw
2
1 95
189 0
end_mutex_group
begin_mutex_group
bw
2
1 95
191 0
end_mutex_group
begin_mutex_group
bw
2
1 95
193 0
end_mutex_group
begin_mutex_group
bw
2
1 95
195 0
end_mutex_group
begin_mutex_group
bw
2
1 95
197 0
end_mutex_group
begin_mutex_group
bw
2
1 95
199 0
end_mutex_group
begin_mutex_group
bw
2
1 95
201 0
end_mutex_group
begin_mutex_group
bw
2
1 95
203 0
end_mutex_group
begin_mutex_group
bw
2
1 95
205 0
end_mutex_group
begin_mutex_group
bw
2
1 95
207 0
end_mutex_group
begin_mutex_group
bw
2
1 95
209 0
end_mutex_group
begin_mutex_group
bw
2
1 95
211 0
end_mutex_group
begin_mutex_group
bw
2
1 95
213 0
end_mutex_group
begin_mutex_group
bw
2
1 95
215 0
end_mutex_group
begin_mutex_group
bw
2
1 95
217 0
end_mutex_group
begin_mutex_group
bw
2
1 95
219 0
end_mutex_group
begin_mutex_group
bw
2
1 95
221 0
end_mutex_group
begin_mutex_group
bw
2
1 95
223 0
end_mutex_group
begin_mutex_group
bw
2
1 95
225 0
end_mutex_group
begin_mutex_group
bw
2
1 95
227 0
end_mutex_group
begin_mutex_group
bw
2
1 95
229 0
end_mutex_group
begin_mutex_group
bw
2
1 95
231 0
end_mutex_group
begin_mutex_group
bw
2
1 95
233 0
end_mutex_group
begin_mutex_group
bw
2
1 95
235 0
end_mutex_group
begin_mutex_group
bw
2
1 95
237 0
end_mutex_group
begin_mutex_group
bw
2
1 95
239 0
end_mutex_group
begin_mutex_group
bw
2
1 95
241 0
end_mutex_group
begin_mutex_group
bw
2
1 95
243 0
end_mutex_group
begin_mutex_group
bw
2
1 95
245 0
end_mutex_group
begin_mutex_group
bw
2
1 95
247 0
end_mutex_group
begin_mutex_group
bw
2
1 95
249 0
end_mutex_group
begin_mutex_group
bw
2
1 95
251 0
end_mutex_group
begin_mutex_group
bw
2
1 95
253 0
end_mutex_group
begin_mutex_group
bw
2
1 95
255 0
end_mutex_group
begin_mutex_group
bw
2
1 95
257 0
end_mutex_group
begin_mutex_group
bw
2
1 95
259 0
end_mutex_group
begin_mutex_group
bw
2
1 96
3 0
end_mutex_group
begin_mutex_group
bw
2
1 96
5 0
end_mutex_group
begin_mutex_group
bw
2
1 96
7 0
end_mutex_group
begin_mutex_group
bw
2
1 96
9 0
end_mutex_group
begin_mutex_group
bw
2
1 96
11 0
end_mutex_group
begin_mutex_group
bw
2
1 96
13 0
end_mutex_group
begin_mutex_group
bw
2
1 96
15 0
end_mutex_group
begin_mutex_group
bw
2
1 96
17 0
end_mutex_group
begin_mutex_group
bw
2
1 96
19 0
end_mutex_group
begin_mutex_group
bw
2
1 96
21 0
end_mutex_group
begin_mutex_group
bw
2
1 96
23 0
end_mutex_group
begin_mutex_group
bw
2
1 96
25 0
end_mutex_group
begin_mutex_group
bw
2
1 96
27 0
end_mutex_group
begin_mutex_group
bw
2
1 96
29 0
end_mutex_group
begin_mutex_group
bw
2
1 96
31 0
end_mutex_group
begin_mutex_group
bw
2
1 96
33 0
end_mutex_group
begin_mutex_group
bw
2
1 96
35 0
end_mutex_group
begin_mutex_group
bw
2
1 96
37 0
end_mutex_group
begin_mutex_group
bw
2
1 96
39 0
end_mutex_group
begin_mutex_group
bw
2
1 96
41 0
end_mutex_group
begin_mutex_group
bw
2
1 96
43 0
end_mutex_group
begin_mutex_group
bw
2
1 96
45 0
end_mutex_group
begin_mutex_group
bw
2
1 96
47 0
end_mutex_group
begin_mutex_group
bw
2
1 96
49 0
end_mutex_group
begin_mutex_group
bw
2
1 96
51 0
end_mutex_group
begin_mutex_group
bw
2
1 96
53 0
end_mutex_group
begin_mutex_group
bw
2
1 96
55 0
end_mutex_group
begin_mutex_group
bw
2
1 96
57 0
end_mutex_group
begin_mutex_group
bw
2
1 96
59 0
end_mutex_group
begin_mutex_group
bw
2
1 96
61 0
end_mutex_group
begin_mutex_group
bw
2
1 96
63 0
end_mutex_group
begin_mutex_group
bw
2
1 96
65 0
end_mutex_group
begin_mutex_group
bw
2
1 96
67 0
end_mutex_group
begin_mutex_group
bw
2
1 96
69 0
end_mutex_group
begin_mutex_group
bw
2
1 96
71 0
end_mutex_group
begin_mutex_group
bw
2
1 96
73 0
end_mutex_group
begin_mutex_group
bw
2
1 96
75 0
end_mutex_group
begin_mutex_group
bw
2
1 96
77 0
end_mutex_group
begin_mutex_group
bw
2
1 96
79 0
end_mutex_group
begin_mutex_group
bw
2
1 96
81 0
end_mutex_group
begin_mutex_group
bw
2
1 96
83 0
end_mutex_group
begin_mutex_group
bw
2
1 96
85 0
end_mutex_group
begin_mutex_group
bw
2
1 96
87 0
end_mutex_group
begin_mutex_group
bw
2
1 96
89 0
end_mutex_group
begin_mutex_group
bw
2
1 96
91 0
end_mutex_group
begin_mutex_group
bw
2
1 96
93 0
end_mutex_group
begin_mutex_group
bw
2
1 96
95 0
end_mutex_group
begin_mutex_group
bw
2
1 96
97 0
end_mutex_group
begin_mutex_group
bw
2
1 96
99 0
end_mutex_group
begin_mutex_group
bw
2
1 96
101 0
end_mutex_group
begin_mutex_group
bw
2
1 96
103 0
end_mutex_group
begin_mutex_group
bw
2
1 96
105 0
end_mutex_group
begin_mutex_group
bw
2
1 96
107 0
end_mutex_group
begin_mutex_group
bw
2
1 96
109 0
end_mutex_group
begin_mutex_group
bw
2
1 96
111 0
end_mutex_group
begin_mutex_group
bw
2
1 96
113 0
end_mutex_group
begin_mutex_group
bw
2
1 96
115 0
end_mutex_group
begin_mutex_group
bw
2
1 96
117 0
end_mutex_group
begin_mutex_group
bw
2
1 96
119 0
end_mutex_group
begin_mutex_group
bw
2
1 96
121 0
end_mutex_group
begin_mutex_group
bw
2
1 96
123 0
end_mutex_group
begin_mutex_group
bw
2
1 96
125 0
end_mutex_group
begin_mutex_group
bw
2
1 96
127 0
end_mutex_group
begin_mutex_group
bw
2
1 96
129 0
end_mutex_group
begin_mutex_group
bw
2
1 96
131 0
end_mutex_group
begin_mutex_group
bw
2
1 96
133 0
end_mutex_group
begin_mutex_group
bw
2
1 96
135 0
end_mutex_group
begin_mutex_group
bw
2
1 96
137 0
end_mutex_group
begin_mutex_group
bw
2
1 96
139 0
end_mutex_group
begin_mutex_group
bw
2
1 96
141 0
end_mutex_group
begin_mutex_group
bw
2
1 96
143 0
end_mutex_group
begin_mutex_group
bw
2
1 96
145 0
end_mutex_group
begin_mutex_group
bw
2
1 96
147 0
end_mutex_group
begin_mutex_group
bw
2
1 96
149 0
end_mutex_group
begin_mutex_group
bw
2
1 96
151 0
end_mutex_group
begin_mutex_group
bw
2
1 96
153 0
end_mutex_group
begin_mutex_group
bw
2
1 96
155 0
end_mutex_group
begin_mutex_group
bw
2
1 96
157 0
end_mutex_group
begin_mutex_group
bw
2
1 96
159 0
end_mutex_group
begin_mutex_group
bw
2
1 96
161 0
end_mutex_group
begin_mutex_group
bw
2
1 96
163 0
end_mutex_group
begin_mutex_group
bw
2
1 96
165 0
end_mutex_group
begin_mutex_group
bw
2
1 96
167 0
end_mutex_group
begin_mutex_group
bw
2
1 96
169 0
end_mutex_group
begin_mutex_group
bw
2
1 96
171 0
end_mutex_group
begin_mutex_group
bw
2
1 96
173 0
end_mutex_group
begin_mutex_group
bw
2
1 96
175 0
end_mutex_group
begin_mutex_group
bw
2
1 96
177 0
end_mutex_group
begin_mutex_group
bw
2
1 96
179 0
end_mutex_group
begin_mutex_group
bw
2
1 96
181 0
end_mutex_group
begin_mutex_group
bw
2
1 96
183 0
end_mutex_group
begin_mutex_group
bw
2
1 96
185 0
end_mutex_group
begin_mutex_group
bw
2
1 96
187 0
end_mutex_group
begin_mutex_group
bw
2
1 96
189 0
end_mutex_group
begin_mutex_group
bw
2
1 96
191 0
end_mutex_group
begin_mutex_group
bw
2
1 96
193 0
end_mutex_group
begin_mutex_group
bw
2
1 96
195 0
end_mutex_group
begin_mutex_group
bw
2
1 96
197 0
end_mutex_group
begin_mutex_group
bw
2
1 96
199 0
end_mutex_group
begin_mutex_group
bw
2
1 96
201 0
end_mutex_group
begin_mutex_group
bw
2
1 96
203 0
end_mutex_group
begin_mutex_group
bw
2
1 96
205 0
end_mutex_group
begin_mutex_group
bw
2
1 96
207 0
end_mutex_group
begin_mutex_group
bw
2
1 96
209 0
end_mutex_group
begin_mutex_group
bw
2
1 96
211 0
end_mutex_group
begin_mutex_group
bw
2
1 96
213 0
end_mutex_group
begin_mutex_group
bw
2
1 96
215 0
end_mutex_group
begin_mutex_group
bw
2
1 96
217 0
end_mutex_group
begin_mutex_group
bw
2
1 96
219 0
end_mutex_group
begin_mutex_group
bw
2
1 96
221 0
end_mutex_group
begin_mutex_group
bw
2
1 96
223 0
end_mutex_group
begin_mutex_group
bw
2
1 96
225 0
end_mutex_group
begin_mutex_group
bw
2
1 96
227 0
end_mutex_group
begin_mutex_group
bw
2
1 96
229 0
end_mutex_group
begin_mutex_group
bw
2
1 96
231 0
end_mutex_group
begin_mutex_group
bw
2
1 96
233 0
end_mutex_group
begin_mutex_group
bw
2
1 96
235 0
end_mutex_group
begin_mutex_group
bw
2
1 96
237 0
end_mutex_group
begin_mutex_group
bw
2
1 96
239 0
end_mutex_group
begin_mutex_group
bw
2
1 96
241 0
end_mutex_group
begin_mutex_group
bw
2
1 96
243 0
end_mutex_group
begin_mutex_group
bw
2
1 96
245 0
end_mutex_group
begin_mutex_group
bw
2
1 96
247 0
end_mutex_group
begin_mutex_group
bw
2
1 96
249 0
end_mutex_group
begin_mutex_group
bw
2
1 96
251 0
end_mutex_group
begin_mutex_group
bw
2
1 96
253 0
end_mutex_group
begin_mutex_group
bw
2
1 96
255 0
end_mutex_group
begin_mutex_group
bw
2
1 96
257 0
end_mutex_group
begin_mutex_group
bw
2
1 96
259 0
end_mutex_group
begin_mutex_group
bw
2
1 97
3 0
end_mutex_group
begin_mutex_group
bw
2
1 97
5 0
end_mutex_group
begin_mutex_group
bw
2
1 97
7 0
end_mutex_group
begin_mutex_group
bw
2
1 97
9 0
end_mutex_group
begin_mutex_group
bw
2
1 97
11 0
end_mutex_group
begin_mutex_group
bw
2
1 97
13 0
end_mutex_group
begin_mutex_group
bw
2
1 97
15 0
end_mutex_group
begin_mutex_group
bw
2
1 97
17 0
end_mutex_group
begin_mutex_group
bw
2
1 97
19 0
end_mutex_group
begin_mutex_group
bw
2
1 97
21 0
end_mutex_group
begin_mutex_group
bw
2
1 97
23 0
end_mutex_group
begin_mutex_group
bw
2
1 97
25 0
end_mutex_group
begin_mutex_group
bw
2
1 97
27 0
end_mutex_group
begin_mutex_group
bw
2
1 97
29 0
end_mutex_group
begin_mutex_group
bw
2
1 97
31 0
end_mutex_group
begin_mutex_group
bw
2
1 97
33 0
end_mutex_group
begin_mutex_group
bw
2
1 97
35 0
end_mutex_group
begin_mutex_group
bw
2
1 97
37 0
end_mutex_group
begin_mutex_group
bw
2
1 97
39 0
end_mutex_group
begin_mutex_group
bw
2
1 97
41 0
end_mutex_group
begin_mutex_group
bw
2
1 97
43 0
end_mutex_group
begin_mutex_group
bw
2
1 97
45 0
end_mutex_group
begin_mutex_group
bw
2
1 97
47 0
end_mutex_group
begin_mutex_group
bw
2
1 97
49 0
end_mutex_group
begin_mutex_group
bw
2
1 97
51 0
end_mutex_group
begin_mutex_group
bw
2
1 97
53 0
end_mutex_group
begin_mutex_group
bw
2
1 97
55 0
end_mutex_group
begin_mutex_group
bw
2
1 97
57 0
end_mutex_group
begin_mutex_group
bw
2
1 97
59 0
end_mutex_group
begin_mutex_group
bw
2
1 97
61 0
end_mutex_group
begin_mutex_group
bw
2
1 97
63 0
end_mutex_group
begin_mutex_group
bw
2
1 97
65 0
end_mutex_group
begin_mutex_group
bw
2
1 97
67 0
end_mutex_group
begin_mutex_group
bw
2
1 97
69 0
end_mutex_group
begin_mutex_group
bw
2
1 97
71 0
end_mutex_group
begin_mutex_group
bw
2
1 97
73 0
end_mutex_group
begin_mutex_group
bw
2
1 97
75 0
end_mutex_group
begin_mutex_group
bw
2
1 97
77 0
end_mutex_group
begin_mutex_group
bw
2
1 97
79 0
end_mutex_group
begin_mutex_group
bw
2
1 97
81 0
end_mutex_group
begin_mutex_group
bw
2
1 97
83 0
end_mutex_group
begin_mutex_group
bw
2
1 97
85 0
end_mutex_group
begin_mutex_group
bw
2
1 97
87 0
end_mutex_group
begin_mutex_group
bw
2
1 97
89 0
end_mutex_group
begin_mutex_group
bw
2
1 97
91 0
end_mutex_group
begin_mutex_group
bw
2
1 97
93 0
end_mutex_group
begin_mutex_group
bw
2
1 97
95 0
end_mutex_group
begin_mutex_group
bw
2
1 97
97 0
end_mutex_group
begin_mutex_group
bw
2
1 97
99 0
end_mutex_group
begin_mutex_group
bw
2
1 97
101 0
end_mutex_group
begin_mutex_group
bw
2
1 97
103 0
end_mutex_group
begin_mutex_group
bw
2
1 97
105 0
end_mutex_group
begin_mutex_group
bw
2
1 97
107 0
end_mutex_group
begin_mutex_group
bw
2
1 97
109 0
end_mutex_group
begin_mutex_group
bw
2
1 97
111 0
end_mutex_group
begin_mutex_group
bw
2
1 97
113 0
end_mutex_group
begin_mutex_group
bw
2
1 97
115 0
end_mutex_group
begin_mutex_group
bw
2
1 97
117 0
end_mutex_group
begin_mutex_group
bw
2
1 97
119 0
end_mutex_group
begin_mutex_group
bw
2
1 97
121 0
end_mutex_group
begin_mutex_group
bw
2
1 97
123 0
end_mutex_group
begin_mutex_group
bw
2
1 97
125 0
end_mutex_group
begin_mutex_group
bw
2
1 97
127 0
end_mutex_group
begin_mutex_group
bw
2
1 97
129 0
end_mutex_group
begin_mutex_group
bw
2
1 97
131 0
end_mutex_group
begin_mutex_group
bw
2
1 97
133 0
end_mutex_group
begin_mutex_group
bw
2
1 97
135 0
end_mutex_group
begin_mutex_group
bw
2
1 97
137 0
end_mutex_group
begin_mutex_group
bw
2
1 97
139 0
end_mutex_group
begin_mutex_group
bw
2
1 97
141 0
end_mutex_group
begin_mutex_group
bw
2
1 97
143 0
end_mutex_group
begin_mutex_group
bw
2
1 97
145 0
end_mutex_group
begin_mutex_group
bw
2
1 97
147 0
end_mutex_group
begin_mutex_group
bw
2
1 97
149 0
end_mutex_group
begin_mutex_group
bw
2
1 97
151 0
end_mutex_group
begin_mutex_group
bw
2
1 97
153 0
end_mutex_group
begin_mutex_group
bw
2
1 97
155 0
end_mutex_group
begin_mutex_group
bw
2
1 97
157 0
end_mutex_group
begin_mutex_group
bw
2
1 97
159 0
end_mutex_group
begin_mutex_group
bw
2
1 97
161 0
end_mutex_group
begin_mutex_group
bw
2
1 97
163 0
end_mutex_group
begin_mutex_group
bw
2
1 97
165 0
end_mutex_group
begin_mutex_group
bw
2
1 97
167 0
end_mutex_group
begin_mutex_group
bw
2
1 97
169 0
end_mutex_group
begin_mutex_group
bw
2
1 97
171 0
end_mutex_group
begin_mutex_group
bw
2
1 97
173 0
end_mutex_group
begin_mutex_group
bw
2
1 97
175 0
end_mutex_group
begin_mutex_group
bw
2
1 97
177 0
end_mutex_group
begin_mutex_group
bw
2
1 97
179 0
end_mutex_group
begin_mutex_group
bw
2
1 97
181 0
end_mutex_group
begin_mutex_group
bw
2
1 97
183 0
end_mutex_group
begin_mutex_group
bw
2
1 97
185 0
end_mutex_group
begin_mutex_group
bw
2
1 97
187 0
end_mutex_group
begin_mutex_group
bw
2
1 97
189 0
end_mutex_group
begin_mutex_group
bw
2
1 97
191 0
end_mutex_group
begin_mutex_group
bw
2
1 97
193 0
end_mutex_group
begin_mutex_group
bw
2
1 97
195 0
end_mutex_group
begin_mutex_group
bw
2
1 97
197 0
end_mutex_group
begin_mutex_group
bw
2
1 97
199 0
end_mutex_group
begin_mutex_group
bw
2
1 97
201 0
end_mutex_group
begin_mutex_group
bw
2
1 97
203 0
end_mutex_group
begin_mutex_group
bw
2
1 97
205 0
end_mutex_group
begin_mutex_group
bw
2
1 97
207 0
end_mutex_group
begin_mutex_group
bw
2
1 97
209 0
end_mutex_group
begin_mutex_group
bw
2
1 97
211 0
end_mutex_group
begin_mutex_group
bw
2
1 97
213 0
end_mutex_group
begin_mutex_group
bw
2
1 97
215 0
end_mutex_group
begin_mutex_group
bw
2
1 97
217 0
end_mutex_group
begin_mutex_group
bw
2
1 97
219 0
end_mutex_group
begin_mutex_group
bw
2
1 97
221 0
end_mutex_group
begin_mutex_group
bw
2
1 97
223 0
end_mutex_group
begin_mutex_group
bw
2
1 97
225 0
end_mutex_group
begin_mutex_group
bw
2
1 97
227 0
end_mutex_group
begin_mutex_group
bw
2
1 97
229 0
end_mutex_group
begin_mutex_group
bw
2
1 97
231 0
end_mutex_group
begin_mutex_group
bw
2
1 97
233 0
end_mutex_group
begin_mutex_group
bw
2
1 97
235 0
end_mutex_group
begin_mutex_group
bw
2
1 97
237 0
end_mutex_group
begin_mutex_group
bw
2
1 97
239 0
end_mutex_group
begin_mutex_group
bw
2
1 97
241 0
end_mutex_group
begin_mutex_group
bw
2
1 97
243 0
end_mutex_group
begin_mutex_group
bw
2
1 97
245 0
end_mutex_group
begin_mutex_group
bw
2
1 97
247 0
end_mutex_group
begin_mutex_group
bw
2
1 97
249 0
end_mutex_group
begin_mutex_group
bw
2
1 97
251 0
end_mutex_group
begin_mutex_group
bw
2
1 97
253 0
end_mutex_group
begin_mutex_group
bw
2
1 97
255 0
end_mutex_group
begin_mutex_group
bw
2
1 97
257 0
end_mutex_group
begin_mutex_group
bw
2
1 97
259 0
end_mutex_group
begin_mutex_group
bw
2
1 98
3 0
end_mutex_group
begin_mutex_group
bw
2
1 98
5 0
end_mutex_group
begin_mutex_group
bw
2
1 98
7 0
end_mutex_group
begin_mutex_group
bw
2
1 98
9 0
end_mutex_group
begin_mutex_group
bw
2
1 98
11 0
end_mutex_group
begin_mutex_group
bw
2
1 98
13 0
end_mutex_group
begin_mutex_group
bw
2
1 98
15 0
end_mutex_group
begin_mutex_group
bw
2
1 98
17 0
end_mutex_group
begin_mutex_group
bw
2
1 98
19 0
end_mutex_group
begin_mutex_group
bw
2
1 98
21 0
end_mutex_group
begin_mutex_group
bw
2
1 98
23 0
end_mutex_group
begin_mutex_group
bw
2
1 98
25 0
end_mutex_group
begin_mutex_group
bw
2
1 98
27 0
end_mutex_group
begin_mutex_group
bw
2
1 98
29 0
end_mutex_group
begin_mutex_group
bw
2
1 98
31 0
end_mutex_group
begin_mutex_group
bw
2
1 98
33 0
end_mutex_group
begin_mutex_group
bw
2
1 98
35 0
end_mutex_group
begin_mutex_group
bw
2
1 98
37 0
end_mutex_group
begin_mutex_group
bw
2
1 98
39 0
end_mutex_group
begin_mutex_group
bw
2
1 98
41 0
end_mutex_group
begin_mutex_group
bw
2
1 98
43 0
end_mutex_group
begin_mutex_group
bw
2
1 98
45 0
end_mutex_group
begin_mutex_group
bw
2
1 98
47 0
end_mutex_group
begin_mutex_group
bw
2
1 98
49 0
end_mutex_group
begin_mutex_group
bw
2
1 98
51 0
end_mutex_group
begin_mutex_group
bw
2
1 98
53 0
end_mutex_group
begin_mutex_group
bw
2
1 98
55 0
end_mutex_group
begin_mutex_group
bw
2
1 98
57 0
end_mutex_group
begin_mutex_group
bw
2
1 98
59 0
end_mutex_group
begin_mutex_group
bw
2
1 98
61 0
end_mutex_group
begin_mutex_group
bw
2
1 98
63 0
end_mutex_group
begin_mutex_group
bw
2
1 98
65 0
end_mutex_group
begin_mutex_group
bw
2
1 98
67 0
end_mutex_group
begin_mutex_group
bw
2
1 98
69 0
end_mutex_group
begin_mutex_group
bw
2
1 98
71 0
end_mutex_group
begin_mutex_group
bw
2
1 98
73 0
end_mutex_group
begin_mutex_group
bw
2
1 98
75 0
end_mutex_group
begin_mutex_group
bw
2
1 98
77 0
end_mutex_group
begin_mutex_group
bw
2
1 98
79 0
end_mutex_group
begin_mutex_group
bw
2
1 98
81 0
end_mutex_group
begin_mutex_group
bw
2
1 98
83 0
end_mutex_group
begin_mutex_group
bw
2
1 98
85 0
end_mutex_group
begin_mutex_group
bw
2
1 98
87 0
end_mutex_group
begin_mutex_group
bw
2
1 98
89 0
end_mutex_group
begin_mutex_group
bw
2
1 98
91 0
end_mutex_group
begin_mutex_group
bw
2
1 98
93 0
end_mutex_group
begin_mutex_group
bw
2
1 98
95 0
end_mutex_group
begin_mutex_group
bw
2
1 98
97 0
end_mutex_group
begin_mutex_group
bw
2
1 98
99 0
end_mutex_group
begin_mutex_group
bw
2
1 98
101 0
end_mutex_group
begin_mutex_group
bw
2
1 98
103 0
end_mutex_group
begin_mutex_group
bw
2
1 98
105 0
end_mutex_group
begin_mutex_group
bw
2
1 98
107 0
end_mutex_group
begin_mutex_group
bw
2
1 98
109 0
end_mutex_group
begin_mutex_group
bw
2
1 98
111 0
end_mutex_group
begin_mutex_group
bw
2
1 98
113 0
end_mutex_group
begin_mutex_group
bw
2
1 98
115 0
end_mutex_group
begin_mutex_group
bw
2
1 98
117 0
end_mutex_group
begin_mutex_group
bw
2
1 98
119 0
end_mutex_group
begin_mutex_group
bw
2
1 98
121 0
end_mutex_group
begin_mutex_group
bw
2
1 98
123 0
end_mutex_group
begin_mutex_group
bw
2
1 98
125 0
end_mutex_group
begin_mutex_group
bw
2
1 98
127 0
end_mutex_group
begin_mutex_group
bw
2
1 98
129 0
end_mutex_group
begin_mutex_group
bw
2
1 98
131 0
end_mutex_group
begin_mutex_group
bw
2
1 98
133 0
end_mutex_group
begin_mutex_group
bw
2
1 98
135 0
end_mutex_group
begin_mutex_group
bw
2
1 98
137 0
end_mutex_group
begin_mutex_group
bw
2
1 98
139 0
end_mutex_group
begin_mutex_group
bw
2
1 98
141 0
end_mutex_group
begin_mutex_group
bw
2
1 98
143 0
end_mutex_group
begin_mutex_group
bw
2
1 98
145 0
end_mutex_group
begin_mutex_group
bw
2
1 98
147 0
end_mutex_group
begin_mutex_group
bw
2
1 98
149 0
end_mutex_group
begin_mutex_group
bw
2
1 98
151 0
end_mutex_group
begin_mutex_group
bw
2
1 98
153 0
end_mutex_group
begin_mutex_group
bw
2
1 98
155 0
end_mutex_group
begin_mutex_group
bw
2
1 98
157 0
end_mutex_group
begin_mutex_group
bw
2
1 98
159 0
end_mutex_group
begin_mutex_group
bw
2
1 98
161 0
end_mutex_group
begin_mutex_group
bw
2
1 98
163 0
end_mutex_group
begin_mutex_group
bw
2
1 98
165 0
end_mutex_group
begin_mutex_group
bw
2
1 98
167 0
end_mutex_group
begin_mutex_group
bw
2
1 98
169 0
end_mutex_group
begin_mutex_group
bw
2
1 98
171 0
end_mutex_group
begin_mutex_group
bw
2
1 98
173 0
end_mutex_group
begin_mutex_group
bw
2
1 98
175 0
end_mutex_group
begin_mutex_group
bw
2
1 98
177 0
end_mutex_group
begin_mutex_group
bw
2
1 98
179 0
end_mutex_group
begin_mutex_group
bw
2
1 98
181 0
end_mutex_group
begin_mutex_group
bw
2
1 98
183 0
end_mutex_group
begin_mutex_group
bw
2
1 98
185 0
end_mutex_group
begin_mutex_group
bw
2
1 98
187 0
end_mutex_group
begin_mutex_group
bw
2
1 98
189 0
end_mutex_group
begin_mutex_group
bw
2
1 98
191 0
end_mutex_group
begin_mutex_group
bw
2
1 98
193 0
end_mutex_group
begin_mutex_group
bw
2
1 98
195 0
end_mutex_group
begin_mutex_group
bw
2
1 98
197 0
end_mutex_group
begin_mutex_group
bw
2
1 98
199 0
end_mutex_group
begin_mutex_group
bw
2
1 98
201 0
end_mutex_group
begin_mutex_group
bw
2
1 98
203 0
end_mutex_group
begin_mutex_group
bw
2
1 98
205 0
end_mutex_group
begin_mutex_group
bw
2
1 98
207 0
end_mutex_group
begin_mutex_group
bw
2
1 98
209 0
end_mutex_group
begin_mutex_group
bw
2
1 98
211 0
end_mutex_group
begin_mutex_group
bw
2
1 98
213 0
end_mutex_group
begin_mutex_group
bw
2
1 98
215 0
end_mutex_group
begin_mutex_group
bw
2
1 98
217 0
end_mutex_group
begin_mutex_group
bw
2
1 98
219 0
end_mutex_group
begin_mutex_group
bw
2
1 98
221 0
end_mutex_group
begin_mutex_group
bw
2
1 98
223 0
end_mutex_group
begin_mutex_group
bw
2
1 98
225 0
end_mutex_group
begin_mutex_group
bw
2
1 98
227 0
end_mutex_group
begin_mutex_group
bw
2
1 98
229 0
end_mutex_group
begin_mutex_group
bw
2
1 98
231 0
end_mutex_group
begin_mutex_group
bw
2
1 98
233 0
end_mutex_group
begin_mutex_group
bw
2
1 98
235 0
end_mutex_group
begin_mutex_group
bw
2
1 98
237 0
end_mutex_group
begin_mutex_group
bw
2
1 98
239 0
end_mutex_group
begin_mutex_group
bw
2
1 98
241 0
end_mutex_group
begin_mutex_group
bw
2
1 98
243 0
end_mutex_group
begin_mutex_group
bw
2
1 98
245 0
end_mutex_group
begin_mutex_group
bw
2
1 98
247 0
end_mutex_group
begin_mutex_group
bw
2
1 98
249 0
end_mutex_group
begin_mutex_group
bw
2
1 98
251 0
end_mutex_group
begin_mutex_group
bw
2
1 98
253 0
end_mutex_group
begin_mutex_group
bw
2
1 98
255 0
end_mutex_group
begin_mutex_group
bw
2
1 98
257 0
end_mutex_group
begin_mutex_group
bw
2
1 98
259 0
end_mutex_group
begin_mutex_group
bw
2
1 99
3 0
end_mutex_group
begin_mutex_group
bw
2
1 99
5 0
end_mutex_group
begin_mutex_group
bw
2
1 99
7 0
end_mutex_group
begin_mutex_group
bw
2
1 99
9 0
end_mutex_group
begin_mutex_group
bw
2
1 99
11 0
end_mutex_group
begin_mutex_group
bw
2
1 99
13 0
end_mutex_group
begin_mutex_group
bw
2
1 99
15 0
end_mutex_group
begin_mutex_group
bw
2
1 99
17 0
end_mutex_group
begin_mutex_group
bw
2
1 99
19 0
end_mutex_group
begin_mutex_group
bw
2
1 99
21 0
end_mutex_group
begin_mutex_group
bw
2
1 99
23 0
end_mutex_group
begin_mutex_group
bw
2
1 99
25 0
end_mutex_group
begin_mutex_group
bw
2
1 99
27 0
end_mutex_group
begin_mutex_group
bw
2
1 99
29 0
end_mutex_group
begin_mutex_group
bw
2
1 99
31 0
end_mutex_group
begin_mutex_group
bw
2
1 99
33 0
end_mutex_group
begin_mutex_group
bw
2
1 99
35 0
end_mutex_group
begin_mutex_group
bw
2
1 99
37 0
end_mutex_group
begin_mutex_group
bw
2
1 99
39 0
end_mutex_group
begin_mutex_group
bw
2
1 99
41 0
end_mutex_group
begin_mutex_group
bw
2
1 99
43 0
end_mutex_group
begin_mutex_group
bw
2
1 99
45 0
end_mutex_group
begin_mutex_group
bw
2
1 99
47 0
end_mutex_group
begin_mutex_group
bw
2
1 99
49 0
end_mutex_group
begin_mutex_group
bw
2
1 99
51 0
end_mutex_group
begin_mutex_group
bw
2
1 99
53 0
end_mutex_group
begin_mutex_group
bw
2
1 99
55 0
end_mutex_group
begin_mutex_group
bw
2
1 99
57 0
end_mutex_group
begin_mutex_group
bw
2
1 99
59 0
end_mutex_group
begin_mutex_group
bw
2
1 99
61 0
end_mutex_group
begin_mutex_group
bw
2
1 99
63 0
end_mutex_group
begin_mutex_group
bw
2
1 99
65 0
end_mutex_group
begin_mutex_group
bw
2
1 99
67 0
end_mutex_group
begin_mutex_group
bw
2
1 99
69 0
end_mutex_group
begin_mutex_group
bw
2
1 99
71 0
end_mutex_group
begin_mutex_group
bw
2
1 99
73 0
end_mutex_group
begin_mutex_group
bw
2
1 99
75 0
end_mutex_group
begin_mutex_group
bw
2
1 99
77 0
end_mutex_group
begin_mutex_group
bw
2
1 99
79 0
end_mutex_group
begin_mutex_group
bw
2
1 99
81 0
end_mutex_group
begin_mutex_group
bw
2
1 99
83 0
end_mutex_group
begin_mutex_group
bw
2
1 99
85 0
end_mutex_group
begin_mutex_group
bw
2
1 99
87 0
end_mutex_group
begin_mutex_group
bw
2
1 99
89 0
end_mutex_group
begin_mutex_group
bw
2
1 99
91 0
end_mutex_group
begin_mutex_group
bw
2
1 99
93 0
end_mutex_group
begin_mutex_group
bw
2
1 99
95 0
end_mutex_group
begin_mutex_group
bw
2
1 99
97 0
end_mutex_group
begin_mutex_group
bw
2
1 99
99 0
end_mutex_group
begin_mutex_group
bw
2
1 99
101 0
end_mutex_group
begin_mutex_group
bw
2
1 99
103 0
end_mutex_group
begin_mutex_group
bw
2
1 99
105 0
end_mutex_group
begin_mutex_group
bw
2
1 99
107 0
end_mutex_group
begin_mutex_group
bw
2
1 99
109 0
end_mutex_group
begin_mutex_group
bw
2
1 99
111 0
end_mutex_group
begin_mutex_group
bw
2
1 99
113 0
end_mutex_group
begin_mutex_group
bw
2
1 99
115 0
end_mutex_group
begin_mutex_group
bw
2
1 99
117 0
end_mutex_group
begin_mutex_group
bw
2
1 99
119 0
end_mutex_group
begin_mutex_group
bw
2
1 99
121 0
end_mutex_group
begin_mutex_group
bw
2
1 99
123 0
end_mutex_group
begin_mutex_group
bw
2
1 99
125 0
end_mutex_group
begin_mutex_group
bw
2
1 99
127 0
end_mutex_group
begin_mutex_group
bw
2
1 99
129 0
end_mutex_group
begin_mutex_group
bw
2
1 99
131 0
end_mutex_group
begin_mutex_group
bw
2
1 99
133 0
end_mutex_group
begin_mutex_group
bw
2
1 99
135 0
end_mutex_group
begin_mutex_group
bw
2
1 99
137 0
end_mutex_group
begin_mutex_group
bw
2
1 99
139 0
end_mutex_group
begin_mutex_group
bw
2
1 99
141 0
end_mutex_group
begin_mutex_group
bw
2
1 99
143 0
end_mutex_group
begin_mutex_group
bw
2
1 99
145 0
end_mutex_group
begin_mutex_group
bw
2
1 99
147 0
end_mutex_group
begin_mutex_group
bw
2
1 99
149 0
end_mutex_group
begin_mutex_group
bw
2
1 99
151 0
end_mutex_group
begin_mutex_group
bw
2
1 99
153 0
end_mutex_group
begin_mutex_group
bw
2
1 99
155 0
end_mutex_group
begin_mutex_group
bw
2
1 99
157 0
end_mutex_group
begin_mutex_group
bw
2
1 99
159 0
end_mutex_group
begin_mutex_group
bw
2
1 99
161 0
end_mutex_group
begin_mutex_group
bw
2
1 99
163 0
end_mutex_group
begin_mutex_group
bw
2
1 99
165 0
end_mutex_group
begin_mutex_group
bw
2
1 99
167 0
end_mutex_group
begin_mutex_group
bw
2
1 99
169 0
end_mutex_group
begin_mutex_group
bw
2
1 99
171 0
end_mutex_group
begin_mutex_group
bw
2
1 99
173 0
end_mutex_group
begin_mutex_group
bw
2
1 99
175 0
end_mutex_group
begin_mutex_group
bw
2
1 99
177 0
end_mutex_group
begin_mutex_group
bw
2
1 99
179 0
end_mutex_group
begin_mutex_group
bw
2
1 99
181 0
end_mutex_group
begin_mutex_group
bw
2
1 99
183 0
end_mutex_group
begin_mutex_group
bw
2
1 99
185 0
end_mutex_group
begin_mutex_group
bw
2
1 99
187 0
end_mutex_group
begin_mutex_group
bw
2
1 99
189 0
end_mutex_group
begin_mutex_group
bw
2
1 99
191 0
end_mutex_group
begin_mutex_group
bw
2
1 99
193 0
end_mutex_group
begin_mutex_group
bw
2
1 99
195 0
end_mutex_group
begin_mutex_group
bw
2
1 99
197 0
end_mutex_group
begin_mutex_group
bw
2
1 99
199 0
end_mutex_group
begin_mutex_group
bw
2
1 99
201 0
end_mutex_group
begin_mutex_group
bw
2
1 99
203 0
end_mutex_group
begin_mutex_group
bw
2
1 99
205 0
end_mutex_group
begin_mutex_group
bw
2
1 99
207 0
end_mutex_group
begin_mutex_group
bw
2
1 99
209 0
end_mutex_group
begin_mutex_group
bw
2
1 99
211 0
end_mutex_group
begin_mutex_group
bw
2
1 99
213 0
end_mutex_group
begin_mutex_group
bw
2
1 99
215 0
end_mutex_group
begin_mutex_group
bw
2
1 99
217 0
end_mutex_group
begin_mutex_group
bw
2
1 99
219 0
end_mutex_group
begin_mutex_group
bw
2
1 99
221 0
end_mutex_group
begin_mutex_group
bw
2
1 99
223 0
end_mutex_group
begin_mutex_group
bw
2
1 99
225 0
end_mutex_group
begin_mutex_group
bw
2
1 99
227 0
end_mutex_group
begin_mutex_group
bw
2
1 99
229 0
end_mutex_group
begin_mutex_group
bw
2
1 99
231 0
end_mutex_group
begin_mutex_group
bw
2
1 99
233 0
end_mutex_group
begin_mutex_group
bw
2
1 99
235 0
end_mutex_group
begin_mutex_group
bw
2
1 99
237 0
end_mutex_group
begin_mutex_group
bw
2
1 99
239 0
end_mutex_group
begin_mutex_group
bw
2
1 99
241 0
end_mutex_group
begin_mutex_group
bw
2
1 99
243 0
end_mutex_group
begin_mutex_group
bw
2
1 99
245 0
end_mutex_group
begin_mutex_group
bw
2
1 99
247 0
end_mutex_group
begin_mutex_group
bw
2
1 99
249 0
end_mutex_group
begin_mutex_group
bw
2
1 99
251 0
end_mutex_group
begin_mutex_group
bw
2
1 99
253 0
end_mutex_group
begin_mutex_group
bw
2
1 99
255 0
end_mutex_group
begin_mutex_group
bw
2
1 99
257 0
end_mutex_group
begin_mutex_group
bw
2
1 99
259 0
end_mutex_group
begin_mutex_group
bw
2
1 100
3 0
end_mutex_group
begin_mutex_group
bw
2
1 100
5 0
end_mutex_group
begin_mutex_group
bw
2
1 100
7 0
end_mutex_group
begin_mutex_group
bw
2
1 100
9 0
end_mutex_group
begin_mutex_group
bw
2
1 100
11 0
end_mutex_group
begin_mutex_group
bw
2
1 100
13 0
end_mutex_group
begin_mutex_group
bw
2
1 100
15 0
end_mutex_group
begin_mutex_group
bw
2
1 100
17 0
end_mutex_group
begin_mutex_group
bw
2
1 100
19 0
end_mutex_group
begin_mutex_group
bw
2
1 100
21 0
end_mutex_group
begin_mutex_group
bw
2
1 100
23 0
end_mutex_group
begin_mutex_group
bw
2
1 100
25 0
end_mutex_group
begin_mutex_group
bw
2
1 100
27 0
end_mutex_group
begin_mutex_group
bw
2
1 100
29 0
end_mutex_group
begin_mutex_group
bw
2
1 100
31 0
end_mutex_group
begin_mutex_group
bw
2
1 100
33 0
end_mutex_group
begin_mutex_group
bw
2
1 100
35 0
end_mutex_group
begin_mutex_group
bw
2
1 100
37 0
end_mutex_group
begin_mutex_group
bw
2
1 100
39 0
end_mutex_group
begin_mutex_group
bw
2
1 100
41 0
end_mutex_group
begin_mutex_group
bw
2
1 100
43 0
end_mutex_group
begin_mutex_group
bw
2
1 100
45 0
end_mutex_group
begin_mutex_group
bw
2
1 100
47 0
end_mutex_group
begin_mutex_group
bw
2
1 100
49 0
end_mutex_group
begin_mutex_group
bw
2
1 100
51 0
end_mutex_group
begin_mutex_group
bw
2
1 100
53 0
end_mutex_group
begin_mutex_group
bw
2
1 100
55 0
end_mutex_group
begin_mutex_group
bw
2
1 100
57 0
end_mutex_group
begin_mutex_group
bw
2
1 100
59 0
end_mutex_group
begin_mutex_group
bw
2
1 100
61 0
end_mutex_group
begin_mutex_group
bw
2
1 100
63 0
end_mutex_group
begin_mutex_group
bw
2
1 100
65 0
end_mutex_group
begin_mutex_group
bw
2
1 100
67 0
end_mutex_group
begin_mutex_group
bw
2
1 100
69 0
end_mutex_group
begin_mutex_group
bw
2
1 100
71 0
end_mutex_group
begin_mutex_group
bw
2
1 100
73 0
end_mutex_group
begin_mutex_group
bw
2
1 100
75 0
end_mutex_group
begin_mutex_group
bw
2
1 100
77 0
end_mutex_group
begin_mutex_group
bw
2
1 100
79 0
end_mutex_group
begin_mutex_group
bw
2
1 100
81 0
end_mutex_group
begin_mutex_group
bw
2
1 100
83 0
end_mutex_group
begin_mutex_group
bw
2
1 100
85 0
end_mutex_group
begin_mutex_group
bw
2
1 100
87 0
end_mutex_group
begin_mutex_group
bw
2
1 100
89 0
end_mutex_group
begin_mutex_group
bw
2
1 100
91 0
end_mutex_group
begin_mutex_group
bw
2
1 100
93 0
end_mutex_group
begin_mutex_group
bw
2
1 100
95 0
end_mutex_group
begin_mutex_group
bw
2
1 100
97 0
end_mutex_group
begin_mutex_group
bw
2
1 100
99 0
end_mutex_group
begin_mutex_group
bw
2
1 100
101 0
end_mutex_group
begin_mutex_group
bw
2
1 100
103 0
end_mutex_group
begin_mutex_group
bw
2
1 100
105 0
end_mutex_group
begin_mutex_group
bw
2
1 100
107 0
end_mutex_group
begin_mutex_group
bw
2
1 100
109 0
end_mutex_group
begin_mutex_group
bw
2
1 100
111 0
end_mutex_group
begin_mutex_group
bw
2
1 100
113 0
end_mutex_group
begin_mutex_group
bw
2
1 100
115 0
end_mutex_group
begin_mutex_group
bw
2
1 100
117 0
end_mutex_group
begin_mutex_group
bw
2
1 100
119 0
end_mutex_group
begin_mutex_group
bw
2
1 100
121 0
end_mutex_group
begin_mutex_group
bw
2
1 100
123 0
end_mutex_group
begin_mutex_group
bw
2
1 100
125 0
end_mutex_group
begin_mutex_group
bw
2
1 100
127 0
end_mutex_group
begin_mutex_group
bw
2
1 100
129 0
end_mutex_group
begin_mutex_group
bw
2
1 100
131 0
end_mutex_group
begin_mutex_group
bw
2
1 100
133 0
end_mutex_group
begin_mutex_group
bw
2
1 100
135 0
end_mutex_group
begin_mutex_group
bw
2
1 100
137 0
end_mutex_group
begin_mutex_group
bw
2
1 100
139 0
end_mutex_group
begin_mutex_group
bw
2
1 100
141 0
end_mutex_group
begin_mutex_group
bw
2
1 100
143 0
end_mutex_group
begin_mutex_group
bw
2
1 100
145 0
end_mutex_group
begin_mutex_group
bw
2
1 100
147 0
end_mutex_group
begin_mutex_group
bw
2
1 100
149 0
end_mutex_group
begin_mutex_group
bw
2
1 100
151 0
end_mutex_group
begin_mutex_group
bw
2
1 100
153 0
end_mutex_group
begin_mutex_group
bw
2
1 100
155 0
end_mutex_group
begin_mutex_group
bw
2
1 100
157 0
end_mutex_group
begin_mutex_group
bw
2
1 100
159 0
end_mutex_group
begin_mutex_group
bw
2
1 100
161 0
end_mutex_group
begin_mutex_group
bw
2
1 100
163 0
end_mutex_group
begin_mutex_group
bw
2
1 100
165 0
end_mutex_group
begin_mutex_group
bw
2
1 100
167 0
end_mutex_group
begin_mutex_group
bw
2
1 100
169 0
end_mutex_group
begin_mutex_group
bw
2
1 100
171 0
end_mutex_group
begin_mutex_group
bw
2
1 100
173 0
end_mutex_group
begin_mutex_group
bw
2
1 100
175 0
end_mutex_group
begin_mutex_group
bw
2
1 100
177 0
end_mutex_group
begin_mutex_group
bw
2
1 100
179 0
end_mutex_group
begin_mutex_group
bw
2
1 100
181 0
end_mutex_group
begin_mutex_group
bw
2
1 100
183 0
end_mutex_group
begin_mutex_group
bw
2
1 100
185 0
end_mutex_group
begin_mutex_group
bw
2
1 100
187 0
end_mutex_group
begin_mutex_group
bw
2
1 100
189 0
end_mutex_group
begin_mutex_group
bw
2
1 100
191 0
end_mutex_group
begin_mutex_group
bw
2
1 100
193 0
end_mutex_group
begin_mutex_group
bw
2
1 100
195 0
end_mutex_group
begin_mutex_group
bw
2
1 100
197 0
end_mutex_group
begin_mutex_group
bw
2
1 100
199 0
end_mutex_group
begin_mutex_group
bw
2
1 100
201 0
end_mutex_group
begin_mutex_group
bw
2
1 100
203 0
end_mutex_group
begin_mutex_group
bw
2
1 100
205 0
end_mutex_group
begin_mutex_group
bw
2
1 100
207 0
end_mutex_group
begin_mutex_group
bw
2
1 100
209 0
end_mutex_group
begin_mutex_group
bw
2
1 100
211 0
end_mutex_group
begin_mutex_group
bw
2
1 100
213 0
end_mutex_group
begin_mutex_group
bw
2
1 100
215 0
end_mutex_group
begin_mutex_group
bw
2
1 100
217 0
end_mutex_group
begin_mutex_group
bw
2
1 100
219 0
end_mutex_group
begin_mutex_group
bw
2
1 100
221 0
end_mutex_group
begin_mutex_group
bw
2
1 100
223 0
end_mutex_group
begin_mutex_group
bw
2
1 100
225 0
end_mutex_group
begin_mutex_group
bw
2
1 100
227 0
end_mutex_group
begin_mutex_group
bw
2
1 100
229 0
end_mutex_group
begin_mutex_group
bw
2
1 100
231 0
end_mutex_group
begin_mutex_group
bw
2
1 100
233 0
end_mutex_group
begin_mutex_group
bw
2
1 100
235 0
end_mutex_group
begin_mutex_group
bw
2
1 100
237 0
end_mutex_group
begin_mutex_group
bw
2
1 100
239 0
end_mutex_group
begin_mutex_group
bw
2
1 100
241 0
end_mutex_group
begin_mutex_group
bw
2
1 100
243 0
end_mutex_group
begin_mutex_group
bw
2
1 100
245 0
end_mutex_group
begin_mutex_group
bw
2
1 100
247 0
end_mutex_group
begin_mutex_group
bw
2
1 100
249 0
end_mutex_group
begin_mutex_group
bw
2
1 100
251 0
end_mutex_group
begin_mutex_group
bw
2
1 100
253 0
end_mutex_group
begin_mutex_group
bw
2
1 100
255 0
end_mutex_group
begin_mutex_group
bw
2
1 100
257 0
end_mutex_group
begin_mutex_group
bw
2
1 100
259 0
end_mutex_group
begin_mutex_group
bw
2
1 101
3 0
end_mutex_group
begin_mutex_group
bw
2
1 101
5 0
end_mutex_group
begin_mutex_group
bw
2
1 101
7 0
end_mutex_group
begin_mutex_group
bw
2
1 101
9 0
end_mutex_group
begin_mutex_group
bw
2
1 101
11 0
end_mutex_group
begin_mutex_group
bw
2
1 101
13 0
end_mutex_group
begin_mutex_group
bw
2
1 101
15 0
end_mutex_group
begin_mutex_group
bw
2
1 101
17 0
end_mutex_group
begin_mutex_group
bw
2
1 101
19 0
end_mutex_group
begin_mutex_group
bw
2
1 101
21 0
end_mutex_group
begin_mutex_group
bw
2
1 101
23 0
end_mutex_group
begin_mutex_group
bw
2
1 101
25 0
end_mutex_group
begin_mutex_group
bw
2
1 101
27 0
end_mutex_group
begin_mutex_group
bw
2
1 101
29 0
end_mutex_group
begin_mutex_group
bw
2
1 101
31 0
end_mutex_group
begin_mutex_group
bw
2
1 101
33 0
end_mutex_group
begin_mutex_group
bw
2
1 101
35 0
end_mutex_group
begin_mutex_group
bw
2
1 101
37 0
end_mutex_group
begin_mutex_group
bw
2
1 101
39 0
end_mutex_group
begin_mutex_group
bw
2
1 101
41 0
end_mutex_group
begin_mutex_group
bw
2
1 101
43 0
end_mutex_group
begin_mutex_group
bw
2
1 101
45 0
end_mutex_group
begin_mutex_group
bw
2
1 101
47 0
end_mutex_group
begin_mutex_group
bw
2
1 101
49 0
end_mutex_group
begin_mutex_group
bw
2
1 101
51 0
end_mutex_group
begin_mutex_group
bw
2
1 101
53 0
end_mutex_group
begin_mutex_group
bw
2
1 101
55 0
end_mutex_group
begin_mutex_group
bw
2
1 101
57 0
end_mutex_group
begin_mutex_group
bw
2
1 101
59 0
end_mutex_group
begin_mutex_group
bw
2
1 101
61 0
end_mutex_group
begin_mutex_group
bw
2
1 101
63 0
end_mutex_group
begin_mutex_group
bw
2
1 101
65 0
end_mutex_group
begin_mutex_group
bw
2
1 101
67 0
end_mutex_group
begin_mutex_group
bw
2
1 101
69 0
end_mutex_group
begin_mutex_group
bw
2
1 101
71 0
end_mutex_group
begin_mutex_group
bw
2
1 101
73 0
end_mutex_group
begin_mutex_group
bw
2
1 101
75 0
end_mutex_group
begin_mutex_group
bw
2
1 101
77 0
end_mutex_group
begin_mutex_group
bw
2
1 101
79 0
end_mutex_group
begin_mutex_group
bw
2
1 101
81 0
end_mutex_group
begin_mutex_group
bw
2
1 101
83 0
end_mutex_group
begin_mutex_group
bw
2
1 101
85 0
end_mutex_group
begin_mutex_group
bw
2
1 101
87 0
end_mutex_group
begin_mutex_group
bw
2
1 101
89 0
end_mutex_group
begin_mutex_group
bw
2
1 101
91 0
end_mutex_group
begin_mutex_group
bw
2
1 101
93 0
end_mutex_group
begin_mutex_group
bw
2
1 101
95 0
end_mutex_group
begin_mutex_group
bw
2
1 101
97 0
end_mutex_group
begin_mutex_group
bw
2
1 101
99 0
end_mutex_group
begin_mutex_group
bw
2
1 101
101 0
end_mutex_group
begin_mutex_group
bw
2
1 101
103 0
end_mutex_group
begin_mutex_group
bw
2
1 101
105 0
end_mutex_group
begin_mutex_group
bw
2
1 101
107 0
end_mutex_group
begin_mutex_group
bw
2
1 101
109 0
end_mutex_group
begin_mutex_group
bw
2
1 101
111 0
end_mutex_group
begin_mutex_group
bw
2
1 101
113 0
end_mutex_group
begin_mutex_group
bw
2
1 101
115 0
end_mutex_group
begin_mutex_group
bw
2
1 101
117 0
end_mutex_group
begin_mutex_group
bw
2
1 101
119 0
end_mutex_group
begin_mutex_group
bw
2
1 101
121 0
end_mutex_group
begin_mutex_group
bw
2
1 101
123 0
end_mutex_group
begin_mutex_group
bw
2
1 101
125 0
end_mutex_group
begin_mutex_group
bw
2
1 101
127 0
end_mutex_group
begin_mutex_group
bw
2
1 101
129 0
end_mutex_group
begin_mutex_group
bw
2
1 101
131 0
end_mutex_group
begin_mutex_group
bw
2
1 101
133 0
end_mutex_group
begin_mutex_group
bw
2
1 101
135 0
end_mutex_group
begin_mutex_group
bw
2
1 101
137 0
end_mutex_group
begin_mutex_group
bw
2
1 101
139 0
end_mutex_group
begin_mutex_group
bw
2
1 101
141 0
end_mutex_group
begin_mutex_group
bw
2
1 101
143 0
end_mutex_group
begin_mutex_group
bw
2
1 101
145 0
end_mutex_group
begin_mutex_group
bw
2
1 101
147 0
end_mutex_group
begin_mutex_group
bw
2
1 101
149 0
end_mutex_group
begin_mutex_group
bw
2
1 101
151 0
end_mutex_group
begin_mutex_group
bw
2
1 101
153 0
end_mutex_group
begin_mutex_group
bw
2
1 101
155 0
end_mutex_group
begin_mutex_group
bw
2
1 101
157 0
end_mutex_group
begin_mutex_group
bw
2
1 101
159 0
end_mutex_group
begin_mutex_group
bw
2
1 101
161 0
end_mutex_group
begin_mutex_group
bw
2
1 101
163 0
end_mutex_group
begin_mutex_group
bw
2
1 101
165 0
end_mutex_group
begin_mutex_group
bw
2
1 101
167 0
end_mutex_group
begin_mutex_group
bw
2
1 101
169 0
end_mutex_group
begin_mutex_group
bw
2
1 101
171 0
end_mutex_group
begin_mutex_group
bw
2
1 101
173 0
end_mutex_group
begin_mutex_group
bw
2
1 101
175 0
end_mutex_group
begin_mutex_group
bw
2
1 101
177 0
end_mutex_group
begin_mutex_group
bw
2
1 101
179 0
end_mutex_group
begin_mutex_group
bw
2
1 101
181 0
end_mutex_group
begin_mutex_group
bw
2
1 101
183 0
end_mutex_group
begin_mutex_group
bw
2
1 101
185 0
end_mutex_group
begin_mutex_group
bw
2
1 101
187 0
end_mutex_group
begin_mutex_group
bw
2
1 101
189 0
end_mutex_group
begin_mutex_group
bw
2
1 101
191 0
end_mutex_group
begin_mutex_group
bw
2
1 101
193 0
end_mutex_group
begin_mutex_group
bw
2
1 101
195 0
end_mutex_group
begin_mutex_group
bw
2
1 101
197 0
end_mutex_group
begin_mutex_group
bw
2
1 101
199 0
end_mutex_group
begin_mutex_group
bw
2
1 101
201 0
end_mutex_group
begin_mutex_group
bw
2
1 101
203 0
end_mutex_group
begin_mutex_group
bw
2
1 101
205 0
end_mutex_group
begin_mutex_group
bw
2
1 101
207 0
end_mutex_group
begin_mutex_group
bw
2
1 101
209 0
end_mutex_group
begin_mutex_group
bw
2
1 101
211 0
end_mutex_group
begin_mutex_group
bw
2
1 101
213 0
end_mutex_group
begin_mutex_group
bw
2
1 101
215 0
end_mutex_group
begin_mutex_group
bw
2
1 101
217 0
end_mutex_group
begin_mutex_group
bw
2
1 101
219 0
end_mutex_group
begin_mutex_group
bw
2
1 101
221 0
end_mutex_group
begin_mutex_group
bw
2
1 101
223 0
end_mutex_group
begin_mutex_group
bw
2
1 101
225 0
end_mutex_group
begin_mutex_group
bw
2
1 101
227 0
end_mutex_group
begin_mutex_group
bw
2
1 101
229 0
end_mutex_group
begin_mutex_group
bw
2
1 101
231 0
end_mutex_group
begin_mutex_group
bw
2
1 101
233 0
end_mutex_group
begin_mutex_group
bw
2
1 101
235 0
end_mutex_group
begin_mutex_group
bw
2
1 101
237 0
end_mutex_group
begin_mutex_group
bw
2
1 101
239 0
end_mutex_group
begin_mutex_group
bw
2
1 101
241 0
end_mutex_group
begin_mutex_group
bw
2
1 101
243 0
end_mutex_group
begin_mutex_group
bw
2
1 101
245 0
end_mutex_group
begin_mutex_group
bw
2
1 101
247 0
end_mutex_group
begin_mutex_group
bw
2
1 101
249 0
end_mutex_group
begin_mutex_group
bw
2
1 101
251 0
end_mutex_group
begin_mutex_group
bw
2
1 101
253 0
end_mutex_group
begin_mutex_group
bw
2
1 101
255 0
end_mutex_group
begin_mutex_group
bw
2
1 101
257 0
end_mutex_group
begin_mutex_group
bw
2
1 101
259 0
end_mutex_group
begin_mutex_group
bw
2
1 102
3 0
end_mutex_group
begin_mutex_group
bw
2
1 102
5 0
end_mutex_group
begin_mutex_group
bw
2
1 102
7 0
end_mutex_group
begin_mutex_group
bw
2
1 102
9 0
end_mutex_group
begin_mutex_group
bw
2
1 102
11 0
end_mutex_group
begin_mutex_group
bw
2
1 102
13 0
end_mutex_group
begin_mutex_group
bw
2
1 102
15 0
end_mutex_group
begin_mutex_group
bw
2
1 102
17 0
end_mutex_group
begin_mutex_group
bw
2
1 102
19 0
end_mutex_group
begin_mutex_group
bw
2
1 102
21 0
end_mutex_group
begin_mutex_group
bw
2
1 102
23 0
end_mutex_group
begin_mutex_group
bw
2
1 102
25 0
end_mutex_group
begin_mutex_group
bw
2
1 102
27 0
end_mutex_group
begin_mutex_group
bw
2
1 102
29 0
end_mutex_group
begin_mutex_group
bw
2
1 102
31 0
end_mutex_group
begin_mutex_group
bw
2
1 102
33 0
end_mutex_group
begin_mutex_group
bw
2
1 102
35 0
end_mutex_group
begin_mutex_group
bw
2
1 102
37 0
end_mutex_group
begin_mutex_group
bw
2
1 102
39 0
end_mutex_group
begin_mutex_group
bw
2
1 102
41 0
end_mutex_group
begin_mutex_group
bw
2
1 102
43 0
end_mutex_group
begin_mutex_group
bw
2
1 102
45 0
end_mutex_group
begin_mutex_group
bw
2
1 102
47 0
end_mutex_group
begin_mutex_group
bw
2
1 102
49 0
end_mutex_group
begin_mutex_group
bw
2
1 102
51 0
end_mutex_group
begin_mutex_group
bw
2
1 102
53 0
end_mutex_group
begin_mutex_group
bw
2
1 102
55 0
end_mutex_group
begin_mutex_group
bw
2
1 102
57 0
end_mutex_group
begin_mutex_group
bw
2
1 102
59 0
end_mutex_group
begin_mutex_group
bw
2
1 102
61 0
end_mutex_group
begin_mutex_group
bw
2
1 102
63 0
end_mutex_group
begin_mutex_group
bw
2
1 102
65 0
end_mutex_group
begin_mutex_group
bw
2
1 102
67 0
end_mutex_group
begin_mutex_group
bw
2
1 102
69 0
end_mutex_group
begin_mutex_group
bw
2
1 102
71 0
end_mutex_group
begin_mutex_group
bw
2
1 102
73 0
end_mutex_group
begin_mutex_group
bw
2
1 102
75 0
end_mutex_group
begin_mutex_group
bw
2
1 102
77 0
end_mutex_group
begin_mutex_group
bw
2
1 102
79 0
end_mutex_group
begin_mutex_group
bw
2
1 102
81 0
end_mutex_group
begin_mutex_group
bw
2
1 102
83 0
end_mutex_group
begin_mutex_group
bw
2
1 102
85 0
end_mutex_group
begin_mutex_group
bw
2
1 102
87 0
end_mutex_group
begin_mutex_group
bw
2
1 102
89 0
end_mutex_group
begin_mutex_group
bw
2
1 102
91 0
end_mutex_group
begin_mutex_group
bw
2
1 102
93 0
end_mutex_group
begin_mutex_group
bw
2
1 102
95 0
end_mutex_group
begin_mutex_group
bw
2
1 102
97 0
end_mutex_group
begin_mutex_group
bw
2
1 102
99 0
end_mutex_group
begin_mutex_group
bw
2
1 102
101 0
end_mutex_group
begin_mutex_group
bw
2
1 102
103 0
end_mutex_group
begin_mutex_group
bw
2
1 102
105 0
end_mutex_group
begin_mutex_group
bw
2
1 102
107 0
end_mutex_group
begin_mutex_group
bw
2
1 102
109 0
end_mutex_group
begin_mutex_group
bw
2
1 102
111 0
end_mutex_group
begin_mutex_group
bw
2
1 102
113 0
end_mutex_group
begin_mutex_group
bw
2
1 102
115 0
end_mutex_group
begin_mutex_group
bw
2
1 102
117 0
end_mutex_group
begin_mutex_group
bw
2
1 102
119 0
end_mutex_group
begin_mutex_group
bw
2
1 102
121 0
end_mutex_group
begin_mutex_group
bw
2
1 102
123 0
end_mutex_group
begin_mutex_group
bw
2
1 102
125 0
end_mutex_group
begin_mutex_group
bw
2
1 102
127 0
end_mutex_group
begin_mutex_group
bw
2
1 102
129 0
end_mutex_group
begin_mutex_group
bw
2
1 102
131 0
end_mutex_group
begin_mutex_group
bw
2
1 102
133 0
end_mutex_group
begin_mutex_group
bw
2
1 102
135 0
end_mutex_group
begin_mutex_group
bw
2
1 102
137 0
end_mutex_group
begin_mutex_group
bw
2
1 102
139 0
end_mutex_group
begin_mutex_group
bw
2
1 102
141 0
end_mutex_group
begin_mutex_group
bw
2
1 102
143 0
end_mutex_group
begin_mutex_group
bw
2
1 102
145 0
end_mutex_group
begin_mutex_group
bw
2
1 102
147 0
end_mutex_group
begin_mutex_group
bw
2
1 102
149 0
end_mutex_group
begin_mutex_group
bw
2
1 102
151 0
end_mutex_group
begin_mutex_group
bw
2
1 102
153 0
end_mutex_group
begin_mutex_group
bw
2
1 102
155 0
end_mutex_group
begin_mutex_group
bw
2
1 102
157 0
end_mutex_group
begin_mutex_group
bw
2
1 102
159 0
end_mutex_group
begin_mutex_group
bw
2
1 102
161 0
end_mutex_group
begin_mutex_group
bw
2
1 102
163 0
end_mutex_group
begin_mutex_group
bw
2
1 102
165 0
end_mutex_group
begin_mutex_group
bw
2
1 102
167 0
end_mutex_group
begin_mutex_group
bw
2
1 102
169 0
end_mutex_group
begin_mutex_group
bw
2
1 102
171 0
end_mutex_group
begin_mutex_group
bw
2
1 102
173 0
end_mutex_group
begin_mutex_group
bw
2
1 102
175 0
end_mutex_group
begin_mutex_group
bw
2
1 102
177 0
end_mutex_group
begin_mutex_group
bw
2
1 102
179 0
end_mutex_group
begin_mutex_group
bw
2
1 102
181 0
end_mutex_group
begin_mutex_group
bw
2
1 102
183 0
end_mutex_group
begin_mutex_group
bw
2
1 102
185 0
end_mutex_group
begin_mutex_group
bw
2
1 102
187 0
end_mutex_group
begin_mutex_group
bw
2
1 102
189 0
end_mutex_group
begin_mutex_group
bw
2
1 102
191 0
end_mutex_group
begin_mutex_group
bw
2
1 102
193 0
end_mutex_group
begin_mutex_group
bw
2
1 102
195 0
end_mutex_group
begin_mutex_group
bw
2
1 102
197 0
end_mutex_group
begin_mutex_group
bw
2
1 102
199 0
end_mutex_group
begin_mutex_group
bw
2
1 102
201 0
end_mutex_group
begin_mutex_group
bw
2
1 102
203 0
end_mutex_group
begin_mutex_group
bw
2
1 102
205 0
end_mutex_group
begin_mutex_group
bw
2
1 102
207 0
end_mutex_group
begin_mutex_group
bw
2
1 102
209 0
end_mutex_group
begin_mutex_group
bw
2
1 102
211 0
end_mutex_group
begin_mutex_group
bw
2
1 102
213 0
end_mutex_group
begin_mutex_group
bw
2
1 102
215 0
end_mutex_group
begin_mutex_group
bw
2
1 102
217 0
end_mutex_group
begin_mutex_group
bw
2
1 102
219 0
end_mutex_group
begin_mutex_group
bw
2
1 102
221 0
end_mutex_group
begin_mutex_group
bw
2
1 102
223 0
end_mutex_group
begin_mutex_group
bw
2
1 102
225 0
end_mutex_group
begin_mutex_group
bw
2
1 102
227 0
end_mutex_group
begin_mutex_group
bw
2
1 102
229 0
end_mutex_group
begin_mutex_group
bw
2
1 102
231 0
end_mutex_group
begin_mutex_group
bw
2
1 102
233 0
end_mutex_group
begin_mutex_group
bw
2
1 102
235 0
end_mutex_group
begin_mutex_group
bw
2
1 102
237 0
end_mutex_group
begin_mutex_group
bw
2
1 102
239 0
end_mutex_group
begin_mutex_group
bw
2
1 102
241 0
end_mutex_group
begin_mutex_group
bw
2
1 102
243 0
end_mutex_group
begin_mutex_group
bw
2
1 102
245 0
end_mutex_group
begin_mutex_group
bw
2
1 102
247 0
end_mutex_group
begin_mutex_group
bw
2
1 102
249 0
end_mutex_group
begin_mutex_group
bw
2
1 102
251 0
end_mutex_group
begin_mutex_group
bw
2
1 102
253 0
end_mutex_group
begin_mutex_group
bw
2
1 102
255 0
end_mutex_group
begin_mutex_group
bw
2
1 102
257 0
end_mutex_group
begin_mutex_group
bw
2
1 102
259 0
end_mutex_group
begin_mutex_group
bw
2
1 103
3 0
end_mutex_group
begin_mutex_group
bw
2
1 103
5 0
end_mutex_group
begin_mutex_group
bw
2
1 103
7 0
end_mutex_group
begin_mutex_group
bw
2
1 103
9 0
end_mutex_group
begin_mutex_group
bw
2
1 103
11 0
end_mutex_group
begin_mutex_group
bw
2
1 103
13 0
end_mutex_group
begin_mutex_group
bw
2
1 103
15 0
end_mutex_group
begin_mutex_group
bw
2
1 103
17 0
end_mutex_group
begin_mutex_group
bw
2
1 103
19 0
end_mutex_group
begin_mutex_group
bw
2
1 103
21 0
end_mutex_group
begin_mutex_group
bw
2
1 103
23 0
end_mutex_group
begin_mutex_group
bw
2
1 103
25 0
end_mutex_group
begin_mutex_group
bw
2
1 103
27 0
end_mutex_group
begin_mutex_group
bw
2
1 103
29 0
end_mutex_group
begin_mutex_group
bw
2
1 103
31 0
end_mutex_group
begin_mutex_group
bw
2
1 103
33 0
end_mutex_group
begin_mutex_group
bw
2
1 103
35 0
end_mutex_group
begin_mutex_group
bw
2
1 103
37 0
end_mutex_group
begin_mutex_group
bw
2
1 103
39 0
end_mutex_group
begin_mutex_group
bw
2
1 103
41 0
end_mutex_group
begin_mutex_group
bw
2
1 103
43 0
end_mutex_group
begin_mutex_group
bw
2
1 103
45 0
end_mutex_group
begin_mutex_group
bw
2
1 103
47 0
end_mutex_group
begin_mutex_group
bw
2
1 103
49 0
end_mutex_group
begin_mutex_group
bw
2
1 103
51 0
end_mutex_group
begin_mutex_group
bw
2
1 103
53 0
end_mutex_group
begin_mutex_group
bw
2
1 103
55 0
end_mutex_group
begin_mutex_group
bw
2
1 103
57 0
end_mutex_group
begin_mutex_group
bw
2
1 103
59 0
end_mutex_group
begin_mutex_group
bw
2
1 103
61 0
end_mutex_group
begin_mutex_group
bw
2
1 103
63 0
end_mutex_group
begin_mutex_group
bw
2
1 103
65 0
end_mutex_group
begin_mutex_group
bw
2
1 103
67 0
end_mutex_group
begin_mutex_group
bw
2
1 103
69 0
end_mutex_group
begin_mutex_group
bw
2
1 103
71 0
end_mutex_group
begin_mutex_group
bw
2
1 103
73 0
end_mutex_group
begin_mutex_group
bw
2
1 103
75 0
end_mutex_group
begin_mutex_group
bw
2
1 103
77 0
end_mutex_group
begin_mutex_group
bw
2
1 103
79 0
end_mutex_group
begin_mutex_group
bw
2
1 103
81 0
end_mutex_group
begin_mutex_group
bw
2
1 103
83 0
end_mutex_group
begin_mutex_group
bw
2
1 103
85 0
end_mutex_group
begin_mutex_group
bw
2
1 103
87 0
end_mutex_group
begin_mutex_group
bw
2
1 103
89 0
end_mutex_group
begin_mutex_group
bw
2
1 103
91 0
end_mutex_group
begin_mutex_group
bw
2
1 103
93 0
end_mutex_group
begin_mutex_group
bw
2
1 103
95 0
end_mutex_group
begin_mutex_group
bw
2
1 103
97 0
end_mutex_group
begin_mutex_group
bw
2
1 103
99 0
end_mutex_group
begin_mutex_group
bw
2
1 103
101 0
end_mutex_group
begin_mutex_group
bw
2
1 103
103 0
end_mutex_group
begin_mutex_group
bw
2
1 103
105 0
end_mutex_group
begin_mutex_group
bw
2
1 103
107 0
end_mutex_group
begin_mutex_group
bw
2
1 103
109 0
end_mutex_group
begin_mutex_group
bw
2
1 103
111 0
end_mutex_group
begin_mutex_group
bw
2
1 103
113 0
end_mutex_group
begin_mutex_group
bw
2
1 103
115 0
end_mutex_group
begin_mutex_group
bw
2
1 103
117 0
end_mutex_group
begin_mutex_group
bw
2
1 103
119 0
end_mutex_group
begin_mutex_group
bw
2
1 103
121 0
end_mutex_group
begin_mutex_group
bw
2
1 103
123 0
end_mutex_group
begin_mutex_group
bw
2
1 103
125 0
end_mutex_group
begin_mutex_group
bw
2
1 103
127 0
end_mutex_group
begin_mutex_group
bw
2
1 103
129 0
end_mutex_group
begin_mutex_group
bw
2
1 103
131 0
end_mutex_group
begin_mutex_group
bw
2
1 103
133 0
end_mutex_group
begin_mutex_group
bw
2
1 103
135 0
end_mutex_group
begin_mutex_group
bw
2
1 103
137 0
end_mutex_group
begin_mutex_group
bw
2
1 103
139 0
end_mutex_group
begin_mutex_group
bw
2
1 103
141 0
end_mutex_group
begin_mutex_group
bw
2
1 103
143 0
end_mutex_group
begin_mutex_group
bw
2
1 103
145 0
end_mutex_group
begin_mutex_group
bw
2
1 103
147 0
end_mutex_group
begin_mutex_group
bw
2
1 103
149 0
end_mutex_group
begin_mutex_group
bw
2
1 103
151 0
end_mutex_group
begin_mutex_group
bw
2
1 103
153 0
end_mutex_group
begin_mutex_group
bw
2
1 103
155 0
end_mutex_group
begin_mutex_group
bw
2
1 103
157 0
end_mutex_group
begin_mutex_group
bw
2
1 103
159 0
end_mutex_group
begin_mutex_group
bw
2
1 103
161 0
end_mutex_group
begin_mutex_group
bw
2
1 103
163 0
end_mutex_group
begin_mutex_group
bw
2
1 103
165 0
end_mutex_group
begin_mutex_group
bw
2
1 103
167 0
end_mutex_group
begin_mutex_group
bw
2
1 103
169 0
end_mutex_group
begin_mutex_group
bw
2
1 103
171 0
end_mutex_group
begin_mutex_group
bw
2
1 103
173 0
end_mutex_group
begin_mutex_group
bw
2
1 103
175 0
end_mutex_group
begin_mutex_group
bw
2
1 103
177 0
end_mutex_group
begin_mutex_group
bw
2
1 103
179 0
end_mutex_group
begin_mutex_group
bw
2
1 103
181 0
end_mutex_group
begin_mutex_group
bw
2
1 103
183 0
end_mutex_group
begin_mutex_group
bw
2
1 103
185 0
end_mutex_group
begin_mutex_group
bw
2
1 103
187 0
end_mutex_group
begin_mutex_group
bw
2
1 103
189 0
end_mutex_group
begin_mutex_group
bw
2
1 103
191 0
end_mutex_group
begin_mutex_group
bw
2
1 103
193 0
end_mutex_group
begin_mutex_group
bw
2
1 103
195 0
end_mutex_group
begin_mutex_group
bw
2
1 103
197 0
end_mutex_group
begin_mutex_group
bw
2
1 103
199 0
end_mutex_group
begin_mutex_group
bw
2
1 103
201 0
end_mutex_group
begin_mutex_group
bw
2
1 103
203 0
end_mutex_group
begin_mutex_group
bw
2
1 103
205 0
end_mutex_group
begin_mutex_group
bw
2
1 103
207 0
end_mutex_group
begin_mutex_group
bw
2
1 103
209 0
end_mutex_group
begin_mutex_group
bw
2
1 103
211 0
end_mutex_group
begin_mutex_group
bw
2
1 103
213 0
end_mutex_group
begin_mutex_group
bw
2
1 103
215 0
end_mutex_group
begin_mutex_group
bw
2
1 103
217 0
end_mutex_group
begin_mutex_group
bw
2
1 103
219 0
end_mutex_group
begin_mutex_group
bw
2
1 103
221 0
end_mutex_group
begin_mutex_group
bw
2
1 103
223 0
end_mutex_group
begin_mutex_group
bw
2
1 103
225 0
end_mutex_group
begin_mutex_group
bw
2
1 103
227 0
end_mutex_group
begin_mutex_group
bw
2
1 103
229 0
end_mutex_group
begin_mutex_group
bw
2
1 103
231 0
end_mutex_group
begin_mutex_group
bw
2
1 103
233 0
end_mutex_group
begin_mutex_group
bw
2
1 103
235 0
end_mutex_group
begin_mutex_group
bw
2
1 103
237 0
end_mutex_group
begin_mutex_group
bw
2
1 103
239 0
end_mutex_group
begin_mutex_group
bw
2
1 103
241 0
end_mutex_group
begin_mutex_group
bw
2
1 103
243 0
end_mutex_group
begin_mutex_group
bw
2
1 103
245 0
end_mutex_group
begin_mutex_group
bw
2
1 103
247 0
end_mutex_group
begin_mutex_group
bw
2
1 103
249 0
end_mutex_group
begin_mutex_group
bw
2
1 103
251 0
end_mutex_group
begin_mutex_group
bw
2
1 103
253 0
end_mutex_group
begin_mutex_group
bw
2
1 103
255 0
end_mutex_group
begin_mutex_group
bw
2
1 103
257 0
end_mutex_group
begin_mutex_group
bw
2
1 103
259 0
end_mutex_group
begin_mutex_group
bw
2
1 104
3 0
end_mutex_group
begin_mutex_group
bw
2
1 104
5 0
end_mutex_group
begin_mutex_group
bw
2
1 104
7 0
end_mutex_group
begin_mutex_group
bw
2
1 104
9 0
end_mutex_group
begin_mutex_group
bw
2
1 104
11 0
end_mutex_group
begin_mutex_group
bw
2
1 104
13 0
end_mutex_group
begin_mutex_group
bw
2
1 104
15 0
end_mutex_group
begin_mutex_group
bw
2
1 104
17 0
end_mutex_group
begin_mutex_group
bw
2
1 104
19 0
end_mutex_group
begin_mutex_group
bw
2
1 104
21 0
end_mutex_group
begin_mutex_group
bw
2
1 104
23 0
end_mutex_group
begin_mutex_group
bw
2
1 104
25 0
end_mutex_group
begin_mutex_group
bw
2
1 104
27 0
end_mutex_group
begin_mutex_group
bw
2
1 104
29 0
end_mutex_group
begin_mutex_group
bw
2
1 104
31 0
end_mutex_group
begin_mutex_group
bw
2
1 104
33 0
end_mutex_group
begin_mutex_group
bw
2
1 104
35 0
end_mutex_group
begin_mutex_group
bw
2
1 104
37 0
end_mutex_group
begin_mutex_group
bw
2
1 104
39 0
end_mutex_group
begin_mutex_group
bw
2
1 104
41 0
end_mutex_group
begin_mutex_group
bw
2
1 104
43 0
end_mutex_group
begin_mutex_group
bw
2
1 104
45 0
end_mutex_group
begin_mutex_group
bw
2
1 104
47 0
end_mutex_group
begin_mutex_group
bw
2
1 104
49 0
end_mutex_group
begin_mutex_group
bw
2
1 104
51 0
end_mutex_group
begin_mutex_group
bw
2
1 104
53 0
end_mutex_group
begin_mutex_group
bw
2
1 104
55 0
end_mutex_group
begin_mutex_group
bw
2
1 104
57 0
end_mutex_group
begin_mutex_group
bw
2
1 104
59 0
end_mutex_group
begin_mutex_group
bw
2
1 104
61 0
end_mutex_group
begin_mutex_group
bw
2
1 104
63 0
end_mutex_group
begin_mutex_group
bw
2
1 104
65 0
end_mutex_group
begin_mutex_group
bw
2
1 104
67 0
end_mutex_group
begin_mutex_group
bw
2
1 104
69 0
end_mutex_group
begin_mutex_group
bw
2
1 104
71 0
end_mutex_group
begin_mutex_group
bw
2
1 104
73 0
end_mutex_group
begin_mutex_group
bw
2
1 104
75 0
end_mutex_group
begin_mutex_group
bw
2
1 104
77 0
end_mutex_group
begin_mutex_group
bw
2
1 104
79 0
end_mutex_group
begin_mutex_group
bw
2
1 104
81 0
end_mutex_group
begin_mutex_group
bw
2
1 104
83 0
end_mutex_group
begin_mutex_group
bw
2
1 104
85 0
end_mutex_group
begin_mutex_group
bw
2
1 104
87 0
end_mutex_group
begin_mutex_group
bw
2
1 104
89 0
end_mutex_group
begin_mutex_group
bw
2
1 104
91 0
end_mutex_group
begin_mutex_group
bw
2
1 104
93 0
end_mutex_group
begin_mutex_group
bw
2
1 104
95 0
end_mutex_group
begin_mutex_group
bw
2
1 104
97 0
end_mutex_group
begin_mutex_group
bw
2
1 104
99 0
end_mutex_group
begin_mutex_group
bw
2
1 104
101 0
end_mutex_group
begin_mutex_group
bw
2
1 104
103 0
end_mutex_group
begin_mutex_group
bw
2
1 104
105 0
end_mutex_group
begin_mutex_group
bw
2
1 104
107 0
end_mutex_group
begin_mutex_group
bw
2
1 104
109 0
end_mutex_group
begin_mutex_group
bw
2
1 104
111 0
end_mutex_group
begin_mutex_group
bw
2
1 104
113 0
end_mutex_group
begin_mutex_group
bw
2
1 104
115 0
end_mutex_group
begin_mutex_group
bw
2
1 104
117 0
end_mutex_group
begin_mutex_group
bw
2
1 104
119 0
end_mutex_group
begin_mutex_group
bw
2
1 104
121 0
end_mutex_group
begin_mutex_group
bw
2
1 104
123 0
end_mutex_group
begin_mutex_group
bw
2
1 104
125 0
end_mutex_group
begin_mutex_group
bw
2
1 104
127 0
end_mutex_group
begin_mutex_group
bw
2
1 104
129 0
end_mutex_group
begin_mutex_group
bw
2
1 104
131 0
end_mutex_group
begin_mutex_group
bw
2
1 104
133 0
end_mutex_group
begin_mutex_group
bw
2
1 104
135 0
end_mutex_group
begin_mutex_group
bw
2
1 104
137 0
end_mutex_group
begin_mutex_group
bw
2
1 104
139 0
end_mutex_group
begin_mutex_group
bw
2
1 104
141 0
end_mutex_group
begin_mutex_group
bw
2
1 104
143 0
end_mutex_group
begin_mutex_group
bw
2
1 104
145 0
end_mutex_group
begin_mutex_group
bw
2
1 104
147 0
end_mutex_group
begin_mutex_group
bw
2
1 104
149 0
end_mutex_group
begin_mutex_group
bw
2
1 104
151 0
end_mutex_group
begin_mutex_group
bw
2
1 104
153 0
end_mutex_group
begin_mutex_group
bw
2
1 104
155 0
end_mutex_group
begin_mutex_group
bw
2
1 104
157 0
end_mutex_group
begin_mutex_group
bw
2
1 104
159 0
end_mutex_group
begin_mutex_group
bw
2
1 104
161 0
end_mutex_group
begin_mutex_group
bw
2
1 104
163 0
end_mutex_group
begin_mutex_group
bw
2
1 104
165 0
end_mutex_group
begin_mutex_group
bw
2
1 104
167 0
end_mutex_group
begin_mutex_group
bw
2
1 104
169 0
end_mutex_group
begin_mutex_group
bw
2
1 104
171 0
end_mutex_group
begin_mutex_group
bw
2
1 104
173 0
end_mutex_group
begin_mutex_group
bw
2
1 104
175 0
end_mutex_group
begin_mutex_group
bw
2
1 104
177 0
end_mutex_group
begin_mutex_group
bw
2
1 104
179 0
end_mutex_group
begin_mutex_group
bw
2
1 104
181 0
end_mutex_group
begin_mutex_group
bw
2
1 104
183 0
end_mutex_group
begin_mutex_group
bw
2
1 104
185 0
end_mutex_group
begin_mutex_group
bw
2
1 104
187 0
end_mutex_group
begin_mutex_group
bw
2
1 104
189 0
end_mutex_group
begin_mutex_group
bw
2
1 104
191 0
end_mutex_group
begin_mutex_group
bw
2
1 104
193 0
end_mutex_group
begin_mutex_group
bw
2
1 104
195 0
end_mutex_group
begin_mutex_group
bw
2
1 104
197 0
end_mutex_group
begin_mutex_group
bw
2
1 104
199 0
end_mutex_group
begin_mutex_group
bw
2
1 104
201 0
end_mutex_group
begin_mutex_group
bw
2
1 104
203 0
end_mutex_group
begin_mutex_group
bw
2
1 104
205 0
end_mutex_group
begin_mutex_group
bw
2
1 104
207 0
end_mutex_group
begin_mutex_group
bw
2
1 104
209 0
end_mutex_group
begin_mutex_group
bw
2
1 104
211 0
end_mutex_group
begin_mutex_group
bw
2
1 104
213 0
end_mutex_group
begin_mutex_group
bw
2
1 104
215 0
end_mutex_group
begin_mutex_group
bw
2
1 104
217 0
end_mutex_group
begin_mutex_group
bw
2
1 104
219 0
end_mutex_group
begin_mutex_group
bw
2
1 104
221 0
end_mutex_group
begin_mutex_group
bw
2
1 104
223 0
end_mutex_group
begin_mutex_group
bw
2
1 104
225 0
end_mutex_group
begin_mutex_group
bw
2
1 104
227 0
end_mutex_group
begin_mutex_group
bw
2
1 104
229 0
end_mutex_group
begin_mutex_group
bw
2
1 104
231 0
end_mutex_group
begin_mutex_group
bw
2
1 104
233 0
end_mutex_group
begin_mutex_group
bw
2
1 104
235 0
end_mutex_group
begin_mutex_group
bw
2
1 104
237 0
end_mutex_group
begin_mutex_group
bw
2
1 104
239 0
end_mutex_group
begin_mutex_group
bw
2
1 104
241 0
end_mutex_group
begin_mutex_group
bw
2
1 104
243 0
end_mutex_group
begin_mutex_group
bw
2
1 104
245 0
end_mutex_group
begin_mutex_group
bw
2
1 104
247 0
end_mutex_group
begin_mutex_group
bw
2
1 104
249 0
end_mutex_group
begin_mutex_group
bw
2
1 104
251 0
end_mutex_group
begin_mutex_group
bw
2
1 104
253 0
end_mutex_group
begin_mutex_group
bw
2
1 104
255 0
end_mutex_group
begin_mutex_group
bw
2
1 104
257 0
end_mutex_group
begin_mutex_group
bw
2
1 104
259 0
end_mutex_group
begin_mutex_group
bw
2
1 105
3 0
end_mutex_group
begin_mutex_group
bw
2
1 105
5 0
end_mutex_group
begin_mutex_group
bw
2
1 105
7 0
end_mutex_group
begin_mutex_group
bw
2
1 105
9 0
end_mutex_group
begin_mutex_group
bw
2
1 105
11 0
end_mutex_group
begin_mutex_group
bw
2
1 105
13 0
end_mutex_group
begin_mutex_group
bw
2
1 105
15 0
end_mutex_group
begin_mutex_group
bw
2
1 105
17 0
end_mutex_group
begin_mutex_group
bw
2
1 105
19 0
end_mutex_group
begin_mutex_group
bw
2
1 105
21 0
end_mutex_group
begin_mutex_group
bw
2
1 105
23 0
end_mutex_group
begin_mutex_group
bw
2
1 105
25 0
end_mutex_group
begin_mutex_group
bw
2
1 105
27 0
end_mutex_group
begin_mutex_group
bw
2
1 105
29 0
end_mutex_group
begin_mutex_group
bw
2
1 105
31 0
end_mutex_group
begin_mutex_group
bw
2
1 105
33 0
end_mutex_group
begin_mutex_group
bw
2
1 105
35 0
end_mutex_group
begin_mutex_group
bw
2
1 105
37 0
end_mutex_group
begin_mutex_group
bw
2
1 105
39 0
end_mutex_group
begin_mutex_group
bw
2
1 105
41 0
end_mutex_group
begin_mutex_group
bw
2
1 105
43 0
end_mutex_group
begin_mutex_group
bw
2
1 105
45 0
end_mutex_group
begin_mutex_group
bw
2
1 105
47 0
end_mutex_group
begin_mutex_group
bw
2
1 105
49 0
end_mutex_group
begin_mutex_group
bw
2
1 105
51 0
end_mutex_group
begin_mutex_group
bw
2
1 105
53 0
end_mutex_group
begin_mutex_group
bw
2
1 105
55 0
end_mutex_group
begin_mutex_group
bw
2
1 105
57 0
end_mutex_group
begin_mutex_group
bw
2
1 105
59 0
end_mutex_group
begin_mutex_group
bw
2
1 105
61 0
end_mutex_group
begin_mutex_group
bw
2
1 105
63 0
end_mutex_group
begin_mutex_group
bw
2
1 105
65 0
end_mutex_group
begin_mutex_group
bw
2
1 105
67 0
end_mutex_group
begin_mutex_group
bw
2
1 105
69 0
end_mutex_group
begin_mutex_group
bw
2
1 105
71 0
end_mutex_group
begin_mutex_group
bw
2
1 105
73 0
end_mutex_group
begin_mutex_group
bw
2
1 105
75 0
end_mutex_group
begin_mutex_group
bw
2
1 105
77 0
end_mutex_group
begin_mutex_group
bw
2
1 105
79 0
end_mutex_group
begin_mutex_group
bw
2
1 105
81 0
end_mutex_group
begin_mutex_group
bw
2
1 105
83 0
end_mutex_group
begin_mutex_group
bw
2
1 105
85 0
end_mutex_group
begin_mutex_group
bw
2
1 105
87 0
end_mutex_group
begin_mutex_group
bw
2
1 105
89 0
end_mutex_group
begin_mutex_group
bw
2
1 105
91 0
end_mutex_group
begin_mutex_group
bw
2
1 105
93 0
end_mutex_group
begin_mutex_group
bw
2
1 105
95 0
end_mutex_group
begin_mutex_group
bw
2
1 105
97 0
end_mutex_group
begin_mutex_group
bw
2
1 105
99 0
end_mutex_group
begin_mutex_group
bw
2
1 105
101 0
end_mutex_group
begin_mutex_group
bw
2
1 105
103 0
end_mutex_group
begin_mutex_group
bw
2
1 105
105 0
end_mutex_group
begin_mutex_group
bw
2
1 105
107 0
end_mutex_group
begin_mutex_group
bw
2
1 105
109 0
end_mutex_group
begin_mutex_group
bw
2
1 105
111 0
end_mutex_group
begin_mutex_group
bw
2
1 105
113 0
end_mutex_group
begin_mutex_group
bw
2
1 105
115 0
end_mutex_group
begin_mutex_group
bw
2
1 105
117 0
end_mutex_group
begin_mutex_group
bw
2
1 105
119 0
end_mutex_group
begin_mutex_group
bw
2
1 105
121 0
end_mutex_group
begin_mutex_group
bw
2
1 105
123 0
end_mutex_group
begin_mutex_group
bw
2
1 105
125 0
end_mutex_group
begin_mutex_group
bw
2
1 105
127 0
end_mutex_group
begin_mutex_group
bw
2
1 105
129 0
end_mutex_group
begin_mutex_group
bw
2
1 105
131 0
end_mutex_group
begin_mutex_group
bw
2
1 105
133 0
end_mutex_group
begin_mutex_group
bw
2
1 105
135 0
end_mutex_group
begin_mutex_group
bw
2
1 105
137 0
end_mutex_group
begin_mutex_group
bw
2
1 105
139 0
end_mutex_group
begin_mutex_group
bw
2
1 105
141 0
end_mutex_group
begin_mutex_group
bw
2
1 105
143 0
end_mutex_group
begin_mutex_group
bw
2
1 105
145 0
end_mutex_group
begin_mutex_group
bw
2
1 105
147 0
end_mutex_group
begin_mutex_group
bw
2
1 105
149 0
end_mutex_group
begin_mutex_group
bw
2
1 105
151 0
end_mutex_group
begin_mutex_group
bw
2
1 105
153 0
end_mutex_group
begin_mutex_group
bw
2
1 105
155 0
end_mutex_group
begin_mutex_group
bw
2
1 105
157 0
end_mutex_group
begin_mutex_group
bw
2
1 105
159 0
end_mutex_group
begin_mutex_group
bw
2
1 105
161 0
end_mutex_group
begin_mutex_group
bw
2
1 105
163 0
end_mutex_group
begin_mutex_group
bw
2
1 105
165 0
end_mutex_group
begin_mutex_group
bw
2
1 105
167 0
end_mutex_group
begin_mutex_group
bw
2
1 105
169 0
end_mutex_group
begin_mutex_group
bw
2
1 105
171 0
end_mutex_group
begin_mutex_group
bw
2
1 105
173 0
end_mutex_group
begin_mutex_group
bw
2
1 105
175 0
end_mutex_group
begin_mutex_group
bw
2
1 105
177 0
end_mutex_group
begin_mutex_group
bw
2
1 105
179 0
end_mutex_group
begin_mutex_group
bw
2
1 105
181 0
end_mutex_group
begin_mutex_group
bw
2
1 105
183 0
end_mutex_group
begin_mutex_group
bw
2
1 105
185 0
end_mutex_group
begin_mutex_group
bw
2
1 105
187 0
end_mutex_group
begin_mutex_group
bw
2
1 105
189 0
end_mutex_group
begin_mutex_group
bw
2
1 105
191 0
end_mutex_group
begin_mutex_group
bw
2
1 105
193 0
end_mutex_group
begin_mutex_group
bw
2
1 105
195 0
end_mutex_group
begin_mutex_group
bw
2
1 105
197 0
end_mutex_group
begin_mutex_group
bw
2
1 105
199 0
end_mutex_group
begin_mutex_group
bw
2
1 105
201 0
end_mutex_group
begin_mutex_group
bw
2
1 105
203 0
end_mutex_group
begin_mutex_group
bw
2
1 105
205 0
end_mutex_group
begin_mutex_group
bw
2
1 105
207 0
end_mutex_group
begin_mutex_group
bw
2
1 105
209 0
end_mutex_group
begin_mutex_group
bw
2
1 105
211 0
end_mutex_group
begin_mutex_group
bw
2
1 105
213 0
end_mutex_group
begin_mutex_group
bw
2
1 105
215 0
end_mutex_group
begin_mutex_group
bw
2
1 105
217 0
end_mutex_group
begin_mutex_group
bw
2
1 105
219 0
end_mutex_group
begin_mutex_group
bw
2
1 105
221 0
end_mutex_group
begin_mutex_group
bw
2
1 105
223 0
end_mutex_group
begin_mutex_group
bw
2
1 105
225 0
end_mutex_group
begin_mutex_group
bw
2
1 105
227 0
end_mutex_group
begin_mutex_group
bw
2
1 105
229 0
end_mutex_group
begin_mutex_group
bw
2
1 105
231 0
end_mutex_group
begin_mutex_group
bw
2
1 105
233 0
end_mutex_group
begin_mutex_group
bw
2
1 105
235 0
end_mutex_group
begin_mutex_group
bw
2
1 105
237 0
end_mutex_group
begin_mutex_group
bw
2
1 105
239 0
end_mutex_group
begin_mutex_group
bw
2
1 105
241 0
end_mutex_group
begin_mutex_group
bw
2
1 105
243 0
end_mutex_group
begin_mutex_group
bw
2
1 105
245 0
end_mutex_group
begin_mutex_group
bw
2
1 105
247 0
end_mutex_group
begin_mutex_group
bw
2
1 105
249 0
end_mutex_group
begin_mutex_group
bw
2
1 105
251 0
end_mutex_group
begin_mutex_group
bw
2
1 105
253 0
end_mutex_group
begin_mutex_group
bw
2
1 105
255 0
end_mutex_group
begin_mutex_group
bw
2
1 105
257 0
end_mutex_group
begin_mutex_group
bw
2
1 105
259 0
end_mutex_group
begin_mutex_group
bw
2
1 106
3 0
end_mutex_group
begin_mutex_group
bw
2
1 106
5 0
end_mutex_group
begin_mutex_group
bw
2
1 106
7 0
end_mutex_group
begin_mutex_group
bw
2
1 106
9 0
end_mutex_group
begin_mutex_group
bw
2
1 106
11 0
end_mutex_group
begin_mutex_group
bw
2
1 106
13 0
end_mutex_group
begin_mutex_group
bw
2
1 106
15 0
end_mutex_group
begin_mutex_group
bw
2
1 106
17 0
end_mutex_group
begin_mutex_group
bw
2
1 106
19 0
end_mutex_group
begin_mutex_group
bw
2
1 106
21 0
end_mutex_group
begin_mutex_group
bw
2
1 106
23 0
end_mutex_group
begin_mutex_group
bw
2
1 106
25 0
end_mutex_group
begin_mutex_group
bw
2
1 106
27 0
end_mutex_group
begin_mutex_group
bw
2
1 106
29 0
end_mutex_group
begin_mutex_group
bw
2
1 106
31 0
end_mutex_group
begin_mutex_group
bw
2
1 106
33 0
end_mutex_group
begin_mutex_group
bw
2
1 106
35 0
end_mutex_group
begin_mutex_group
bw
2
1 106
37 0
end_mutex_group
begin_mutex_group
bw
2
1 106
39 0
end_mutex_group
begin_mutex_group
bw
2
1 106
41 0
end_mutex_group
begin_mutex_group
bw
2
1 106
43 0
end_mutex_group
begin_mutex_group
bw
2
1 106
45 0
end_mutex_group
begin_mutex_group
bw
2
1 106
47 0
end_mutex_group
begin_mutex_group
bw
2
1 106
49 0
end_mutex_group
begin_mutex_group
bw
2
1 106
51 0
end_mutex_group
begin_mutex_group
bw
2
1 106
53 0
end_mutex_group
begin_mutex_group
bw
2
1 106
55 0
end_mutex_group
begin_mutex_group
bw
2
1 106
57 0
end_mutex_group
begin_mutex_group
bw
2
1 106
59 0
end_mutex_group
begin_mutex_group
bw
2
1 106
61 0
end_mutex_group
begin_mutex_group
bw
2
1 106
63 0
end_mutex_group
begin_mutex_group
bw
2
1 106
65 0
end_mutex_group
begin_mutex_group
bw
2
1 106
67 0
end_mutex_group
begin_mutex_group
bw
2
1 106
69 0
end_mutex_group
begin_mutex_group
bw
2
1 106
71 0
end_mutex_group
begin_mutex_group
bw
2
1 106
73 0
end_mutex_group
begin_mutex_group
bw
2
1 106
75 0
end_mutex_group
begin_mutex_group
bw
2
1 106
77 0
end_mutex_group
begin_mutex_group
bw
2
1 106
79 0
end_mutex_group
begin_mutex_group
bw
2
1 106
81 0
end_mutex_group
begin_mutex_group
bw
2
1 106
83 0
end_mutex_group
begin_mutex_group
bw
2
1 106
85 0
end_mutex_group
begin_mutex_group
bw
2
1 106
87 0
end_mutex_group
begin_mutex_group
bw
2
1 106
89 0
end_mutex_group
begin_mutex_group
bw
2
1 106
91 0
end_mutex_group
begin_mutex_group
bw
2
1 106
93 0
end_mutex_group
begin_mutex_group
bw
2
1 106
95 0
end_mutex_group
begin_mutex_group
bw
2
1 106
97 0
end_mutex_group
begin_mutex_group
bw
2
1 106
99 0
end_mutex_group
begin_mutex_group
bw
2
1 106
101 0
end_mutex_group
begin_mutex_group
bw
2
1 106
103 0
end_mutex_group
begin_mutex_group
bw
2
1 106
105 0
end_mutex_group
begin_mutex_group
bw
2
1 106
107 0
end_mutex_group
begin_mutex_group
bw
2
1 106
109 0
end_mutex_group
begin_mutex_group
bw
2
1 106
111 0
end_mutex_group
begin_mutex_group
bw
2
1 106
113 0
end_mutex_group
begin_mutex_group
bw
2
1 106
115 0
end_mutex_group
begin_mutex_group
bw
2
1 106
117 0
end_mutex_group
begin_mutex_group
bw
2
1 106
119 0
end_mutex_group
begin_mutex_group
bw
2
1 106
121 0
end_mutex_group
begin_mutex_group
bw
2
1 106
123 0
end_mutex_group
begin_mutex_group
bw
2
1 106
125 0
end_mutex_group
begin_mutex_group
bw
2
1 106
127 0
end_mutex_group
begin_mutex_group
bw
2
1 106
129 0
end_mutex_group
begin_mutex_group
bw
2
1 106
131 0
end_mutex_group
begin_mutex_group
bw
2
1 106
133 0
end_mutex_group
begin_mutex_group
bw
2
1 106
135 0
end_mutex_group
begin_mutex_group
bw
2
1 106
137 0
end_mutex_group
begin_mutex_group
bw
2
1 106
139 0
end_mutex_group
begin_mutex_group
bw
2
1 106
141 0
end_mutex_group
begin_mutex_group
bw
2
1 106
143 0
end_mutex_group
begin_mutex_group
bw
2
1 106
145 0
end_mutex_group
begin_mutex_group
bw
2
1 106
147 0
end_mutex_group
begin_mutex_group
bw
2
1 106
149 0
end_mutex_group
begin_mutex_group
bw
2
1 106
151 0
end_mutex_group
begin_mutex_group
bw
2
1 106
153 0
end_mutex_group
begin_mutex_group
bw
2
1 106
155 0
end_mutex_group
begin_mutex_group
bw
2
1 106
157 0
end_mutex_group
begin_mutex_group
bw
2
1 106
159 0
end_mutex_group
begin_mutex_group
bw
2
1 106
161 0
end_mutex_group
begin_mutex_group
bw
2
1 106
163 0
end_mutex_group
begin_mutex_group
bw
2
1 106
165 0
end_mutex_group
begin_mutex_group
bw
2
1 106
167 0
end_mutex_group
begin_mutex_group
bw
2
1 106
169 0
end_mutex_group
begin_mutex_group
bw
2
1 106
171 0
end_mutex_group
begin_mutex_group
bw
2
1 106
173 0
end_mutex_group
begin_mutex_group
bw
2
1 106
175 0
end_mutex_group
begin_mutex_group
bw
2
1 106
177 0
end_mutex_group
begin_mutex_group
bw
2
1 106
179 0
end_mutex_group
begin_mutex_group
bw
2
1 106
181 0
end_mutex_group
begin_mutex_group
bw
2
1 106
183 0
end_mutex_group
begin_mutex_group
bw
2
1 106
185 0
end_mutex_group
begin_mutex_group
bw
2
1 106
187 0
end_mutex_group
begin_mutex_group
bw
2
1 106
189 0
end_mutex_group
begin_mutex_group
bw
2
1 106
191 0
end_mutex_group
begin_mutex_group
bw
2
1 106
193 0
end_mutex_group
begin_mutex_group
bw
2
1 106
195 0
end_mutex_group
begin_mutex_group
bw
2
1 106
197 0
end_mutex_group
begin_mutex_group
bw
2
1 106
199 0
end_mutex_group
begin_mutex_group
bw
2
1 106
201 0
end_mutex_group
begin_mutex_group
bw
2
1 106
203 0
end_mutex_group
begin_mutex_group
bw
2
1 106
205 0
end_mutex_group
begin_mutex_group
bw
2
1 106
207 0
end_mutex_group
begin_mutex_group
bw
2
1 106
209 0
end_mutex_group
begin_mutex_group
bw
2
1 106
211 0
end_mutex_group
begin_mutex_group
bw
2
1 106
213 0
end_mutex_group
begin_mutex_group
bw
2
1 106
215 0
end_mutex_group
begin_mutex_group
bw
2
1 106
217 0
end_mutex_group
begin_mutex_group
bw
2
1 106
219 0
end_mutex_group
begin_mutex_group
bw
2
1 106
221 0
end_mutex_group
begin_mutex_group
bw
2
1 106
223 0
end_mutex_group
begin_mutex_group
bw
2
1 106
225 0
end_mutex_group
begin_mutex_group
bw
2
1 106
227 0
end_mutex_group
begin_mutex_group
bw
2
1 106
229 0
end_mutex_group
begin_mutex_group
bw
2
1 106
231 0
end_mutex_group
begin_mutex_group
bw
2
1 106
233 0
end_mutex_group
begin_mutex_group
bw
2
1 106
235 0
end_mutex_group
begin_mutex_group
bw
2
1 106
237 0
end_mutex_group
begin_mutex_group
bw
2
1 106
239 0
end_mutex_group
begin_mutex_group
bw
2
1 106
241 0
end_mutex_group
begin_mutex_group
bw
2
1 106
243 0
end_mutex_group
begin_mutex_group
bw
2
1 106
245 0
end_mutex_group
begin_mutex_group
bw
2
1 106
247 0
end_mutex_group
begin_mutex_group
bw
2
1 106
249 0
end_mutex_group
begin_mutex_group
bw
2
1 106
251 0
end_mutex_group
begin_mutex_group
bw
2
1 106
253 0
end_mutex_group
begin_mutex_group
bw
2
1 106
255 0
end_mutex_group
begin_mutex_group
bw
2
1 106
257 0
end_mutex_group
begin_mutex_group
bw
2
1 106
259 0
end_mutex_group
begin_mutex_group
bw
2
1 107
3 0
end_mutex_group
begin_mutex_group
bw
2
1 107
5 0
end_mutex_group
begin_mutex_group
bw
2
1 107
7 0
end_mutex_group
begin_mutex_group
bw
2
1 107
9 0
end_mutex_group
begin_mutex_group
bw
2
1 107
11 0
end_mutex_group
begin_mutex_group
bw
2
1 107
13 0
end_mutex_group
begin_mutex_group
bw
2
1 107
15 0
end_mutex_group
begin_mutex_group
bw
2
1 107
17 0
end_mutex_group
begin_mutex_group
bw
2
1 107
19 0
end_mutex_group
begin_mutex_group
bw
2
1 107
21 0
end_mutex_group
begin_mutex_group
bw
2
1 107
23 0
end_mutex_group
begin_mutex_group
bw
2
1 107
25 0
end_mutex_group
begin_mutex_group
bw
2
1 107
27 0
end_mutex_group
begin_mutex_group
bw
2
1 107
29 0
end_mutex_group
begin_mutex_group
bw
2
1 107
31 0
end_mutex_group
begin_mutex_group
bw
2
1 107
33 0
end_mutex_group
begin_mutex_group
bw
2
1 107
35 0
end_mutex_group
begin_mutex_group
bw
2
1 107
37 0
end_mutex_group
begin_mutex_group
bw
2
1 107
39 0
end_mutex_group
begin_mutex_group
bw
2
1 107
41 0
end_mutex_group
begin_mutex_group
bw
2
1 107
43 0
end_mutex_group
begin_mutex_group
bw
2
1 107
45 0
end_mutex_group
begin_mutex_group
bw
2
1 107
47 0
end_mutex_group
begin_mutex_group
bw
2
1 107
49 0
end_mutex_group
begin_mutex_group
bw
2
1 107
51 0
end_mutex_group
begin_mutex_group
bw
2
1 107
53 0
end_mutex_group
begin_mutex_group
bw
2
1 107
55 0
end_mutex_group
begin_mutex_group
bw
2
1 107
57 0
end_mutex_group
begin_mutex_group
bw
2
1 107
59 0
end_mutex_group
begin_mutex_group
bw
2
1 107
61 0
end_mutex_group
begin_mutex_group
bw
2
1 107
63 0
end_mutex_group
begin_mutex_group
bw
2
1 107
65 0
end_mutex_group
begin_mutex_group
bw
2
1 107
67 0
end_mutex_group
begin_mutex_group
bw
2
1 107
69 0
end_mutex_group
begin_mutex_group
bw
2
1 107
71 0
end_mutex_group
begin_mutex_group
bw
2
1 107
73 0
end_mutex_group
begin_mutex_group
bw
2
1 107
75 0
end_mutex_group
begin_mutex_group
bw
2
1 107
77 0
end_mutex_group
begin_mutex_group
bw
2
1 107
79 0
end_mutex_group
begin_mutex_group
bw
2
1 107
81 0
end_mutex_group
begin_mutex_group
bw
2
1 107
83 0
end_mutex_group
begin_mutex_group
bw
2
1 107
85 0
end_mutex_group
begin_mutex_group
bw
2
1 107
87 0
end_mutex_group
begin_mutex_group
bw
2
1 107
89 0
end_mutex_group
begin_mutex_group
bw
2
1 107
91 0
end_mutex_group
begin_mutex_group
bw
2
1 107
93 0
end_mutex_group
begin_mutex_group
bw
2
1 107
95 0
end_mutex_group
begin_mutex_group
bw
2
1 107
97 0
end_mutex_group
begin_mutex_group
bw
2
1 107
99 0
end_mutex_group
begin_mutex_group
bw
2
1 107
101 0
end_mutex_group
begin_mutex_group
bw
2
1 107
103 0
end_mutex_group
begin_mutex_group
bw
2
1 107
105 0
end_mutex_group
begin_mutex_group
bw
2
1 107
107 0
end_mutex_group
begin_mutex_group
bw
2
1 107
109 0
end_mutex_group
begin_mutex_group
bw
2
1 107
111 0
end_mutex_group
begin_mutex_group
bw
2
1 107
113 0
end_mutex_group
begin_mutex_group
bw
2
1 107
115 0
end_mutex_group
begin_mutex_group
bw
2
1 107
117 0
end_mutex_group
begin_mutex_group
bw
2
1 107
119 0
end_mutex_group
begin_mutex_group
bw
2
1 107
121 0
end_mutex_group
begin_mutex_group
bw
2
1 107
123 0
end_mutex_group
begin_mutex_group
bw
2
1 107
125 0
end_mutex_group
begin_mutex_group
bw
2
1 107
127 0
end_mutex_group
begin_mutex_group
bw
2
1 107
129 0
end_mutex_group
begin_mutex_group
bw
2
1 107
131 0
end_mutex_group
begin_mutex_group
bw
2
1 107
133 0
end_mutex_group
begin_mutex_group
bw
2
1 107
135 0
end_mutex_group
begin_mutex_group
bw
2
1 107
137 0
end_mutex_group
begin_mutex_group
bw
2
1 107
139 0
end_mutex_group
begin_mutex_group
bw
2
1 107
141 0
end_mutex_group
begin_mutex_group
bw
2
1 107
143 0
end_mutex_group
begin_mutex_group
bw
2
1 107
145 0
end_mutex_group
begin_mutex_group
bw
2
1 107
147 0
end_mutex_group
begin_mutex_group
bw
2
1 107
149 0
end_mutex_group
begin_mutex_group
bw
2
1 107
151 0
end_mutex_group
begin_mutex_group
bw
2
1 107
153 0
end_mutex_group
begin_mutex_group
bw
2
1 107
155 0
end_mutex_group
begin_mutex_group
bw
2
1 107
157 0
end_mutex_group
begin_mutex_group
bw
2
1 107
159 0
end_mutex_group
begin_mutex_group
bw
2
1 107
161 0
end_mutex_group
begin_mutex_group
bw
2
1 107
163 0
end_mutex_group
begin_mutex_group
bw
2
1 107
165 0
end_mutex_group
begin_mutex_group
bw
2
1 107
167 0
end_mutex_group
begin_mutex_group
bw
2
1 107
169 0
end_mutex_group
begin_mutex_group
bw
2
1 107
171 0
end_mutex_group
begin_mutex_group
bw
2
1 107
173 0
end_mutex_group
begin_mutex_group
bw
2
1 107
175 0
end_mutex_group
begin_mutex_group
bw
2
1 107
177 0
end_mutex_group
begin_mutex_group
bw
2
1 107
179 0
end_mutex_group
begin_mutex_group
bw
2
1 107
181 0
end_mutex_group
begin_mutex_group
bw
2
1 107
183 0
end_mutex_group
begin_mutex_group
bw
2
1 107
185 0
end_mutex_group
begin_mutex_group
bw
2
1 107
187 0
end_mutex_group
begin_mutex_group
bw
2
1 107
189 0
end_mutex_group
begin_mutex_group
bw
2
1 107
191 0
end_mutex_group
begin_mutex_group
bw
2
1 107
193 0
end_mutex_group
begin_mutex_group
bw
2
1 107
195 0
end_mutex_group
begin_mutex_group
bw
2
1 107
197 0
end_mutex_group
begin_mutex_group
bw
2
1 107
199 0
end_mutex_group
begin_mutex_group
bw
2
1 107
201 0
end_mutex_group
begin_mutex_group
bw
2
1 107
203 0
end_mutex_group
begin_mutex_group
bw
2
1 107
205 0
end_mutex_group
begin_mutex_group
bw
2
1 107
207 0
end_mutex_group
begin_mutex_group
bw
2
1 107
209 0
end_mutex_group
begin_mutex_group
bw
2
1 107
211 0
end_mutex_group
begin_mutex_group
bw
2
1 107
213 0
end_mutex_group
begin_mutex_group
bw
2
1 107
215 0
end_mutex_group
begin_mutex_group
bw
2
1 107
217 0
end_mutex_group
begin_mutex_group
bw
2
1 107
219 0
end_mutex_group
begin_mutex_group
bw
2
1 107
221 0
end_mutex_group
begin_mutex_group
bw
2
1 107
223 0
end_mutex_group
begin_mutex_group
bw
2
1 107
225 0
end_mutex_group
begin_mutex_group
bw
2
1 107
227 0
end_mutex_group
begin_mutex_group
bw
2
1 107
229 0
end_mutex_group
begin_mutex_group
bw
2
1 107
231 0
end_mutex_group
begin_mutex_group
bw
2
1 107
233 0
end_mutex_group
begin_mutex_group
bw
2
1 107
235 0
end_mutex_group
begin_mutex_group
bw
2
1 107
237 0
end_mutex_group
begin_mutex_group
bw
2
1 107
239 0
end_mutex_group
begin_mutex_group
bw
2
1 107
241 0
end_mutex_group
begin_mutex_group
bw
2
1 107
243 0
end_mutex_group
begin_mutex_group
bw
2
1 107
245 0
end_mutex_group
begin_mutex_group
bw
2
1 107
247 0
end_mutex_group
begin_mutex_group
bw
2
1 107
249 0
end_mutex_group
begin_mutex_group
bw
2
1 107
251 0
end_mutex_group
begin_mutex_group
bw
2
1 107
253 0
end_mutex_group
begin_mutex_group
bw
2
1 107
255 0
end_mutex_group
begin_mutex_group
bw
2
1 107
257 0
end_mutex_group
begin_mutex_group
bw
2
1 107
259 0
end_mutex_group
begin_mutex_group
bw
2
1 108
3 0
end_mutex_group
begin_mutex_group
bw
2
1 108
5 0
end_mutex_group
begin_mutex_group
bw
2
1 108
7 0
end_mutex_group
begin_mutex_group
bw
2
1 108
9 0
end_mutex_group
begin_mutex_group
bw
2
1 108
11 0
end_mutex_group
begin_mutex_group
bw
2
1 108
13 0
end_mutex_group
begin_mutex_group
bw
2
1 108
15 0
end_mutex_group
begin_mutex_group
bw
2
1 108
17 0
end_mutex_group
begin_mutex_group
bw
2
1 108
19 0
end_mutex_group
begin_mutex_group
bw
2
1 108
21 0
end_mutex_group
begin_mutex_group
bw
2
1 108
23 0
end_mutex_group
begin_mutex_group
bw
2
1 108
25 0
end_mutex_group
begin_mutex_group
bw
2
1 108
27 0
end_mutex_group
begin_mutex_group
bw
2
1 108
29 0
end_mutex_group
begin_mutex_group
bw
2
1 108
31 0
end_mutex_group
begin_mutex_group
bw
2
1 108
33 0
end_mutex_group
begin_mutex_group
bw
2
1 108
35 0
end_mutex_group
begin_mutex_group
bw
2
1 108
37 0
end_mutex_group
begin_mutex_group
bw
2
1 108
39 0
end_mutex_group
begin_mutex_group
bw
2
1 108
41 0
end_mutex_group
begin_mutex_group
bw
2
1 108
43 0
end_mutex_group
begin_mutex_group
bw
2
1 108
45 0
end_mutex_group
begin_mutex_group
bw
2
1 108
47 0
end_mutex_group
begin_mutex_group
bw
2
1 108
49 0
end_mutex_group
begin_mutex_group
bw
2
1 108
51 0
end_mutex_group
begin_mutex_group
bw
2
1 108
53 0
end_mutex_group
begin_mutex_group
bw
2
1 108
55 0
end_mutex_group
begin_mutex_group
bw
2
1 108
57 0
end_mutex_group
begin_mutex_group
bw
2
1 108
59 0
end_mutex_group
begin_mutex_group
bw
2
1 108
61 0
end_mutex_group
begin_mutex_group
bw
2
1 108
63 0
end_mutex_group
begin_mutex_group
bw
2
1 108
65 0
end_mutex_group
begin_mutex_group
bw
2
1 108
67 0
end_mutex_group
begin_mutex_group
bw
2
1 108
69 0
end_mutex_group
begin_mutex_group
bw
2
1 108
71 0
end_mutex_group
begin_mutex_group
bw
2
1 108
73 0
end_mutex_group
begin_mutex_group
bw
2
1 108
75 0
end_mutex_group
begin_mutex_group
bw
2
1 108
77 0
end_mutex_group
begin_mutex_group
bw
2
1 108
79 0
end_mutex_group
begin_mutex_group
bw
2
1 108
81 0
end_mutex_group
begin_mutex_group
bw
2
1 108
83 0
end_mutex_group
begin_mutex_group
bw
2
1 108
85 0
end_mutex_group
begin_mutex_group
bw
2
1 108
87 0
end_mutex_group
begin_mutex_group
bw
2
1 108
89 0
end_mutex_group
begin_mutex_group
bw
2
1 108
91 0
end_mutex_group
begin_mutex_group
bw
2
1 108
93 0
end_mutex_group
begin_mutex_group
bw
2
1 108
95 0
end_mutex_group
begin_mutex_group
bw
2
1 108
97 0
end_mutex_group
begin_mutex_group
bw
2
1 108
99 0
end_mutex_group
begin_mutex_group
bw
2
1 108
101 0
end_mutex_group
begin_mutex_group
bw
2
1 108
103 0
end_mutex_group
begin_mutex_group
bw
2
1 108
105 0
end_mutex_group
begin_mutex_group
bw
2
1 108
107 0
end_mutex_group
begin_mutex_group
bw
2
1 108
109 0
end_mutex_group
begin_mutex_group
bw
2
1 108
111 0
end_mutex_group
begin_mutex_group
bw
2
1 108
113 0
end_mutex_group
begin_mutex_group
bw
2
1 108
115 0
end_mutex_group
begin_mutex_group
bw
2
1 108
117 0
end_mutex_group
begin_mutex_group
bw
2
1 108
119 0
end_mutex_group
begin_mutex_group
bw
2
1 108
121 0
end_mutex_group
begin_mutex_group
bw
2
1 108
123 0
end_mutex_group
begin_mutex_group
bw
2
1 108
125 0
end_mutex_group
begin_mutex_group
bw
2
1 108
127 0
end_mutex_group
begin_mutex_group
bw
2
1 108
129 0
end_mutex_group
begin_mutex_group
bw
2
1 108
131 0
end_mutex_group
begin_mutex_group
bw
2
1 108
133 0
end_mutex_group
begin_mutex_group
bw
2
1 108
135 0
end_mutex_group
begin_mutex_group
bw
2
1 108
137 0
end_mutex_group
begin_mutex_group
bw
2
1 108
139 0
end_mutex_group
begin_mutex_group
bw
2
1 108
141 0
end_mutex_group
begin_mutex_group
bw
2
1 108
143 0
end_mutex_group
begin_mutex_group
bw
2
1 108
145 0
end_mutex_group
begin_mutex_group
bw
2
1 108
147 0
end_mutex_group
begin_mutex_group
bw
2
1 108
149 0
end_mutex_group
begin_mutex_group
bw
2
1 108
151 0
end_mutex_group
begin_mutex_group
bw
2
1 108
153 0
end_mutex_group
begin_mutex_group
bw
2
1 108
155 0
end_mutex_group
begin_mutex_group
bw
2
1 108
157 0
end_mutex_group
begin_mutex_group
bw
2
1 108
159 0
end_mutex_group
begin_mutex_group
bw
2
1 108
161 0
end_mutex_group
begin_mutex_group
bw
2
1 108
163 0
end_mutex_group
begin_mutex_group
bw
2
1 108
165 0
end_mutex_group
begin_mutex_group
bw
2
1 108
167 0
end_mutex_group
begin_mutex_group
bw
2
1 108
169 0
end_mutex_group
begin_mutex_group
bw
2
1 108
171 0
end_mutex_group
begin_mutex_group
bw
2
1 108
173 0
end_mutex_group
begin_mutex_group
bw
2
1 108
175 0
end_mutex_group
begin_mutex_group
bw
2
1 108
177 0
end_mutex_group
begin_mutex_group
bw
2
1 108
179 0
end_mutex_group
begin_mutex_group
bw
2
1 108
181 0
end_mutex_group
begin_mutex_group
bw
2
1 108
183 0
end_mutex_group
begin_mutex_group
bw
2
1 108
185 0
end_mutex_group
begin_mutex_group
bw
2
1 108
187 0
end_mutex_group
begin_mutex_group
bw
2
1 108
189 0
end_mutex_group
begin_mutex_group
bw
2
1 108
191 0
end_mutex_group
begin_mutex_group
bw
2
1 108
193 0
end_mutex_group
begin_mutex_group
bw
2
1 108
195 0
end_mutex_group
begin_mutex_group
bw
2
1 108
197 0
end_mutex_group
begin_mutex_group
bw
2
1 108
199 0
end_mutex_group
begin_mutex_group
bw
2
1 108
201 0
end_mutex_group
begin_mutex_group
bw
2
1 108
203 0
end_mutex_group
begin_mutex_group
bw
2
1 108
205 0
end_mutex_group
begin_mutex_group
bw
2
1 108
207 0
end_mutex_group
begin_mutex_group
bw
2
1 108
209 0
end_mutex_group
begin_mutex_group
bw
2
1 108
211 0
end_mutex_group
begin_mutex_group
bw
2
1 108
213 0
end_mutex_group
begin_mutex_group
bw
2
1 108
215 0
end_mutex_group
begin_mutex_group
bw
2
1 108
217 0
end_mutex_group
begin_mutex_group
bw
2
1 108
219 0
end_mutex_group
begin_mutex_group
bw
2
1 108
221 0
end_mutex_group
begin_mutex_group
bw
2
1 108
223 0
end_mutex_group
begin_mutex_group
bw
2
1 108
225 0
end_mutex_group
begin_mutex_group
bw
2
1 108
227 0
end_mutex_group
begin_mutex_group
bw
2
1 108
229 0
end_mutex_group
begin_mutex_group
bw
2
1 108
231 0
end_mutex_group
begin_mutex_group
bw
2
1 108
233 0
end_mutex_group
begin_mutex_group
bw
2
1 108
235 0
end_mutex_group
begin_mutex_group
bw
2
1 108
237 0
end_mutex_group
begin_mutex_group
bw
2
1 108
239 0
end_mutex_group
begin_mutex_group
bw
2
1 108
241 0
end_mutex_group
begin_mutex_group
bw
2
1 108
243 0
end_mutex_group
begin_mutex_group
bw
2
1 108
245 0
end_mutex_group
begin_mutex_group
bw
2
1 108
247 0
end_mutex_group
begin_mutex_group
bw
2
1 108
249 0
end_mutex_group
begin_mutex_group
bw
2
1 108
251 0
end_mutex_group
begin_mutex_group
bw
2
1 108
253 0
end_mutex_group
begin_mutex_group
bw
2
1 108
255 0
end_mutex_group
begin_mutex_group
bw
2
1 108
257 0
end_mutex_group
begin_mutex_group
bw
2
1 108
259 0
end_mutex_group
begin_mutex_group
bw
2
1 109
3 0
end_mutex_group
begin_mutex_group
bw
2
1 109
5 0
end_mutex_group
begin_mutex_group
bw
2
1 109
7 0
end_mutex_group
begin_mutex_group
bw
2
1 109
9 0
end_mutex_group
begin_mutex_group
bw
2
1 109
11 0
end_mutex_group
begin_mutex_group
bw
2
1 109
13 0
end_mutex_group
begin_mutex_group
bw
2
1 109
15 0
end_mutex_group
begin_mutex_group
bw
2
1 109
17 0
end_mutex_group
begin_mutex_group
bw
2
1 109
19 0
end_mutex_group
begin_mutex_group
bw
2
1 109
21 0
end_mutex_group
begin_mutex_group
bw
2
1 109
23 0
end_mutex_group
begin_mutex_group
bw
2
1 109
25 0
end_mutex_group
begin_mutex_group
bw
2
1 109
27 0
end_mutex_group
begin_mutex_group
bw
2
1 109
29 0
end_mutex_group
begin_mutex_group
bw
2
1 109
31 0
end_mutex_group
begin_mutex_group
bw
2
1 109
33 0
end_mutex_group
begin_mutex_group
bw
2
1 109
35 0
end_mutex_group
begin_mutex_group
bw
2
1 109
37 0
end_mutex_group
begin_mutex_group
bw
2
1 109
39 0
end_mutex_group
begin_mutex_group
bw
2
1 109
41 0
end_mutex_group
begin_mutex_group
bw
2
1 109
43 0
end_mutex_group
begin_mutex_group
bw
2
1 109
45 0
end_mutex_group
begin_mutex_group
bw
2
1 109
47 0
end_mutex_group
begin_mutex_group
bw
2
1 109
49 0
end_mutex_group
begin_mutex_group
bw
2
1 109
51 0
end_mutex_group
begin_mutex_group
bw
2
1 109
53 0
end_mutex_group
begin_mutex_group
bw
2
1 109
55 0
end_mutex_group
begin_mutex_group
bw
2
1 109
57 0
end_mutex_group
begin_mutex_group
bw
2
1 109
59 0
end_mutex_group
begin_mutex_group
bw
2
1 109
61 0
end_mutex_group
begin_mutex_group
bw
2
1 109
63 0
end_mutex_group
begin_mutex_group
bw
2
1 109
65 0
end_mutex_group
begin_mutex_group
bw
2
1 109
67 0
end_mutex_group
begin_mutex_group
bw
2
1 109
69 0
end_mutex_group
begin_mutex_group
bw
2
1 109
71 0
end_mutex_group
begin_mutex_group
bw
2
1 109
73 0
end_mutex_group
begin_mutex_group
bw
2
1 109
75 0
end_mutex_group
begin_mutex_group
bw
2
1 109
77 0
end_mutex_group
begin_mutex_group
bw
2
1 109
79 0
end_mutex_group
begin_mutex_group
bw
2
1 109
81 0
end_mutex_group
begin_mutex_group
bw
2
1 109
83 0
end_mutex_group
begin_mutex_group
bw
2
1 109
85 0
end_mutex_group
begin_mutex_group
bw
2
1 109
87 0
end_mutex_group
begin_mutex_group
bw
2
1 109
89 0
end_mutex_group
begin_mutex_group
bw
2
1 109
91 0
end_mutex_group
begin_mutex_group
bw
2
1 109
93 0
end_mutex_group
begin_mutex_group
bw
2
1 109
95 0
end_mutex_group
begin_mutex_group
bw
2
1 109
97 0
end_mutex_group
begin_mutex_group
bw
2
1 109
99 0
end_mutex_group
begin_mutex_group
bw
2
1 109
101 0
end_mutex_group
begin_mutex_group
bw
2
1 109
103 0
end_mutex_group
begin_mutex_group
bw
2
1 109
105 0
end_mutex_group
begin_mutex_group
bw
2
1 109
107 0
end_mutex_group
begin_mutex_group
bw
2
1 109
109 0
end_mutex_group
begin_mutex_group
bw
2
1 109
111 0
end_mutex_group
begin_mutex_group
bw
2
1 109
113 0
end_mutex_group
begin_mutex_group
bw
2
1 109
115 0
end_mutex_group
begin_mutex_group
bw
2
1 109
117 0
end_mutex_group
begin_mutex_group
bw
2
1 109
119 0
end_mutex_group
begin_mutex_group
bw
2
1 109
121 0
end_mutex_group
begin_mutex_group
bw
2
1 109
123 0
end_mutex_group
begin_mutex_group
bw
2
1 109
125 0
end_mutex_group
begin_mutex_group
bw
2
1 109
127 0
end_mutex_group
begin_mutex_group
bw
2
1 109
129 0
end_mutex_group
begin_mutex_group
bw
2
1 109
131 0
end_mutex_group
begin_mutex_group
bw
2
1 109
133 0
end_mutex_group
begin_mutex_group
bw
2
1 109
135 0
end_mutex_group
begin_mutex_group
bw
2
1 109
137 0
end_mutex_group
begin_mutex_group
bw
2
1 109
139 0
end_mutex_group
begin_mutex_group
bw
2
1 109
141 0
end_mutex_group
begin_mutex_group
bw
2
1 109
143 0
end_mutex_group
begin_mutex_group
bw
2
1 109
145 0
end_mutex_group
begin_mutex_group
bw
2
1 109
147 0
end_mutex_group
begin_mutex_group
bw
2
1 109
149 0
end_mutex_group
begin_mutex_group
bw
2
1 109
151 0
end_mutex_group
begin_mutex_group
bw
2
1 109
153 0
end_mutex_group
begin_mutex_group
bw
2
1 109
155 0
end_mutex_group
begin_mutex_group
bw
2
1 109
157 0
end_mutex_group
begin_mutex_group
bw
2
1 109
159 0
end_mutex_group
begin_mutex_group
bw
2
1 109
161 0
end_mutex_group
begin_mutex_group
bw
2
1 109
163 0
end_mutex_group
begin_mutex_group
bw
2
1 109
165 0
end_mutex_group
begin_mutex_group
bw
2
1 109
167 0
end_mutex_group
begin_mutex_group
bw
2
1 109
169 0
end_mutex_group
begin_mutex_group
bw
2
1 109
171 0
end_mutex_group
begin_mutex_group
bw
2
1 109
173 0
end_mutex_group
begin_mutex_group
bw
2
1 109
175 0
end_mutex_group
begin_mutex_group
bw
2
1 109
177 0
end_mutex_group
begin_mutex_group
bw
2
1 109
179 0
end_mutex_group
begin_mutex_group
bw
2
1 109
181 0
end_mutex_group
begin_mutex_group
bw
2
1 109
183 0
end_mutex_group
begin_mutex_group
bw
2
1 109
185 0
end_mutex_group
begin_mutex_group
bw
2
1 109
187 0
end_mutex_group
begin_mutex_group
bw
2
1 109
189 0
end_mutex_group
begin_mutex_group
bw
2
1 109
191 0
end_mutex_group
begin_mutex_group
bw
2
1 109
193 0
end_mutex_group
begin_mutex_group
bw
2
1 109
195 0
end_mutex_group
begin_mutex_group
bw
2
1 109
197 0
end_mutex_group
begin_mutex_group
bw
2
1 109
199 0
end_mutex_group
begin_mutex_group
bw
2
1 109
201 0
end_mutex_group
begin_mutex_group
bw
2
1 109
203 0
end_mutex_group
begin_mutex_group
bw
2
1 109
205 0
end_mutex_group
begin_mutex_group
bw
2
1 109
207 0
end_mutex_group
begin_mutex_group
bw
2
1 109
209 0
end_mutex_group
begin_mutex_group
bw
2
1 109
211 0
end_mutex_group
begin_mutex_group
bw
2
1 109
213 0
end_mutex_group
begin_mutex_group
bw
2
1 109
215 0
end_mutex_group
begin_mutex_group
bw
2
1 109
217 0
end_mutex_group
begin_mutex_group
bw
2
1 109
219 0
end_mutex_group
begin_mutex_group
bw
2
1 109
221 0
end_mutex_group
begin_mutex_group
bw
2
1 109
223 0
end_mutex_group
begin_mutex_group
bw
2
1 109
225 0
end_mutex_group
begin_mutex_group
bw
2
1 109
227 0
end_mutex_group
begin_mutex_group
bw
2
1 109
229 0
end_mutex_group
begin_mutex_group
bw
2
1 109
231 0
end_mutex_group
begin_mutex_group
bw
2
1 109
233 0
end_mutex_group
begin_mutex_group
bw
2
1 109
235 0
end_mutex_group
begin_mutex_group
bw
2
1 109
237 0
end_mutex_group
begin_mutex_group
bw
2
1 109
239 0
end_mutex_group
begin_mutex_group
bw
2
1 109
241 0
end_mutex_group
begin_mutex_group
bw
2
1 109
243 0
end_mutex_group
begin_mutex_group
bw
2
1 109
245 0
end_mutex_group
begin_mutex_group
bw
2
1 109
247 0
end_mutex_group
begin_mutex_group
bw
2
1 109
249 0
end_mutex_group
begin_mutex_group
bw
2
1 109
251 0
end_mutex_group
begin_mutex_group
bw
2
1 109
253 0
end_mutex_group
begin_mutex_group
bw
2
1 109
255 0
end_mutex_group
begin_mutex_group
bw
2
1 109
257 0
end_mutex_group
begin_mutex_group
bw
2
1 109
259 0
end_mutex_group
begin_mutex_group
bw
2
1 110
3 0
end_mutex_group
begin_mutex_group
bw
2
1 110
5 0
end_mutex_group
begin_mutex_group
bw
2
1 110
7 0
end_mutex_group
begin_mutex_group
bw
2
1 110
9 0
end_mutex_group
begin_mutex_group
bw
2
1 110
11 0
end_mutex_group
begin_mutex_group
bw
2
1 110
13 0
end_mutex_group
begin_mutex_group
bw
2
1 110
15 0
end_mutex_group
begin_mutex_group
bw
2
1 110
17 0
end_mutex_group
begin_mutex_group
bw
2
1 110
19 0
end_mutex_group
begin_mutex_group
bw
2
1 110
21 0
end_mutex_group
begin_mutex_group
bw
2
1 110
23 0
end_mutex_group
begin_mutex_group
bw
2
1 110
25 0
end_mutex_group
begin_mutex_group
bw
2
1 110
27 0
end_mutex_group
begin_mutex_group
bw
2
1 110
29 0
end_mutex_group
begin_mutex_group
bw
2
1 110
31 0
end_mutex_group
begin_mutex_group
bw
2
1 110
33 0
end_mutex_group
begin_mutex_group
bw
2
1 110
35 0
end_mutex_group
begin_mutex_group
bw
2
1 110
37 0
end_mutex_group
begin_mutex_group
bw
2
1 110
39 0
end_mutex_group
begin_mutex_group
bw
2
1 110
41 0
end_mutex_group
begin_mutex_group
bw
2
1 110
43 0
end_mutex_group
begin_mutex_group
bw
2
1 110
45 0
end_mutex_group
begin_mutex_group
bw
2
1 110
47 0
end_mutex_group
begin_mutex_group
bw
2
1 110
49 0
end_mutex_group
begin_mutex_group
bw
2
1 110
51 0
end_mutex_group
begin_mutex_group
bw
2
1 110
53 0
end_mutex_group
begin_mutex_group
bw
2
1 110
55 0
end_mutex_group
begin_mutex_group
bw
2
1 110
57 0
end_mutex_group
begin_mutex_group
bw
2
1 110
59 0
end_mutex_group
begin_mutex_group
bw
2
1 110
61 0
end_mutex_group
begin_mutex_group
bw
2
1 110
63 0
end_mutex_group
begin_mutex_group
bw
2
1 110
65 0
end_mutex_group
begin_mutex_group
bw
2
1 110
67 0
end_mutex_group
begin_mutex_group
bw
2
1 110
69 0
end_mutex_group
begin_mutex_group
bw
2
1 110
71 0
end_mutex_group
begin_mutex_group
bw
2
1 110
73 0
end_mutex_group
begin_mutex_group
bw
2
1 110
75 0
end_mutex_group
begin_mutex_group
bw
2
1 110
77 0
end_mutex_group
begin_mutex_group
bw
2
1 110
79 0
end_mutex_group
begin_mutex_group
bw
2
1 110
81 0
end_mutex_group
begin_mutex_group
bw
2
1 110
83 0
end_mutex_group
begin_mutex_group
bw
2
1 110
85 0
end_mutex_group
begin_mutex_group
bw
2
1 110
87 0
end_mutex_group
begin_mutex_group
bw
2
1 110
89 0
end_mutex_group
begin_mutex_group
bw
2
1 110
91 0
end_mutex_group
begin_mutex_group
bw
2
1 110
93 0
end_mutex_group
begin_mutex_group
bw
2
1 110
95 0
end_mutex_group
begin_mutex_group
bw
2
1 110
97 0
end_mutex_group
begin_mutex_group
bw
2
1 110
99 0
end_mutex_group
begin_mutex_group
bw
2
1 110
101 0
end_mutex_group
begin_mutex_group
bw
2
1 110
103 0
end_mutex_group
begin_mutex_group
bw
2
1 110
105 0
end_mutex_group
begin_mutex_group
bw
2
1 110
107 0
end_mutex_group
begin_mutex_group
bw
2
1 110
109 0
end_mutex_group
begin_mutex_group
bw
2
1 110
111 0
end_mutex_group
begin_mutex_group
bw
2
1 110
113 0
end_mutex_group
begin_mutex_group
bw
2
1 110
115 0
end_mutex_group
begin_mutex_group
bw
2
1 110
117 0
end_mutex_group
begin_mutex_group
bw
2
1 110
119 0
end_mutex_group
begin_mutex_group
bw
2
1 110
121 0
end_mutex_group
begin_mutex_group
bw
2
1 110
123 0
end_mutex_group
begin_mutex_group
bw
2
1 110
125 0
end_mutex_group
begin_mutex_group
bw
2
1 110
127 0
end_mutex_group
begin_mutex_group
bw
2
1 110
129 0
end_mutex_group
begin_mutex_group
bw
2
1 110
131 0
end_mutex_group
begin_mutex_group
bw
2
1 110
133 0
end_mutex_group
begin_mutex_group
bw
2
1 110
135 0
end_mutex_group
begin_mutex_group
bw
2
1 110
137 0
end_mutex_group
begin_mutex_group
bw
2
1 110
139 0
end_mutex_group
begin_mutex_group
bw
2
1 110
141 0
end_mutex_group
begin_mutex_group
bw
2
1 110
143 0
end_mutex_group
begin_mutex_group
bw
2
1 110
145 0
end_mutex_group
begin_mutex_group
bw
2
1 110
147 0
end_mutex_group
begin_mutex_group
bw
2
1 110
149 0
end_mutex_group
begin_mutex_group
bw
2
1 110
151 0
end_mutex_group
begin_mutex_group
bw
2
1 110
153 0
end_mutex_group
begin_mutex_group
bw
2
1 110
155 0
end_mutex_group
begin_mutex_group
bw
2
1 110
157 0
end_mutex_group
begin_mutex_group
bw
2
1 110
159 0
end_mutex_group
begin_mutex_group
bw
2
1 110
161 0
end_mutex_group
begin_mutex_group
bw
2
1 110
163 0
end_mutex_group
begin_mutex_group
bw
2
1 110
165 0
end_mutex_group
begin_mutex_group
bw
2
1 110
167 0
end_mutex_group
begin_mutex_group
bw
2
1 110
169 0
end_mutex_group
begin_mutex_group
bw
2
1 110
171 0
end_mutex_group
begin_mutex_group
bw
2
1 110
173 0
end_mutex_group
begin_mutex_group
bw
2
1 110
175 0
end_mutex_group
begin_mutex_group
bw
2
1 110
177 0
end_mutex_group
begin_mutex_group
bw
2
1 110
179 0
end_mutex_group
begin_mutex_group
bw
2
1 110
181 0
end_mutex_group
begin_mutex_group
bw
2
1 110
183 0
end_mutex_group
begin_mutex_group
bw
2
1 110
185 0
end_mutex_group
begin_mutex_group
bw
2
1 110
187 0
end_mutex_group
begin_mutex_group
bw
2
1 110
189 0
end_mutex_group
begin_mutex_group
bw
2
1 110
191 0
end_mutex_group
begin_mutex_group
bw
2
1 110
193 0
end_mutex_group
begin_mutex_group
bw
2
1 110
195 0
end_mutex_group
begin_mutex_group
bw
2
1 110
197 0
end_mutex_group
begin_mutex_group
bw
2
1 110
199 0
end_mutex_group
begin_mutex_group
bw
2
1 110
201 0
end_mutex_group
begin_mutex_group
bw
2
1 110
203 0
end_mutex_group
begin_mutex_group
bw
2
1 110
205 0
end_mutex_group
begin_mutex_group
bw
2
1 110
207 0
end_mutex_group
begin_mutex_group
bw
2
1 110
209 0
end_mutex_group
begin_mutex_group
bw
2
1 110
211 0
end_mutex_group
begin_mutex_group
bw
2
1 110
213 0
end_mutex_group
begin_mutex_group
bw
2
1 110
215 0
end_mutex_group
begin_mutex_group
bw
2
1 110
217 0
end_mutex_group
begin_mutex_group
bw
2
1 110
219 0
end_mutex_group
begin_mutex_group
bw
2
1 110
221 0
end_mutex_group
begin_mutex_group
bw
2
1 110
223 0
end_mutex_group
begin_mutex_group
bw
2
1 110
225 0
end_mutex_group
begin_mutex_group
bw
2
1 110
227 0
end_mutex_group
begin_mutex_group
bw
2
1 110
229 0
end_mutex_group
begin_mutex_group
bw
2
1 110
231 0
end_mutex_group
begin_mutex_group
bw
2
1 110
233 0
end_mutex_group
begin_mutex_group
bw
2
1 110
235 0
end_mutex_group
begin_mutex_group
bw
2
1 110
237 0
end_mutex_group
begin_mutex_group
bw
2
1 110
239 0
end_mutex_group
begin_mutex_group
bw
2
1 110
241 0
end_mutex_group
begin_mutex_group
bw
2
1 110
243 0
end_mutex_group
begin_mutex_group
bw
2
1 110
245 0
end_mutex_group
begin_mutex_group
bw
2
1 110
247 0
end_mutex_group
begin_mutex_group
bw
2
1 110
249 0
end_mutex_group
begin_mutex_group
bw
2
1 110
251 0
end_mutex_group
begin_mutex_group
bw
2
1 110
253 0
end_mutex_group
begin_mutex_group
bw
2
1 110
255 0
end_mutex_group
begin_mutex_group
bw
2
1 110
257 0
end_mutex_group
begin_mutex_group
bw
2
1 110
259 0
end_mutex_group
begin_mutex_group
bw
2
1 111
3 0
end_mutex_group
begin_mutex_group
bw
2
1 111
5 0
end_mutex_group
begin_mutex_group
bw
2
1 111
7 0
end_mutex_group
begin_mutex_group
bw
2
1 111
9 0
end_mutex_group
begin_mutex_group
bw
2
1 111
11 0
end_mutex_group
begin_mutex_group
bw
2
1 111
13 0
end_mutex_group
begin_mutex_group
bw
2
1 111
15 0
end_mutex_group
begin_mutex_group
bw
2
1 111
17 0
end_mutex_group
begin_mutex_group
bw
2
1 111
19 0
end_mutex_group
begin_mutex_group
bw
2
1 111
21 0
end_mutex_group
begin_mutex_group
bw
2
1 111
23 0
end_mutex_group
begin_mutex_group
bw
2
1 111
25 0
end_mutex_group
begin_mutex_group
bw
2
1 111
27 0
end_mutex_group
begin_mutex_group
bw
2
1 111
29 0
end_mutex_group
begin_mutex_group
bw
2
1 111
31 0
end_mutex_group
begin_mutex_group
bw
2
1 111
33 0
end_mutex_group
begin_mutex_group
bw
2
1 111
35 0
end_mutex_group
begin_mutex_group
bw
2
1 111
37 0
end_mutex_group
begin_mutex_group
bw
2
1 111
39 0
end_mutex_group
begin_mutex_group
bw
2
1 111
41 0
end_mutex_group
begin_mutex_group
bw
2
1 111
43 0
end_mutex_group
begin_mutex_group
bw
2
1 111
45 0
end_mutex_group
begin_mutex_group
bw
2
1 111
47 0
end_mutex_group
begin_mutex_group
bw
2
1 111
49 0
end_mutex_group
begin_mutex_group
bw
2
1 111
51 0
end_mutex_group
begin_mutex_group
bw
2
1 111
53 0
end_mutex_group
begin_mutex_group
bw
2
1 111
55 0
end_mutex_group
begin_mutex_group
bw
2
1 111
57 0
end_mutex_group
begin_mutex_group
bw
2
1 111
59 0
end_mutex_group
begin_mutex_group
bw
2
1 111
61 0
end_mutex_group
begin_mutex_group
bw
2
1 111
63 0
end_mutex_group
begin_mutex_group
bw
2
1 111
65 0
end_mutex_group
begin_mutex_group
bw
2
1 111
67 0
end_mutex_group
begin_mutex_group
bw
2
1 111
69 0
end_mutex_group
begin_mutex_group
bw
2
1 111
71 0
end_mutex_group
begin_mutex_group
bw
2
1 111
73 0
end_mutex_group
begin_mutex_group
bw
2
1 111
75 0
end_mutex_group
begin_mutex_group
bw
2
1 111
77 0
end_mutex_group
begin_mutex_group
bw
2
1 111
79 0
end_mutex_group
begin_mutex_group
bw
2
1 111
81 0
end_mutex_group
begin_mutex_group
bw
2
1 111
83 0
end_mutex_group
begin_mutex_group
bw
2
1 111
85 0
end_mutex_group
begin_mutex_group
bw
2
1 111
87 0
end_mutex_group
begin_mutex_group
bw
2
1 111
89 0
end_mutex_group
begin_mutex_group
bw
2
1 111
91 0
end_mutex_group
begin_mutex_group
bw
2
1 111
93 0
end_mutex_group
begin_mutex_group
bw
2
1 111
95 0
end_mutex_group
begin_mutex_group
bw
2
1 111
97 0
end_mutex_group
begin_mutex_group
bw
2
1 111
99 0
end_mutex_group
begin_mutex_group
bw
2
1 111
101 0
end_mutex_group
begin_mutex_group
bw
2
1 111
103 0
end_mutex_group
begin_mutex_group
bw
2
1 111
105 0
end_mutex_group
begin_mutex_group
bw
2
1 111
107 0
end_mutex_group
begin_mutex_group
bw
2
1 111
109 0
end_mutex_group
begin_mutex_group
bw
2
1 111
111 0
end_mutex_group
begin_mutex_group
bw
2
1 111
113 0
end_mutex_group
begin_mutex_group
bw
2
1 111
115 0
end_mutex_group
begin_mutex_group
bw
2
1 111
117 0
end_mutex_group
begin_mutex_group
bw
2
1 111
119 0
end_mutex_group
begin_mutex_group
bw
2
1 111
121 0
end_mutex_group
begin_mutex_group
bw
2
1 111
123 0
end_mutex_group
begin_mutex_group
bw
2
1 111
125 0
end_mutex_group
begin_mutex_group
bw
2
1 111
127 0
end_mutex_group
begin_mutex_group
bw
2
1 111
129 0
end_mutex_group
begin_mutex_group
bw
2
1 111
131 0
end_mutex_group
begin_mutex_group
bw
2
1 111
133 0
end_mutex_group
begin_mutex_group
bw
2
1 111
135 0
end_mutex_group
begin_mutex_group
bw
2
1 111
137 0
end_mutex_group
begin_mutex_group
bw
2
1 111
139 0
end_mutex_group
begin_mutex_group
bw
2
1 111
141 0
end_mutex_group
begin_mutex_group
bw
2
1 111
143 0
end_mutex_group
begin_mutex_group
bw
2
1 111
145 0
end_mutex_group
begin_mutex_group
bw
2
1 111
147 0
end_mutex_group
begin_mutex_group
bw
2
1 111
149 0
end_mutex_group
begin_mutex_group
bw
2
1 111
151 0
end_mutex_group
begin_mutex_group
bw
2
1 111
153 0
end_mutex_group
begin_mutex_group
bw
2
1 111
155 0
end_mutex_group
begin_mutex_group
bw
2
1 111
157 0
end_mutex_group
begin_mutex_group
bw
2
1 111
159 0
end_mutex_group
begin_mutex_group
bw
2
1 111
161 0
end_mutex_group
begin_mutex_group
bw
2
1 111
163 0
end_mutex_group
begin_mutex_group
bw
2
1 111
165 0
end_mutex_group
begin_mutex_group
bw
2
1 111
167 0
end_mutex_group
begin_mutex_group
bw
2
1 111
169 0
end_mutex_group
begin_mutex_group
bw
2
1 111
171 0
end_mutex_group
begin_mutex_group
bw
2
1 111
173 0
end_mutex_group
begin_mutex_group
bw
2
1 111
175 0
end_mutex_group
begin_mutex_group
bw
2
1 111
177 0
end_mutex_group
begin_mutex_group
bw
2
1 111
179 0
end_mutex_group
begin_mutex_group
bw
2
1 111
181 0
end_mutex_group
begin_mutex_group
bw
2
1 111
183 0
end_mutex_group
begin_mutex_group
bw
2
1 111
185 0
end_mutex_group
begin_mutex_group
bw
2
1 111
187 0
end_mutex_group
begin_mutex_group
bw
2
1 111
189 0
end_mutex_group
begin_mutex_group
bw
2
1 111
191 0
end_mutex_group
begin_mutex_group
bw
2
1 111
193 0
end_mutex_group
begin_mutex_group
bw
2
1 111
195 0
end_mutex_group
begin_mutex_group
bw
2
1 111
197 0
end_mutex_group
begin_mutex_group
bw
2
1 111
199 0
end_mutex_group
begin_mutex_group
bw
2
1 111
201 0
end_mutex_group
begin_mutex_group
bw
2
1 111
203 0
end_mutex_group
begin_mutex_group
bw
2
1 111
205 0
end_mutex_group
begin_mutex_group
bw
2
1 111
207 0
end_mutex_group
begin_mutex_group
bw
2
1 111
209 0
end_mutex_group
begin_mutex_group
bw
2
1 111
211 0
end_mutex_group
begin_mutex_group
bw
2
1 111
213 0
end_mutex_group
begin_mutex_group
bw
2
1 111
215 0
end_mutex_group
begin_mutex_group
bw
2
1 111
217 0
end_mutex_group
begin_mutex_group
bw
2
1 111
219 0
end_mutex_group
begin_mutex_group
bw
2
1 111
221 0
end_mutex_group
begin_mutex_group
bw
2
1 111
223 0
end_mutex_group
begin_mutex_group
bw
2
1 111
225 0
end_mutex_group
begin_mutex_group
bw
2
1 111
227 0
end_mutex_group
begin_mutex_group
bw
2
1 111
229 0
end_mutex_group
begin_mutex_group
bw
2
1 111
231 0
end_mutex_group
begin_mutex_group
bw
2
1 111
233 0
end_mutex_group
begin_mutex_group
bw
2
1 111
235 0
end_mutex_group
begin_mutex_group
bw
2
1 111
237 0
end_mutex_group
begin_mutex_group
bw
2
1 111
239 0
end_mutex_group
begin_mutex_group
bw
2
1 111
241 0
end_mutex_group
begin_mutex_group
bw
2
1 111
243 0
end_mutex_group
begin_mutex_group
bw
2
1 111
245 0
end_mutex_group
begin_mutex_group
bw
2
1 111
247 0
end_mutex_group
begin_mutex_group
bw
2
1 111
249 0
end_mutex_group
begin_mutex_group
bw
2
1 111
251 0
end_mutex_group
begin_mutex_group
bw
2
1 111
253 0
end_mutex_group
begin_mutex_group
bw
2
1 111
255 0
end_mutex_group
begin_mutex_group
bw
2
1 111
257 0
end_mutex_group
begin_mutex_group
bw
2
1 111
259 0
end_mutex_group
begin_mutex_group
bw
2
1 112
3 0
end_mutex_group
begin_mutex_group
bw
2
1 112
5 0
end_mutex_group
begin_mutex_group
bw
2
1 112
7 0
end_mutex_group
begin_mutex_group
bw
2
1 112
9 0
end_mutex_group
begin_mutex_group
bw
2
1 112
11 0
end_mutex_group
begin_mutex_group
bw
2
1 112
13 0
end_mutex_group
begin_mutex_group
bw
2
1 112
15 0
end_mutex_group
begin_mutex_group
bw
2
1 112
17 0
end_mutex_group
begin_mutex_group
bw
2
1 112
19 0
end_mutex_group
begin_mutex_group
bw
2
1 112
21 0
end_mutex_group
begin_mutex_group
bw
2
1 112
23 0
end_mutex_group
begin_mutex_group
bw
2
1 112
25 0
end_mutex_group
begin_mutex_group
bw
2
1 112
27 0
end_mutex_group
begin_mutex_group
bw
2
1 112
29 0
end_mutex_group
begin_mutex_group
bw
2
1 112
31 0
end_mutex_group
begin_mutex_group
bw
2
1 112
33 0
end_mutex_group
begin_mutex_group
bw
2
1 112
35 0
end_mutex_group
begin_mutex_group
bw
2
1 112
37 0
end_mutex_group
begin_mutex_group
bw
2
1 112
39 0
end_mutex_group
begin_mutex_group
bw
2
1 112
41 0
end_mutex_group
begin_mutex_group
bw
2
1 112
43 0
end_mutex_group
begin_mutex_group
bw
2
1 112
45 0
end_mutex_group
begin_mutex_group
bw
2
1 112
47 0
end_mutex_group
begin_mutex_group
bw
2
1 112
49 0
end_mutex_group
begin_mutex_group
bw
2
1 112
51 0
end_mutex_group
begin_mutex_group
bw
2
1 112
53 0
end_mutex_group
begin_mutex_group
bw
2
1 112
55 0
end_mutex_group
begin_mutex_group
bw
2
1 112
57 0
end_mutex_group
begin_mutex_group
bw
2
1 112
59 0
end_mutex_group
begin_mutex_group
bw
2
1 112
61 0
end_mutex_group
begin_mutex_group
bw
2
1 112
63 0
end_mutex_group
begin_mutex_group
bw
2
1 112
65 0
end_mutex_group
begin_mutex_group
bw
2
1 112
67 0
end_mutex_group
begin_mutex_group
bw
2
1 112
69 0
end_mutex_group
begin_mutex_group
bw
2
1 112
71 0
end_mutex_group
begin_mutex_group
bw
2
1 112
73 0
end_mutex_group
begin_mutex_group
bw
2
1 112
75 0
end_mutex_group
begin_mutex_group
bw
2
1 112
77 0
end_mutex_group
begin_mutex_group
bw
2
1 112
79 0
end_mutex_group
begin_mutex_group
bw
2
1 112
81 0
end_mutex_group
begin_mutex_group
bw
2
1 112
83 0
end_mutex_group
begin_mutex_group
bw
2
1 112
85 0
end_mutex_group
begin_mutex_group
bw
2
1 112
87 0
end_mutex_group
begin_mutex_group
bw
2
1 112
89 0
end_mutex_group
begin_mutex_group
bw
2
1 112
91 0
end_mutex_group
begin_mutex_group
bw
2
1 112
93 0
end_mutex_group
begin_mutex_group
bw
2
1 112
95 0
end_mutex_group
begin_mutex_group
bw
2
1 112
97 0
end_mutex_group
begin_mutex_group
bw
2
1 112
99 0
end_mutex_group
begin_mutex_group
bw
2
1 112
101 0
end_mutex_group
begin_mutex_group
bw
2
1 112
103 0
end_mutex_group
begin_mutex_group
bw
2
1 112
105 0
end_mutex_group
begin_mutex_group
bw
2
1 112
107 0
end_mutex_group
begin_mutex_group
bw
2
1 112
109 0
end_mutex_group
begin_mutex_group
bw
2
1 112
111 0
end_mutex_group
begin_mutex_group
bw
2
1 112
113 0
end_mutex_group
begin_mutex_group
bw
2
1 112
115 0
end_mutex_group
begin_mutex_group
bw
2
1 112
117 0
end_mutex_group
begin_mutex_group
bw
2
1 112
119 0
end_mutex_group
begin_mutex_group
bw
2
1 112
121 0
end_mutex_group
begin_mutex_group
bw
2
1 112
123 0
end_mutex_group
begin_mutex_group
bw
2
1 112
125 0
end_mutex_group
begin_mutex_group
bw
2
1 112
127 0
end_mutex_group
begin_mutex_group
bw
2
1 112
129 0
end_mutex_group
begin_mutex_group
bw
2
1 112
131 0
end_mutex_group
begin_mutex_group
bw
2
1 112
133 0
end_mutex_group
begin_mutex_group
bw
2
1 112
135 0
end_mutex_group
begin_mutex_group
bw
2
1 112
137 0
end_mutex_group
begin_mutex_group
bw
2
1 112
139 0
end_mutex_group
begin_mutex_group
bw
2
1 112
141 0
end_mutex_group
begin_mutex_group
bw
2
1 112
143 0
end_mutex_group
begin_mutex_group
bw
2
1 112
145 0
end_mutex_group
begin_mutex_group
bw
2
1 112
147 0
end_mutex_group
begin_mutex_group
bw
2
1 112
149 0
end_mutex_group
begin_mutex_group
bw
2
1 112
151 0
end_mutex_group
begin_mutex_group
bw
2
1 112
153 0
end_mutex_group
begin_mutex_group
bw
2
1 112
155 0
end_mutex_group
begin_mutex_group
bw
2
1 112
157 0
end_mutex_group
begin_mutex_group
bw
2
1 112
159 0
end_mutex_group
begin_mutex_group
bw
2
1 112
161 0
end_mutex_group
begin_mutex_group
bw
2
1 112
163 0
end_mutex_group
begin_mutex_group
bw
2
1 112
165 0
end_mutex_group
begin_mutex_group
bw
2
1 112
167 0
end_mutex_group
begin_mutex_group
bw
2
1 112
169 0
end_mutex_group
begin_mutex_group
bw
2
1 112
171 0
end_mutex_group
begin_mutex_group
bw
2
1 112
173 0
end_mutex_group
begin_mutex_group
bw
2
1 112
175 0
end_mutex_group
begin_mutex_group
bw
2
1 112
177 0
end_mutex_group
begin_mutex_group
bw
2
1 112
179 0
end_mutex_group
begin_mutex_group
bw
2
1 112
181 0
end_mutex_group
begin_mutex_group
bw
2
1 112
183 0
end_mutex_group
begin_mutex_group
bw
2
1 112
185 0
end_mutex_group
begin_mutex_group
bw
2
1 112
187 0
end_mutex_group
begin_mutex_group
bw
2
1 112
189 0
end_mutex_group
begin_mutex_group
bw
2
1 112
191 0
end_mutex_group
begin_mutex_group
bw
2
1 112
193 0
end_mutex_group
begin_mutex_group
bw
2
1 112
195 0
end_mutex_group
begin_mutex_group
bw
2
1 112
197 0
end_mutex_group
begin_mutex_group
bw
2
1 112
199 0
end_mutex_group
begin_mutex_group
bw
2
1 112
201 0
end_mutex_group
begin_mutex_group
bw
2
1 112
203 0
end_mutex_group
begin_mutex_group
bw
2
1 112
205 0
end_mutex_group
begin_mutex_group
bw
2
1 112
207 0
end_mutex_group
begin_mutex_group
bw
2
1 112
209 0
end_mutex_group
begin_mutex_group
bw
2
1 112
211 0
end_mutex_group
begin_mutex_group
bw
2
1 112
213 0
end_mutex_group
begin_mutex_group
bw
2
1 112
215 0
end_mutex_group
begin_mutex_group
bw
2
1 112
217 0
end_mutex_group
begin_mutex_group
bw
2
1 112
219 0
end_mutex_group
begin_mutex_group
bw
2
1 112
221 0
end_mutex_group
begin_mutex_group
bw
2
1 112
223 0
end_mutex_group
begin_mutex_group
bw
2
1 112
225 0
end_mutex_group
begin_mutex_group
bw
2
1 112
227 0
end_mutex_group
begin_mutex_group
bw
2
1 112
229 0
end_mutex_group
begin_mutex_group
bw
2
1 112
231 0
end_mutex_group
begin_mutex_group
bw
2
1 112
233 0
end_mutex_group
begin_mutex_group
bw
2
1 112
235 0
end_mutex_group
begin_mutex_group
bw
2
1 112
237 0
end_mutex_group
begin_mutex_group
bw
2
1 112
239 0
end_mutex_group
begin_mutex_group
bw
2
1 112
241 0
end_mutex_group
begin_mutex_group
bw
2
1 112
243 0
end_mutex_group
begin_mutex_group
bw
2
1 112
245 0
end_mutex_group
begin_mutex_group
bw
2
1 112
247 0
end_mutex_group
begin_mutex_group
bw
2
1 112
249 0
end_mutex_group
begin_mutex_group
bw
2
1 112
251 0
end_mutex_group
begin_mutex_group
bw
2
1 112
253 0
end_mutex_group
begin_mutex_group
bw
2
1 112
255 0
end_mutex_group
begin_mutex_group
bw
2
1 112
257 0
end_mutex_group
begin_mutex_group
bw
2
1 112
259 0
end_mutex_group
begin_mutex_group
bw
2
1 113
3 0
end_mutex_group
begin_mutex_group
bw
2
1 113
5 0
end_mutex_group
begin_mutex_group
bw
2
1 113
7 0
end_mutex_group
begin_mutex_group
bw
2
1 113
9 0
end_mutex_group
begin_mutex_group
bw
2
1 113
11 0
end_mutex_group
begin_mutex_group
bw
2
1 113
13 0
end_mutex_group
begin_mutex_group
bw
2
1 113
15 0
end_mutex_group
begin_mutex_group
bw
2
1 113
17 0
end_mutex_group
begin_mutex_group
bw
2
1 113
19 0
end_mutex_group
begin_mutex_group
bw
2
1 113
21 0
end_mutex_group
begin_mutex_group
bw
2
1 113
23 0
end_mutex_group
begin_mutex_group
bw
2
1 113
25 0
end_mutex_group
begin_mutex_group
bw
2
1 113
27 0
end_mutex_group
begin_mutex_group
bw
2
1 113
29 0
end_mutex_group
begin_mutex_group
bw
2
1 113
31 0
end_mutex_group
begin_mutex_group
bw
2
1 113
33 0
end_mutex_group
begin_mutex_group
bw
2
1 113
35 0
end_mutex_group
begin_mutex_group
bw
2
1 113
37 0
end_mutex_group
begin_mutex_group
bw
2
1 113
39 0
end_mutex_group
begin_mutex_group
bw
2
1 113
41 0
end_mutex_group
begin_mutex_group
bw
2
1 113
43 0
end_mutex_group
begin_mutex_group
bw
2
1 113
45 0
end_mutex_group
begin_mutex_group
bw
2
1 113
47 0
end_mutex_group
begin_mutex_group
bw
2
1 113
49 0
end_mutex_group
begin_mutex_group
bw
2
1 113
51 0
end_mutex_group
begin_mutex_group
bw
2
1 113
53 0
end_mutex_group
begin_mutex_group
bw
2
1 113
55 0
end_mutex_group
begin_mutex_group
bw
2
1 113
57 0
end_mutex_group
begin_mutex_group
bw
2
1 113
59 0
end_mutex_group
begin_mutex_group
bw
2
1 113
61 0
end_mutex_group
begin_mutex_group
bw
2
1 113
63 0
end_mutex_group
begin_mutex_group
bw
2
1 113
65 0
end_mutex_group
begin_mutex_group
bw
2
1 113
67 0
end_mutex_group
begin_mutex_group
bw
2
1 113
69 0
end_mutex_group
begin_mutex_group
bw
2
1 113
71 0
end_mutex_group
begin_mutex_group
bw
2
1 113
73 0
end_mutex_group
begin_mutex_group
bw
2
1 113
75 0
end_mutex_group
begin_mutex_group
bw
2
1 113
77 0
end_mutex_group
begin_mutex_group
bw
2
1 113
79 0
end_mutex_group
begin_mutex_group
bw
2
1 113
81 0
end_mutex_group
begin_mutex_group
bw
2
1 113
83 0
end_mutex_group
begin_mutex_group
bw
2
1 113
85 0
end_mutex_group
begin_mutex_group
bw
2
1 113
87 0
end_mutex_group
begin_mutex_group
bw
2
1 113
89 0
end_mutex_group
begin_mutex_group
bw
2
1 113
91 0
end_mutex_group
begin_mutex_group
bw
2
1 113
93 0
end_mutex_group
begin_mutex_group
bw
2
1 113
95 0
end_mutex_group
begin_mutex_group
bw
2
1 113
97 0
end_mutex_group
begin_mutex_group
bw
2
1 113
99 0
end_mutex_group
begin_mutex_group
bw
2
1 113
101 0
end_mutex_group
begin_mutex_group
bw
2
1 113
103 0
end_mutex_group
begin_mutex_group
bw
2
1 113
105 0
end_mutex_group
begin_mutex_group
bw
2
1 113
107 0
end_mutex_group
begin_mutex_group
bw
2
1 113
109 0
end_mutex_group
begin_mutex_group
bw
2
1 113
111 0
end_mutex_group
begin_mutex_group
bw
2
1 113
113 0
end_mutex_group
begin_mutex_group
bw
2
1 113
115 0
end_mutex_group
begin_mutex_group
bw
2
1 113
117 0
end_mutex_group
begin_mutex_group
bw
2
1 113
119 0
end_mutex_group
begin_mutex_group
bw
2
1 113
121 0
end_mutex_group
begin_mutex_group
bw
2
1 113
123 0
end_mutex_group
begin_mutex_group
bw
2
1 113
125 0
end_mutex_group
begin_mutex_group
bw
2
1 113
127 0
end_mutex_group
begin_mutex_group
bw
2
1 113
129 0
end_mutex_group
begin_mutex_group
bw
2
1 113
131 0
end_mutex_group
begin_mutex_group
bw
2
1 113
133 0
end_mutex_group
begin_mutex_group
bw
2
1 113
135 0
end_mutex_group
begin_mutex_group
bw
2
1 113
137 0
end_mutex_group
begin_mutex_group
bw
2
1 113
139 0
end_mutex_group
begin_mutex_group
bw
2
1 113
141 0
end_mutex_group
begin_mutex_group
bw
2
1 113
143 0
end_mutex_group
begin_mutex_group
bw
2
1 113
145 0
end_mutex_group
begin_mutex_group
bw
2
1 113
147 0
end_mutex_group
begin_mutex_group
bw
2
1 113
149 0
end_mutex_group
begin_mutex_group
bw
2
1 113
151 0
end_mutex_group
begin_mutex_group
bw
2
1 113
153 0
end_mutex_group
begin_mutex_group
bw
2
1 113
155 0
end_mutex_group
begin_mutex_group
bw
2
1 113
157 0
end_mutex_group
begin_mutex_group
bw
2
1 113
159 0
end_mutex_group
begin_mutex_group
bw
2
1 113
161 0
end_mutex_group
begin_mutex_group
bw
2
1 113
163 0
end_mutex_group
begin_mutex_group
bw
2
1 113
165 0
end_mutex_group
begin_mutex_group
bw
2
1 113
167 0
end_mutex_group
begin_mutex_group
bw
2
1 113
169 0
end_mutex_group
begin_mutex_group
bw
2
1 113
171 0
end_mutex_group
begin_mutex_group
bw
2
1 113
173 0
end_mutex_group
begin_mutex_group
bw
2
1 113
175 0
end_mutex_group
begin_mutex_group
bw
2
1 113
177 0
end_mutex_group
begin_mutex_group
bw
2
1 113
179 0
end_mutex_group
begin_mutex_group
bw
2
1 113
181 0
end_mutex_group
begin_mutex_group
bw
2
1 113
183 0
end_mutex_group
begin_mutex_group
bw
2
1 113
185 0
end_mutex_group
begin_mutex_group
bw
2
1 113
187 0
end_mutex_group
begin_mutex_group
bw
2
1 113
189 0
end_mutex_group
begin_mutex_group
bw
2
1 113
191 0
end_mutex_group
begin_mutex_group
bw
2
1 113
193 0
end_mutex_group
begin_mutex_group
bw
2
1 113
195 0
end_mutex_group
begin_mutex_group
bw
2
1 113
197 0
end_mutex_group
begin_mutex_group
bw
2
1 113
199 0
end_mutex_group
begin_mutex_group
bw
2
1 113
201 0
end_mutex_group
begin_mutex_group
bw
2
1 113
203 0
end_mutex_group
begin_mutex_group
bw
2
1 113
205 0
end_mutex_group
begin_mutex_group
bw
2
1 113
207 0
end_mutex_group
begin_mutex_group
bw
2
1 113
209 0
end_mutex_group
begin_mutex_group
bw
2
1 113
211 0
end_mutex_group
begin_mutex_group
bw
2
1 113
213 0
end_mutex_group
begin_mutex_group
bw
2
1 113
215 0
end_mutex_group
begin_mutex_group
bw
2
1 113
217 0
end_mutex_group
begin_mutex_group
bw
2
1 113
219 0
end_mutex_group
begin_mutex_group
bw
2
1 113
221 0
end_mutex_group
begin_mutex_group
bw
2
1 113
223 0
end_mutex_group
begin_mutex_group
bw
2
1 113
225 0
end_mutex_group
begin_mutex_group
bw
2
1 113
227 0
end_mutex_group
begin_mutex_group
bw
2
1 113
229 0
end_mutex_group
begin_mutex_group
bw
2
1 113
231 0
end_mutex_group
begin_mutex_group
bw
2
1 113
233 0
end_mutex_group
begin_mutex_group
bw
2
1 113
235 0
end_mutex_group
begin_mutex_group
bw
2
1 113
237 0
end_mutex_group
begin_mutex_group
bw
2
1 113
239 0
end_mutex_group
begin_mutex_group
bw
2
1 113
241 0
end_mutex_group
begin_mutex_group
bw
2
1 113
243 0
end_mutex_group
begin_mutex_group
bw
2
1 113
245 0
end_mutex_group
begin_mutex_group
bw
2
1 113
247 0
end_mutex_group
begin_mutex_group
bw
2
1 113
249 0
end_mutex_group
begin_mutex_group
bw
2
1 113
251 0
end_mutex_group
begin_mutex_group
bw
2
1 113
253 0
end_mutex_group
begin_mutex_group
bw
2
1 113
255 0
end_mutex_group
begin_mutex_group
bw
2
1 113
257 0
end_mutex_group
begin_mutex_group
bw
2
1 113
259 0
end_mutex_group
begin_mutex_group
bw
2
1 114
3 0
end_mutex_group
begin_mutex_group
bw
2
1 114
5 0
end_mutex_group
begin_mutex_group
bw
2
1 114
7 0
end_mutex_group
begin_mutex_group
bw
2
1 114
9 0
end_mutex_group
begin_mutex_group
bw
2
1 114
11 0
end_mutex_group
begin_mutex_group
bw
2
1 114
13 0
end_mutex_group
begin_mutex_group
bw
2
1 114
15 0
end_mutex_group
begin_mutex_group
bw
2
1 114
17 0
end_mutex_group
begin_mutex_group
bw
2
1 114
19 0
end_mutex_group
begin_mutex_group
bw
2
1 114
21 0
end_mutex_group
begin_mutex_group
bw
2
1 114
23 0
end_mutex_group
begin_mutex_group
bw
2
1 114
25 0
end_mutex_group
begin_mutex_group
bw
2
1 114
27 0
end_mutex_group
begin_mutex_group
bw
2
1 114
29 0
end_mutex_group
begin_mutex_group
bw
2
1 114
31 0
end_mutex_group
begin_mutex_group
bw
2
1 114
33 0
end_mutex_group
begin_mutex_group
bw
2
1 114
35 0
end_mutex_group
begin_mutex_group
bw
2
1 114
37 0
end_mutex_group
begin_mutex_group
bw
2
1 114
39 0
end_mutex_group
begin_mutex_group
bw
2
1 114
41 0
end_mutex_group
begin_mutex_group
bw
2
1 114
43 0
end_mutex_group
begin_mutex_group
bw
2
1 114
45 0
end_mutex_group
begin_mutex_group
bw
2
1 114
47 0
end_mutex_group
begin_mutex_group
bw
2
1 114
49 0
end_mutex_group
begin_mutex_group
bw
2
1 114
51 0
end_mutex_group
begin_mutex_group
bw
2
1 114
53 0
end_mutex_group
begin_mutex_group
bw
2
1 114
55 0
end_mutex_group
begin_mutex_group
bw
2
1 114
57 0
end_mutex_group
begin_mutex_group
bw
2
1 114
59 0
end_mutex_group
begin_mutex_group
bw
2
1 114
61 0
end_mutex_group
begin_mutex_group
bw
2
1 114
63 0
end_mutex_group
begin_mutex_group
bw
2
1 114
65 0
end_mutex_group
begin_mutex_group
bw
2
1 114
67 0
end_mutex_group
begin_mutex_group
bw
2
1 114
69 0
end_mutex_group
begin_mutex_group
bw
2
1 114
71 0
end_mutex_group
begin_mutex_group
bw
2
1 114
73 0
end_mutex_group
begin_mutex_group
bw
2
1 114
75 0
end_mutex_group
begin_mutex_group
bw
2
1 114
77 0
end_mutex_group
begin_mutex_group
bw
2
1 114
79 0
end_mutex_group
begin_mutex_group
bw
2
1 114
81 0
end_mutex_group
begin_mutex_group
bw
2
1 114
83 0
end_mutex_group
begin_mutex_group
bw
2
1 114
85 0
end_mutex_group
begin_mutex_group
bw
2
1 114
87 0
end_mutex_group
begin_mutex_group
bw
2
1 114
89 0
end_mutex_group
begin_mutex_group
bw
2
1 114
91 0
end_mutex_group
begin_mutex_group
bw
2
1 114
93 0
end_mutex_group
begin_mutex_group
bw
2
1 114
95 0
end_mutex_group
begin_mutex_group
bw
2
1 114
97 0
end_mutex_group
begin_mutex_group
bw
2
1 114
99 0
end_mutex_group
begin_mutex_group
bw
2
1 114
101 0
end_mutex_group
begin_mutex_group
bw
2
1 114
103 0
end_mutex_group
begin_mutex_group
bw
2
1 114
105 0
end_mutex_group
begin_mutex_group
bw
2
1 114
107 0
end_mutex_group
begin_mutex_group
bw
2
1 114
109 0
end_mutex_group
begin_mutex_group
bw
2
1 114
111 0
end_mutex_group
begin_mutex_group
bw
2
1 114
113 0
end_mutex_group
begin_mutex_group
bw
2
1 114
115 0
end_mutex_group
begin_mutex_group
bw
2
1 114
117 0
end_mutex_group
begin_mutex_group
bw
2
1 114
119 0
end_mutex_group
begin_mutex_group
bw
2
1 114
121 0
end_mutex_group
begin_mutex_group
bw
2
1 114
123 0
end_mutex_group
begin_mutex_group
bw
2
1 114
125 0
end_mutex_group
begin_mutex_group
bw
2
1 114
127 0
end_mutex_group
begin_mutex_group
bw
2
1 114
129 0
end_mutex_group
begin_mutex_group
bw
2
1 114
131 0
end_mutex_group
begin_mutex_group
bw
2
1 114
133 0
end_mutex_group
begin_mutex_group
bw
2
1 114
135 0
end_mutex_group
begin_mutex_group
bw
2
1 114
137 0
end_mutex_group
begin_mutex_group
bw
2
1 114
139 0
end_mutex_group
begin_mutex_group
bw
2
1 114
141 0
end_mutex_group
begin_mutex_group
bw
2
1 114
143 0
end_mutex_group
begin_mutex_group
bw
2
1 114
145 0
end_mutex_group
begin_mutex_group
bw
2
1 114
147 0
end_mutex_group
begin_mutex_group
bw
2
1 114
149 0
end_mutex_group
begin_mutex_group
bw
2
1 114
151 0
end_mutex_group
begin_mutex_group
bw
2
1 114
153 0
end_mutex_group
begin_mutex_group
bw
2
1 114
155 0
end_mutex_group
begin_mutex_group
bw
2
1 114
157 0
end_mutex_group
begin_mutex_group
bw
2
1 114
159 0
end_mutex_group
begin_mutex_group
bw
2
1 114
161 0
end_mutex_group
begin_mutex_group
bw
2
1 114
163 0
end_mutex_group
begin_mutex_group
bw
2
1 114
165 0
end_mutex_group
begin_mutex_group
bw
2
1 114
167 0
end_mutex_group
begin_mutex_group
bw
2
1 114
169 0
end_mutex_group
begin_mutex_group
bw
2
1 114
171 0
end_mutex_group
begin_mutex_group
bw
2
1 114
173 0
end_mutex_group
begin_mutex_group
bw
2
1 114
175 0
end_mutex_group
begin_mutex_group
bw
2
1 114
177 0
end_mutex_group
begin_mutex_group
bw
2
1 114
179 0
end_mutex_group
begin_mutex_group
bw
2
1 114
181 0
end_mutex_group
begin_mutex_group
bw
2
1 114
183 0
end_mutex_group
begin_mutex_group
bw
2
1 114
185 0
end_mutex_group
begin_mutex_group
bw
2
1 114
187 0
end_mutex_group
begin_mutex_group
bw
2
1 114
189 0
end_mutex_group
begin_mutex_group
bw
2
1 114
191 0
end_mutex_group
begin_mutex_group
bw
2
1 114
193 0
end_mutex_group
begin_mutex_group
bw
2
1 114
195 0
end_mutex_group
begin_mutex_group
bw
2
1 114
197 0
end_mutex_group
begin_mutex_group
bw
2
1 114
199 0
end_mutex_group
begin_mutex_group
bw
2
1 114
201 0
end_mutex_group
begin_mutex_group
bw
2
1 114
203 0
end_mutex_group
begin_mutex_group
bw
2
1 114
205 0
end_mutex_group
begin_mutex_group
bw
2
1 114
207 0
end_mutex_group
begin_mutex_group
bw
2
1 114
209 0
end_mutex_group
begin_mutex_group
bw
2
1 114
211 0
end_mutex_group
begin_mutex_group
bw
2
1 114
213 0
end_mutex_group
begin_mutex_group
bw
2
1 114
215 0
end_mutex_group
begin_mutex_group
bw
2
1 114
217 0
end_mutex_group
begin_mutex_group
bw
2
1 114
219 0
end_mutex_group
begin_mutex_group
bw
2
1 114
221 0
end_mutex_group
begin_mutex_group
bw
2
1 114
223 0
end_mutex_group
begin_mutex_group
bw
2
1 114
225 0
end_mutex_group
begin_mutex_group
bw
2
1 114
227 0
end_mutex_group
begin_mutex_group
bw
2
1 114
229 0
end_mutex_group
begin_mutex_group
bw
2
1 114
231 0
end_mutex_group
begin_mutex_group
bw
2
1 114
233 0
end_mutex_group
begin_mutex_group
bw
2
1 114
235 0
end_mutex_group
begin_mutex_group
bw
2
1 114
237 0
end_mutex_group
begin_mutex_group
bw
2
1 114
239 0
end_mutex_group
begin_mutex_group
bw
2
1 114
241 0
end_mutex_group
begin_mutex_group
bw
2
1 114
243 0
end_mutex_group
begin_mutex_group
bw
2
1 114
245 0
end_mutex_group
begin_mutex_group
bw
2
1 114
247 0
end_mutex_group
begin_mutex_group
bw
2
1 114
249 0
end_mutex_group
begin_mutex_group
bw
2
1 114
251 0
end_mutex_group
begin_mutex_group
bw
2
1 114
253 0
end_mutex_group
begin_mutex_group
bw
2
1 114
255 0
end_mutex_group
begin_mutex_group
bw
2
1 114
257 0
end_mutex_group
begin_mutex_group
bw
2
1 114
259 0
end_mutex_group
begin_mutex_group
bw
2
1 115
3 0
end_mutex_group
begin_mutex_group
bw
2
1 115
5 0
end_mutex_group
begin_mutex_group
bw
2
1 115
7 0
end_mutex_group
begin_mutex_group
bw
2
1 115
9 0
end_mutex_group
begin_mutex_group
bw
2
1 115
11 0
end_mutex_group
begin_mutex_group
bw
2
1 115
13 0
end_mutex_group
begin_mutex_group
bw
2
1 115
15 0
end_mutex_group
begin_mutex_group
bw
2
1 115
17 0
end_mutex_group
begin_mutex_group
bw
2
1 115
19 0
end_mutex_group
begin_mutex_group
bw
2
1 115
21 0
end_mutex_group
begin_mutex_group
bw
2
1 115
23 0
end_mutex_group
begin_mutex_group
bw
2
1 115
25 0
end_mutex_group
begin_mutex_group
bw
2
1 115
27 0
end_mutex_group
begin_mutex_group
bw
2
1 115
29 0
end_mutex_group
begin_mutex_group
bw
2
1 115
31 0
end_mutex_group
begin_mutex_group
bw
2
1 115
33 0
end_mutex_group
begin_mutex_group
bw
2
1 115
35 0
end_mutex_group
begin_mutex_group
bw
2
1 115
37 0
end_mutex_group
begin_mutex_group
bw
2
1 115
39 0
end_mutex_group
begin_mutex_group
bw
2
1 115
41 0
end_mutex_group
begin_mutex_group
bw
2
1 115
43 0
end_mutex_group
begin_mutex_group
bw
2
1 115
45 0
end_mutex_group
begin_mutex_group
bw
2
1 115
47 0
end_mutex_group
begin_mutex_group
bw
2
1 115
49 0
end_mutex_group
begin_mutex_group
bw
2
1 115
51 0
end_mutex_group
begin_mutex_group
bw
2
1 115
53 0
end_mutex_group
begin_mutex_group
bw
2
1 115
55 0
end_mutex_group
begin_mutex_group
bw
2
1 115
57 0
end_mutex_group
begin_mutex_group
bw
2
1 115
59 0
end_mutex_group
begin_mutex_group
bw
2
1 115
61 0
end_mutex_group
begin_mutex_group
bw
2
1 115
63 0
end_mutex_group
begin_mutex_group
bw
2
1 115
65 0
end_mutex_group
begin_mutex_group
bw
2
1 115
67 0
end_mutex_group
begin_mutex_group
bw
2
1 115
69 0
end_mutex_group
begin_mutex_group
bw
2
1 115
71 0
end_mutex_group
begin_mutex_group
bw
2
1 115
73 0
end_mutex_group
begin_mutex_group
bw
2
1 115
75 0
end_mutex_group
begin_mutex_group
bw
2
1 115
77 0
end_mutex_group
begin_mutex_group
bw
2
1 115
79 0
end_mutex_group
begin_mutex_group
bw
2
1 115
81 0
end_mutex_group
begin_mutex_group
bw
2
1 115
83 0
end_mutex_group
begin_mutex_group
bw
2
1 115
85 0
end_mutex_group
begin_mutex_group
bw
2
1 115
87 0
end_mutex_group
begin_mutex_group
bw
2
1 115
89 0
end_mutex_group
begin_mutex_group
bw
2
1 115
91 0
end_mutex_group
begin_mutex_group
bw
2
1 115
93 0
end_mutex_group
begin_mutex_group
bw
2
1 115
95 0
end_mutex_group
begin_mutex_group
bw
2
1 115
97 0
end_mutex_group
begin_mutex_group
bw
2
1 115
99 0
end_mutex_group
begin_mutex_group
bw
2
1 115
101 0
end_mutex_group
begin_mutex_group
bw
2
1 115
103 0
end_mutex_group
begin_mutex_group
bw
2
1 115
105 0
end_mutex_group
begin_mutex_group
bw
2
1 115
107 0
end_mutex_group
begin_mutex_group
bw
2
1 115
109 0
end_mutex_group
begin_mutex_group
bw
2
1 115
111 0
end_mutex_group
begin_mutex_group
bw
2
1 115
113 0
end_mutex_group
begin_mutex_group
bw
2
1 115
115 0
end_mutex_group
begin_mutex_group
bw
2
1 115
117 0
end_mutex_group
begin_mutex_group
bw
2
1 115
119 0
end_mutex_group
begin_mutex_group
bw
2
1 115
121 0
end_mutex_group
begin_mutex_group
bw
2
1 115
123 0
end_mutex_group
begin_mutex_group
bw
2
1 115
125 0
end_mutex_group
begin_mutex_group
bw
2
1 115
127 0
end_mutex_group
begin_mutex_group
bw
2
1 115
129 0
end_mutex_group
begin_mutex_group
bw
2
1 115
131 0
end_mutex_group
begin_mutex_group
bw
2
1 115
133 0
end_mutex_group
begin_mutex_group
bw
2
1 115
135 0
end_mutex_group
begin_mutex_group
bw
2
1 115
137 0
end_mutex_group
begin_mutex_group
bw
2
1 115
139 0
end_mutex_group
begin_mutex_group
bw
2
1 115
141 0
end_mutex_group
begin_mutex_group
bw
2
1 115
143 0
end_mutex_group
begin_mutex_group
bw
2
1 115
145 0
end_mutex_group
begin_mutex_group
bw
2
1 115
147 0
end_mutex_group
begin_mutex_group
bw
2
1 115
149 0
end_mutex_group
begin_mutex_group
bw
2
1 115
151 0
end_mutex_group
begin_mutex_group
bw
2
1 115
153 0
end_mutex_group
begin_mutex_group
bw
2
1 115
155 0
end_mutex_group
begin_mutex_group
bw
2
1 115
157 0
end_mutex_group
begin_mutex_group
bw
2
1 115
159 0
end_mutex_group
begin_mutex_group
bw
2
1 115
161 0
end_mutex_group
begin_mutex_group
bw
2
1 115
163 0
end_mutex_group
begin_mutex_group
bw
2
1 115
165 0
end_mutex_group
begin_mutex_group
bw
2
1 115
167 0
end_mutex_group
begin_mutex_group
bw
2
1 115
169 0
end_mutex_group
begin_mutex_group
bw
2
1 115
171 0
end_mutex_group
begin_mutex_group
bw
2
1 115
173 0
end_mutex_group
begin_mutex_group
bw
2
1 115
175 0
end_mutex_group
begin_mutex_group
bw
2
1 115
177 0
end_mutex_group
begin_mutex_group
bw
2
1 115
179 0
end_mutex_group
begin_mutex_group
bw
2
1 115
181 0
end_mutex_group
begin_mutex_group
bw
2
1 115
183 0
end_mutex_group
begin_mutex_group
bw
2
1 115
185 0
end_mutex_group
begin_mutex_group
bw
2
1 115
187 0
end_mutex_group
begin_mutex_group
bw
2
1 115
189 0
end_mutex_group
begin_mutex_group
bw
2
1 115
191 0
end_mutex_group
begin_mutex_group
bw
2
1 115
193 0
end_mutex_group
begin_mutex_group
bw
2
1 115
195 0
end_mutex_group
begin_mutex_group
bw
2
1 115
197 0
end_mutex_group
begin_mutex_group
bw
2
1 115
199 0
end_mutex_group
begin_mutex_group
bw
2
1 115
201 0
end_mutex_group
begin_mutex_group
bw
2
1 115
203 0
end_mutex_group
begin_mutex_group
bw
2
1 115
205 0
end_mutex_group
begin_mutex_group
bw
2
1 115
207 0
end_mutex_group
begin_mutex_group
bw
2
1 115
209 0
end_mutex_group
begin_mutex_group
bw
2
1 115
211 0
end_mutex_group
begin_mutex_group
bw
2
1 115
213 0
end_mutex_group
begin_mutex_group
bw
2
1 115
215 0
end_mutex_group
begin_mutex_group
bw
2
1 115
217 0
end_mutex_group
begin_mutex_group
bw
2
1 115
219 0
end_mutex_group
begin_mutex_group
bw
2
1 115
221 0
end_mutex_group
begin_mutex_group
bw
2
1 115
223 0
end_mutex_group
begin_mutex_group
bw
2
1 115
225 0
end_mutex_group
begin_mutex_group
bw
2
1 115
227 0
end_mutex_group
begin_mutex_group
bw
2
1 115
229 0
end_mutex_group
begin_mutex_group
bw
2
1 115
231 0
end_mutex_group
begin_mutex_group
bw
2
1 115
233 0
end_mutex_group
begin_mutex_group
bw
2
1 115
235 0
end_mutex_group
begin_mutex_group
bw
2
1 115
237 0
end_mutex_group
begin_mutex_group
bw
2
1 115
239 0
end_mutex_group
begin_mutex_group
bw
2
1 115
241 0
end_mutex_group
begin_mutex_group
bw
2
1 115
243 0
end_mutex_group
begin_mutex_group
bw
2
1 115
245 0
end_mutex_group
begin_mutex_group
bw
2
1 115
247 0
end_mutex_group
begin_mutex_group
bw
2
1 115
249 0
end_mutex_group
begin_mutex_group
bw
2
1 115
251 0
end_mutex_group
begin_mutex_group
bw
2
1 115
253 0
end_mutex_group
begin_mutex_group
bw
2
1 115
255 0
end_mutex_group
begin_mutex_group
bw
2
1 115
257 0
end_mutex_group
begin_mutex_group
bw
2
1 115
259 0
end_mutex_group
begin_mutex_group
bw
2
1 116
3 0
end_mutex_group
begin_mutex_group
bw
2
1 116
5 0
end_mutex_group
begin_mutex_group
bw
2
1 116
7 0
end_mutex_group
begin_mutex_group
bw
2
1 116
9 0
end_mutex_group
begin_mutex_group
bw
2
1 116
11 0
end_mutex_group
begin_mutex_group
bw
2
1 116
13 0
end_mutex_group
begin_mutex_group
bw
2
1 116
15 0
end_mutex_group
begin_mutex_group
bw
2
1 116
17 0
end_mutex_group
begin_mutex_group
bw
2
1 116
19 0
end_mutex_group
begin_mutex_group
bw
2
1 116
21 0
end_mutex_group
begin_mutex_group
bw
2
1 116
23 0
end_mutex_group
begin_mutex_group
bw
2
1 116
25 0
end_mutex_group
begin_mutex_group
bw
2
1 116
27 0
end_mutex_group
begin_mutex_group
bw
2
1 116
29 0
end_mutex_group
begin_mutex_group
bw
2
1 116
31 0
end_mutex_group
begin_mutex_group
bw
2
1 116
33 0
end_mutex_group
begin_mutex_group
bw
2
1 116
35 0
end_mutex_group
begin_mutex_group
bw
2
1 116
37 0
end_mutex_group
begin_mutex_group
bw
2
1 116
39 0
end_mutex_group
begin_mutex_group
bw
2
1 116
41 0
end_mutex_group
begin_mutex_group
bw
2
1 116
43 0
end_mutex_group
begin_mutex_group
bw
2
1 116
45 0
end_mutex_group
begin_mutex_group
bw
2
1 116
47 0
end_mutex_group
begin_mutex_group
bw
2
1 116
49 0
end_mutex_group
begin_mutex_group
bw
2
1 116
51 0
end_mutex_group
begin_mutex_group
bw
2
1 116
53 0
end_mutex_group
begin_mutex_group
bw
2
1 116
55 0
end_mutex_group
begin_mutex_group
bw
2
1 116
57 0
end_mutex_group
begin_mutex_group
bw
2
1 116
59 0
end_mutex_group
begin_mutex_group
bw
2
1 116
61 0
end_mutex_group
begin_mutex_group
bw
2
1 116
63 0
end_mutex_group
begin_mutex_group
bw
2
1 116
65 0
end_mutex_group
begin_mutex_group
bw
2
1 116
67 0
end_mutex_group
begin_mutex_group
bw
2
1 116
69 0
end_mutex_group
begin_mutex_group
bw
2
1 116
71 0
end_mutex_group
begin_mutex_group
bw
2
1 116
73 0
end_mutex_group
begin_mutex_group
bw
2
1 116
75 0
end_mutex_group
begin_mutex_group
bw
2
1 116
77 0
end_mutex_group
begin_mutex_group
bw
2
1 116
79 0
end_mutex_group
begin_mutex_group
bw
2
1 116
81 0
end_mutex_group
begin_mutex_group
bw
2
1 116
83 0
end_mutex_group
begin_mutex_group
bw
2
1 116
85 0
end_mutex_group
begin_mutex_group
bw
2
1 116
87 0
end_mutex_group
begin_mutex_group
bw
2
1 116
89 0
end_mutex_group
begin_mutex_group
bw
2
1 116
91 0
end_mutex_group
begin_mutex_group
bw
2
1 116
93 0
end_mutex_group
begin_mutex_group
bw
2
1 116
95 0
end_mutex_group
begin_mutex_group
bw
2
1 116
97 0
end_mutex_group
begin_mutex_group
bw
2
1 116
99 0
end_mutex_group
begin_mutex_group
bw
2
1 116
101 0
end_mutex_group
begin_mutex_group
bw
2
1 116
103 0
end_mutex_group
begin_mutex_group
bw
2
1 116
105 0
end_mutex_group
begin_mutex_group
bw
2
1 116
107 0
end_mutex_group
begin_mutex_group
bw
2
1 116
109 0
end_mutex_group
begin_mutex_group
bw
2
1 116
111 0
end_mutex_group
begin_mutex_group
bw
2
1 116
113 0
end_mutex_group
begin_mutex_group
bw
2
1 116
115 0
end_mutex_group
begin_mutex_group
bw
2
1 116
117 0
end_mutex_group
begin_mutex_group
bw
2
1 116
119 0
end_mutex_group
begin_mutex_group
bw
2
1 116
121 0
end_mutex_group
begin_mutex_group
bw
2
1 116
123 0
end_mutex_group
begin_mutex_group
bw
2
1 116
125 0
end_mutex_group
begin_mutex_group
bw
2
1 116
127 0
end_mutex_group
begin_mutex_group
bw
2
1 116
129 0
end_mutex_group
begin_mutex_group
bw
2
1 116
131 0
end_mutex_group
begin_mutex_group
bw
2
1 116
133 0
end_mutex_group
begin_mutex_group
bw
2
1 116
135 0
end_mutex_group
begin_mutex_group
bw
2
1 116
137 0
end_mutex_group
begin_mutex_group
bw
2
1 116
139 0
end_mutex_group
begin_mutex_group
bw
2
1 116
141 0
end_mutex_group
begin_mutex_group
bw
2
1 116
143 0
end_mutex_group
begin_mutex_group
bw
2
1 116
145 0
end_mutex_group
begin_mutex_group
bw
2
1 116
147 0
end_mutex_group
begin_mutex_group
bw
2
1 116
149 0
end_mutex_group
begin_mutex_group
bw
2
1 116
151 0
end_mutex_group
begin_mutex_group
bw
2
1 116
153 0
end_mutex_group
begin_mutex_group
bw
2
1 116
155 0
end_mutex_group
begin_mutex_group
bw
2
1 116
157 0
end_mutex_group
begin_mutex_group
bw
2
1 116
159 0
end_mutex_group
begin_mutex_group
bw
2
1 116
161 0
end_mutex_group
begin_mutex_group
bw
2
1 116
163 0
end_mutex_group
begin_mutex_group
bw
2
1 116
165 0
end_mutex_group
begin_mutex_group
bw
2
1 116
167 0
end_mutex_group
begin_mutex_group
bw
2
1 116
169 0
end_mutex_group
begin_mutex_group
bw
2
1 116
171 0
end_mutex_group
begin_mutex_group
bw
2
1 116
173 0
end_mutex_group
begin_mutex_group
bw
2
1 116
175 0
end_mutex_group
begin_mutex_group
bw
2
1 116
177 0
end_mutex_group
begin_mutex_group
bw
2
1 116
179 0
end_mutex_group
begin_mutex_group
bw
2
1 116
181 0
end_mutex_group
begin_mutex_group
bw
2
1 116
183 0
end_mutex_group
begin_mutex_group
bw
2
1 116
185 0
end_mutex_group
begin_mutex_group
bw
2
1 116
187 0
end_mutex_group
begin_mutex_group
bw
2
1 116
189 0
end_mutex_group
begin_mutex_group
bw
2
1 116
191 0
end_mutex_group
begin_mutex_group
bw
2
1 116
193 0
end_mutex_group
begin_mutex_group
bw
2
1 116
195 0
end_mutex_group
begin_mutex_group
bw
2
1 116
197 0
end_mutex_group
begin_mutex_group
bw
2
1 116
199 0
end_mutex_group
begin_mutex_group
bw
2
1 116
201 0
end_mutex_group
begin_mutex_group
bw
2
1 116
203 0
end_mutex_group
begin_mutex_group
bw
2
1 116
205 0
end_mutex_group
begin_mutex_group
bw
2
1 116
207 0
end_mutex_group
begin_mutex_group
bw
2
1 116
209 0
end_mutex_group
begin_mutex_group
bw
2
1 116
211 0
end_mutex_group
begin_mutex_group
bw
2
1 116
213 0
end_mutex_group
begin_mutex_group
bw
2
1 116
215 0
end_mutex_group
begin_mutex_group
bw
2
1 116
217 0
end_mutex_group
begin_mutex_group
bw
2
1 116
219 0
end_mutex_group
begin_mutex_group
bw
2
1 116
221 0
end_mutex_group
begin_mutex_group
bw
2
1 116
223 0
end_mutex_group
begin_mutex_group
bw
2
1 116
225 0
end_mutex_group
begin_mutex_group
bw
2
1 116
227 0
end_mutex_group
begin_mutex_group
bw
2
1 116
229 0
end_mutex_group
begin_mutex_group
bw
2
1 116
231 0
end_mutex_group
begin_mutex_group
bw
2
1 116
233 0
end_mutex_group
begin_mutex_group
bw
2
1 116
235 0
end_mutex_group
begin_mutex_group
bw
2
1 116
237 0
end_mutex_group
begin_mutex_group
bw
2
1 116
239 0
end_mutex_group
begin_mutex_group
bw
2
1 116
241 0
end_mutex_group
begin_mutex_group
bw
2
1 116
243 0
end_mutex_group
begin_mutex_group
bw
2
1 116
245 0
end_mutex_group
begin_mutex_group
bw
2
1 116
247 0
end_mutex_group
begin_mutex_group
bw
2
1 116
249 0
end_mutex_group
begin_mutex_group
bw
2
1 116
251 0
end_mutex_group
begin_mutex_group
bw
2
1 116
253 0
end_mutex_group
begin_mutex_group
bw
2
1 116
255 0
end_mutex_group
begin_mutex_group
bw
2
1 116
257 0
end_mutex_group
begin_mutex_group
bw
2
1 116
259 0
end_mutex_group
begin_mutex_group
bw
2
1 117
3 0
end_mutex_group
begin_mutex_group
bw
2
1 117
5 0
end_mutex_group
begin_mutex_group
bw
2
1 117
7 0
end_mutex_group
begin_mutex_group
bw
2
1 117
9 0
end_mutex_group
begin_mutex_group
bw
2
1 117
11 0
end_mutex_group
begin_mutex_group
bw
2
1 117
13 0
end_mutex_group
begin_mutex_group
bw
2
1 117
15 0
end_mutex_group
begin_mutex_group
bw
2
1 117
17 0
end_mutex_group
begin_mutex_group
bw
2
1 117
19 0
end_mutex_group
begin_mutex_group
bw
2
1 117
21 0
end_mutex_group
begin_mutex_group
bw
2
1 117
23 0
end_mutex_group
begin_mutex_group
bw
2
1 117
25 0
end_mutex_group
begin_mutex_group
bw
2
1 117
27 0
end_mutex_group
begin_mutex_group
bw
2
1 117
29 0
end_mutex_group
begin_mutex_group
bw
2
1 117
31 0
end_mutex_group
begin_mutex_group
bw
2
1 117
33 0
end_mutex_group
begin_mutex_group
bw
2
1 117
35 0
end_mutex_group
begin_mutex_group
bw
2
1 117
37 0
end_mutex_group
begin_mutex_group
bw
2
1 117
39 0
end_mutex_group
begin_mutex_group
bw
2
1 117
41 0
end_mutex_group
begin_mutex_group
bw
2
1 117
43 0
end_mutex_group
begin_mutex_group
bw
2
1 117
45 0
end_mutex_group
begin_mutex_group
bw
2
1 117
47 0
end_mutex_group
begin_mutex_group
bw
2
1 117
49 0
end_mutex_group
begin_mutex_group
bw
2
1 117
51 0
end_mutex_group
begin_mutex_group
bw
2
1 117
53 0
end_mutex_group
begin_mutex_group
bw
2
1 117
55 0
end_mutex_group
begin_mutex_group
bw
2
1 117
57 0
end_mutex_group
begin_mutex_group
bw
2
1 117
59 0
end_mutex_group
begin_mutex_group
bw
2
1 117
61 0
end_mutex_group
begin_mutex_group
bw
2
1 117
63 0
end_mutex_group
begin_mutex_group
bw
2
1 117
65 0
end_mutex_group
begin_mutex_group
bw
2
1 117
67 0
end_mutex_group
begin_mutex_group
bw
2
1 117
69 0
end_mutex_group
begin_mutex_group
bw
2
1 117
71 0
end_mutex_group
begin_mutex_group
bw
2
1 117
73 0
end_mutex_group
begin_mutex_group
bw
2
1 117
75 0
end_mutex_group
begin_mutex_group
bw
2
1 117
77 0
end_mutex_group
begin_mutex_group
bw
2
1 117
79 0
end_mutex_group
begin_mutex_group
bw
2
1 117
81 0
end_mutex_group
begin_mutex_group
bw
2
1 117
83 0
end_mutex_group
begin_mutex_group
bw
2
1 117
85 0
end_mutex_group
begin_mutex_group
bw
2
1 117
87 0
end_mutex_group
begin_mutex_group
bw
2
1 117
89 0
end_mutex_group
begin_mutex_group
bw
2
1 117
91 0
end_mutex_group
begin_mutex_group
bw
2
1 117
93 0
end_mutex_group
begin_mutex_group
bw
2
1 117
95 0
end_mutex_group
begin_mutex_group
bw
2
1 117
97 0
end_mutex_group
begin_mutex_group
bw
2
1 117
99 0
end_mutex_group
begin_mutex_group
bw
2
1 117
101 0
end_mutex_group
begin_mutex_group
bw
2
1 117
103 0
end_mutex_group
begin_mutex_group
bw
2
1 117
105 0
end_mutex_group
begin_mutex_group
bw
2
1 117
107 0
end_mutex_group
begin_mutex_group
bw
2
1 117
109 0
end_mutex_group
begin_mutex_group
bw
2
1 117
111 0
end_mutex_group
begin_mutex_group
bw
2
1 117
113 0
end_mutex_group
begin_mutex_group
bw
2
1 117
115 0
end_mutex_group
begin_mutex_group
bw
2
1 117
117 0
end_mutex_group
begin_mutex_group
bw
2
1 117
119 0
end_mutex_group
begin_mutex_group
bw
2
1 117
121 0
end_mutex_group
begin_mutex_group
bw
2
1 117
123 0
end_mutex_group
begin_mutex_group
bw
2
1 117
125 0
end_mutex_group
begin_mutex_group
bw
2
1 117
127 0
end_mutex_group
begin_mutex_group
bw
2
1 117
129 0
end_mutex_group
begin_mutex_group
bw
2
1 117
131 0
end_mutex_group
begin_mutex_group
bw
2
1 117
133 0
end_mutex_group
begin_mutex_group
bw
2
1 117
135 0
end_mutex_group
begin_mutex_group
bw
2
1 117
137 0
end_mutex_group
begin_mutex_group
bw
2
1 117
139 0
end_mutex_group
begin_mutex_group
bw
2
1 117
141 0
end_mutex_group
begin_mutex_group
bw
2
1 117
143 0
end_mutex_group
begin_mutex_group
bw
2
1 117
145 0
end_mutex_group
begin_mutex_group
bw
2
1 117
147 0
end_mutex_group
begin_mutex_group
bw
2
1 117
149 0
end_mutex_group
begin_mutex_group
bw
2
1 117
151 0
end_mutex_group
begin_mutex_group
bw
2
1 117
153 0
end_mutex_group
begin_mutex_group
bw
2
1 117
155 0
end_mutex_group
begin_mutex_group
bw
2
1 117
157 0
end_mutex_group
begin_mutex_group
bw
2
1 117
159 0
end_mutex_group
begin_mutex_group
bw
2
1 117
161 0
end_mutex_group
begin_mutex_group
bw
2
1 117
163 0
end_mutex_group
begin_mutex_group
bw
2
1 117
165 0
end_mutex_group
begin_mutex_group
bw
2
1 117
167 0
end_mutex_group
begin_mutex_group
bw
2
1 117
169 0
end_mutex_group
begin_mutex_group
bw
2
1 117
171 0
end_mutex_group
begin_mutex_group
bw
2
1 117
173 0
end_mutex_group
begin_mutex_group
bw
2
1 117
175 0
end_mutex_group
begin_mutex_group
bw
2
1 117
177 0
end_mutex_group
begin_mutex_group
bw
2
1 117
179 0
end_mutex_group
begin_mutex_group
bw
2
1 117
181 0
end_mutex_group
begin_mutex_group
bw
2
1 117
183 0
end_mutex_group
begin_mutex_group
bw
2
1 117
185 0
end_mutex_group
begin_mutex_group
bw
2
1 117
187 0
end_mutex_group
begin_mutex_group
bw
2
1 117
189 0
end_mutex_group
begin_mutex_group
bw
2
1 117
191 0
end_mutex_group
begin_mutex_group
bw
2
1 117
193 0
end_mutex_group
begin_mutex_group
bw
2
1 117
195 0
end_mutex_group
begin_mutex_group
bw
2
1 117
197 0
end_mutex_group
begin_mutex_group
bw
2
1 117
199 0
end_mutex_group
begin_mutex_group
bw
2
1 117
201 0
end_mutex_group
begin_mutex_group
bw
2
1 117
203 0
end_mutex_group
begin_mutex_group
bw
2
1 117
205 0
end_mutex_group
begin_mutex_group
bw
2
1 117
207 0
end_mutex_group
begin_mutex_group
bw
2
1 117
209 0
end_mutex_group
begin_mutex_group
bw
2
1 117
211 0
end_mutex_group
begin_mutex_group
bw
2
1 117
213 0
end_mutex_group
begin_mutex_group
bw
2
1 117
215 0
end_mutex_group
begin_mutex_group
bw
2
1 117
217 0
end_mutex_group
begin_mutex_group
bw
2
1 117
219 0
end_mutex_group
begin_mutex_group
bw
2
1 117
221 0
end_mutex_group
begin_mutex_group
bw
2
1 117
223 0
end_mutex_group
begin_mutex_group
bw
2
1 117
225 0
end_mutex_group
begin_mutex_group
bw
2
1 117
227 0
end_mutex_group
begin_mutex_group
bw
2
1 117
229 0
end_mutex_group
begin_mutex_group
bw
2
1 117
231 0
end_mutex_group
begin_mutex_group
bw
2
1 117
233 0
end_mutex_group
begin_mutex_group
bw
2
1 117
235 0
end_mutex_group
begin_mutex_group
bw
2
1 117
237 0
end_mutex_group
begin_mutex_group
bw
2
1 117
239 0
end_mutex_group
begin_mutex_group
bw
2
1 117
241 0
end_mutex_group
begin_mutex_group
bw
2
1 117
243 0
end_mutex_group
begin_mutex_group
bw
2
1 117
245 0
end_mutex_group
begin_mutex_group
bw
2
1 117
247 0
end_mutex_group
begin_mutex_group
bw
2
1 117
249 0
end_mutex_group
begin_mutex_group
bw
2
1 117
251 0
end_mutex_group
begin_mutex_group
bw
2
1 117
253 0
end_mutex_group
begin_mutex_group
bw
2
1 117
255 0
end_mutex_group
begin_mutex_group
bw
2
1 117
257 0
end_mutex_group
begin_mutex_group
bw
2
1 117
259 0
end_mutex_group
begin_mutex_group
bw
2
1 118
3 0
end_mutex_group
begin_mutex_group
bw
2
1 118
5 0
end_mutex_group
begin_mutex_group
bw
2
1 118
7 0
end_mutex_group
begin_mutex_group
bw
2
1 118
9 0
end_mutex_group
begin_mutex_group
bw
2
1 118
11 0
end_mutex_group
begin_mutex_group
bw
2
1 118
13 0
end_mutex_group
begin_mutex_group
bw
2
1 118
15 0
end_mutex_group
begin_mutex_group
bw
2
1 118
17 0
end_mutex_group
begin_mutex_group
bw
2
1 118
19 0
end_mutex_group
begin_mutex_group
bw
2
1 118
21 0
end_mutex_group
begin_mutex_group
bw
2
1 118
23 0
end_mutex_group
begin_mutex_group
bw
2
1 118
25 0
end_mutex_group
begin_mutex_group
bw
2
1 118
27 0
end_mutex_group
begin_mutex_group
bw
2
1 118
29 0
end_mutex_group
begin_mutex_group
bw
2
1 118
31 0
end_mutex_group
begin_mutex_group
bw
2
1 118
33 0
end_mutex_group
begin_mutex_group
bw
2
1 118
35 0
end_mutex_group
begin_mutex_group
bw
2
1 118
37 0
end_mutex_group
begin_mutex_group
bw
2
1 118
39 0
end_mutex_group
begin_mutex_group
bw
2
1 118
41 0
end_mutex_group
begin_mutex_group
bw
2
1 118
43 0
end_mutex_group
begin_mutex_group
bw
2
1 118
45 0
end_mutex_group
begin_mutex_group
bw
2
1 118
47 0
end_mutex_group
begin_mutex_group
bw
2
1 118
49 0
end_mutex_group
begin_mutex_group
bw
2
1 118
51 0
end_mutex_group
begin_mutex_group
bw
2
1 118
53 0
end_mutex_group
begin_mutex_group
bw
2
1 118
55 0
end_mutex_group
begin_mutex_group
bw
2
1 118
57 0
end_mutex_group
begin_mutex_group
bw
2
1 118
59 0
end_mutex_group
begin_mutex_group
bw
2
1 118
61 0
end_mutex_group
begin_mutex_group
bw
2
1 118
63 0
end_mutex_group
begin_mutex_group
bw
2
1 118
65 0
end_mutex_group
begin_mutex_group
bw
2
1 118
67 0
end_mutex_group
begin_mutex_group
bw
2
1 118
69 0
end_mutex_group
begin_mutex_group
bw
2
1 118
71 0
end_mutex_group
begin_mutex_group
bw
2
1 118
73 0
end_mutex_group
begin_mutex_group
bw
2
1 118
75 0
end_mutex_group
begin_mutex_group
bw
2
1 118
77 0
end_mutex_group
begin_mutex_group
bw
2
1 118
79 0
end_mutex_group
begin_mutex_group
bw
2
1 118
81 0
end_mutex_group
begin_mutex_group
bw
2
1 118
83 0
end_mutex_group
begin_mutex_group
bw
2
1 118
85 0
end_mutex_group
begin_mutex_group
bw
2
1 118
87 0
end_mutex_group
begin_mutex_group
bw
2
1 118
89 0
end_mutex_group
begin_mutex_group
bw
2
1 118
91 0
end_mutex_group
begin_mutex_group
bw
2
1 118
93 0
end_mutex_group
begin_mutex_group
bw
2
1 118
95 0
end_mutex_group
begin_mutex_group
bw
2
1 118
97 0
end_mutex_group
begin_mutex_group
bw
2
1 118
99 0
end_mutex_group
begin_mutex_group
bw
2
1 118
101 0
end_mutex_group
begin_mutex_group
bw
2
1 118
103 0
end_mutex_group
begin_mutex_group
bw
2
1 118
105 0
end_mutex_group
begin_mutex_group
bw
2
1 118
107 0
end_mutex_group
begin_mutex_group
bw
2
1 118
109 0
end_mutex_group
begin_mutex_group
bw
2
1 118
111 0
end_mutex_group
begin_mutex_group
bw
2
1 118
113 0
end_mutex_group
begin_mutex_group
bw
2
1 118
115 0
end_mutex_group
begin_mutex_group
bw
2
1 118
117 0
end_mutex_group
begin_mutex_group
bw
2
1 118
119 0
end_mutex_group
begin_mutex_group
bw
2
1 118
121 0
end_mutex_group
begin_mutex_group
bw
2
1 118
123 0
end_mutex_group
begin_mutex_group
bw
2
1 118
125 0
end_mutex_group
begin_mutex_group
bw
2
1 118
127 0
end_mutex_group
begin_mutex_group
bw
2
1 118
129 0
end_mutex_group
begin_mutex_group
bw
2
1 118
131 0
end_mutex_group
begin_mutex_group
bw
2
1 118
133 0
end_mutex_group
begin_mutex_group
bw
2
1 118
135 0
end_mutex_group
begin_mutex_group
bw
2
1 118
137 0
end_mutex_group
begin_mutex_group
bw
2
1 118
139 0
end_mutex_group
begin_mutex_group
bw
2
1 118
141 0
end_mutex_group
begin_mutex_group
bw
2
1 118
143 0
end_mutex_group
begin_mutex_group
bw
2
1 118
145 0
end_mutex_group
begin_mutex_group
bw
2
1 118
147 0
end_mutex_group
begin_mutex_group
bw
2
1 118
149 0
end_mutex_group
begin_mutex_group
bw
2
1 118
151 0
end_mutex_group
begin_mutex_group
bw
2
1 118
153 0
end_mutex_group
begin_mutex_group
bw
2
1 118
155 0
end_mutex_group
begin_mutex_group
bw
2
1 118
157 0
end_mutex_group
begin_mutex_group
bw
2
1 118
159 0
end_mutex_group
begin_mutex_group
bw
2
1 118
161 0
end_mutex_group
begin_mutex_group
bw
2
1 118
163 0
end_mutex_group
begin_mutex_group
bw
2
1 118
165 0
end_mutex_group
begin_mutex_group
bw
2
1 118
167 0
end_mutex_group
begin_mutex_group
bw
2
1 118
169 0
end_mutex_group
begin_mutex_group
bw
2
1 118
171 0
end_mutex_group
begin_mutex_group
bw
2
1 118
173 0
end_mutex_group
begin_mutex_group
bw
2
1 118
175 0
end_mutex_group
begin_mutex_group
bw
2
1 118
177 0
end_mutex_group
begin_mutex_group
bw
2
1 118
179 0
end_mutex_group
begin_mutex_group
bw
2
1 118
181 0
end_mutex_group
begin_mutex_group
bw
2
1 118
183 0
end_mutex_group
begin_mutex_group
bw
2
1 118
185 0
end_mutex_group
begin_mutex_group
bw
2
1 118
187 0
end_mutex_group
begin_mutex_group
bw
2
1 118
189 0
end_mutex_group
begin_mutex_group
bw
2
1 118
191 0
end_mutex_group
begin_mutex_group
bw
2
1 118
193 0
end_mutex_group
begin_mutex_group
bw
2
1 118
195 0
end_mutex_group
begin_mutex_group
bw
2
1 118
197 0
end_mutex_group
begin_mutex_group
bw
2
1 118
199 0
end_mutex_group
begin_mutex_group
bw
2
1 118
201 0
end_mutex_group
begin_mutex_group
bw
2
1 118
203 0
end_mutex_group
begin_mutex_group
bw
2
1 118
205 0
end_mutex_group
begin_mutex_group
bw
2
1 118
207 0
end_mutex_group
begin_mutex_group
bw
2
1 118
209 0
end_mutex_group
begin_mutex_group
bw
2
1 118
211 0
end_mutex_group
begin_mutex_group
bw
2
1 118
213 0
end_mutex_group
begin_mutex_group
bw
2
1 118
215 0
end_mutex_group
begin_mutex_group
bw
2
1 118
217 0
end_mutex_group
begin_mutex_group
bw
2
1 118
219 0
end_mutex_group
begin_mutex_group
bw
2
1 118
221 0
end_mutex_group
begin_mutex_group
bw
2
1 118
223 0
end_mutex_group
begin_mutex_group
bw
2
1 118
225 0
end_mutex_group
begin_mutex_group
bw
2
1 118
227 0
end_mutex_group
begin_mutex_group
bw
2
1 118
229 0
end_mutex_group
begin_mutex_group
bw
2
1 118
231 0
end_mutex_group
begin_mutex_group
bw
2
1 118
233 0
end_mutex_group
begin_mutex_group
bw
2
1 118
235 0
end_mutex_group
begin_mutex_group
bw
2
1 118
237 0
end_mutex_group
begin_mutex_group
bw
2
1 118
239 0
end_mutex_group
begin_mutex_group
bw
2
1 118
241 0
end_mutex_group
begin_mutex_group
bw
2
1 118
243 0
end_mutex_group
begin_mutex_group
bw
2
1 118
245 0
end_mutex_group
begin_mutex_group
bw
2
1 118
247 0
end_mutex_group
begin_mutex_group
bw
2
1 118
249 0
end_mutex_group
begin_mutex_group
bw
2
1 118
251 0
end_mutex_group
begin_mutex_group
bw
2
1 118
253 0
end_mutex_group
begin_mutex_group
bw
2
1 118
255 0
end_mutex_group
begin_mutex_group
bw
2
1 118
257 0
end_mutex_group
begin_mutex_group
bw
2
1 118
259 0
end_mutex_group
begin_mutex_group
bw
2
1 119
3 0
end_mutex_group
begin_mutex_group
bw
2
1 119
5 0
end_mutex_group
begin_mutex_group
bw
2
1 119
7 0
end_mutex_group
begin_mutex_group
bw
2
1 119
9 0
end_mutex_group
begin_mutex_group
bw
2
1 119
11 0
end_mutex_group
begin_mutex_group
bw
2
1 119
13 0
end_mutex_group
begin_mutex_group
bw
2
1 119
15 0
end_mutex_group
begin_mutex_group
bw
2
1 119
17 0
end_mutex_group
begin_mutex_group
bw
2
1 119
19 0
end_mutex_group
begin_mutex_group
bw
2
1 119
21 0
end_mutex_group
begin_mutex_group
bw
2
1 119
23 0
end_mutex_group
begin_mutex_group
bw
2
1 119
25 0
end_mutex_group
begin_mutex_group
bw
2
1 119
27 0
end_mutex_group
begin_mutex_group
bw
2
1 119
29 0
end_mutex_group
begin_mutex_group
bw
2
1 119
31 0
end_mutex_group
begin_mutex_group
bw
2
1 119
33 0
end_mutex_group
begin_mutex_group
bw
2
1 119
35 0
end_mutex_group
begin_mutex_group
bw
2
1 119
37 0
end_mutex_group
begin_mutex_group
bw
2
1 119
39 0
end_mutex_group
begin_mutex_group
bw
2
1 119
41 0
end_mutex_group
begin_mutex_group
bw
2
1 119
43 0
end_mutex_group
begin_mutex_group
bw
2
1 119
45 0
end_mutex_group
begin_mutex_group
bw
2
1 119
47 0
end_mutex_group
begin_mutex_group
bw
2
1 119
49 0
end_mutex_group
begin_mutex_group
bw
2
1 119
51 0
end_mutex_group
begin_mutex_group
bw
2
1 119
53 0
end_mutex_group
begin_mutex_group
bw
2
1 119
55 0
end_mutex_group
begin_mutex_group
bw
2
1 119
57 0
end_mutex_group
begin_mutex_group
bw
2
1 119
59 0
end_mutex_group
begin_mutex_group
bw
2
1 119
61 0
end_mutex_group
begin_mutex_group
bw
2
1 119
63 0
end_mutex_group
begin_mutex_group
bw
2
1 119
65 0
end_mutex_group
begin_mutex_group
bw
2
1 119
67 0
end_mutex_group
begin_mutex_group
bw
2
1 119
69 0
end_mutex_group
begin_mutex_group
bw
2
1 119
71 0
end_mutex_group
begin_mutex_group
bw
2
1 119
73 0
end_mutex_group
begin_mutex_group
bw
2
1 119
75 0
end_mutex_group
begin_mutex_group
bw
2
1 119
77 0
end_mutex_group
begin_mutex_group
bw
2
1 119
79 0
end_mutex_group
begin_mutex_group
bw
2
1 119
81 0
end_mutex_group
begin_mutex_group
bw
2
1 119
83 0
end_mutex_group
begin_mutex_group
bw
2
1 119
85 0
end_mutex_group
begin_mutex_group
bw
2
1 119
87 0
end_mutex_group
begin_mutex_group
bw
2
1 119
89 0
end_mutex_group
begin_mutex_group
bw
2
1 119
91 0
end_mutex_group
begin_mutex_group
bw
2
1 119
93 0
end_mutex_group
begin_mutex_group
bw
2
1 119
95 0
end_mutex_group
begin_mutex_group
bw
2
1 119
97 0
end_mutex_group
begin_mutex_group
bw
2
1 119
99 0
end_mutex_group
begin_mutex_group
bw
2
1 119
101 0
end_mutex_group
begin_mutex_group
bw
2
1 119
103 0
end_mutex_group
begin_mutex_group
bw
2
1 119
105 0
end_mutex_group
begin_mutex_group
bw
2
1 119
107 0
end_mutex_group
begin_mutex_group
bw
2
1 119
109 0
end_mutex_group
begin_mutex_group
bw
2
1 119
111 0
end_mutex_group
begin_mutex_group
bw
2
1 119
113 0
end_mutex_group
begin_mutex_group
bw
2
1 119
115 0
end_mutex_group
begin_mutex_group
bw
2
1 119
117 0
end_mutex_group
begin_mutex_group
bw
2
1 119
119 0
end_mutex_group
begin_mutex_group
bw
2
1 119
121 0
end_mutex_group
begin_mutex_group
bw
2
1 119
123 0
end_mutex_group
begin_mutex_group
bw
2
1 119
125 0
end_mutex_group
begin_mutex_group
bw
2
1 119
127 0
end_mutex_group
begin_mutex_group
bw
2
1 119
129 0
end_mutex_group
begin_mutex_group
bw
2
1 119
131 0
end_mutex_group
begin_mutex_group
bw
2
1 119
133 0
end_mutex_group
begin_mutex_group
bw
2
1 119
135 0
end_mutex_group
begin_mutex_group
bw
2
1 119
137 0
end_mutex_group
begin_mutex_group
bw
2
1 119
139 0
end_mutex_group
begin_mutex_group
bw
2
1 119
141 0
end_mutex_group
begin_mutex_group
bw
2
1 119
143 0
end_mutex_group
begin_mutex_group
bw
2
1 119
145 0
end_mutex_group
begin_mutex_group
bw
2
1 119
147 0
end_mutex_group
begin_mutex_group
bw
2
1 119
149 0
end_mutex_group
begin_mutex_group
bw
2
1 119
151 0
end_mutex_group
begin_mutex_group
bw
2
1 119
153 0
end_mutex_group
begin_mutex_group
bw
2
1 119
155 0
end_mutex_group
begin_mutex_group
bw
2
1 119
157 0
end_mutex_group
begin_mutex_group
bw
2
1 119
159 0
end_mutex_group
begin_mutex_group
bw
2
1 119
161 0
end_mutex_group
begin_mutex_group
bw
2
1 119
163 0
end_mutex_group
begin_mutex_group
bw
2
1 119
165 0
end_mutex_group
begin_mutex_group
bw
2
1 119
167 0
end_mutex_group
begin_mutex_group
bw
2
1 119
169 0
end_mutex_group
begin_mutex_group
bw
2
1 119
171 0
end_mutex_group
begin_mutex_group
bw
2
1 119
173 0
end_mutex_group
begin_mutex_group
bw
2
1 119
175 0
end_mutex_group
begin_mutex_group
bw
2
1 119
177 0
end_mutex_group
begin_mutex_group
bw
2
1 119
179 0
end_mutex_group
begin_mutex_group
bw
2
1 119
181 0
end_mutex_group
begin_mutex_group
bw
2
1 119
183 0
end_mutex_group
begin_mutex_group
bw
2
1 119
185 0
end_mutex_group
begin_mutex_group
bw
2
1 119
187 0
end_mutex_group
begin_mutex_group
bw
2
1 119
189 0
end_mutex_group
begin_mutex_group
bw
2
1 119
191 0
end_mutex_group
begin_mutex_group
bw
2
1 119
193 0
end_mutex_group
begin_mutex_group
bw
2
1 119
195 0
end_mutex_group
begin_mutex_group
bw
2
1 119
197 0
end_mutex_group
begin_mutex_group
bw
2
1 119
199 0
end_mutex_group
begin_mutex_group
bw
2
1 119
201 0
end_mutex_group
begin_mutex_group
bw
2
1 119
203 0
end_mutex_group
begin_mutex_group
bw
2
1 119
205 0
end_mutex_group
begin_mutex_group
bw
2
1 119
207 0
end_mutex_group
begin_mutex_group
bw
2
1 119
209 0
end_mutex_group
begin_mutex_group
bw
2
1 119
211 0
end_mutex_group
begin_mutex_group
bw
2
1 119
213 0
end_mutex_group
begin_mutex_group
bw
2
1 119
215 0
end_mutex_group
begin_mutex_group
bw
2
1 119
217 0
end_mutex_group
begin_mutex_group
bw
2
1 119
219 0
end_mutex_group
begin_mutex_group
bw
2
1 119
221 0
end_mutex_group
begin_mutex_group
bw
2
1 119
223 0
end_mutex_group
begin_mutex_group
bw
2
1 119
225 0
end_mutex_group
begin_mutex_group
bw
2
1 119
227 0
end_mutex_group
begin_mutex_group
bw
2
1 119
229 0
end_mutex_group
begin_mutex_group
bw
2
1 119
231 0
end_mutex_group
begin_mutex_group
bw
2
1 119
233 0
end_mutex_group
begin_mutex_group
bw
2
1 119
235 0
end_mutex_group
begin_mutex_group
bw
2
1 119
237 0
end_mutex_group
begin_mutex_group
bw
2
1 119
239 0
end_mutex_group
begin_mutex_group
bw
2
1 119
241 0
end_mutex_group
begin_mutex_group
bw
2
1 119
243 0
end_mutex_group
begin_mutex_group
bw
2
1 119
245 0
end_mutex_group
begin_mutex_group
bw
2
1 119
247 0
end_mutex_group
begin_mutex_group
bw
2
1 119
249 0
end_mutex_group
begin_mutex_group
bw
2
1 119
251 0
end_mutex_group
begin_mutex_group
bw
2
1 119
253 0
end_mutex_group
begin_mutex_group
bw
2
1 119
255 0
end_mutex_group
begin_mutex_group
bw
2
1 119
257 0
end_mutex_group
begin_mutex_group
bw
2
1 119
259 0
end_mutex_group
begin_mutex_group
bw
2
1 120
3 0
end_mutex_group
begin_mutex_group
bw
2
1 120
5 0
end_mutex_group
begin_mutex_group
bw
2
1 120
7 0
end_mutex_group
begin_mutex_group
bw
2
1 120
9 0
end_mutex_group
begin_mutex_group
bw
2
1 120
11 0
end_mutex_group
begin_mutex_group
bw
2
1 120
13 0
end_mutex_group
begin_mutex_group
bw
2
1 120
15 0
end_mutex_group
begin_mutex_group
bw
2
1 120
17 0
end_mutex_group
begin_mutex_group
bw
2
1 120
19 0
end_mutex_group
begin_mutex_group
bw
2
1 120
21 0
end_mutex_group
begin_mutex_group
bw
2
1 120
23 0
end_mutex_group
begin_mutex_group
bw
2
1 120
25 0
end_mutex_group
begin_mutex_group
bw
2
1 120
27 0
end_mutex_group
begin_mutex_group
bw
2
1 120
29 0
end_mutex_group
begin_mutex_group
bw
2
1 120
31 0
end_mutex_group
begin_mutex_group
bw
2
1 120
33 0
end_mutex_group
begin_mutex_group
bw
2
1 120
35 0
end_mutex_group
begin_mutex_group
bw
2
1 120
37 0
end_mutex_group
begin_mutex_group
bw
2
1 120
39 0
end_mutex_group
begin_mutex_group
bw
2
1 120
41 0
end_mutex_group
begin_mutex_group
bw
2
1 120
43 0
end_mutex_group
begin_mutex_group
bw
2
1 120
45 0
end_mutex_group
begin_mutex_group
bw
2
1 120
47 0
end_mutex_group
begin_mutex_group
bw
2
1 120
49 0
end_mutex_group
begin_mutex_group
bw
2
1 120
51 0
end_mutex_group
begin_mutex_group
bw
2
1 120
53 0
end_mutex_group
begin_mutex_group
bw
2
1 120
55 0
end_mutex_group
begin_mutex_group
bw
2
1 120
57 0
end_mutex_group
begin_mutex_group
bw
2
1 120
59 0
end_mutex_group
begin_mutex_group
bw
2
1 120
61 0
end_mutex_group
begin_mutex_group
bw
2
1 120
63 0
end_mutex_group
begin_mutex_group
bw
2
1 120
65 0
end_mutex_group
begin_mutex_group
bw
2
1 120
67 0
end_mutex_group
begin_mutex_group
bw
2
1 120
69 0
end_mutex_group
begin_mutex_group
bw
2
1 120
71 0
end_mutex_group
begin_mutex_group
bw
2
1 120
73 0
end_mutex_group
begin_mutex_group
bw
2
1 120
75 0
end_mutex_group
begin_mutex_group
bw
2
1 120
77 0
end_mutex_group
begin_mutex_group
bw
2
1 120
79 0
end_mutex_group
begin_mutex_group
bw
2
1 120
81 0
end_mutex_group
begin_mutex_group
bw
2
1 120
83 0
end_mutex_group
begin_mutex_group
bw
2
1 120
85 0
end_mutex_group
begin_mutex_group
bw
2
1 120
87 0
end_mutex_group
begin_mutex_group
bw
2
1 120
89 0
end_mutex_group
begin_mutex_group
bw
2
1 120
91 0
end_mutex_group
begin_mutex_group
bw
2
1 120
93 0
end_mutex_group
begin_mutex_group
bw
2
1 120
95 0
end_mutex_group
begin_mutex_group
bw
2
1 120
97 0
end_mutex_group
begin_mutex_group
bw
2
1 120
99 0
end_mutex_group
begin_mutex_group
bw
2
1 120
101 0
end_mutex_group
begin_mutex_group
bw
2
1 120
103 0
end_mutex_group
begin_mutex_group
bw
2
1 120
105 0
end_mutex_group
begin_mutex_group
bw
2
1 120
107 0
end_mutex_group
begin_mutex_group
bw
2
1 120
109 0
end_mutex_group
begin_mutex_group
bw
2
1 120
111 0
end_mutex_group
begin_mutex_group
bw
2
1 120
113 0
end_mutex_group
begin_mutex_group
bw
2
1 120
115 0
end_mutex_group
begin_mutex_group
bw
2
1 120
117 0
end_mutex_group
begin_mutex_group
bw
2
1 120
119 0
end_mutex_group
begin_mutex_group
bw
2
1 120
121 0
end_mutex_group
begin_mutex_group
bw
2
1 120
123 0
end_mutex_group
begin_mutex_group
bw
2
1 120
125 0
end_mutex_group
begin_mutex_group
bw
2
1 120
127 0
end_mutex_group
begin_mutex_group
bw
2
1 120
129 0
end_mutex_group
begin_mutex_group
bw
2
1 120
131 0
end_mutex_group
begin_mutex_group
bw
2
1 120
133 0
end_mutex_group
begin_mutex_group
bw
2
1 120
135 0
end_mutex_group
begin_mutex_group
bw
2
1 120
137 0
end_mutex_group
begin_mutex_group
bw
2
1 120
139 0
end_mutex_group
begin_mutex_group
bw
2
1 120
141 0
end_mutex_group
begin_mutex_group
bw
2
1 120
143 0
end_mutex_group
begin_mutex_group
bw
2
1 120
145 0
end_mutex_group
begin_mutex_group
bw
2
1 120
147 0
end_mutex_group
begin_mutex_group
bw
2
1 120
149 0
end_mutex_group
begin_mutex_group
bw
2
1 120
151 0
end_mutex_group
begin_mutex_group
bw
2
1 120
153 0
end_mutex_group
begin_mutex_group
bw
2
1 120
155 0
end_mutex_group
begin_mutex_group
bw
2
1 120
157 0
end_mutex_group
begin_mutex_group
bw
2
1 120
159 0
end_mutex_group
begin_mutex_group
bw
2
1 120
161 0
end_mutex_group
begin_mutex_group
bw
2
1 120
163 0
end_mutex_group
begin_mutex_group
bw
2
1 120
165 0
end_mutex_group
begin_mutex_group
bw
2
1 120
167 0
end_mutex_group
begin_mutex_group
bw
2
1 120
169 0
end_mutex_group
begin_mutex_group
bw
2
1 120
171 0
end_mutex_group
begin_mutex_group
bw
2
1 120
173 0
end_mutex_group
begin_mutex_group
bw
2
1 120
175 0
end_mutex_group
begin_mutex_group
bw
2
1 120
177 0
end_mutex_group
begin_mutex_group
bw
2
1 120
179 0
end_mutex_group
begin_mutex_group
bw
2
1 120
181 0
end_mutex_group
begin_mutex_group
bw
2
1 120
183 0
end_mutex_group
begin_mutex_group
bw
2
1 120
185 0
end_mutex_group
begin_mutex_group
bw
2
1 120
187 0
end_mutex_group
begin_mutex_group
bw
2
1 120
189 0
end_mutex_group
begin_mutex_group
bw
2
1 120
191 0
end_mutex_group
begin_mutex_group
bw
2
1 120
193 0
end_mutex_group
begin_mutex_group
bw
2
1 120
195 0
end_mutex_group
begin_mutex_group
bw
2
1 120
197 0
end_mutex_group
begin_mutex_group
bw
2
1 120
199 0
end_mutex_group
begin_mutex_group
bw
2
1 120
201 0
end_mutex_group
begin_mutex_group
bw
2
1 120
203 0
end_mutex_group
begin_mutex_group
bw
2
1 120
205 0
end_mutex_group
begin_mutex_group
bw
2
1 120
207 0
end_mutex_group
begin_mutex_group
bw
2
1 120
209 0
end_mutex_group
begin_mutex_group
bw
2
1 120
211 0
end_mutex_group
begin_mutex_group
bw
2
1 120
213 0
end_mutex_group
begin_mutex_group
bw
2
1 120
215 0
end_mutex_group
begin_mutex_group
bw
2
1 120
217 0
end_mutex_group
begin_mutex_group
bw
2
1 120
219 0
end_mutex_group
begin_mutex_group
bw
2
1 120
221 0
end_mutex_group
begin_mutex_group
bw
2
1 120
223 0
end_mutex_group
begin_mutex_group
bw
2
1 120
225 0
end_mutex_group
begin_mutex_group
bw
2
1 120
227 0
end_mutex_group
begin_mutex_group
bw
2
1 120
229 0
end_mutex_group
begin_mutex_group
bw
2
1 120
231 0
end_mutex_group
begin_mutex_group
bw
2
1 120
233 0
end_mutex_group
begin_mutex_group
bw
2
1 120
235 0
end_mutex_group
begin_mutex_group
bw
2
1 120
237 0
end_mutex_group
begin_mutex_group
bw
2
1 120
239 0
end_mutex_group
begin_mutex_group
bw
2
1 120
241 0
end_mutex_group
begin_mutex_group
bw
2
1 120
243 0
end_mutex_group
begin_mutex_group
bw
2
1 120
245 0
end_mutex_group
begin_mutex_group
bw
2
1 120
247 0
end_mutex_group
begin_mutex_group
bw
2
1 120
249 0
end_mutex_group
begin_mutex_group
bw
2
1 120
251 0
end_mutex_group
begin_mutex_group
bw
2
1 120
253 0
end_mutex_group
begin_mutex_group
bw
2
1 120
255 0
end_mutex_group
begin_mutex_group
bw
2
1 120
257 0
end_mutex_group
begin_mutex_group
bw
2
1 120
259 0
end_mutex_group
begin_mutex_group
bw
2
1 121
3 0
end_mutex_group
begin_mutex_group
bw
2
1 121
5 0
end_mutex_group
begin_mutex_group
bw
2
1 121
7 0
end_mutex_group
begin_mutex_group
bw
2
1 121
9 0
end_mutex_group
begin_mutex_group
bw
2
1 121
11 0
end_mutex_group
begin_mutex_group
bw
2
1 121
13 0
end_mutex_group
begin_mutex_group
bw
2
1 121
15 0
end_mutex_group
begin_mutex_group
bw
2
1 121
17 0
end_mutex_group
begin_mutex_group
bw
2
1 121
19 0
end_mutex_group
begin_mutex_group
bw
2
1 121
21 0
end_mutex_group
begin_mutex_group
bw
2
1 121
23 0
end_mutex_group
begin_mutex_group
bw
2
1 121
25 0
end_mutex_group
begin_mutex_group
bw
2
1 121
27 0
end_mutex_group
begin_mutex_group
bw
2
1 121
29 0
end_mutex_group
begin_mutex_group
bw
2
1 121
31 0
end_mutex_group
begin_mutex_group
bw
2
1 121
33 0
end_mutex_group
begin_mutex_group
bw
2
1 121
35 0
end_mutex_group
begin_mutex_group
bw
2
1 121
37 0
end_mutex_group
begin_mutex_group
bw
2
1 121
39 0
end_mutex_group
begin_mutex_group
bw
2
1 121
41 0
end_mutex_group
begin_mutex_group
bw
2
1 121
43 0
end_mutex_group
begin_mutex_group
bw
2
1 121
45 0
end_mutex_group
begin_mutex_group
bw
2
1 121
47 0
end_mutex_group
begin_mutex_group
bw
2
1 121
49 0
end_mutex_group
begin_mutex_group
bw
2
1 121
51 0
end_mutex_group
begin_mutex_group
bw
2
1 121
53 0
end_mutex_group
begin_mutex_group
bw
2
1 121
55 0
end_mutex_group
begin_mutex_group
bw
2
1 121
57 0
end_mutex_group
begin_mutex_group
bw
2
1 121
59 0
end_mutex_group
begin_mutex_group
bw
2
1 121
61 0
end_mutex_group
begin_mutex_group
bw
2
1 121
63 0
end_mutex_group
begin_mutex_group
bw
2
1 121
65 0
end_mutex_group
begin_mutex_group
bw
2
1 121
67 0
end_mutex_group
begin_mutex_group
bw
2
1 121
69 0
end_mutex_group
begin_mutex_group
bw
2
1 121
71 0
end_mutex_group
begin_mutex_group
bw
2
1 121
73 0
end_mutex_group
begin_mutex_group
bw
2
1 121
75 0
end_mutex_group
begin_mutex_group
bw
2
1 121
77 0
end_mutex_group
begin_mutex_group
bw
2
1 121
79 0
end_mutex_group
begin_mutex_group
bw
2
1 121
81 0
end_mutex_group
begin_mutex_group
bw
2
1 121
83 0
end_mutex_group
begin_mutex_group
bw
2
1 121
85 0
end_mutex_group
begin_mutex_group
bw
2
1 121
87 0
end_mutex_group
begin_mutex_group
bw
2
1 121
89 0
end_mutex_group
begin_mutex_group
bw
2
1 121
91 0
end_mutex_group
begin_mutex_group
bw
2
1 121
93 0
end_mutex_group
begin_mutex_group
bw
2
1 121
95 0
end_mutex_group
begin_mutex_group
bw
2
1 121
97 0
end_mutex_group
begin_mutex_group
bw
2
1 121
99 0
end_mutex_group
begin_mutex_group
bw
2
1 121
101 0
end_mutex_group
begin_mutex_group
bw
2
1 121
103 0
end_mutex_group
begin_mutex_group
bw
2
1 121
105 0
end_mutex_group
begin_mutex_group
bw
2
1 121
107 0
end_mutex_group
begin_mutex_group
bw
2
1 121
109 0
end_mutex_group
begin_mutex_group
bw
2
1 121
111 0
end_mutex_group
begin_mutex_group
bw
2
1 121
113 0
end_mutex_group
begin_mutex_group
bw
2
1 121
115 0
end_mutex_group
begin_mutex_group
bw
2
1 121
117 0
end_mutex_group
begin_mutex_group
bw
2
1 121
119 0
end_mutex_group
begin_mutex_group
bw
2
1 121
121 0
end_mutex_group
begin_mutex_group
bw
2
1 121
123 0
end_mutex_group
begin_mutex_group
bw
2
1 121
125 0
end_mutex_group
begin_mutex_group
bw
2
1 121
127 0
end_mutex_group
begin_mutex_group
bw
2
1 121
129 0
end_mutex_group
begin_mutex_group
bw
2
1 121
131 0
end_mutex_group
begin_mutex_group
bw
2
1 121
133 0
end_mutex_group
begin_mutex_group
bw
2
1 121
135 0
end_mutex_group
begin_mutex_group
bw
2
1 121
137 0
end_mutex_group
begin_mutex_group
bw
2
1 121
139 0
end_mutex_group
begin_mutex_group
bw
2
1 121
141 0
end_mutex_group
begin_mutex_group
bw
2
1 121
143 0
end_mutex_group
begin_mutex_group
bw
2
1 121
145 0
end_mutex_group
begin_mutex_group
bw
2
1 121
147 0
end_mutex_group
begin_mutex_group
bw
2
1 121
149 0
end_mutex_group
begin_mutex_group
bw
2
1 121
151 0
end_mutex_group
begin_mutex_group
bw
2
1 121
153 0
end_mutex_group
begin_mutex_group
bw
2
1 121
155 0
end_mutex_group
begin_mutex_group
bw
2
1 121
157 0
end_mutex_group
begin_mutex_group
bw
2
1 121
159 0
end_mutex_group
begin_mutex_group
bw
2
1 121
161 0
end_mutex_group
begin_mutex_group
bw
2
1 121
163 0
end_mutex_group
begin_mutex_group
bw
2
1 121
165 0
end_mutex_group
begin_mutex_group
bw
2
1 121
167 0
end_mutex_group
begin_mutex_group
bw
2
1 121
169 0
end_mutex_group
begin_mutex_group
bw
2
1 121
171 0
end_mutex_group
begin_mutex_group
bw
2
1 121
173 0
end_mutex_group
begin_mutex_group
bw
2
1 121
175 0
end_mutex_group
begin_mutex_group
bw
2
1 121
177 0
end_mutex_group
begin_mutex_group
bw
2
1 121
179 0
end_mutex_group
begin_mutex_group
bw
2
1 121
181 0
end_mutex_group
begin_mutex_group
bw
2
1 121
183 0
end_mutex_group
begin_mutex_group
bw
2
1 121
185 0
end_mutex_group
begin_mutex_group
bw
2
1 121
187 0
end_mutex_group
begin_mutex_group
bw
2
1 121
189 0
end_mutex_group
begin_mutex_group
bw
2
1 121
191 0
end_mutex_group
begin_mutex_group
bw
2
1 121
193 0
end_mutex_group
begin_mutex_group
bw
2
1 121
195 0
end_mutex_group
begin_mutex_group
bw
2
1 121
197 0
end_mutex_group
begin_mutex_group
bw
2
1 121
199 0
end_mutex_group
begin_mutex_group
bw
2
1 121
201 0
end_mutex_group
begin_mutex_group
bw
2
1 121
203 0
end_mutex_group
begin_mutex_group
bw
2
1 121
205 0
end_mutex_group
begin_mutex_group
bw
2
1 121
207 0
end_mutex_group
begin_mutex_group
bw
2
1 121
209 0
end_mutex_group
begin_mutex_group
bw
2
1 121
211 0
end_mutex_group
begin_mutex_group
bw
2
1 121
213 0
end_mutex_group
begin_mutex_group
bw
2
1 121
215 0
end_mutex_group
begin_mutex_group
bw
2
1 121
217 0
end_mutex_group
begin_mutex_group
bw
2
1 121
219 0
end_mutex_group
begin_mutex_group
bw
2
1 121
221 0
end_mutex_group
begin_mutex_group
bw
2
1 121
223 0
end_mutex_group
begin_mutex_group
bw
2
1 121
225 0
end_mutex_group
begin_mutex_group
bw
2
1 121
227 0
end_mutex_group
begin_mutex_group
bw
2
1 121
229 0
end_mutex_group
begin_mutex_group
bw
2
1 121
231 0
end_mutex_group
begin_mutex_group
bw
2
1 121
233 0
end_mutex_group
begin_mutex_group
bw
2
1 121
235 0
end_mutex_group
begin_mutex_group
bw
2
1 121
237 0
end_mutex_group
begin_mutex_group
bw
2
1 121
239 0
end_mutex_group
begin_mutex_group
bw
2
1 121
241 0
end_mutex_group
begin_mutex_group
bw
2
1 121
243 0
end_mutex_group
begin_mutex_group
bw
2
1 121
245 0
end_mutex_group
begin_mutex_group
bw
2
1 121
247 0
end_mutex_group
begin_mutex_group
bw
2
1 121
249 0
end_mutex_group
begin_mutex_group
bw
2
1 121
251 0
end_mutex_group
begin_mutex_group
bw
2
1 121
253 0
end_mutex_group
begin_mutex_group
bw
2
1 121
255 0
end_mutex_group
begin_mutex_group
bw
2
1 121
257 0
end_mutex_group
begin_mutex_group
bw
2
1 121
259 0
end_mutex_group
begin_mutex_group
bw
2
1 122
3 0
end_mutex_group
begin_mutex_group
bw
2
1 122
5 0
end_mutex_group
begin_mutex_group
bw
2
1 122
7 0
end_mutex_group
begin_mutex_group
bw
2
1 122
9 0
end_mutex_group
begin_mutex_group
bw
2
1 122
11 0
end_mutex_group
begin_mutex_group
bw
2
1 122
13 0
end_mutex_group
begin_mutex_group
bw
2
1 122
15 0
end_mutex_group
begin_mutex_group
bw
2
1 122
17 0
end_mutex_group
begin_mutex_group
bw
2
1 122
19 0
end_mutex_group
begin_mutex_group
bw
2
1 122
21 0
end_mutex_group
begin_mutex_group
bw
2
1 122
23 0
end_mutex_group
begin_mutex_group
bw
2
1 122
25 0
end_mutex_group
begin_mutex_group
bw
2
1 122
27 0
end_mutex_group
begin_mutex_group
bw
2
1 122
29 0
end_mutex_group
begin_mutex_group
bw
2
1 122
31 0
end_mutex_group
begin_mutex_group
bw
2
1 122
33 0
end_mutex_group
begin_mutex_group
bw
2
1 122
35 0
end_mutex_group
begin_mutex_group
bw
2
1 122
37 0
end_mutex_group
begin_mutex_group
bw
2
1 122
39 0
end_mutex_group
begin_mutex_group
bw
2
1 122
41 0
end_mutex_group
begin_mutex_group
bw
2
1 122
43 0
end_mutex_group
begin_mutex_group
bw
2
1 122
45 0
end_mutex_group
begin_mutex_group
bw
2
1 122
47 0
end_mutex_group
begin_mutex_group
bw
2
1 122
49 0
end_mutex_group
begin_mutex_group
bw
2
1 122
51 0
end_mutex_group
begin_mutex_group
bw
2
1 122
53 0
end_mutex_group
begin_mutex_group
bw
2
1 122
55 0
end_mutex_group
begin_mutex_group
bw
2
1 122
57 0
end_mutex_group
begin_mutex_group
bw
2
1 122
59 0
end_mutex_group
begin_mutex_group
bw
2
1 122
61 0
end_mutex_group
begin_mutex_group
bw
2
1 122
63 0
end_mutex_group
begin_mutex_group
bw
2
1 122
65 0
end_mutex_group
begin_mutex_group
bw
2
1 122
67 0
end_mutex_group
begin_mutex_group
bw
2
1 122
69 0
end_mutex_group
begin_mutex_group
bw
2
1 122
71 0
end_mutex_group
begin_mutex_group
bw
2
1 122
73 0
end_mutex_group
begin_mutex_group
bw
2
1 122
75 0
end_mutex_group
begin_mutex_group
bw
2
1 122
77 0
end_mutex_group
begin_mutex_group
bw
2
1 122
79 0
end_mutex_group
begin_mutex_group
bw
2
1 122
81 0
end_mutex_group
begin_mutex_group
bw
2
1 122
83 0
end_mutex_group
begin_mutex_group
bw
2
1 122
85 0
end_mutex_group
begin_mutex_group
bw
2
1 122
87 0
end_mutex_group
begin_mutex_group
bw
2
1 122
89 0
end_mutex_group
begin_mutex_group
bw
2
1 122
91 0
end_mutex_group
begin_mutex_group
bw
2
1 122
93 0
end_mutex_group
begin_mutex_group
bw
2
1 122
95 0
end_mutex_group
begin_mutex_group
bw
2
1 122
97 0
end_mutex_group
begin_mutex_group
bw
2
1 122
99 0
end_mutex_group
begin_mutex_group
bw
2
1 122
101 0
end_mutex_group
begin_mutex_group
bw
2
1 122
103 0
end_mutex_group
begin_mutex_group
bw
2
1 122
105 0
end_mutex_group
begin_mutex_group
bw
2
1 122
107 0
end_mutex_group
begin_mutex_group
bw
2
1 122
109 0
end_mutex_group
begin_mutex_group
bw
2
1 122
111 0
end_mutex_group
begin_mutex_group
bw
2
1 122
113 0
end_mutex_group
begin_mutex_group
bw
2
1 122
115 0
end_mutex_group
begin_mutex_group
bw
2
1 122
117 0
end_mutex_group
begin_mutex_group
bw
2
1 122
119 0
end_mutex_group
begin_mutex_group
bw
2
1 122
121 0
end_mutex_group
begin_mutex_group
bw
2
1 122
123 0
end_mutex_group
begin_mutex_group
bw
2
1 122
125 0
end_mutex_group
begin_mutex_group
bw
2
1 122
127 0
end_mutex_group
begin_mutex_group
bw
2
1 122
129 0
end_mutex_group
begin_mutex_group
bw
2
1 122
131 0
end_mutex_group
begin_mutex_group
bw
2
1 122
133 0
end_mutex_group
begin_mutex_group
bw
2
1 122
135 0
end_mutex_group
begin_mutex_group
bw
2
1 122
137 0
end_mutex_group
begin_mutex_group
bw
2
1 122
139 0
end_mutex_group
begin_mutex_group
bw
2
1 122
141 0
end_mutex_group
begin_mutex_group
bw
2
1 122
143 0
end_mutex_group
begin_mutex_group
bw
2
1 122
145 0
end_mutex_group
begin_mutex_group
bw
2
1 122
147 0
end_mutex_group
begin_mutex_group
bw
2
1 122
149 0
end_mutex_group
begin_mutex_group
bw
2
1 122
151 0
end_mutex_group
begin_mutex_group
bw
2
1 122
153 0
end_mutex_group
begin_mutex_group
bw
2
1 122
155 0
end_mutex_group
begin_mutex_group
bw
2
1 122
157 0
end_mutex_group
begin_mutex_group
bw
2
1 122
159 0
end_mutex_group
begin_mutex_group
bw
2
1 122
161 0
end_mutex_group
begin_mutex_group
bw
2
1 122
163 0
end_mutex_group
begin_mutex_group
bw
2
1 122
165 0
end_mutex_group
begin_mutex_group
bw
2
1 122
167 0
end_mutex_group
begin_mutex_group
bw
2
1 122
169 0
end_mutex_group
begin_mutex_group
bw
2
1 122
171 0
end_mutex_group
begin_mutex_group
bw
2
1 122
173 0
end_mutex_group
begin_mutex_group
bw
2
1 122
175 0
end_mutex_group
begin_mutex_group
bw
2
1 122
177 0
end_mutex_group
begin_mutex_group
bw
2
1 122
179 0
end_mutex_group
begin_mutex_group
bw
2
1 122
181 0
end_mutex_group
begin_mutex_group
bw
2
1 122
183 0
end_mutex_group
begin_mutex_group
bw
2
1 122
185 0
end_mutex_group
begin_mutex_group
bw
2
1 122
187 0
end_mutex_group
begin_mutex_group
bw
2
1 122
189 0
end_mutex_group
begin_mutex_group
bw
2
1 122
191 0
end_mutex_group
begin_mutex_group
bw
2
1 122
193 0
end_mutex_group
begin_mutex_group
bw
2
1 122
195 0
end_mutex_group
begin_mutex_group
bw
2
1 122
197 0
end_mutex_group
begin_mutex_group
bw
2
1 122
199 0
end_mutex_group
begin_mutex_group
bw
2
1 122
201 0
end_mutex_group
begin_mutex_group
bw
2
1 122
203 0
end_mutex_group
begin_mutex_group
bw
2
1 122
205 0
end_mutex_group
begin_mutex_group
bw
2
1 122
207 0
end_mutex_group
begin_mutex_group
bw
2
1 122
209 0
end_mutex_group
begin_mutex_group
bw
2
1 122
211 0
end_mutex_group
begin_mutex_group
bw
2
1 122
213 0
end_mutex_group
begin_mutex_group
bw
2
1 122
215 0
end_mutex_group
begin_mutex_group
bw
2
1 122
217 0
end_mutex_group
begin_mutex_group
bw
2
1 122
219 0
end_mutex_group
begin_mutex_group
bw
2
1 122
221 0
end_mutex_group
begin_mutex_group
bw
2
1 122
223 0
end_mutex_group
begin_mutex_group
bw
2
1 122
225 0
end_mutex_group
begin_mutex_group
bw
2
1 122
227 0
end_mutex_group
begin_mutex_group
bw
2
1 122
229 0
end_mutex_group
begin_mutex_group
bw
2
1 122
231 0
end_mutex_group
begin_mutex_group
bw
2
1 122
233 0
end_mutex_group
begin_mutex_group
bw
2
1 122
235 0
end_mutex_group
begin_mutex_group
bw
2
1 122
237 0
end_mutex_group
begin_mutex_group
bw
2
1 122
239 0
end_mutex_group
begin_mutex_group
bw
2
1 122
241 0
end_mutex_group
begin_mutex_group
bw
2
1 122
243 0
end_mutex_group
begin_mutex_group
bw
2
1 122
245 0
end_mutex_group
begin_mutex_group
bw
2
1 122
247 0
end_mutex_group
begin_mutex_group
bw
2
1 122
249 0
end_mutex_group
begin_mutex_group
bw
2
1 122
251 0
end_mutex_group
begin_mutex_group
bw
2
1 122
253 0
end_mutex_group
begin_mutex_group
bw
2
1 122
255 0
end_mutex_group
begin_mutex_group
bw
2
1 122
257 0
end_mutex_group
begin_mutex_group
bw
2
1 122
259 0
end_mutex_group
begin_mutex_group
bw
2
1 123
3 0
end_mutex_group
begin_mutex_group
bw
2
1 123
5 0
end_mutex_group
begin_mutex_group
bw
2
1 123
7 0
end_mutex_group
begin_mutex_group
bw
2
1 123
9 0
end_mutex_group
begin_mutex_group
bw
2
1 123
11 0
end_mutex_group
begin_mutex_group
bw
2
1 123
13 0
end_mutex_group
begin_mutex_group
bw
2
1 123
15 0
end_mutex_group
begin_mutex_group
bw
2
1 123
17 0
end_mutex_group
begin_mutex_group
bw
2
1 123
19 0
end_mutex_group
begin_mutex_group
bw
2
1 123
21 0
end_mutex_group
begin_mutex_group
bw
2
1 123
23 0
end_mutex_group
begin_mutex_group
bw
2
1 123
25 0
end_mutex_group
begin_mutex_group
bw
2
1 123
27 0
end_mutex_group
begin_mutex_group
bw
2
1 123
29 0
end_mutex_group
begin_mutex_group
bw
2
1 123
31 0
end_mutex_group
begin_mutex_group
bw
2
1 123
33 0
end_mutex_group
begin_mutex_group
bw
2
1 123
35 0
end_mutex_group
begin_mutex_group
bw
2
1 123
37 0
end_mutex_group
begin_mutex_group
bw
2
1 123
39 0
end_mutex_group
begin_mutex_group
bw
2
1 123
41 0
end_mutex_group
begin_mutex_group
bw
2
1 123
43 0
end_mutex_group
begin_mutex_group
bw
2
1 123
45 0
end_mutex_group
begin_mutex_group
bw
2
1 123
47 0
end_mutex_group
begin_mutex_group
bw
2
1 123
49 0
end_mutex_group
begin_mutex_group
bw
2
1 123
51 0
end_mutex_group
begin_mutex_group
bw
2
1 123
53 0
end_mutex_group
begin_mutex_group
bw
2
1 123
55 0
end_mutex_group
begin_mutex_group
bw
2
1 123
57 0
end_mutex_group
begin_mutex_group
bw
2
1 123
59 0
end_mutex_group
begin_mutex_group
bw
2
1 123
61 0
end_mutex_group
begin_mutex_group
bw
2
1 123
63 0
end_mutex_group
begin_mutex_group
bw
2
1 123
65 0
end_mutex_group
begin_mutex_group
bw
2
1 123
67 0
end_mutex_group
begin_mutex_group
bw
2
1 123
69 0
end_mutex_group
begin_mutex_group
bw
2
1 123
71 0
end_mutex_group
begin_mutex_group
bw
2
1 123
73 0
end_mutex_group
begin_mutex_group
bw
2
1 123
75 0
end_mutex_group
begin_mutex_group
bw
2
1 123
77 0
end_mutex_group
begin_mutex_group
bw
2
1 123
79 0
end_mutex_group
begin_mutex_group
bw
2
1 123
81 0
end_mutex_group
begin_mutex_group
bw
2
1 123
83 0
end_mutex_group
begin_mutex_group
bw
2
1 123
85 0
end_mutex_group
begin_mutex_group
bw
2
1 123
87 0
end_mutex_group
begin_mutex_group
bw
2
1 123
89 0
end_mutex_group
begin_mutex_group
bw
2
1 123
91 0
end_mutex_group
begin_mutex_group
bw
2
1 123
93 0
end_mutex_group
begin_mutex_group
bw
2
1 123
95 0
end_mutex_group
begin_mutex_group
bw
2
1 123
97 0
end_mutex_group
begin_mutex_group
bw
2
1 123
99 0
end_mutex_group
begin_mutex_group
bw
2
1 123
101 0
end_mutex_group
begin_mutex_group
bw
2
1 123
103 0
end_mutex_group
begin_mutex_group
bw
2
1 123
105 0
end_mutex_group
begin_mutex_group
bw
2
1 123
107 0
end_mutex_group
begin_mutex_group
bw
2
1 123
109 0
end_mutex_group
begin_mutex_group
bw
2
1 123
111 0
end_mutex_group
begin_mutex_group
bw
2
1 123
113 0
end_mutex_group
begin_mutex_group
bw
2
1 123
115 0
end_mutex_group
begin_mutex_group
bw
2
1 123
117 0
end_mutex_group
begin_mutex_group
bw
2
1 123
119 0
end_mutex_group
begin_mutex_group
bw
2
1 123
121 0
end_mutex_group
begin_mutex_group
bw
2
1 123
123 0
end_mutex_group
begin_mutex_group
bw
2
1 123
125 0
end_mutex_group
begin_mutex_group
bw
2
1 123
127 0
end_mutex_group
begin_mutex_group
bw
2
1 123
129 0
end_mutex_group
begin_mutex_group
bw
2
1 123
131 0
end_mutex_group
begin_mutex_group
bw
2
1 123
133 0
end_mutex_group
begin_mutex_group
bw
2
1 123
135 0
end_mutex_group
begin_mutex_group
bw
2
1 123
137 0
end_mutex_group
begin_mutex_group
bw
2
1 123
139 0
end_mutex_group
begin_mutex_group
bw
2
1 123
141 0
end_mutex_group
begin_mutex_group
bw
2
1 123
143 0
end_mutex_group
begin_mutex_group
bw
2
1 123
145 0
end_mutex_group
begin_mutex_group
bw
2
1 123
147 0
end_mutex_group
begin_mutex_group
bw
2
1 123
149 0
end_mutex_group
begin_mutex_group
bw
2
1 123
151 0
end_mutex_group
begin_mutex_group
bw
2
1 123
153 0
end_mutex_group
begin_mutex_group
bw
2
1 123
155 0
end_mutex_group
begin_mutex_group
bw
2
1 123
157 0
end_mutex_group
begin_mutex_group
bw
2
1 123
159 0
end_mutex_group
begin_mutex_group
bw
2
1 123
161 0
end_mutex_group
begin_mutex_group
bw
2
1 123
163 0
end_mutex_group
begin_mutex_group
bw
2
1 123
165 0
end_mutex_group
begin_mutex_group
bw
2
1 123
167 0
end_mutex_group
begin_mutex_group
bw
2
1 123
169 0
end_mutex_group
begin_mutex_group
bw
2
1 123
171 0
end_mutex_group
begin_mutex_group
bw
2
1 123
173 0
end_mutex_group
begin_mutex_group
bw
2
1 123
175 0
end_mutex_group
begin_mutex_group
bw
2
1 123
177 0
end_mutex_group
begin_mutex_group
bw
2
1 123
179 0
end_mutex_group
begin_mutex_group
bw
2
1 123
181 0
end_mutex_group
begin_mutex_group
bw
2
1 123
183 0
end_mutex_group
begin_mutex_group
bw
2
1 123
185 0
end_mutex_group
begin_mutex_group
bw
2
1 123
187 0
end_mutex_group
begin_mutex_group
bw
2
1 123
189 0
end_mutex_group
begin_mutex_group
bw
2
1 123
191 0
end_mutex_group
begin_mutex_group
bw
2
1 123
193 0
end_mutex_group
begin_mutex_group
bw
2
1 123
195 0
end_mutex_group
begin_mutex_group
bw
2
1 123
197 0
end_mutex_group
begin_mutex_group
bw
2
1 123
199 0
end_mutex_group
begin_mutex_group
bw
2
1 123
201 0
end_mutex_group
begin_mutex_group
bw
2
1 123
203 0
end_mutex_group
begin_mutex_group
bw
2
1 123
205 0
end_mutex_group
begin_mutex_group
bw
2
1 123
207 0
end_mutex_group
begin_mutex_group
bw
2
1 123
209 0
end_mutex_group
begin_mutex_group
bw
2
1 123
211 0
end_mutex_group
begin_mutex_group
bw
2
1 123
213 0
end_mutex_group
begin_mutex_group
bw
2
1 123
215 0
end_mutex_group
begin_mutex_group
bw
2
1 123
217 0
end_mutex_group
begin_mutex_group
bw
2
1 123
219 0
end_mutex_group
begin_mutex_group
bw
2
1 123
221 0
end_mutex_group
begin_mutex_group
bw
2
1 123
223 0
end_mutex_group
begin_mutex_group
bw
2
1 123
225 0
end_mutex_group
begin_mutex_group
bw
2
1 123
227 0
end_mutex_group
begin_mutex_group
bw
2
1 123
229 0
end_mutex_group
begin_mutex_group
bw
2
1 123
231 0
end_mutex_group
begin_mutex_group
bw
2
1 123
233 0
end_mutex_group
begin_mutex_group
bw
2
1 123
235 0
end_mutex_group
begin_mutex_group
bw
2
1 123
237 0
end_mutex_group
begin_mutex_group
bw
2
1 123
239 0
end_mutex_group
begin_mutex_group
bw
2
1 123
241 0
end_mutex_group
begin_mutex_group
bw
2
1 123
243 0
end_mutex_group
begin_mutex_group
bw
2
1 123
245 0
end_mutex_group
begin_mutex_group
bw
2
1 123
247 0
end_mutex_group
begin_mutex_group
bw
2
1 123
249 0
end_mutex_group
begin_mutex_group
bw
2
1 123
251 0
end_mutex_group
begin_mutex_group
bw
2
1 123
253 0
end_mutex_group
begin_mutex_group
bw
2
1 123
255 0
end_mutex_group
begin_mutex_group
bw
2
1 123
257 0
end_mutex_group
begin_mutex_group
bw
2
1 123
259 0
end_mutex_group
begin_mutex_group
bw
2
1 124
3 0
end_mutex_group
begin_mutex_group
bw
2
1 124
5 0
end_mutex_group
begin_mutex_group
bw
2
1 124
7 0
end_mutex_group
begin_mutex_group
bw
2
1 124
9 0
end_mutex_group
begin_mutex_group
bw
2
1 124
11 0
end_mutex_group
begin_mutex_group
bw
2
1 124
13 0
end_mutex_group
begin_mutex_group
bw
2
1 124
15 0
end_mutex_group
begin_mutex_group
bw
2
1 124
17 0
end_mutex_group
begin_mutex_group
bw
2
1 124
19 0
end_mutex_group
begin_mutex_group
bw
2
1 124
21 0
end_mutex_group
begin_mutex_group
bw
2
1 124
23 0
end_mutex_group
begin_mutex_group
bw
2
1 124
25 0
end_mutex_group
begin_mutex_group
bw
2
1 124
27 0
end_mutex_group
begin_mutex_group
bw
2
1 124
29 0
end_mutex_group
begin_mutex_group
bw
2
1 124
31 0
end_mutex_group
begin_mutex_group
bw
2
1 124
33 0
end_mutex_group
begin_mutex_group
bw
2
1 124
35 0
end_mutex_group
begin_mutex_group
bw
2
1 124
37 0
end_mutex_group
begin_mutex_group
bw
2
1 124
39 0
end_mutex_group
begin_mutex_group
bw
2
1 124
41 0
end_mutex_group
begin_mutex_group
bw
2
1 124
43 0
end_mutex_group
begin_mutex_group
bw
2
1 124
45 0
end_mutex_group
begin_mutex_group
bw
2
1 124
47 0
end_mutex_group
begin_mutex_group
bw
2
1 124
49 0
end_mutex_group
begin_mutex_group
bw
2
1 124
51 0
end_mutex_group
begin_mutex_group
bw
2
1 124
53 0
end_mutex_group
begin_mutex_group
bw
2
1 124
55 0
end_mutex_group
begin_mutex_group
bw
2
1 124
57 0
end_mutex_group
begin_mutex_group
bw
2
1 124
59 0
end_mutex_group
begin_mutex_group
bw
2
1 124
61 0
end_mutex_group
begin_mutex_group
bw
2
1 124
63 0
end_mutex_group
begin_mutex_group
bw
2
1 124
65 0
end_mutex_group
begin_mutex_group
bw
2
1 124
67 0
end_mutex_group
begin_mutex_group
bw
2
1 124
69 0
end_mutex_group
begin_mutex_group
bw
2
1 124
71 0
end_mutex_group
begin_mutex_group
bw
2
1 124
73 0
end_mutex_group
begin_mutex_group
bw
2
1 124
75 0
end_mutex_group
begin_mutex_group
bw
2
1 124
77 0
end_mutex_group
begin_mutex_group
bw
2
1 124
79 0
end_mutex_group
begin_mutex_group
bw
2
1 124
81 0
end_mutex_group
begin_mutex_group
bw
2
1 124
83 0
end_mutex_group
begin_mutex_group
bw
2
1 124
85 0
end_mutex_group
begin_mutex_group
bw
2
1 124
87 0
end_mutex_group
begin_mutex_group
bw
2
1 124
89 0
end_mutex_group
begin_mutex_group
bw
2
1 124
91 0
end_mutex_group
begin_mutex_group
bw
2
1 124
93 0
end_mutex_group
begin_mutex_group
bw
2
1 124
95 0
end_mutex_group
begin_mutex_group
bw
2
1 124
97 0
end_mutex_group
begin_mutex_group
bw
2
1 124
99 0
end_mutex_group
begin_mutex_group
bw
2
1 124
101 0
end_mutex_group
begin_mutex_group
bw
2
1 124
103 0
end_mutex_group
begin_mutex_group
bw
2
1 124
105 0
end_mutex_group
begin_mutex_group
bw
2
1 124
107 0
end_mutex_group
begin_mutex_group
bw
2
1 124
109 0
end_mutex_group
begin_mutex_group
bw
2
1 124
111 0
end_mutex_group
begin_mutex_group
bw
2
1 124
113 0
end_mutex_group
begin_mutex_group
bw
2
1 124
115 0
end_mutex_group
begin_mutex_group
bw
2
1 124
117 0
end_mutex_group
begin_mutex_group
bw
2
1 124
119 0
end_mutex_group
begin_mutex_group
bw
2
1 124
121 0
end_mutex_group
begin_mutex_group
bw
2
1 124
123 0
end_mutex_group
begin_mutex_group
bw
2
1 124
125 0
end_mutex_group
begin_mutex_group
bw
2
1 124
127 0
end_mutex_group
begin_mutex_group
bw
2
1 124
129 0
end_mutex_group
begin_mutex_group
bw
2
1 124
131 0
end_mutex_group
begin_mutex_group
bw
2
1 124
133 0
end_mutex_group
begin_mutex_group
bw
2
1 124
135 0
end_mutex_group
begin_mutex_group
bw
2
1 124
137 0
end_mutex_group
begin_mutex_group
bw
2
1 124
139 0
end_mutex_group
begin_mutex_group
bw
2
1 124
141 0
end_mutex_group
begin_mutex_group
bw
2
1 124
143 0
end_mutex_group
begin_mutex_group
bw
2
1 124
145 0
end_mutex_group
begin_mutex_group
bw
2
1 124
147 0
end_mutex_group
begin_mutex_group
bw
2
1 124
149 0
end_mutex_group
begin_mutex_group
bw
2
1 124
151 0
end_mutex_group
begin_mutex_group
bw
2
1 124
153 0
end_mutex_group
begin_mutex_group
bw
2
1 124
155 0
end_mutex_group
begin_mutex_group
bw
2
1 124
157 0
end_mutex_group
begin_mutex_group
bw
2
1 124
159 0
end_mutex_group
begin_mutex_group
bw
2
1 124
161 0
end_mutex_group
begin_mutex_group
bw
2
1 124
163 0
end_mutex_group
begin_mutex_group
bw
2
1 124
165 0
end_mutex_group
begin_mutex_group
bw
2
1 124
167 0
end_mutex_group
begin_mutex_group
bw
2
1 124
169 0
end_mutex_group
begin_mutex_group
bw
2
1 124
171 0
end_mutex_group
begin_mutex_group
bw
2
1 124
173 0
end_mutex_group
begin_mutex_group
bw
2
1 124
175 0
end_mutex_group
begin_mutex_group
bw
2
1 124
177 0
end_mutex_group
begin_mutex_group
bw
2
1 124
179 0
end_mutex_group
begin_mutex_group
bw
2
1 124
181 0
end_mutex_group
begin_mutex_group
bw
2
1 124
183 0
end_mutex_group
begin_mutex_group
bw
2
1 124
185 0
end_mutex_group
begin_mutex_group
bw
2
1 124
187 0
end_mutex_group
begin_mutex_group
bw
2
1 124
189 0
end_mutex_group
begin_mutex_group
bw
2
1 124
191 0
end_mutex_group
begin_mutex_group
bw
2
1 124
193 0
end_mutex_group
begin_mutex_group
bw
2
1 124
195 0
end_mutex_group
begin_mutex_group
bw
2
1 124
197 0
end_mutex_group
begin_mutex_group
bw
2
1 124
199 0
end_mutex_group
begin_mutex_group
bw
2
1 124
201 0
end_mutex_group
begin_mutex_group
bw
2
1 124
203 0
end_mutex_group
begin_mutex_group
bw
2
1 124
205 0
end_mutex_group
begin_mutex_group
bw
2
1 124
207 0
end_mutex_group
begin_mutex_group
bw
2
1 124
209 0
end_mutex_group
begin_mutex_group
bw
2
1 124
211 0
end_mutex_group
begin_mutex_group
bw
2
1 124
213 0
end_mutex_group
begin_mutex_group
bw
2
1 124
215 0
end_mutex_group
begin_mutex_group
bw
2
1 124
217 0
end_mutex_group
begin_mutex_group
bw
2
1 124
219 0
end_mutex_group
begin_mutex_group
bw
2
1 124
221 0
end_mutex_group
begin_mutex_group
bw
2
1 124
223 0
end_mutex_group
begin_mutex_group
bw
2
1 124
225 0
end_mutex_group
begin_mutex_group
bw
2
1 124
227 0
end_mutex_group
begin_mutex_group
bw
2
1 124
229 0
end_mutex_group
begin_mutex_group
bw
2
1 124
231 0
end_mutex_group
begin_mutex_group
bw
2
1 124
233 0
end_mutex_group
begin_mutex_group
bw
2
1 124
235 0
end_mutex_group
begin_mutex_group
bw
2
1 124
237 0
end_mutex_group
begin_mutex_group
bw
2
1 124
239 0
end_mutex_group
begin_mutex_group
bw
2
1 124
241 0
end_mutex_group
begin_mutex_group
bw
2
1 124
243 0
end_mutex_group
begin_mutex_group
bw
2
1 124
245 0
end_mutex_group
begin_mutex_group
bw
2
1 124
247 0
end_mutex_group
begin_mutex_group
bw
2
1 124
249 0
end_mutex_group
begin_mutex_group
bw
2
1 124
251 0
end_mutex_group
begin_mutex_group
bw
2
1 124
253 0
end_mutex_group
begin_mutex_group
bw
2
1 124
255 0
end_mutex_group
begin_mutex_group
bw
2
1 124
257 0
end_mutex_group
begin_mutex_group
bw
2
1 124
259 0
end_mutex_group
begin_mutex_group
bw
2
1 125
3 0
end_mutex_group
begin_mutex_group
bw
2
1 125
5 0
end_mutex_group
begin_mutex_group
bw
2
1 125
7 0
end_mutex_group
begin_mutex_group
bw
2
1 125
9 0
end_mutex_group
begin_mutex_group
bw
2
1 125
11 0
end_mutex_group
begin_mutex_group
bw
2
1 125
13 0
end_mutex_group
begin_mutex_group
bw
2
1 125
15 0
end_mutex_group
begin_mutex_group
bw
2
1 125
17 0
end_mutex_group
begin_mutex_group
bw
2
1 125
19 0
end_mutex_group
begin_mutex_group
bw
2
1 125
21 0
end_mutex_group
begin_mutex_group
bw
2
1 125
23 0
end_mutex_group
begin_mutex_group
bw
2
1 125
25 0
end_mutex_group
begin_mutex_group
bw
2
1 125
27 0
end_mutex_group
begin_mutex_group
bw
2
1 125
29 0
end_mutex_group
begin_mutex_group
bw
2
1 125
31 0
end_mutex_group
begin_mutex_group
bw
2
1 125
33 0
end_mutex_group
begin_mutex_group
bw
2
1 125
35 0
end_mutex_group
begin_mutex_group
bw
2
1 125
37 0
end_mutex_group
begin_mutex_group
bw
2
1 125
39 0
end_mutex_group
begin_mutex_group
bw
2
1 125
41 0
end_mutex_group
begin_mutex_group
bw
2
1 125
43 0
end_mutex_group
begin_mutex_group
bw
2
1 125
45 0
end_mutex_group
begin_mutex_group
bw
2
1 125
47 0
end_mutex_group
begin_mutex_group
bw
2
1 125
49 0
end_mutex_group
begin_mutex_group
bw
2
1 125
51 0
end_mutex_group
begin_mutex_group
bw
2
1 125
53 0
end_mutex_group
begin_mutex_group
bw
2
1 125
55 0
end_mutex_group
begin_mutex_group
bw
2
1 125
57 0
end_mutex_group
begin_mutex_group
bw
2
1 125
59 0
end_mutex_group
begin_mutex_group
bw
2
1 125
61 0
end_mutex_group
begin_mutex_group
bw
2
1 125
63 0
end_mutex_group
begin_mutex_group
bw
2
1 125
65 0
end_mutex_group
begin_mutex_group
bw
2
1 125
67 0
end_mutex_group
begin_mutex_group
bw
2
1 125
69 0
end_mutex_group
begin_mutex_group
bw
2
1 125
71 0
end_mutex_group
begin_mutex_group
bw
2
1 125
73 0
end_mutex_group
begin_mutex_group
bw
2
1 125
75 0
end_mutex_group
begin_mutex_group
bw
2
1 125
77 0
end_mutex_group
begin_mutex_group
bw
2
1 125
79 0
end_mutex_group
begin_mutex_group
bw
2
1 125
81 0
end_mutex_group
begin_mutex_group
bw
2
1 125
83 0
end_mutex_group
begin_mutex_group
bw
2
1 125
85 0
end_mutex_group
begin_mutex_group
bw
2
1 125
87 0
end_mutex_group
begin_mutex_group
bw
2
1 125
89 0
end_mutex_group
begin_mutex_group
bw
2
1 125
91 0
end_mutex_group
begin_mutex_group
bw
2
1 125
93 0
end_mutex_group
begin_mutex_group
bw
2
1 125
95 0
end_mutex_group
begin_mutex_group
bw
2
1 125
97 0
end_mutex_group
begin_mutex_group
bw
2
1 125
99 0
end_mutex_group
begin_mutex_group
bw
2
1 125
101 0
end_mutex_group
begin_mutex_group
bw
2
1 125
103 0
end_mutex_group
begin_mutex_group
bw
2
1 125
105 0
end_mutex_group
begin_mutex_group
bw
2
1 125
107 0
end_mutex_group
begin_mutex_group
bw
2
1 125
109 0
end_mutex_group
begin_mutex_group
bw
2
1 125
111 0
end_mutex_group
begin_mutex_group
bw
2
1 125
113 0
end_mutex_group
begin_mutex_group
bw
2
1 125
115 0
end_mutex_group
begin_mutex_group
bw
2
1 125
117 0
end_mutex_group
begin_mutex_group
bw
2
1 125
119 0
end_mutex_group
begin_mutex_group
bw
2
1 125
121 0
end_mutex_group
begin_mutex_group
bw
2
1 125
123 0
end_mutex_group
begin_mutex_group
bw
2
1 125
125 0
end_mutex_group
begin_mutex_group
bw
2
1 125
127 0
end_mutex_group
begin_mutex_group
bw
2
1 125
129 0
end_mutex_group
begin_mutex_group
bw
2
1 125
131 0
end_mutex_group
begin_mutex_group
bw
2
1 125
133 0
end_mutex_group
begin_mutex_group
bw
2
1 125
135 0
end_mutex_group
begin_mutex_group
bw
2
1 125
137 0
end_mutex_group
begin_mutex_group
bw
2
1 125
139 0
end_mutex_group
begin_mutex_group
bw
2
1 125
141 0
end_mutex_group
begin_mutex_group
bw
2
1 125
143 0
end_mutex_group
begin_mutex_group
bw
2
1 125
145 0
end_mutex_group
begin_mutex_group
bw
2
1 125
147 0
end_mutex_group
begin_mutex_group
bw
2
1 125
149 0
end_mutex_group
begin_mutex_group
bw
2
1 125
151 0
end_mutex_group
begin_mutex_group
bw
2
1 125
153 0
end_mutex_group
begin_mutex_group
bw
2
1 125
155 0
end_mutex_group
begin_mutex_group
bw
2
1 125
157 0
end_mutex_group
begin_mutex_group
bw
2
1 125
159 0
end_mutex_group
begin_mutex_group
bw
2
1 125
161 0
end_mutex_group
begin_mutex_group
bw
2
1 125
163 0
end_mutex_group
begin_mutex_group
bw
2
1 125
165 0
end_mutex_group
begin_mutex_group
bw
2
1 125
167 0
end_mutex_group
begin_mutex_group
bw
2
1 125
169 0
end_mutex_group
begin_mutex_group
bw
2
1 125
171 0
end_mutex_group
begin_mutex_group
bw
2
1 125
173 0
end_mutex_group
begin_mutex_group
bw
2
1 125
175 0
end_mutex_group
begin_mutex_group
bw
2
1 125
177 0
end_mutex_group
begin_mutex_group
bw
2
1 125
179 0
end_mutex_group
begin_mutex_group
bw
2
1 125
181 0
end_mutex_group
begin_mutex_group
bw
2
1 125
183 0
end_mutex_group
begin_mutex_group
bw
2
1 125
185 0
end_mutex_group
begin_mutex_group
bw
2
1 125
187 0
end_mutex_group
begin_mutex_group
bw
2
1 125
189 0
end_mutex_group
begin_mutex_group
bw
2
1 125
191 0
end_mutex_group
begin_mutex_group
bw
2
1 125
193 0
end_mutex_group
begin_mutex_group
bw
2
1 125
195 0
end_mutex_group
begin_mutex_group
bw
2
1 125
197 0
end_mutex_group
begin_mutex_group
bw
2
1 125
199 0
end_mutex_group
begin_mutex_group
bw
2
1 125
201 0
end_mutex_group
begin_mutex_group
bw
2
1 125
203 0
end_mutex_group
begin_mutex_group
bw
2
1 125
205 0
end_mutex_group
begin_mutex_group
bw
2
1 125
207 0
end_mutex_group
begin_mutex_group
bw
2
1 125
209 0
end_mutex_group
begin_mutex_group
bw
2
1 125
211 0
end_mutex_group
begin_mutex_group
bw
2
1 125
213 0
end_mutex_group
begin_mutex_group
bw
2
1 125
215 0
end_mutex_group
begin_mutex_group
bw
2
1 125
217 0
end_mutex_group
begin_mutex_group
bw
2
1 125
219 0
end_mutex_group
begin_mutex_group
bw
2
1 125
221 0
end_mutex_group
begin_mutex_group
bw
2
1 125
223 0
end_mutex_group
begin_mutex_group
bw
2
1 125
225 0
end_mutex_group
begin_mutex_group
bw
2
1 125
227 0
end_mutex_group
begin_mutex_group
bw
2
1 125
229 0
end_mutex_group
begin_mutex_group
bw
2
1 125
231 0
end_mutex_group
begin_mutex_group
bw
2
1 125
233 0
end_mutex_group
begin_mutex_group
bw
2
1 125
235 0
end_mutex_group
begin_mutex_group
bw
2
1 125
237 0
end_mutex_group
begin_mutex_group
bw
2
1 125
239 0
end_mutex_group
begin_mutex_group
bw
2
1 125
241 0
end_mutex_group
begin_mutex_group
bw
2
1 125
243 0
end_mutex_group
begin_mutex_group
bw
2
1 125
245 0
end_mutex_group
begin_mutex_group
bw
2
1 125
247 0
end_mutex_group
begin_mutex_group
bw
2
1 125
249 0
end_mutex_group
begin_mutex_group
bw
2
1 125
251 0
end_mutex_group
begin_mutex_group
bw
2
1 125
253 0
end_mutex_group
begin_mutex_group
bw
2
1 125
255 0
end_mutex_group
begin_mutex_group
bw
2
1 125
257 0
end_mutex_group
begin_mutex_group
bw
2
1 125
259 0
end_mutex_group
begin_mutex_group
bw
2
1 126
3 0
end_mutex_group
begin_mutex_group
bw
2
1 126
5 0
end_mutex_group
begin_mutex_group
bw
2
1 126
7 0
end_mutex_group
begin_mutex_group
bw
2
1 126
9 0
end_mutex_group
begin_mutex_group
bw
2
1 126
11 0
end_mutex_group
begin_mutex_group
bw
2
1 126
13 0
end_mutex_group
begin_mutex_group
bw
2
1 126
15 0
end_mutex_group
begin_mutex_group
bw
2
1 126
17 0
end_mutex_group
begin_mutex_group
bw
2
1 126
19 0
end_mutex_group
begin_mutex_group
bw
2
1 126
21 0
end_mutex_group
begin_mutex_group
bw
2
1 126
23 0
end_mutex_group
begin_mutex_group
bw
2
1 126
25 0
end_mutex_group
begin_mutex_group
bw
2
1 126
27 0
end_mutex_group
begin_mutex_group
bw
2
1 126
29 0
end_mutex_group
begin_mutex_group
bw
2
1 126
31 0
end_mutex_group
begin_mutex_group
bw
2
1 126
33 0
end_mutex_group
begin_mutex_group
bw
2
1 126
35 0
end_mutex_group
begin_mutex_group
bw
2
1 126
37 0
end_mutex_group
begin_mutex_group
bw
2
1 126
39 0
end_mutex_group
begin_mutex_group
bw
2
1 126
41 0
end_mutex_group
begin_mutex_group
bw
2
1 126
43 0
end_mutex_group
begin_mutex_group
bw
2
1 126
45 0
end_mutex_group
begin_mutex_group
bw
2
1 126
47 0
end_mutex_group
begin_mutex_group
bw
2
1 126
49 0
end_mutex_group
begin_mutex_group
bw
2
1 126
51 0
end_mutex_group
begin_mutex_group
bw
2
1 126
53 0
end_mutex_group
begin_mutex_group
bw
2
1 126
55 0
end_mutex_group
begin_mutex_group
bw
2
1 126
57 0
end_mutex_group
begin_mutex_group
bw
2
1 126
59 0
end_mutex_group
begin_mutex_group
bw
2
1 126
61 0
end_mutex_group
begin_mutex_group
bw
2
1 126
63 0
end_mutex_group
begin_mutex_group
bw
2
1 126
65 0
end_mutex_group
begin_mutex_group
bw
2
1 126
67 0
end_mutex_group
begin_mutex_group
bw
2
1 126
69 0
end_mutex_group
begin_mutex_group
bw
2
1 126
71 0
end_mutex_group
begin_mutex_group
bw
2
1 126
73 0
end_mutex_group
begin_mutex_group
bw
2
1 126
75 0
end_mutex_group
begin_mutex_group
bw
2
1 126
77 0
end_mutex_group
begin_mutex_group
bw
2
1 126
79 0
end_mutex_group
begin_mutex_group
bw
2
1 126
81 0
end_mutex_group
begin_mutex_group
bw
2
1 126
83 0
end_mutex_group
begin_mutex_group
bw
2
1 126
85 0
end_mutex_group
begin_mutex_group
bw
2
1 126
87 0
end_mutex_group
begin_mutex_group
bw
2
1 126
89 0
end_mutex_group
begin_mutex_group
bw
2
1 126
91 0
end_mutex_group
begin_mutex_group
bw
2
1 126
93 0
end_mutex_group
begin_mutex_group
bw
2
1 126
95 0
end_mutex_group
begin_mutex_group
bw
2
1 126
97 0
end_mutex_group
begin_mutex_group
bw
2
1 126
99 0
end_mutex_group
begin_mutex_group
bw
2
1 126
101 0
end_mutex_group
begin_mutex_group
bw
2
1 126
103 0
end_mutex_group
begin_mutex_group
bw
2
1 126
105 0
end_mutex_group
begin_mutex_group
bw
2
1 126
107 0
end_mutex_group
begin_mutex_group
bw
2
1 126
109 0
end_mutex_group
begin_mutex_group
bw
2
1 126
111 0
end_mutex_group
begin_mutex_group
bw
2
1 126
113 0
end_mutex_group
begin_mutex_group
bw
2
1 126
115 0
end_mutex_group
begin_mutex_group
bw
2
1 126
117 0
end_mutex_group
begin_mutex_group
bw
2
1 126
119 0
end_mutex_group
begin_mutex_group
bw
2
1 126
121 0
end_mutex_group
begin_mutex_group
bw
2
1 126
123 0
end_mutex_group
begin_mutex_group
bw
2
1 126
125 0
end_mutex_group
begin_mutex_group
bw
2
1 126
127 0
end_mutex_group
begin_mutex_group
bw
2
1 126
129 0
end_mutex_group
begin_mutex_group
bw
2
1 126
131 0
end_mutex_group
begin_mutex_group
bw
2
1 126
133 0
end_mutex_group
begin_mutex_group
bw
2
1 126
135 0
end_mutex_group
begin_mutex_group
bw
2
1 126
137 0
end_mutex_group
begin_mutex_group
bw
2
1 126
139 0
end_mutex_group
begin_mutex_group
bw
2
1 126
141 0
end_mutex_group
begin_mutex_group
bw
2
1 126
143 0
end_mutex_group
begin_mutex_group
bw
2
1 126
145 0
end_mutex_group
begin_mutex_group
bw
2
1 126
147 0
end_mutex_group
begin_mutex_group
bw
2
1 126
149 0
end_mutex_group
begin_mutex_group
bw
2
1 126
151 0
end_mutex_group
begin_mutex_group
bw
2
1 126
153 0
end_mutex_group
begin_mutex_group
bw
2
1 126
155 0
end_mutex_group
begin_mutex_group
bw
2
1 126
157 0
end_mutex_group
begin_mutex_group
bw
2
1 126
159 0
end_mutex_group
begin_mutex_group
bw
2
1 126
161 0
end_mutex_group
begin_mutex_group
bw
2
1 126
163 0
end_mutex_group
begin_mutex_group
bw
2
1 126
165 0
end_mutex_group
begin_mutex_group
bw
2
1 126
167 0
end_mutex_group
begin_mutex_group
bw
2
1 126
169 0
end_mutex_group
begin_mutex_group
bw
2
1 126
171 0
end_mutex_group
begin_mutex_group
bw
2
1 126
173 0
end_mutex_group
begin_mutex_group
bw
2
1 126
175 0
end_mutex_group
begin_mutex_group
bw
2
1 126
177 0
end_mutex_group
begin_mutex_group
bw
2
1 126
179 0
end_mutex_group
begin_mutex_group
bw
2
1 126
181 0
end_mutex_group
begin_mutex_group
bw
2
1 126
183 0
end_mutex_group
begin_mutex_group
bw
2
1 126
185 0
end_mutex_group
begin_mutex_group
bw
2
1 126
187 0
end_mutex_group
begin_mutex_group
bw
2
1 126
189 0
end_mutex_group
begin_mutex_group
bw
2
1 126
191 0
end_mutex_group
begin_mutex_group
bw
2
1 126
193 0
end_mutex_group
begin_mutex_group
bw
2
1 126
195 0
end_mutex_group
begin_mutex_group
bw
2
1 126
197 0
end_mutex_group
begin_mutex_group
bw
2
1 126
199 0
end_mutex_group
begin_mutex_group
bw
2
1 126
201 0
end_mutex_group
begin_mutex_group
bw
2
1 126
203 0
end_mutex_group
begin_mutex_group
bw
2
1 126
205 0
end_mutex_group
begin_mutex_group
bw
2
1 126
207 0
end_mutex_group
begin_mutex_group
bw
2
1 126
209 0
end_mutex_group
begin_mutex_group
bw
2
1 126
211 0
end_mutex_group
begin_mutex_group
bw
2
1 126
213 0
end_mutex_group
begin_mutex_group
bw
2
1 126
215 0
end_mutex_group
begin_mutex_group
bw
2
1 126
217 0
end_mutex_group
begin_mutex_group
bw
2
1 126
219 0
end_mutex_group
begin_mutex_group
bw
2
1 126
221 0
end_mutex_group
begin_mutex_group
bw
2
1 126
223 0
end_mutex_group
begin_mutex_group
bw
2
1 126
225 0
end_mutex_group
begin_mutex_group
bw
2
1 126
227 0
end_mutex_group
begin_mutex_group
bw
2
1 126
229 0
end_mutex_group
begin_mutex_group
bw
2
1 126
231 0
end_mutex_group
begin_mutex_group
bw
2
1 126
233 0
end_mutex_group
begin_mutex_group
bw
2
1 126
235 0
end_mutex_group
begin_mutex_group
bw
2
1 126
237 0
end_mutex_group
begin_mutex_group
bw
2
1 126
239 0
end_mutex_group
begin_mutex_group
bw
2
1 126
241 0
end_mutex_group
begin_mutex_group
bw
2
1 126
243 0
end_mutex_group
begin_mutex_group
bw
2
1 126
245 0
end_mutex_group
begin_mutex_group
bw
2
1 126
247 0
end_mutex_group
begin_mutex_group
bw
2
1 126
249 0
end_mutex_group
begin_mutex_group
bw
2
1 126
251 0
end_mutex_group
begin_mutex_group
bw
2
1 126
253 0
end_mutex_group
begin_mutex_group
bw
2
1 126
255 0
end_mutex_group
begin_mutex_group
bw
2
1 126
257 0
end_mutex_group
begin_mutex_group
bw
2
1 126
259 0
end_mutex_group
begin_mutex_group
bw
2
1 127
3 0
end_mutex_group
begin_mutex_group
bw
2
1 127
5 0
end_mutex_group
begin_mutex_group
bw
2
1 127
7 0
end_mutex_group
begin_mutex_group
bw
2
1 127
9 0
end_mutex_group
begin_mutex_group
bw
2
1 127
11 0
end_mutex_group
begin_mutex_group
bw
2
1 127
13 0
end_mutex_group
begin_mutex_group
bw
2
1 127
15 0
end_mutex_group
begin_mutex_group
bw
2
1 127
17 0
end_mutex_group
begin_mutex_group
bw
2
1 127
19 0
end_mutex_group
begin_mutex_group
bw
2
1 127
21 0
end_mutex_group
begin_mutex_group
bw
2
1 127
23 0
end_mutex_group
begin_mutex_group
bw
2
1 127
25 0
end_mutex_group
begin_mutex_group
bw
2
1 127
27 0
end_mutex_group
begin_mutex_group
bw
2
1 127
29 0
end_mutex_group
begin_mutex_group
bw
2
1 127
31 0
end_mutex_group
begin_mutex_group
bw
2
1 127
33 0
end_mutex_group
begin_mutex_group
bw
2
1 127
35 0
end_mutex_group
begin_mutex_group
bw
2
1 127
37 0
end_mutex_group
begin_mutex_group
bw
2
1 127
39 0
end_mutex_group
begin_mutex_group
bw
2
1 127
41 0
end_mutex_group
begin_mutex_group
bw
2
1 127
43 0
end_mutex_group
begin_mutex_group
bw
2
1 127
45 0
end_mutex_group
begin_mutex_group
bw
2
1 127
47 0
end_mutex_group
begin_mutex_group
bw
2
1 127
49 0
end_mutex_group
begin_mutex_group
bw
2
1 127
51 0
end_mutex_group
begin_mutex_group
bw
2
1 127
53 0
end_mutex_group
begin_mutex_group
bw
2
1 127
55 0
end_mutex_group
begin_mutex_group
bw
2
1 127
57 0
end_mutex_group
begin_mutex_group
bw
2
1 127
59 0
end_mutex_group
begin_mutex_group
bw
2
1 127
61 0
end_mutex_group
begin_mutex_group
bw
2
1 127
63 0
end_mutex_group
begin_mutex_group
bw
2
1 127
65 0
end_mutex_group
begin_mutex_group
bw
2
1 127
67 0
end_mutex_group
begin_mutex_group
bw
2
1 127
69 0
end_mutex_group
begin_mutex_group
bw
2
1 127
71 0
end_mutex_group
begin_mutex_group
bw
2
1 127
73 0
end_mutex_group
begin_mutex_group
bw
2
1 127
75 0
end_mutex_group
begin_mutex_group
bw
2
1 127
77 0
end_mutex_group
begin_mutex_group
bw
2
1 127
79 0
end_mutex_group
begin_mutex_group
bw
2
1 127
81 0
end_mutex_group
begin_mutex_group
bw
2
1 127
83 0
end_mutex_group
begin_mutex_group
bw
2
1 127
85 0
end_mutex_group
begin_mutex_group
bw
2
1 127
87 0
end_mutex_group
begin_mutex_group
bw
2
1 127
89 0
end_mutex_group
begin_mutex_group
bw
2
1 127
91 0
end_mutex_group
begin_mutex_group
bw
2
1 127
93 0
end_mutex_group
begin_mutex_group
bw
2
1 127
95 0
end_mutex_group
begin_mutex_group
bw
2
1 127
97 0
end_mutex_group
begin_mutex_group
bw
2
1 127
99 0
end_mutex_group
begin_mutex_group
bw
2
1 127
101 0
end_mutex_group
begin_mutex_group
bw
2
1 127
103 0
end_mutex_group
begin_mutex_group
bw
2
1 127
105 0
end_mutex_group
begin_mutex_group
bw
2
1 127
107 0
end_mutex_group
begin_mutex_group
bw
2
1 127
109 0
end_mutex_group
begin_mutex_group
bw
2
1 127
111 0
end_mutex_group
begin_mutex_group
bw
2
1 127
113 0
end_mutex_group
begin_mutex_group
bw
2
1 127
115 0
end_mutex_group
begin_mutex_group
bw
2
1 127
117 0
end_mutex_group
begin_mutex_group
bw
2
1 127
119 0
end_mutex_group
begin_mutex_group
bw
2
1 127
121 0
end_mutex_group
begin_mutex_group
bw
2
1 127
123 0
end_mutex_group
begin_mutex_group
bw
2
1 127
125 0
end_mutex_group
begin_mutex_group
bw
2
1 127
127 0
end_mutex_group
begin_mutex_group
bw
2
1 127
129 0
end_mutex_group
begin_mutex_group
bw
2
1 127
131 0
end_mutex_group
begin_mutex_group
bw
2
1 127
133 0
end_mutex_group
begin_mutex_group
bw
2
1 127
135 0
end_mutex_group
begin_mutex_group
bw
2
1 127
137 0
end_mutex_group
begin_mutex_group
bw
2
1 127
139 0
end_mutex_group
begin_mutex_group
bw
2
1 127
141 0
end_mutex_group
begin_mutex_group
bw
2
1 127
143 0
end_mutex_group
begin_mutex_group
bw
2
1 127
145 0
end_mutex_group
begin_mutex_group
bw
2
1 127
147 0
end_mutex_group
begin_mutex_group
bw
2
1 127
149 0
end_mutex_group
begin_mutex_group
bw
2
1 127
151 0
end_mutex_group
begin_mutex_group
bw
2
1 127
153 0
end_mutex_group
begin_mutex_group
bw
2
1 127
155 0
end_mutex_group
begin_mutex_group
bw
2
1 127
157 0
end_mutex_group
begin_mutex_group
bw
2
1 127
159 0
end_mutex_group
begin_mutex_group
bw
2
1 127
161 0
end_mutex_group
begin_mutex_group
bw
2
1 127
163 0
end_mutex_group
begin_mutex_group
bw
2
1 127
165 0
end_mutex_group
begin_mutex_group
bw
2
1 127
167 0
end_mutex_group
begin_mutex_group
bw
2
1 127
169 0
end_mutex_group
begin_mutex_group
bw
2
1 127
171 0
end_mutex_group
begin_mutex_group
bw
2
1 127
173 0
end_mutex_group
begin_mutex_group
bw
2
1 127
175 0
end_mutex_group
begin_mutex_group
bw
2
1 127
177 0
end_mutex_group
begin_mutex_group
bw
2
1 127
179 0
end_mutex_group
begin_mutex_group
bw
2
1 127
181 0
end_mutex_group
begin_mutex_group
bw
2
1 127
183 0
end_mutex_group
begin_mutex_group
bw
2
1 127
185 0
end_mutex_group
begin_mutex_group
bw
2
1 127
187 0
end_mutex_group
begin_mutex_group
bw
2
1 127
189 0
end_mutex_group
begin_mutex_group
bw
2
1 127
191 0
end_mutex_group
begin_mutex_group
bw
2
1 127
193 0
end_mutex_group
begin_mutex_group
bw
2
1 127
195 0
end_mutex_group
begin_mutex_group
bw
2
1 127
197 0
end_mutex_group
begin_mutex_group
bw
2
1 127
199 0
end_mutex_group
begin_mutex_group
bw
2
1 127
201 0
end_mutex_group
begin_mutex_group
bw
2
1 127
203 0
end_mutex_group
begin_mutex_group
bw
2
1 127
205 0
end_mutex_group
begin_mutex_group
bw
2
1 127
207 0
end_mutex_group
begin_mutex_group
bw
2
1 127
209 0
end_mutex_group
begin_mutex_group
bw
2
1 127
211 0
end_mutex_group
begin_mutex_group
bw
2
1 127
213 0
end_mutex_group
begin_mutex_group
bw
2
1 127
215 0
end_mutex_group
begin_mutex_group
bw
2
1 127
217 0
end_mutex_group
begin_mutex_group
bw
2
1 127
219 0
end_mutex_group
begin_mutex_group
bw
2
1 127
221 0
end_mutex_group
begin_mutex_group
bw
2
1 127
223 0
end_mutex_group
begin_mutex_group
bw
2
1 127
225 0
end_mutex_group
begin_mutex_group
bw
2
1 127
227 0
end_mutex_group
begin_mutex_group
bw
2
1 127
229 0
end_mutex_group
begin_mutex_group
bw
2
1 127
231 0
end_mutex_group
begin_mutex_group
bw
2
1 127
233 0
end_mutex_group
begin_mutex_group
bw
2
1 127
235 0
end_mutex_group
begin_mutex_group
bw
2
1 127
237 0
end_mutex_group
begin_mutex_group
bw
2
1 127
239 0
end_mutex_group
begin_mutex_group
bw
2
1 127
241 0
end_mutex_group
begin_mutex_group
bw
2
1 127
243 0
end_mutex_group
begin_mutex_group
bw
2
1 127
245 0
end_mutex_group
begin_mutex_group
bw
2
1 127
247 0
end_mutex_group
begin_mutex_group
bw
2
1 127
249 0
end_mutex_group
begin_mutex_group
bw
2
1 127
251 0
end_mutex_group
begin_mutex_group
bw
2
1 127
253 0
end_mutex_group
begin_mutex_group
bw
2
1 127
255 0
end_mutex_group
begin_mutex_group
bw
2
1 127
257 0
end_mutex_group
begin_mutex_group
bw
2
1 127
259 0
end_mutex_group
begin_mutex_group
bw
2
1 128
3 0
end_mutex_group
begin_mutex_group
bw
2
1 128
5 0
end_mutex_group
begin_mutex_group
bw
2
1 128
7 0
end_mutex_group
begin_mutex_group
bw
2
1 128
9 0
end_mutex_group
begin_mutex_group
bw
2
1 128
11 0
end_mutex_group
begin_mutex_group
bw
2
1 128
13 0
end_mutex_group
begin_mutex_group
bw
2
1 128
15 0
end_mutex_group
begin_mutex_group
bw
2
1 128
17 0
end_mutex_group
begin_mutex_group
bw
2
1 128
19 0
end_mutex_group
begin_mutex_group
bw
2
1 128
21 0
end_mutex_group
begin_mutex_group
bw
2
1 128
23 0
end_mutex_group
begin_mutex_group
bw
2
1 128
25 0
end_mutex_group
begin_mutex_group
bw
2
1 128
27 0
end_mutex_group
begin_mutex_group
bw
2
1 128
29 0
end_mutex_group
begin_mutex_group
bw
2
1 128
31 0
end_mutex_group
begin_mutex_group
bw
2
1 128
33 0
end_mutex_group
begin_mutex_group
bw
2
1 128
35 0
end_mutex_group
begin_mutex_group
bw
2
1 128
37 0
end_mutex_group
begin_mutex_group
bw
2
1 128
39 0
end_mutex_group
begin_mutex_group
bw
2
1 128
41 0
end_mutex_group
begin_mutex_group
bw
2
1 128
43 0
end_mutex_group
begin_mutex_group
bw
2
1 128
45 0
end_mutex_group
begin_mutex_group
bw
2
1 128
47 0
end_mutex_group
begin_mutex_group
bw
2
1 128
49 0
end_mutex_group
begin_mutex_group
bw
2
1 128
51 0
end_mutex_group
begin_mutex_group
bw
2
1 128
53 0
end_mutex_group
begin_mutex_group
bw
2
1 128
55 0
end_mutex_group
begin_mutex_group
bw
2
1 128
57 0
end_mutex_group
begin_mutex_group
bw
2
1 128
59 0
end_mutex_group
begin_mutex_group
bw
2
1 128
61 0
end_mutex_group
begin_mutex_group
bw
2
1 128
63 0
end_mutex_group
begin_mutex_group
bw
2
1 128
65 0
end_mutex_group
begin_mutex_group
bw
2
1 128
67 0
end_mutex_group
begin_mutex_group
bw
2
1 128
69 0
end_mutex_group
begin_mutex_group
bw
2
1 128
71 0
end_mutex_group
begin_mutex_group
bw
2
1 128
73 0
end_mutex_group
begin_mutex_group
bw
2
1 128
75 0
end_mutex_group
begin_mutex_group
bw
2
1 128
77 0
end_mutex_group
begin_mutex_group
bw
2
1 128
79 0
end_mutex_group
begin_mutex_group
bw
2
1 128
81 0
end_mutex_group
begin_mutex_group
bw
2
1 128
83 0
end_mutex_group
begin_mutex_group
bw
2
1 128
85 0
end_mutex_group
begin_mutex_group
bw
2
1 128
87 0
end_mutex_group
begin_mutex_group
bw
2
1 128
89 0
end_mutex_group
begin_mutex_group
bw
2
1 128
91 0
end_mutex_group
begin_mutex_group
bw
2
1 128
93 0
end_mutex_group
begin_mutex_group
bw
2
1 128
95 0
end_mutex_group
begin_mutex_group
bw
2
1 128
97 0
end_mutex_group
begin_mutex_group
bw
2
1 128
99 0
end_mutex_group
begin_mutex_group
bw
2
1 128
101 0
end_mutex_group
begin_mutex_group
bw
2
1 128
103 0
end_mutex_group
begin_mutex_group
bw
2
1 128
105 0
end_mutex_group
begin_mutex_group
bw
2
1 128
107 0
end_mutex_group
begin_mutex_group
bw
2
1 128
109 0
end_mutex_group
begin_mutex_group
bw
2
1 128
111 0
end_mutex_group
begin_mutex_group
bw
2
1 128
113 0
end_mutex_group
begin_mutex_group
bw
2
1 128
115 0
end_mutex_group
begin_mutex_group
bw
2
1 128
117 0
end_mutex_group
begin_mutex_group
bw
2
1 128
119 0
end_mutex_group
begin_mutex_group
bw
2
1 128
121 0
end_mutex_group
begin_mutex_group
bw
2
1 128
123 0
end_mutex_group
begin_mutex_group
bw
2
1 128
125 0
end_mutex_group
begin_mutex_group
bw
2
1 128
127 0
end_mutex_group
begin_mutex_group
bw
2
1 128
129 0
end_mutex_group
begin_mutex_group
bw
2
1 128
131 0
end_mutex_group
begin_mutex_group
bw
2
1 128
133 0
end_mutex_group
begin_mutex_group
bw
2
1 128
135 0
end_mutex_group
begin_mutex_group
bw
2
1 128
137 0
end_mutex_group
begin_mutex_group
bw
2
1 128
139 0
end_mutex_group
begin_mutex_group
bw
2
1 128
141 0
end_mutex_group
begin_mutex_group
bw
2
1 128
143 0
end_mutex_group
begin_mutex_group
bw
2
1 128
145 0
end_mutex_group
begin_mutex_group
bw
2
1 128
147 0
end_mutex_group
begin_mutex_group
bw
2
1 128
149 0
end_mutex_group
begin_mutex_group
bw
2
1 128
151 0
end_mutex_group
begin_mutex_group
bw
2
1 128
153 0
end_mutex_group
begin_mutex_group
bw
2
1 128
155 0
end_mutex_group
begin_mutex_group
bw
2
1 128
157 0
end_mutex_group
begin_mutex_group
bw
2
1 128
159 0
end_mutex_group
begin_mutex_group
bw
2
1 128
161 0
end_mutex_group
begin_mutex_group
bw
2
1 128
163 0
end_mutex_group
begin_mutex_group
bw
2
1 128
165 0
end_mutex_group
begin_mutex_group
bw
2
1 128
167 0
end_mutex_group
begin_mutex_group
bw
2
1 128
169 0
end_mutex_group
begin_mutex_group
bw
2
1 128
171 0
end_mutex_group
begin_mutex_group
bw
2
1 128
173 0
end_mutex_group
begin_mutex_group
bw
2
1 128
175 0
end_mutex_group
begin_mutex_group
bw
2
1 128
177 0
end_mutex_group
begin_mutex_group
bw
2
1 128
179 0
end_mutex_group
begin_mutex_group
bw
2
1 128
181 0
end_mutex_group
begin_mutex_group
bw
2
1 128
183 0
end_mutex_group
begin_mutex_group
bw
2
1 128
185 0
end_mutex_group
begin_mutex_group
bw
2
1 128
187 0
end_mutex_group
begin_mutex_group
bw
2
1 128
189 0
end_mutex_group
begin_mutex_group
bw
2
1 128
191 0
end_mutex_group
begin_mutex_group
bw
2
1 128
193 0
end_mutex_group
begin_mutex_group
bw
2
1 128
195 0
end_mutex_group
begin_mutex_group
bw
2
1 128
197 0
end_mutex_group
begin_mutex_group
bw
2
1 128
199 0
end_mutex_group
begin_mutex_group
bw
2
1 128
201 0
end_mutex_group
begin_mutex_group
bw
2
1 128
203 0
end_mutex_group
begin_mutex_group
bw
2
1 128
205 0
end_mutex_group
begin_mutex_group
bw
2
1 128
207 0
end_mutex_group
begin_mutex_group
bw
2
1 128
209 0
end_mutex_group
begin_mutex_group
bw
2
1 128
211 0
end_mutex_group
begin_mutex_group
bw
2
1 128
213 0
end_mutex_group
begin_mutex_group
bw
2
1 128
215 0
end_mutex_group
begin_mutex_group
bw
2
1 128
217 0
end_mutex_group
begin_mutex_group
bw
2
1 128
219 0
end_mutex_group
begin_mutex_group
bw
2
1 128
221 0
end_mutex_group
begin_mutex_group
bw
2
1 128
223 0
end_mutex_group
begin_mutex_group
bw
2
1 128
225 0
end_mutex_group
begin_mutex_group
bw
2
1 128
227 0
end_mutex_group
begin_mutex_group
bw
2
1 128
229 0
end_mutex_group
begin_mutex_group
bw
2
1 128
231 0
end_mutex_group
begin_mutex_group
bw
2
1 128
233 0
end_mutex_group
begin_mutex_group
bw
2
1 128
235 0
end_mutex_group
begin_mutex_group
bw
2
1 128
237 0
end_mutex_group
begin_mutex_group
bw
2
1 128
239 0
end_mutex_group
begin_mutex_group
bw
2
1 128
241 0
end_mutex_group
begin_mutex_group
bw
2
1 128
243 0
end_mutex_group
begin_mutex_group
bw
2
1 128
245 0
end_mutex_group
begin_mutex_group
bw
2
1 128
247 0
end_mutex_group
begin_mutex_group
bw
2
1 128
249 0
end_mutex_group
begin_mutex_group
bw
2
1 128
251 0
end_mutex_group
begin_mutex_group
bw
2
1 128
253 0
end_mutex_group
begin_mutex_group
bw
2
1 128
255 0
end_mutex_group
begin_mutex_group
bw
2
1 128
257 0
end_mutex_group
begin_mutex_group
bw
2
1 128
259 0
end_mutex_group
begin_mutex_group
bw
2
1 129
3 0
end_mutex_group
begin_mutex_group
bw
2
1 129
5 0
end_mutex_group
begin_mutex_group
bw
2
1 129
7 0
end_mutex_group
begin_mutex_group
bw
2
1 129
9 0
end_mutex_group
begin_mutex_group
bw
2
1 129
11 0
end_mutex_group
begin_mutex_group
bw
2
1 129
13 0
end_mutex_group
begin_mutex_group
bw
2
1 129
15 0
end_mutex_group
begin_mutex_group
bw
2
1 129
17 0
end_mutex_group
begin_mutex_group
bw
2
1 129
19 0
end_mutex_group
begin_mutex_group
bw
2
1 129
21 0
end_mutex_group
begin_mutex_group
bw
2
1 129
23 0
end_mutex_group
begin_mutex_group
bw
2
1 129
25 0
end_mutex_group
begin_mutex_group
bw
2
1 129
27 0
end_mutex_group
begin_mutex_group
bw
2
1 129
29 0
end_mutex_group
begin_mutex_group
bw
2
1 129
31 0
end_mutex_group
begin_mutex_group
bw
2
1 129
33 0
end_mutex_group
begin_mutex_group
bw
2
1 129
35 0
end_mutex_group
begin_mutex_group
bw
2
1 129
37 0
end_mutex_group
begin_mutex_group
bw
2
1 129
39 0
end_mutex_group
begin_mutex_group
bw
2
1 129
41 0
end_mutex_group
begin_mutex_group
bw
2
1 129
43 0
end_mutex_group
begin_mutex_group
bw
2
1 129
45 0
end_mutex_group
begin_mutex_group
bw
2
1 129
47 0
end_mutex_group
begin_mutex_group
bw
2
1 129
49 0
end_mutex_group
begin_mutex_group
bw
2
1 129
51 0
end_mutex_group
begin_mutex_group
bw
2
1 129
53 0
end_mutex_group
begin_mutex_group
bw
2
1 129
55 0
end_mutex_group
begin_mutex_group
bw
2
1 129
57 0
end_mutex_group
begin_mutex_group
bw
2
1 129
59 0
end_mutex_group
begin_mutex_group
bw
2
1 129
61 0
end_mutex_group
begin_mutex_group
bw
2
1 129
63 0
end_mutex_group
begin_mutex_group
bw
2
1 129
65 0
end_mutex_group
begin_mutex_group
bw
2
1 129
67 0
end_mutex_group
begin_mutex_group
bw
2
1 129
69 0
end_mutex_group
begin_mutex_group
bw
2
1 129
71 0
end_mutex_group
begin_mutex_group
bw
2
1 129
73 0
end_mutex_group
begin_mutex_group
bw
2
1 129
75 0
end_mutex_group
begin_mutex_group
bw
2
1 129
77 0
end_mutex_group
begin_mutex_group
bw
2
1 129
79 0
end_mutex_group
begin_mutex_group
bw
2
1 129
81 0
end_mutex_group
begin_mutex_group
bw
2
1 129
83 0
end_mutex_group
begin_mutex_group
bw
2
1 129
85 0
end_mutex_group
begin_mutex_group
bw
2
1 129
87 0
end_mutex_group
begin_mutex_group
bw
2
1 129
89 0
end_mutex_group
begin_mutex_group
bw
2
1 129
91 0
end_mutex_group
begin_mutex_group
bw
2
1 129
93 0
end_mutex_group
begin_mutex_group
bw
2
1 129
95 0
end_mutex_group
begin_mutex_group
bw
2
1 129
97 0
end_mutex_group
begin_mutex_group
bw
2
1 129
99 0
end_mutex_group
begin_mutex_group
bw
2
1 129
101 0
end_mutex_group
begin_mutex_group
bw
2
1 129
103 0
end_mutex_group
begin_mutex_group
bw
2
1 129
105 0
end_mutex_group
begin_mutex_group
bw
2
1 129
107 0
end_mutex_group
begin_mutex_group
bw
2
1 129
109 0
end_mutex_group
begin_mutex_group
bw
2
1 129
111 0
end_mutex_group
begin_mutex_group
bw
2
1 129
113 0
end_mutex_group
begin_mutex_group
bw
2
1 129
115 0
end_mutex_group
begin_mutex_group
bw
2
1 129
117 0
end_mutex_group
begin_mutex_group
bw
2
1 129
119 0
end_mutex_group
begin_mutex_group
bw
2
1 129
121 0
end_mutex_group
begin_mutex_group
bw
2
1 129
123 0
end_mutex_group
begin_mutex_group
bw
2
1 129
125 0
end_mutex_group
begin_mutex_group
bw
2
1 129
127 0
end_mutex_group
begin_mutex_group
bw
2
1 129
129 0
end_mutex_group
begin_mutex_group
bw
2
1 129
131 0
end_mutex_group
begin_mutex_group
bw
2
1 129
133 0
end_mutex_group
begin_mutex_group
bw
2
1 129
135 0
end_mutex_group
begin_mutex_group
bw
2
1 129
137 0
end_mutex_group
begin_mutex_group
bw
2
1 129
139 0
end_mutex_group
begin_mutex_group
bw
2
1 129
141 0
end_mutex_group
begin_mutex_group
bw
2
1 129
143 0
end_mutex_group
begin_mutex_group
bw
2
1 129
145 0
end_mutex_group
begin_mutex_group
bw
2
1 129
147 0
end_mutex_group
begin_mutex_group
bw
2
1 129
149 0
end_mutex_group
begin_mutex_group
bw
2
1 129
151 0
end_mutex_group
begin_mutex_group
bw
2
1 129
153 0
end_mutex_group
begin_mutex_group
bw
2
1 129
155 0
end_mutex_group
begin_mutex_group
bw
2
1 129
157 0
end_mutex_group
begin_mutex_group
bw
2
1 129
159 0
end_mutex_group
begin_mutex_group
bw
2
1 129
161 0
end_mutex_group
begin_mutex_group
bw
2
1 129
163 0
end_mutex_group
begin_mutex_group
bw
2
1 129
165 0
end_mutex_group
begin_mutex_group
bw
2
1 129
167 0
end_mutex_group
begin_mutex_group
bw
2
1 129
169 0
end_mutex_group
begin_mutex_group
bw
2
1 129
171 0
end_mutex_group
begin_mutex_group
bw
2
1 129
173 0
end_mutex_group
begin_mutex_group
bw
2
1 129
175 0
end_mutex_group
begin_mutex_group
bw
2
1 129
177 0
end_mutex_group
begin_mutex_group
bw
2
1 129
179 0
end_mutex_group
begin_mutex_group
bw
2
1 129
181 0
end_mutex_group
begin_mutex_group
bw
2
1 129
183 0
end_mutex_group
begin_mutex_group
bw
2
1 129
185 0
end_mutex_group
begin_mutex_group
bw
2
1 129
187 0
end_mutex_group
begin_mutex_group
bw
2
1 129
189 0
end_mutex_group
begin_mutex_group
bw
2
1 129
191 0
end_mutex_group
begin_mutex_group
bw
2
1 129
193 0
end_mutex_group
begin_mutex_group
bw
2
1 129
195 0
end_mutex_group
begin_mutex_group
bw
2
1 129
197 0
end_mutex_group
begin_mutex_group
bw
2
1 129
199 0
end_mutex_group
begin_mutex_group
bw
2
1 129
201 0
end_mutex_group
begin_mutex_group
bw
2
1 129
203 0
end_mutex_group
begin_mutex_group
bw
2
1 129
205 0
end_mutex_group
begin_mutex_group
bw
2
1 129
207 0
end_mutex_group
begin_mutex_group
bw
2
1 129
209 0
end_mutex_group
begin_mutex_group
bw
2
1 129
211 0
end_mutex_group
begin_mutex_group
bw
2
1 129
213 0
end_mutex_group
begin_mutex_group
bw
2
1 129
215 0
end_mutex_group
begin_mutex_group
bw
2
1 129
217 0
end_mutex_group
begin_mutex_group
bw
2
1 129
219 0
end_mutex_group
begin_mutex_group
bw
2
1 129
221 0
end_mutex_group
begin_mutex_group
bw
2
1 129
223 0
end_mutex_group
begin_mutex_group
bw
2
1 129
225 0
end_mutex_group
begin_mutex_group
bw
2
1 129
227 0
end_mutex_group
begin_mutex_group
bw
2
1 129
229 0
end_mutex_group
begin_mutex_group
bw
2
1 129
231 0
end_mutex_group
begin_mutex_group
bw
2
1 129
233 0
end_mutex_group
begin_mutex_group
bw
2
1 129
235 0
end_mutex_group
begin_mutex_group
bw
2
1 129
237 0
end_mutex_group
begin_mutex_group
bw
2
1 129
239 0
end_mutex_group
begin_mutex_group
bw
2
1 129
241 0
end_mutex_group
begin_mutex_group
bw
2
1 129
243 0
end_mutex_group
begin_mutex_group
bw
2
1 129
245 0
end_mutex_group
begin_mutex_group
bw
2
1 129
247 0
end_mutex_group
begin_mutex_group
bw
2
1 129
249 0
end_mutex_group
begin_mutex_group
bw
2
1 129
251 0
end_mutex_group
begin_mutex_group
bw
2
1 129
253 0
end_mutex_group
begin_mutex_group
bw
2
1 129
255 0
end_mutex_group
begin_mutex_group
bw
2
1 129
257 0
end_mutex_group
begin_mutex_group
bw
2
1 129
259 0
end_mutex_group
begin_mutex_group
bw
2
1 130
3 0
end_mutex_group
begin_mutex_group
bw
2
1 130
5 0
end_mutex_group
begin_mutex_group
bw
2
1 130
7 0
end_mutex_group
begin_mutex_group
bw
2
1 130
9 0
end_mutex_group
begin_mutex_group
bw
2
1 130
11 0
end_mutex_group
begin_mutex_group
bw
2
1 130
13 0
end_mutex_group
begin_mutex_group
bw
2
1 130
15 0
end_mutex_group
begin_mutex_group
bw
2
1 130
17 0
end_mutex_group
begin_mutex_group
bw
2
1 130
19 0
end_mutex_group
begin_mutex_group
bw
2
1 130
21 0
end_mutex_group
begin_mutex_group
bw
2
1 130
23 0
end_mutex_group
begin_mutex_group
bw
2
1 130
25 0
end_mutex_group
begin_mutex_group
bw
2
1 130
27 0
end_mutex_group
begin_mutex_group
bw
2
1 130
29 0
end_mutex_group
begin_mutex_group
bw
2
1 130
31 0
end_mutex_group
begin_mutex_group
bw
2
1 130
33 0
end_mutex_group
begin_mutex_group
bw
2
1 130
35 0
end_mutex_group
begin_mutex_group
bw
2
1 130
37 0
end_mutex_group
begin_mutex_group
bw
2
1 130
39 0
end_mutex_group
begin_mutex_group
bw
2
1 130
41 0
end_mutex_group
begin_mutex_group
bw
2
1 130
43 0
end_mutex_group
begin_mutex_group
bw
2
1 130
45 0
end_mutex_group
begin_mutex_group
bw
2
1 130
47 0
end_mutex_group
begin_mutex_group
bw
2
1 130
49 0
end_mutex_group
begin_mutex_group
bw
2
1 130
51 0
end_mutex_group
begin_mutex_group
bw
2
1 130
53 0
end_mutex_group
begin_mutex_group
bw
2
1 130
55 0
end_mutex_group
begin_mutex_group
bw
2
1 130
57 0
end_mutex_group
begin_mutex_group
bw
2
1 130
59 0
end_mutex_group
begin_mutex_group
bw
2
1 130
61 0
end_mutex_group
begin_mutex_group
bw
2
1 130
63 0
end_mutex_group
begin_mutex_group
bw
2
1 130
65 0
end_mutex_group
begin_mutex_group
bw
2
1 130
67 0
end_mutex_group
begin_mutex_group
bw
2
1 130
69 0
end_mutex_group
begin_mutex_group
bw
2
1 130
71 0
end_mutex_group
begin_mutex_group
bw
2
1 130
73 0
end_mutex_group
begin_mutex_group
bw
2
1 130
75 0
end_mutex_group
begin_mutex_group
bw
2
1 130
77 0
end_mutex_group
begin_mutex_group
bw
2
1 130
79 0
end_mutex_group
begin_mutex_group
bw
2
1 130
81 0
end_mutex_group
begin_mutex_group
bw
2
1 130
83 0
end_mutex_group
begin_mutex_group
bw
2
1 130
85 0
end_mutex_group
begin_mutex_group
bw
2
1 130
87 0
end_mutex_group
begin_mutex_group
bw
2
1 130
89 0
end_mutex_group
begin_mutex_group
bw
2
1 130
91 0
end_mutex_group
begin_mutex_group
bw
2
1 130
93 0
end_mutex_group
begin_mutex_group
bw
2
1 130
95 0
end_mutex_group
begin_mutex_group
bw
2
1 130
97 0
end_mutex_group
begin_mutex_group
bw
2
1 130
99 0
end_mutex_group
begin_mutex_group
bw
2
1 130
101 0
end_mutex_group
begin_mutex_group
bw
2
1 130
103 0
end_mutex_group
begin_mutex_group
bw
2
1 130
105 0
end_mutex_group
begin_mutex_group
bw
2
1 130
107 0
end_mutex_group
begin_mutex_group
bw
2
1 130
109 0
end_mutex_group
begin_mutex_group
bw
2
1 130
111 0
end_mutex_group
begin_mutex_group
bw
2
1 130
113 0
end_mutex_group
begin_mutex_group
bw
2
1 130
115 0
end_mutex_group
begin_mutex_group
bw
2
1 130
117 0
end_mutex_group
begin_mutex_group
bw
2
1 130
119 0
end_mutex_group
begin_mutex_group
bw
2
1 130
121 0
end_mutex_group
begin_mutex_group
bw
2
1 130
123 0
end_mutex_group
begin_mutex_group
bw
2
1 130
125 0
end_mutex_group
begin_mutex_group
bw
2
1 130
127 0
end_mutex_group
begin_mutex_group
bw
2
1 130
129 0
end_mutex_group
begin_mutex_group
bw
2
1 130
131 0
end_mutex_group
begin_mutex_group
bw
2
1 130
133 0
end_mutex_group
begin_mutex_group
bw
2
1 130
135 0
end_mutex_group
begin_mutex_group
bw
2
1 130
137 0
end_mutex_group
begin_mutex_group
bw
2
1 130
139 0
end_mutex_group
begin_mutex_group
bw
2
1 130
141 0
end_mutex_group
begin_mutex_group
bw
2
1 130
143 0
end_mutex_group
begin_mutex_group
bw
2
1 130
145 0
end_mutex_group
begin_mutex_group
bw
2
1 130
147 0
end_mutex_group
begin_mutex_group
bw
2
1 130
149 0
end_mutex_group
begin_mutex_group
bw
2
1 130
151 0
end_mutex_group
begin_mutex_group
bw
2
1 130
153 0
end_mutex_group
begin_mutex_group
bw
2
1 130
155 0
end_mutex_group
begin_mutex_group
bw
2
1 130
157 0
end_mutex_group
begin_mutex_group
bw
2
1 130
159 0
end_mutex_group
begin_mutex_group
bw
2
1 130
161 0
end_mutex_group
begin_mutex_group
bw
2
1 130
163 0
end_mutex_group
begin_mutex_group
bw
2
1 130
165 0
end_mutex_group
begin_mutex_group
bw
2
1 130
167 0
end_mutex_group
begin_mutex_group
bw
2
1 130
169 0
end_mutex_group
begin_mutex_group
bw
2
1 130
171 0
end_mutex_group
begin_mutex_group
bw
2
1 130
173 0
end_mutex_group
begin_mutex_group
bw
2
1 130
175 0
end_mutex_group
begin_mutex_group
bw
2
1 130
177 0
end_mutex_group
begin_mutex_group
bw
2
1 130
179 0
end_mutex_group
begin_mutex_group
bw
2
1 130
181 0
end_mutex_group
begin_mutex_group
bw
2
1 130
183 0
end_mutex_group
begin_mutex_group
bw
2
1 130
185 0
end_mutex_group
begin_mutex_group
bw
2
1 130
187 0
end_mutex_group
begin_mutex_group
bw
2
1 130
189 0
end_mutex_group
begin_mutex_group
bw
2
1 130
191 0
end_mutex_group
begin_mutex_group
bw
2
1 130
193 0
end_mutex_group
begin_mutex_group
bw
2
1 130
195 0
end_mutex_group
begin_mutex_group
bw
2
1 130
197 0
end_mutex_group
begin_mutex_group
bw
2
1 130
199 0
end_mutex_group
begin_mutex_group
bw
2
1 130
201 0
end_mutex_group
begin_mutex_group
bw
2
1 130
203 0
end_mutex_group
begin_mutex_group
bw
2
1 130
205 0
end_mutex_group
begin_mutex_group
bw
2
1 130
207 0
end_mutex_group
begin_mutex_group
bw
2
1 130
209 0
end_mutex_group
begin_mutex_group
bw
2
1 130
211 0
end_mutex_group
begin_mutex_group
bw
2
1 130
213 0
end_mutex_group
begin_mutex_group
bw
2
1 130
215 0
end_mutex_group
begin_mutex_group
bw
2
1 130
217 0
end_mutex_group
begin_mutex_group
bw
2
1 130
219 0
end_mutex_group
begin_mutex_group
bw
2
1 130
221 0
end_mutex_group
begin_mutex_group
bw
2
1 130
223 0
end_mutex_group
begin_mutex_group
bw
2
1 130
225 0
end_mutex_group
begin_mutex_group
bw
2
1 130
227 0
end_mutex_group
begin_mutex_group
bw
2
1 130
229 0
end_mutex_group
begin_mutex_group
bw
2
1 130
231 0
end_mutex_group
begin_mutex_group
bw
2
1 130
233 0
end_mutex_group
begin_mutex_group
bw
2
1 130
235 0
end_mutex_group
begin_mutex_group
bw
2
1 130
237 0
end_mutex_group
begin_mutex_group
bw
2
1 130
239 0
end_mutex_group
begin_mutex_group
bw
2
1 130
241 0
end_mutex_group
begin_mutex_group
bw
2
1 130
243 0
end_mutex_group
begin_mutex_group
bw
2
1 130
245 0
end_mutex_group
begin_mutex_group
bw
2
1 130
247 0
end_mutex_group
begin_mutex_group
bw
2
1 130
249 0
end_mutex_group
begin_mutex_group
bw
2
1 130
251 0
end_mutex_group
begin_mutex_group
bw
2
1 130
253 0
end_mutex_group
begin_mutex_group
bw
2
1 130
255 0
end_mutex_group
begin_mutex_group
bw
2
1 130
257 0
end_mutex_group
begin_mutex_group
bw
2
1 130
259 0
end_mutex_group
begin_state
1
2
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
130
1 0
3 0
5 0
7 0
9 0
11 0
13 0
15 0
17 0
19 0
21 0
23 0
25 0
27 0
29 0
31 0
33 0
35 0
37 0
39 0
41 0
43 0
45 0
47 0
49 0
51 0
53 0
55 0
57 0
59 0
61 0
63 0
65 0
67 0
69 0
71 0
73 0
75 0
77 0
79 0
81 0
83 0
85 0
87 0
89 0
91 0
93 0
95 0
97 0
99 0
101 0
103 0
105 0
107 0
109 0
111 0
113 0
115 0
117 0
119 0
121 0
123 0
125 0
127 0
129 0
131 0
133 0
135 0
137 0
139 0
141 0
143 0
145 0
147 0
149 0
151 0
153 0
155 0
157 0
159 0
161 0
163 0
165 0
167 0
169 0
171 0
173 0
175 0
177 0
179 0
181 0
183 0
185 0
187 0
189 0
191 0
193 0
195 0
197 0
199 0
201 0
203 0
205 0
207 0
209 0
211 0
213 0
215 0
217 0
219 0
221 0
223 0
225 0
227 0
229 0
231 0
233 0
235 0
237 0
239 0
241 0
243 0
245 0
247 0
249 0
251 0
253 0
255 0
257 0
259 0
end_goal
1808
begin_operator
collect p10
2
0 0
2 0
1
0 3 -1 0
0
end_operator
begin_operator
collect p11
2
0 0
4 0
1
0 5 -1 0
0
end_operator
begin_operator
collect p12
2
0 0
6 0
1
0 7 -1 0
0
end_operator
begin_operator
collect p123
2
0 0
8 0
1
0 9 -1 0
0
end_operator
begin_operator
collect p124
2
0 0
10 0
1
0 11 -1 0
0
end_operator
begin_operator
collect p13
2
0 0
12 0
1
0 13 -1 0
0
end_operator
begin_operator
collect p14
2
0 0
14 0
1
0 15 -1 0
0
end_operator
begin_operator
collect p148
2
0 0
16 0
1
0 17 -1 0
0
end_operator
begin_operator
collect p149
2
0 0
18 0
1
0 19 -1 0
0
end_operator
begin_operator
collect p15
2
0 0
20 0
1
0 21 -1 0
0
end_operator
begin_operator
collect p150
2
0 0
22 0
1
0 23 -1 0
0
end_operator
begin_operator
collect p16
2
0 0
24 0
1
0 25 -1 0
0
end_operator
begin_operator
collect p17
2
0 0
26 0
1
0 27 -1 0
0
end_operator
begin_operator
collect p173
2
0 0
28 0
1
0 29 -1 0
0
end_operator
begin_operator
collect p174
2
0 0
30 0
1
0 31 -1 0
0
end_operator
begin_operator
collect p175
2
0 0
32 0
1
0 33 -1 0
0
end_operator
begin_operator
collect p18
2
0 0
34 0
1
0 35 -1 0
0
end_operator
begin_operator
collect p19
2
0 0
36 0
1
0 37 -1 0
0
end_operator
begin_operator
collect p198
2
0 0
38 0
1
0 39 -1 0
0
end_operator
begin_operator
collect p199
2
0 0
40 0
1
0 41 -1 0
0
end_operator
begin_operator
collect p20
2
0 0
42 0
1
0 43 -1 0
0
end_operator
begin_operator
collect p200
2
0 0
44 0
1
0 45 -1 0
0
end_operator
begin_operator
collect p21
2
0 0
46 0
1
0 47 -1 0
0
end_operator
begin_operator
collect p22
2
0 0
48 0
1
0 49 -1 0
0
end_operator
begin_operator
collect p223
2
0 0
50 0
1
0 51 -1 0
0
end_operator
begin_operator
collect p224
2
0 0
52 0
1
0 53 -1 0
0
end_operator
begin_operator
collect p225
2
0 0
54 0
1
0 55 -1 0
0
end_operator
begin_operator
collect p23
2
0 0
56 0
1
0 57 -1 0
0
end_operator
begin_operator
collect p24
2
0 0
58 0
1
0 59 -1 0
0
end_operator
begin_operator
collect p248
2
0 0
60 0
1
0 61 -1 0
0
end_operator
begin_operator
collect p249
2
0 0
62 0
1
0 63 -1 0
0
end_operator
begin_operator
collect p250
2
0 0
64 0
1
0 65 -1 0
0
end_operator
begin_operator
collect p251
2
0 0
66 0
1
0 67 -1 0
0
end_operator
begin_operator
collect p273
2
0 0
68 0
1
0 69 -1 0
0
end_operator
begin_operator
collect p274
2
0 0
70 0
1
0 71 -1 0
0
end_operator
begin_operator
collect p275
2
0 0
72 0
1
0 73 -1 0
0
end_operator
begin_operator
collect p276
2
0 0
74 0
1
0 75 -1 0
0
end_operator
begin_operator
collect p298
2
0 0
76 0
1
0 77 -1 0
0
end_operator
begin_operator
collect p299
2
0 0
78 0
1
0 79 -1 0
0
end_operator
begin_operator
collect p3
2
0 0
80 0
1
0 81 -1 0
0
end_operator
begin_operator
collect p300
2
0 0
82 0
1
0 83 -1 0
0
end_operator
begin_operator
collect p301
2
0 0
84 0
1
0 85 -1 0
0
end_operator
begin_operator
collect p32
2
0 0
86 0
1
0 87 -1 0
0
end_operator
begin_operator
collect p323
2
0 0
88 0
1
0 89 -1 0
0
end_operator
begin_operator
collect p324
2
0 0
90 0
1
0 91 -1 0
0
end_operator
begin_operator
collect p325
2
0 0
92 0
1
0 93 -1 0
0
end_operator
begin_operator
collect p326
2
0 0
94 0
1
0 95 -1 0
0
end_operator
begin_operator
collect p33
2
0 0
96 0
1
0 97 -1 0
0
end_operator
begin_operator
collect p34
2
0 0
98 0
1
0 99 -1 0
0
end_operator
begin_operator
collect p348
2
0 0
100 0
1
0 101 -1 0
0
end_operator
begin_operator
collect p349
2
0 0
102 0
1
0 103 -1 0
0
end_operator
begin_operator
collect p35
2
0 0
104 0
1
0 105 -1 0
0
end_operator
begin_operator
collect p350
2
0 0
106 0
1
0 107 -1 0
0
end_operator
begin_operator
collect p351
2
0 0
108 0
1
0 109 -1 0
0
end_operator
begin_operator
collect p352
2
0 0
110 0
1
0 111 -1 0
0
end_operator
begin_operator
collect p36
2
0 0
112 0
1
0 113 -1 0
0
end_operator
begin_operator
collect p37
2
0 0
114 0
1
0 115 -1 0
0
end_operator
begin_operator
collect p372
2
0 0
116 0
1
0 117 -1 0
0
end_operator
begin_operator
collect p373
2
0 0
118 0
1
0 119 -1 0
0
end_operator
begin_operator
collect p374
2
0 0
120 0
1
0 121 -1 0
0
end_operator
begin_operator
collect p375
2
0 0
122 0
1
0 123 -1 0
0
end_operator
begin_operator
collect p376
2
0 0
124 0
1
0 125 -1 0
0
end_operator
begin_operator
collect p377
2
0 0
126 0
1
0 127 -1 0
0
end_operator
begin_operator
collect p378
2
0 0
128 0
1
0 129 -1 0
0
end_operator
begin_operator
collect p379
2
0 0
130 0
1
0 131 -1 0
0
end_operator
begin_operator
collect p38
2
0 0
132 0
1
0 133 -1 0
0
end_operator
begin_operator
collect p380
2
0 0
134 0
1
0 135 -1 0
0
end_operator
begin_operator
collect p381
2
0 0
136 0
1
0 137 -1 0
0
end_operator
begin_operator
collect p382
2
0 0
138 0
1
0 139 -1 0
0
end_operator
begin_operator
collect p39
2
0 0
140 0
1
0 141 -1 0
0
end_operator
begin_operator
collect p392
2
0 0
142 0
1
0 143 -1 0
0
end_operator
begin_operator
collect p393
2
0 0
144 0
1
0 145 -1 0
0
end_operator
begin_operator
collect p394
2
0 0
146 0
1
0 147 -1 0
0
end_operator
begin_operator
collect p395
2
0 0
148 0
1
0 149 -1 0
0
end_operator
begin_operator
collect p396
2
0 0
150 0
1
0 151 -1 0
0
end_operator
begin_operator
collect p397
2
0 0
152 0
1
0 153 -1 0
0
end_operator
begin_operator
collect p398
2
0 0
154 0
1
0 155 -1 0
0
end_operator
begin_operator
collect p399
2
0 0
156 0
1
0 157 -1 0
0
end_operator
begin_operator
collect p40
2
0 0
158 0
1
0 159 -1 0
0
end_operator
begin_operator
collect p400
2
0 0
160 0
1
0 161 -1 0
0
end_operator
begin_operator
collect p401
2
0 0
162 0
1
0 163 -1 0
0
end_operator
begin_operator
collect p402
2
0 0
164 0
1
0 165 -1 0
0
end_operator
begin_operator
collect p403
2
0 0
166 0
1
0 167 -1 0
0
end_operator
begin_operator
collect p404
2
0 0
168 0
1
0 169 -1 0
0
end_operator
begin_operator
collect p405
2
0 0
170 0
1
0 171 -1 0
0
end_operator
begin_operator
collect p406
2
0 0
172 0
1
0 173 -1 0
0
end_operator
begin_operator
collect p407
2
0 0
174 0
1
0 175 -1 0
0
end_operator
begin_operator
collect p408
2
0 0
176 0
1
0 177 -1 0
0
end_operator
begin_operator
collect p409
2
0 0
178 0
1
0 179 -1 0
0
end_operator
begin_operator
collect p410
2
0 0
180 0
1
0 181 -1 0
0
end_operator
begin_operator
collect p411
2
0 0
182 0
1
0 183 -1 0
0
end_operator
begin_operator
collect p412
2
0 0
184 0
1
0 185 -1 0
0
end_operator
begin_operator
collect p413
2
0 0
186 0
1
0 187 -1 0
0
end_operator
begin_operator
collect p414
2
0 0
188 0
1
0 189 -1 0
0
end_operator
begin_operator
collect p415
2
0 0
190 0
1
0 191 -1 0
0
end_operator
begin_operator
collect p416
2
0 0
192 0
1
0 193 -1 0
0
end_operator
begin_operator
collect p417
2
0 0
194 0
1
0 195 -1 0
0
end_operator
begin_operator
collect p418
2
0 0
196 0
1
0 197 -1 0
0
end_operator
begin_operator
collect p419
2
0 0
198 0
1
0 199 -1 0
0
end_operator
begin_operator
collect p42
2
0 0
200 0
1
0 201 -1 0
0
end_operator
begin_operator
collect p420
2
0 0
202 0
1
0 203 -1 0
0
end_operator
begin_operator
collect p421
2
0 0
204 0
1
0 205 -1 0
0
end_operator
begin_operator
collect p422
2
0 0
206 0
1
0 207 -1 0
0
end_operator
begin_operator
collect p423
2
0 0
208 0
1
0 209 -1 0
0
end_operator
begin_operator
collect p424
2
0 0
210 0
1
0 211 -1 0
0
end_operator
begin_operator
collect p43
2
0 0
212 0
1
0 213 -1 0
0
end_operator
begin_operator
collect p44
2
0 0
214 0
1
0 215 -1 0
0
end_operator
begin_operator
collect p45
2
0 0
216 0
1
0 217 -1 0
0
end_operator
begin_operator
collect p46
2
0 0
218 0
1
0 219 -1 0
0
end_operator
begin_operator
collect p47
2
0 0
220 0
1
0 221 -1 0
0
end_operator
begin_operator
collect p48
2
0 0
222 0
1
0 223 -1 0
0
end_operator
begin_operator
collect p49
2
0 0
224 0
1
0 225 -1 0
0
end_operator
begin_operator
collect p54
2
0 0
226 0
1
0 227 -1 0
0
end_operator
begin_operator
collect p56
2
0 0
228 0
1
0 229 -1 0
0
end_operator
begin_operator
collect p57
2
0 0
230 0
1
0 231 -1 0
0
end_operator
begin_operator
collect p58
2
0 0
232 0
1
0 233 -1 0
0
end_operator
begin_operator
collect p59
2
0 0
234 0
1
0 235 -1 0
0
end_operator
begin_operator
collect p7
2
0 0
236 0
1
0 237 -1 0
0
end_operator
begin_operator
collect p72
2
0 0
238 0
1
0 239 -1 0
0
end_operator
begin_operator
collect p73
2
0 0
240 0
1
0 241 -1 0
0
end_operator
begin_operator
collect p74
2
0 0
242 0
1
0 243 -1 0
0
end_operator
begin_operator
collect p79
2
0 0
244 0
1
0 245 -1 0
0
end_operator
begin_operator
collect p8
2
0 0
246 0
1
0 247 -1 0
0
end_operator
begin_operator
collect p81
2
0 0
248 0
1
0 249 -1 0
0
end_operator
begin_operator
collect p82
2
0 0
250 0
1
0 251 -1 0
0
end_operator
begin_operator
collect p83
2
0 0
252 0
1
0 253 -1 0
0
end_operator
begin_operator
collect p9
2
0 0
254 0
1
0 255 -1 0
0
end_operator
begin_operator
collect p98
2
0 0
256 0
1
0 257 -1 0
0
end_operator
begin_operator
collect p99
2
0 0
258 0
1
0 259 -1 0
0
end_operator
begin_operator
end 
0
1
0 0 1 0
0
end_operator
begin_operator
forgo p10
1
0 0
1
0 3 -1 0
408
end_operator
begin_operator
forgo p11
1
0 0
1
0 5 -1 0
387
end_operator
begin_operator
forgo p12
1
0 0
1
0 7 -1 0
376
end_operator
begin_operator
forgo p123
1
0 0
1
0 9 -1 0
290
end_operator
begin_operator
forgo p124
1
0 0
1
0 11 -1 0
382
end_operator
begin_operator
forgo p13
1
0 0
1
0 13 -1 0
370
end_operator
begin_operator
forgo p14
1
0 0
1
0 15 -1 0
367
end_operator
begin_operator
forgo p148
1
0 0
1
0 17 -1 0
281
end_operator
begin_operator
forgo p149
1
0 0
1
0 19 -1 0
374
end_operator
begin_operator
forgo p15
1
0 0
1
0 21 -1 0
366
end_operator
begin_operator
forgo p150
1
0 0
1
0 23 -1 0
304
end_operator
begin_operator
forgo p16
1
0 0
1
0 25 -1 0
366
end_operator
begin_operator
forgo p17
1
0 0
1
0 27 -1 0
367
end_operator
begin_operator
forgo p173
1
0 0
1
0 29 -1 0
276
end_operator
begin_operator
forgo p174
1
0 0
1
0 31 -1 0
369
end_operator
begin_operator
forgo p175
1
0 0
1
0 33 -1 0
337
end_operator
begin_operator
forgo p18
1
0 0
1
0 35 -1 0
369
end_operator
begin_operator
forgo p19
1
0 0
1
0 37 -1 0
374
end_operator
begin_operator
forgo p198
1
0 0
1
0 39 -1 0
274
end_operator
begin_operator
forgo p199
1
0 0
1
0 41 -1 0
367
end_operator
begin_operator
forgo p20
1
0 0
1
0 43 -1 0
382
end_operator
begin_operator
forgo p200
1
0 0
1
0 45 -1 0
353
end_operator
begin_operator
forgo p21
1
0 0
1
0 47 -1 0
397
end_operator
begin_operator
forgo p22
1
0 0
1
0 49 -1 0
424
end_operator
begin_operator
forgo p223
1
0 0
1
0 51 -1 0
273
end_operator
begin_operator
forgo p224
1
0 0
1
0 53 -1 0
367
end_operator
begin_operator
forgo p225
1
0 0
1
0 55 -1 0
360
end_operator
begin_operator
forgo p23
1
0 0
1
0 57 -1 0
466
end_operator
begin_operator
forgo p24
1
0 0
1
0 59 -1 0
518
end_operator
begin_operator
forgo p248
1
0 0
1
0 61 -1 0
274
end_operator
begin_operator
forgo p249
1
0 0
1
0 63 -1 0
367
end_operator
begin_operator
forgo p250
1
0 0
1
0 65 -1 0
366
end_operator
begin_operator
forgo p251
1
0 0
1
0 67 -1 0
272
end_operator
begin_operator
forgo p273
1
0 0
1
0 69 -1 0
276
end_operator
begin_operator
forgo p274
1
0 0
1
0 71 -1 0
369
end_operator
begin_operator
forgo p275
1
0 0
1
0 73 -1 0
372
end_operator
begin_operator
forgo p276
1
0 0
1
0 75 -1 0
279
end_operator
begin_operator
forgo p298
1
0 0
1
0 77 -1 0
281
end_operator
begin_operator
forgo p299
1
0 0
1
0 79 -1 0
374
end_operator
begin_operator
forgo p3
1
0 0
1
0 81 -1 0
318
end_operator
begin_operator
forgo p300
1
0 0
1
0 83 -1 0
381
end_operator
begin_operator
forgo p301
1
0 0
1
0 85 -1 0
289
end_operator
begin_operator
forgo p32
1
0 0
1
0 87 -1 0
493
end_operator
begin_operator
forgo p323
1
0 0
1
0 89 -1 0
290
end_operator
begin_operator
forgo p324
1
0 0
1
0 91 -1 0
382
end_operator
begin_operator
forgo p325
1
0 0
1
0 93 -1 0
397
end_operator
begin_operator
forgo p326
1
0 0
1
0 95 -1 0
308
end_operator
begin_operator
forgo p33
1
0 0
1
0 97 -1 0
448
end_operator
begin_operator
forgo p34
1
0 0
1
0 99 -1 0
364
end_operator
begin_operator
forgo p348
1
0 0
1
0 101 -1 0
308
end_operator
begin_operator
forgo p349
1
0 0
1
0 103 -1 0
397
end_operator
begin_operator
forgo p35
1
0 0
1
0 105 -1 0
319
end_operator
begin_operator
forgo p350
1
0 0
1
0 107 -1 0
423
end_operator
begin_operator
forgo p351
1
0 0
1
0 109 -1 0
340
end_operator
begin_operator
forgo p352
1
0 0
1
0 111 -1 0
284
end_operator
begin_operator
forgo p36
1
0 0
1
0 113 -1 0
295
end_operator
begin_operator
forgo p37
1
0 0
1
0 115 -1 0
283
end_operator
begin_operator
forgo p372
1
0 0
1
0 117 -1 0
284
end_operator
begin_operator
forgo p373
1
0 0
1
0 119 -1 0
341
end_operator
begin_operator
forgo p374
1
0 0
1
0 121 -1 0
424
end_operator
begin_operator
forgo p375
1
0 0
1
0 123 -1 0
465
end_operator
begin_operator
forgo p376
1
0 0
1
0 125 -1 0
394
end_operator
begin_operator
forgo p377
1
0 0
1
0 127 -1 0
340
end_operator
begin_operator
forgo p378
1
0 0
1
0 129 -1 0
308
end_operator
begin_operator
forgo p379
1
0 0
1
0 131 -1 0
290
end_operator
begin_operator
forgo p38
1
0 0
1
0 133 -1 0
276
end_operator
begin_operator
forgo p380
1
0 0
1
0 135 -1 0
280
end_operator
begin_operator
forgo p381
1
0 0
1
0 137 -1 0
275
end_operator
begin_operator
forgo p382
1
0 0
1
0 139 -1 0
273
end_operator
begin_operator
forgo p39
1
0 0
1
0 141 -1 0
274
end_operator
begin_operator
forgo p392
1
0 0
1
0 143 -1 0
273
end_operator
begin_operator
forgo p393
1
0 0
1
0 145 -1 0
275
end_operator
begin_operator
forgo p394
1
0 0
1
0 147 -1 0
280
end_operator
begin_operator
forgo p395
1
0 0
1
0 149 -1 0
290
end_operator
begin_operator
forgo p396
1
0 0
1
0 151 -1 0
308
end_operator
begin_operator
forgo p397
1
0 0
1
0 153 -1 0
340
end_operator
begin_operator
forgo p398
1
0 0
1
0 155 -1 0
394
end_operator
begin_operator
forgo p399
1
0 0
1
0 157 -1 0
466
end_operator
begin_operator
forgo p40
1
0 0
1
0 159 -1 0
272
end_operator
begin_operator
forgo p400
1
0 0
1
0 161 -1 0
518
end_operator
begin_operator
forgo p401
1
0 0
1
0 163 -1 0
466
end_operator
begin_operator
forgo p402
1
0 0
1
0 165 -1 0
424
end_operator
begin_operator
forgo p403
1
0 0
1
0 167 -1 0
397
end_operator
begin_operator
forgo p404
1
0 0
1
0 169 -1 0
382
end_operator
begin_operator
forgo p405
1
0 0
1
0 171 -1 0
373
end_operator
begin_operator
forgo p406
1
0 0
1
0 173 -1 0
369
end_operator
begin_operator
forgo p407
1
0 0
1
0 175 -1 0
367
end_operator
begin_operator
forgo p408
1
0 0
1
0 177 -1 0
365
end_operator
begin_operator
forgo p409
1
0 0
1
0 179 -1 0
365
end_operator
begin_operator
forgo p410
1
0 0
1
0 181 -1 0
364
end_operator
begin_operator
forgo p411
1
0 0
1
0 183 -1 0
364
end_operator
begin_operator
forgo p412
1
0 0
1
0 185 -1 0
364
end_operator
begin_operator
forgo p413
1
0 0
1
0 187 -1 0
364
end_operator
begin_operator
forgo p414
1
0 0
1
0 189 -1 0
364
end_operator
begin_operator
forgo p415
1
0 0
1
0 191 -1 0
365
end_operator
begin_operator
forgo p416
1
0 0
1
0 193 -1 0
365
end_operator
begin_operator
forgo p417
1
0 0
1
0 195 -1 0
367
end_operator
begin_operator
forgo p418
1
0 0
1
0 197 -1 0
369
end_operator
begin_operator
forgo p419
1
0 0
1
0 199 -1 0
373
end_operator
begin_operator
forgo p42
1
0 0
1
0 201 -1 0
273
end_operator
begin_operator
forgo p420
1
0 0
1
0 203 -1 0
382
end_operator
begin_operator
forgo p421
1
0 0
1
0 205 -1 0
397
end_operator
begin_operator
forgo p422
1
0 0
1
0 207 -1 0
424
end_operator
begin_operator
forgo p423
1
0 0
1
0 209 -1 0
466
end_operator
begin_operator
forgo p424
1
0 0
1
0 211 -1 0
518
end_operator
begin_operator
forgo p43
1
0 0
1
0 213 -1 0
276
end_operator
begin_operator
forgo p44
1
0 0
1
0 215 -1 0
280
end_operator
begin_operator
forgo p45
1
0 0
1
0 217 -1 0
290
end_operator
begin_operator
forgo p46
1
0 0
1
0 219 -1 0
308
end_operator
begin_operator
forgo p47
1
0 0
1
0 221 -1 0
341
end_operator
begin_operator
forgo p48
1
0 0
1
0 223 -1 0
394
end_operator
begin_operator
forgo p49
1
0 0
1
0 225 -1 0
466
end_operator
begin_operator
forgo p54
1
0 0
1
0 227 -1 0
382
end_operator
begin_operator
forgo p56
1
0 0
1
0 229 -1 0
376
end_operator
begin_operator
forgo p57
1
0 0
1
0 231 -1 0
506
end_operator
begin_operator
forgo p58
1
0 0
1
0 233 -1 0
372
end_operator
begin_operator
forgo p59
1
0 0
1
0 235 -1 0
296
end_operator
begin_operator
forgo p7
1
0 0
1
0 237 -1 0
466
end_operator
begin_operator
forgo p72
1
0 0
1
0 239 -1 0
284
end_operator
begin_operator
forgo p73
1
0 0
1
0 241 -1 0
341
end_operator
begin_operator
forgo p74
1
0 0
1
0 243 -1 0
424
end_operator
begin_operator
forgo p79
1
0 0
1
0 245 -1 0
551
end_operator
begin_operator
forgo p8
1
0 0
1
0 247 -1 0
519
end_operator
begin_operator
forgo p81
1
0 0
1
0 249 -1 0
563
end_operator
begin_operator
forgo p82
1
0 0
1
0 251 -1 0
406
end_operator
begin_operator
forgo p83
1
0 0
1
0 253 -1 0
300
end_operator
begin_operator
forgo p9
1
0 0
1
0 255 -1 0
447
end_operator
begin_operator
forgo p98
1
0 0
1
0 257 -1 0
308
end_operator
begin_operator
forgo p99
1
0 0
1
0 259 -1 0
397
end_operator
begin_operator
goto p0 p10
1
0 1
1
0 1 0 1
210
end_operator
begin_operator
goto p0 p105
1
0 1
1
0 1 0 2
136
end_operator
begin_operator
goto p0 p11
1
0 1
1
0 1 0 3
230
end_operator
begin_operator
goto p0 p12
1
0 1
1
0 1 0 4
251
end_operator
begin_operator
goto p0 p123
1
0 1
1
0 1 0 5
496
end_operator
begin_operator
goto p0 p124
1
0 1
1
0 1 0 6
517
end_operator
begin_operator
goto p0 p13
1
0 1
1
0 1 0 7
272
end_operator
begin_operator
goto p0 p14
1
0 1
1
0 1 0 8
293
end_operator
begin_operator
goto p0 p148
1
0 1
1
0 1 0 9
499
end_operator
begin_operator
goto p0 p149
1
0 1
1
0 1 0 10
520
end_operator
begin_operator
goto p0 p15
1
0 1
1
0 1 0 11
314
end_operator
begin_operator
goto p0 p150
1
0 1
1
0 1 0 12
126
end_operator
begin_operator
goto p0 p16
1
0 1
1
0 1 0 13
335
end_operator
begin_operator
goto p0 p17
1
0 1
1
0 1 0 14
356
end_operator
begin_operator
goto p0 p173
1
0 1
1
0 1 0 15
502
end_operator
begin_operator
goto p0 p174
1
0 1
1
0 1 0 16
523
end_operator
begin_operator
goto p0 p175
1
0 1
1
0 1 0 17
147
end_operator
begin_operator
goto p0 p18
1
0 1
1
0 1 0 18
377
end_operator
begin_operator
goto p0 p19
1
0 1
1
0 1 0 19
398
end_operator
begin_operator
goto p0 p198
1
0 1
1
0 1 0 20
506
end_operator
begin_operator
goto p0 p199
1
0 1
1
0 1 0 21
527
end_operator
begin_operator
goto p0 p20
1
0 1
1
0 1 0 22
419
end_operator
begin_operator
goto p0 p200
1
0 1
1
0 1 0 23
168
end_operator
begin_operator
goto p0 p21
1
0 1
1
0 1 0 24
440
end_operator
begin_operator
goto p0 p22
1
0 1
1
0 1 0 25
461
end_operator
begin_operator
goto p0 p223
1
0 1
1
0 1 0 26
511
end_operator
begin_operator
goto p0 p224
1
0 1
1
0 1 0 27
530
end_operator
begin_operator
goto p0 p225
1
0 1
1
0 1 0 28
189
end_operator
begin_operator
goto p0 p23
1
0 1
1
0 1 0 29
482
end_operator
begin_operator
goto p0 p24
1
0 1
1
0 1 0 30
503
end_operator
begin_operator
goto p0 p248
1
0 1
1
0 1 0 31
519
end_operator
begin_operator
goto p0 p249
1
0 1
1
0 1 0 32
538
end_operator
begin_operator
goto p0 p250
1
0 1
1
0 1 0 33
210
end_operator
begin_operator
goto p0 p251
1
0 1
1
0 1 0 34
213
end_operator
begin_operator
goto p0 p273
1
0 1
1
0 1 0 35
527
end_operator
begin_operator
goto p0 p274
1
0 1
1
0 1 0 36
546
end_operator
begin_operator
goto p0 p275
1
0 1
1
0 1 0 37
230
end_operator
begin_operator
goto p0 p276
1
0 1
1
0 1 0 38
234
end_operator
begin_operator
goto p0 p298
1
0 1
1
0 1 0 39
535
end_operator
begin_operator
goto p0 p299
1
0 1
1
0 1 0 40
554
end_operator
begin_operator
goto p0 p3
1
0 1
1
0 1 0 41
63
end_operator
begin_operator
goto p0 p300
1
0 1
1
0 1 0 42
251
end_operator
begin_operator
goto p0 p301
1
0 1
1
0 1 0 43
255
end_operator
begin_operator
goto p0 p32
1
0 1
1
0 1 0 44
150
end_operator
begin_operator
goto p0 p323
1
0 1
1
0 1 0 45
545
end_operator
begin_operator
goto p0 p324
1
0 1
1
0 1 0 46
562
end_operator
begin_operator
goto p0 p325
1
0 1
1
0 1 0 47
272
end_operator
begin_operator
goto p0 p326
1
0 1
1
0 1 0 48
276
end_operator
begin_operator
goto p0 p33
1
0 1
1
0 1 0 49
171
end_operator
begin_operator
goto p0 p34
1
0 1
1
0 1 0 50
192
end_operator
begin_operator
goto p0 p348
1
0 1
1
0 1 0 51
557
end_operator
begin_operator
goto p0 p349
1
0 1
1
0 1 0 52
575
end_operator
begin_operator
goto p0 p35
1
0 1
1
0 1 0 53
213
end_operator
begin_operator
goto p0 p350
1
0 1
1
0 1 0 54
293
end_operator
begin_operator
goto p0 p351
1
0 1
1
0 1 0 55
297
end_operator
begin_operator
goto p0 p352
1
0 1
1
0 1 0 56
300
end_operator
begin_operator
goto p0 p36
1
0 1
1
0 1 0 57
234
end_operator
begin_operator
goto p0 p37
1
0 1
1
0 1 0 58
255
end_operator
begin_operator
goto p0 p372
1
0 1
1
0 1 0 59
553
end_operator
begin_operator
goto p0 p373
1
0 1
1
0 1 0 60
570
end_operator
begin_operator
goto p0 p374
1
0 1
1
0 1 0 61
587
end_operator
begin_operator
goto p0 p375
1
0 1
1
0 1 0 62
314
end_operator
begin_operator
goto p0 p376
1
0 1
1
0 1 0 63
318
end_operator
begin_operator
goto p0 p377
1
0 1
1
0 1 0 64
321
end_operator
begin_operator
goto p0 p378
1
0 1
1
0 1 0 65
325
end_operator
begin_operator
goto p0 p379
1
0 1
1
0 1 0 66
328
end_operator
begin_operator
goto p0 p38
1
0 1
1
0 1 0 67
276
end_operator
begin_operator
goto p0 p380
1
0 1
1
0 1 0 68
331
end_operator
begin_operator
goto p0 p381
1
0 1
1
0 1 0 69
339
end_operator
begin_operator
goto p0 p382
1
0 1
1
0 1 0 70
347
end_operator
begin_operator
goto p0 p39
1
0 1
1
0 1 0 71
297
end_operator
begin_operator
goto p0 p392
1
0 1
1
0 1 0 72
479
end_operator
begin_operator
goto p0 p393
1
0 1
1
0 1 0 73
496
end_operator
begin_operator
goto p0 p394
1
0 1
1
0 1 0 74
513
end_operator
begin_operator
goto p0 p395
1
0 1
1
0 1 0 75
531
end_operator
begin_operator
goto p0 p396
1
0 1
1
0 1 0 76
548
end_operator
begin_operator
goto p0 p397
1
0 1
1
0 1 0 77
565
end_operator
begin_operator
goto p0 p398
1
0 1
1
0 1 0 78
582
end_operator
begin_operator
goto p0 p399
1
0 1
1
0 1 0 79
599
end_operator
begin_operator
goto p0 p40
1
0 1
1
0 1 0 80
318
end_operator
begin_operator
goto p0 p400
1
0 1
1
0 1 0 81
335
end_operator
begin_operator
goto p0 p401
1
0 1
1
0 1 0 82
339
end_operator
begin_operator
goto p0 p402
1
0 1
1
0 1 0 83
342
end_operator
begin_operator
goto p0 p403
1
0 1
1
0 1 0 84
345
end_operator
begin_operator
goto p0 p404
1
0 1
1
0 1 0 85
349
end_operator
begin_operator
goto p0 p405
1
0 1
1
0 1 0 86
352
end_operator
begin_operator
goto p0 p406
1
0 1
1
0 1 0 87
359
end_operator
begin_operator
goto p0 p407
1
0 1
1
0 1 0 88
367
end_operator
begin_operator
goto p0 p408
1
0 1
1
0 1 0 89
375
end_operator
begin_operator
goto p0 p409
1
0 1
1
0 1 0 90
387
end_operator
begin_operator
goto p0 p410
1
0 1
1
0 1 0 91
400
end_operator
begin_operator
goto p0 p411
1
0 1
1
0 1 0 92
412
end_operator
begin_operator
goto p0 p412
1
0 1
1
0 1 0 93
424
end_operator
begin_operator
goto p0 p413
1
0 1
1
0 1 0 94
437
end_operator
begin_operator
goto p0 p414
1
0 1
1
0 1 0 95
449
end_operator
begin_operator
goto p0 p415
1
0 1
1
0 1 0 96
462
end_operator
begin_operator
goto p0 p416
1
0 1
1
0 1 0 97
474
end_operator
begin_operator
goto p0 p417
1
0 1
1
0 1 0 98
491
end_operator
begin_operator
goto p0 p418
1
0 1
1
0 1 0 99
509
end_operator
begin_operator
goto p0 p419
1
0 1
1
0 1 0 100
526
end_operator
begin_operator
goto p0 p42
1
0 1
1
0 1 0 101
360
end_operator
begin_operator
goto p0 p420
1
0 1
1
0 1 0 102
543
end_operator
begin_operator
goto p0 p421
1
0 1
1
0 1 0 103
560
end_operator
begin_operator
goto p0 p422
1
0 1
1
0 1 0 104
577
end_operator
begin_operator
goto p0 p423
1
0 1
1
0 1 0 105
595
end_operator
begin_operator
goto p0 p424
1
0 1
1
0 1 0 106
612
end_operator
begin_operator
goto p0 p43
1
0 1
1
0 1 0 107
381
end_operator
begin_operator
goto p0 p44
1
0 1
1
0 1 0 108
402
end_operator
begin_operator
goto p0 p45
1
0 1
1
0 1 0 109
422
end_operator
begin_operator
goto p0 p46
1
0 1
1
0 1 0 110
443
end_operator
begin_operator
goto p0 p47
1
0 1
1
0 1 0 111
464
end_operator
begin_operator
goto p0 p48
1
0 1
1
0 1 0 112
485
end_operator
begin_operator
goto p0 p49
1
0 1
1
0 1 0 113
506
end_operator
begin_operator
goto p0 p54
1
0 1
1
0 1 0 114
94
end_operator
begin_operator
goto p0 p56
1
0 1
1
0 1 0 115
133
end_operator
begin_operator
goto p0 p57
1
0 1
1
0 1 0 116
153
end_operator
begin_operator
goto p0 p58
1
0 1
1
0 1 0 117
174
end_operator
begin_operator
goto p0 p59
1
0 1
1
0 1 0 118
195
end_operator
begin_operator
goto p0 p7
1
0 1
1
0 1 0 119
147
end_operator
begin_operator
goto p0 p72
1
0 1
1
0 1 0 120
468
end_operator
begin_operator
goto p0 p73
1
0 1
1
0 1 0 121
489
end_operator
begin_operator
goto p0 p74
1
0 1
1
0 1 0 122
510
end_operator
begin_operator
goto p0 p79
1
0 1
1
0 1 0 123
106
end_operator
begin_operator
goto p0 p8
1
0 1
1
0 1 0 124
168
end_operator
begin_operator
goto p0 p81
1
0 1
1
0 1 0 125
141
end_operator
begin_operator
goto p0 p82
1
0 1
1
0 1 0 126
160
end_operator
begin_operator
goto p0 p83
1
0 1
1
0 1 0 127
179
end_operator
begin_operator
goto p0 p9
1
0 1
1
0 1 0 128
189
end_operator
begin_operator
goto p0 p98
1
0 1
1
0 1 0 129
492
end_operator
begin_operator
goto p0 p99
1
0 1
1
0 1 0 130
513
end_operator
begin_operator
goto p10 p0
1
0 1
1
0 1 1 0
210
end_operator
begin_operator
goto p10 p11
1
0 1
1
0 1 1 3
21
end_operator
begin_operator
goto p10 p12
1
0 1
1
0 1 1 4
42
end_operator
begin_operator
goto p10 p34
1
0 1
1
0 1 1 50
30
end_operator
begin_operator
goto p10 p35
1
0 1
1
0 1 1 53
21
end_operator
begin_operator
goto p10 p36
1
0 1
1
0 1 1 57
30
end_operator
begin_operator
goto p10 p59
1
0 1
1
0 1 1 118
47
end_operator
begin_operator
goto p10 p8
1
0 1
1
0 1 1 124
42
end_operator
begin_operator
goto p10 p9
1
0 1
1
0 1 1 128
21
end_operator
begin_operator
goto p105 p0
1
0 1
1
0 1 2 0
136
end_operator
begin_operator
goto p105 p10
1
0 1
1
0 1 2 1
136
end_operator
begin_operator
goto p105 p11
1
0 1
1
0 1 2 3
153
end_operator
begin_operator
goto p105 p12
1
0 1
1
0 1 2 4
170
end_operator
begin_operator
goto p105 p123
1
0 1
1
0 1 2 5
377
end_operator
begin_operator
goto p105 p124
1
0 1
1
0 1 2 6
398
end_operator
begin_operator
goto p105 p13
1
0 1
1
0 1 2 7
187
end_operator
begin_operator
goto p105 p14
1
0 1
1
0 1 2 8
207
end_operator
begin_operator
goto p105 p148
1
0 1
1
0 1 2 9
381
end_operator
begin_operator
goto p105 p149
1
0 1
1
0 1 2 10
402
end_operator
begin_operator
goto p105 p15
1
0 1
1
0 1 2 11
226
end_operator
begin_operator
goto p105 p150
1
0 1
1
0 1 2 12
113
end_operator
begin_operator
goto p105 p16
1
0 1
1
0 1 2 13
246
end_operator
begin_operator
goto p105 p17
1
0 1
1
0 1 2 14
265
end_operator
begin_operator
goto p105 p173
1
0 1
1
0 1 2 15
384
end_operator
begin_operator
goto p105 p174
1
0 1
1
0 1 2 16
405
end_operator
begin_operator
goto p105 p175
1
0 1
1
0 1 2 17
123
end_operator
begin_operator
goto p105 p18
1
0 1
1
0 1 2 18
286
end_operator
begin_operator
goto p105 p19
1
0 1
1
0 1 2 19
307
end_operator
begin_operator
goto p105 p198
1
0 1
1
0 1 2 20
387
end_operator
begin_operator
goto p105 p199
1
0 1
1
0 1 2 21
408
end_operator
begin_operator
goto p105 p20
1
0 1
1
0 1 2 22
328
end_operator
begin_operator
goto p105 p200
1
0 1
1
0 1 2 23
136
end_operator
begin_operator
goto p105 p21
1
0 1
1
0 1 2 24
349
end_operator
begin_operator
goto p105 p22
1
0 1
1
0 1 2 25
370
end_operator
begin_operator
goto p105 p223
1
0 1
1
0 1 2 26
391
end_operator
begin_operator
goto p105 p224
1
0 1
1
0 1 2 27
412
end_operator
begin_operator
goto p105 p225
1
0 1
1
0 1 2 28
148
end_operator
begin_operator
goto p105 p23
1
0 1
1
0 1 2 29
391
end_operator
begin_operator
goto p105 p24
1
0 1
1
0 1 2 30
412
end_operator
begin_operator
goto p105 p248
1
0 1
1
0 1 2 31
394
end_operator
begin_operator
goto p105 p249
1
0 1
1
0 1 2 32
415
end_operator
begin_operator
goto p105 p250
1
0 1
1
0 1 2 33
165
end_operator
begin_operator
goto p105 p251
1
0 1
1
0 1 2 34
153
end_operator
begin_operator
goto p105 p273
1
0 1
1
0 1 2 35
398
end_operator
begin_operator
goto p105 p274
1
0 1
1
0 1 2 36
419
end_operator
begin_operator
goto p105 p275
1
0 1
1
0 1 2 37
183
end_operator
begin_operator
goto p105 p276
1
0 1
1
0 1 2 38
170
end_operator
begin_operator
goto p105 p298
1
0 1
1
0 1 2 39
406
end_operator
begin_operator
goto p105 p299
1
0 1
1
0 1 2 40
425
end_operator
begin_operator
goto p105 p3
1
0 1
1
0 1 2 41
94
end_operator
begin_operator
goto p105 p300
1
0 1
1
0 1 2 42
200
end_operator
begin_operator
goto p105 p301
1
0 1
1
0 1 2 43
187
end_operator
begin_operator
goto p105 p32
1
0 1
1
0 1 2 44
76
end_operator
begin_operator
goto p105 p323
1
0 1
1
0 1 2 45
414
end_operator
begin_operator
goto p105 p324
1
0 1
1
0 1 2 46
433
end_operator
begin_operator
goto p105 p325
1
0 1
1
0 1 2 47
217
end_operator
begin_operator
goto p105 p326
1
0 1
1
0 1 2 48
207
end_operator
begin_operator
goto p105 p33
1
0 1
1
0 1 2 49
89
end_operator
begin_operator
goto p105 p34
1
0 1
1
0 1 2 50
106
end_operator
begin_operator
goto p105 p348
1
0 1
1
0 1 2 51
422
end_operator
begin_operator
goto p105 p349
1
0 1
1
0 1 2 52
441
end_operator
begin_operator
goto p105 p35
1
0 1
1
0 1 2 53
123
end_operator
begin_operator
goto p105 p350
1
0 1
1
0 1 2 54
234
end_operator
begin_operator
goto p105 p351
1
0 1
1
0 1 2 55
226
end_operator
begin_operator
goto p105 p352
1
0 1
1
0 1 2 56
220
end_operator
begin_operator
goto p105 p36
1
0 1
1
0 1 2 57
141
end_operator
begin_operator
goto p105 p37
1
0 1
1
0 1 2 58
160
end_operator
begin_operator
goto p105 p372
1
0 1
1
0 1 2 59
417
end_operator
begin_operator
goto p105 p373
1
0 1
1
0 1 2 60
434
end_operator
begin_operator
goto p105 p374
1
0 1
1
0 1 2 61
451
end_operator
begin_operator
goto p105 p375
1
0 1
1
0 1 2 62
254
end_operator
begin_operator
goto p105 p376
1
0 1
1
0 1 2 63
246
end_operator
begin_operator
goto p105 p377
1
0 1
1
0 1 2 64
241
end_operator
begin_operator
goto p105 p378
1
0 1
1
0 1 2 65
237
end_operator
begin_operator
goto p105 p379
1
0 1
1
0 1 2 66
234
end_operator
begin_operator
goto p105 p38
1
0 1
1
0 1 2 67
179
end_operator
begin_operator
goto p105 p380
1
0 1
1
0 1 2 68
230
end_operator
begin_operator
goto p105 p381
1
0 1
1
0 1 2 69
234
end_operator
begin_operator
goto p105 p382
1
0 1
1
0 1 2 70
237
end_operator
begin_operator
goto p105 p39
1
0 1
1
0 1 2 71
199
end_operator
begin_operator
goto p105 p392
1
0 1
1
0 1 2 72
343
end_operator
begin_operator
goto p105 p393
1
0 1
1
0 1 2 73
360
end_operator
begin_operator
goto p105 p394
1
0 1
1
0 1 2 74
378
end_operator
begin_operator
goto p105 p395
1
0 1
1
0 1 2 75
395
end_operator
begin_operator
goto p105 p396
1
0 1
1
0 1 2 76
412
end_operator
begin_operator
goto p105 p397
1
0 1
1
0 1 2 77
429
end_operator
begin_operator
goto p105 p398
1
0 1
1
0 1 2 78
447
end_operator
begin_operator
goto p105 p399
1
0 1
1
0 1 2 79
464
end_operator
begin_operator
goto p105 p40
1
0 1
1
0 1 2 80
220
end_operator
begin_operator
goto p105 p400
1
0 1
1
0 1 2 81
273
end_operator
begin_operator
goto p105 p401
1
0 1
1
0 1 2 82
265
end_operator
begin_operator
goto p105 p402
1
0 1
1
0 1 2 83
262
end_operator
begin_operator
goto p105 p403
1
0 1
1
0 1 2 84
258
end_operator
begin_operator
goto p105 p404
1
0 1
1
0 1 2 85
255
end_operator
begin_operator
goto p105 p405
1
0 1
1
0 1 2 86
251
end_operator
begin_operator
goto p105 p406
1
0 1
1
0 1 2 87
255
end_operator
begin_operator
goto p105 p407
1
0 1
1
0 1 2 88
258
end_operator
begin_operator
goto p105 p408
1
0 1
1
0 1 2 89
262
end_operator
begin_operator
goto p105 p409
1
0 1
1
0 1 2 90
265
end_operator
begin_operator
goto p105 p410
1
0 1
1
0 1 2 91
273
end_operator
begin_operator
goto p105 p411
1
0 1
1
0 1 2 92
281
end_operator
begin_operator
goto p105 p412
1
0 1
1
0 1 2 93
294
end_operator
begin_operator
goto p105 p413
1
0 1
1
0 1 2 94
306
end_operator
begin_operator
goto p105 p414
1
0 1
1
0 1 2 95
318
end_operator
begin_operator
goto p105 p415
1
0 1
1
0 1 2 96
331
end_operator
begin_operator
goto p105 p416
1
0 1
1
0 1 2 97
343
end_operator
begin_operator
goto p105 p417
1
0 1
1
0 1 2 98
356
end_operator
begin_operator
goto p105 p418
1
0 1
1
0 1 2 99
373
end_operator
begin_operator
goto p105 p419
1
0 1
1
0 1 2 100
390
end_operator
begin_operator
goto p105 p42
1
0 1
1
0 1 2 101
262
end_operator
begin_operator
goto p105 p420
1
0 1
1
0 1 2 102
407
end_operator
begin_operator
goto p105 p421
1
0 1
1
0 1 2 103
424
end_operator
begin_operator
goto p105 p422
1
0 1
1
0 1 2 104
442
end_operator
begin_operator
goto p105 p423
1
0 1
1
0 1 2 105
459
end_operator
begin_operator
goto p105 p424
1
0 1
1
0 1 2 106
476
end_operator
begin_operator
goto p105 p43
1
0 1
1
0 1 2 107
283
end_operator
begin_operator
goto p105 p44
1
0 1
1
0 1 2 108
304
end_operator
begin_operator
goto p105 p45
1
0 1
1
0 1 2 109
325
end_operator
begin_operator
goto p105 p46
1
0 1
1
0 1 2 110
345
end_operator
begin_operator
goto p105 p47
1
0 1
1
0 1 2 111
366
end_operator
begin_operator
goto p105 p48
1
0 1
1
0 1 2 112
387
end_operator
begin_operator
goto p105 p49
1
0 1
1
0 1 2 113
408
end_operator
begin_operator
goto p105 p54
1
0 1
1
0 1 2 114
47
end_operator
begin_operator
goto p105 p56
1
0 1
1
0 1 2 115
47
end_operator
begin_operator
goto p105 p57
1
0 1
1
0 1 2 116
59
end_operator
begin_operator
goto p105 p58
1
0 1
1
0 1 2 117
76
end_operator
begin_operator
goto p105 p59
1
0 1
1
0 1 2 118
94
end_operator
begin_operator
goto p105 p7
1
0 1
1
0 1 2 119
94
end_operator
begin_operator
goto p105 p72
1
0 1
1
0 1 2 120
363
end_operator
begin_operator
goto p105 p73
1
0 1
1
0 1 2 121
384
end_operator
begin_operator
goto p105 p74
1
0 1
1
0 1 2 122
405
end_operator
begin_operator
goto p105 p79
1
0 1
1
0 1 2 123
30
end_operator
begin_operator
goto p105 p8
1
0 1
1
0 1 2 124
106
end_operator
begin_operator
goto p105 p81
1
0 1
1
0 1 2 125
30
end_operator
begin_operator
goto p105 p82
1
0 1
1
0 1 2 126
47
end_operator
begin_operator
goto p105 p83
1
0 1
1
0 1 2 127
66
end_operator
begin_operator
goto p105 p9
1
0 1
1
0 1 2 128
119
end_operator
begin_operator
goto p105 p98
1
0 1
1
0 1 2 129
381
end_operator
begin_operator
goto p105 p99
1
0 1
1
0 1 2 130
402
end_operator
begin_operator
goto p11 p0
1
0 1
1
0 1 3 0
230
end_operator
begin_operator
goto p11 p10
1
0 1
1
0 1 3 1
21
end_operator
begin_operator
goto p11 p12
1
0 1
1
0 1 3 4
21
end_operator
begin_operator
goto p11 p13
1
0 1
1
0 1 3 7
42
end_operator
begin_operator
goto p11 p34
1
0 1
1
0 1 3 50
47
end_operator
begin_operator
goto p11 p35
1
0 1
1
0 1 3 53
30
end_operator
begin_operator
goto p11 p36
1
0 1
1
0 1 3 57
21
end_operator
begin_operator
goto p11 p37
1
0 1
1
0 1 3 58
30
end_operator
begin_operator
goto p11 p9
1
0 1
1
0 1 3 128
42
end_operator
begin_operator
goto p12 p0
1
0 1
1
0 1 4 0
251
end_operator
begin_operator
goto p12 p10
1
0 1
1
0 1 4 1
42
end_operator
begin_operator
goto p12 p11
1
0 1
1
0 1 4 3
21
end_operator
begin_operator
goto p12 p13
1
0 1
1
0 1 4 7
21
end_operator
begin_operator
goto p12 p14
1
0 1
1
0 1 4 8
42
end_operator
begin_operator
goto p12 p35
1
0 1
1
0 1 4 53
47
end_operator
begin_operator
goto p12 p36
1
0 1
1
0 1 4 57
30
end_operator
begin_operator
goto p12 p37
1
0 1
1
0 1 4 58
21
end_operator
begin_operator
goto p12 p38
1
0 1
1
0 1 4 67
30
end_operator
begin_operator
goto p123 p0
1
0 1
1
0 1 5 0
496
end_operator
begin_operator
goto p123 p124
1
0 1
1
0 1 5 6
21
end_operator
begin_operator
goto p123 p148
1
0 1
1
0 1 5 9
21
end_operator
begin_operator
goto p123 p149
1
0 1
1
0 1 5 10
30
end_operator
begin_operator
goto p123 p173
1
0 1
1
0 1 5 15
42
end_operator
begin_operator
goto p123 p174
1
0 1
1
0 1 5 16
47
end_operator
begin_operator
goto p123 p73
1
0 1
1
0 1 5 121
42
end_operator
begin_operator
goto p123 p98
1
0 1
1
0 1 5 129
21
end_operator
begin_operator
goto p123 p99
1
0 1
1
0 1 5 130
30
end_operator
begin_operator
goto p124 p0
1
0 1
1
0 1 6 0
517
end_operator
begin_operator
goto p124 p123
1
0 1
1
0 1 6 5
21
end_operator
begin_operator
goto p124 p148
1
0 1
1
0 1 6 9
30
end_operator
begin_operator
goto p124 p149
1
0 1
1
0 1 6 10
21
end_operator
begin_operator
goto p124 p174
1
0 1
1
0 1 6 16
42
end_operator
begin_operator
goto p124 p73
1
0 1
1
0 1 6 121
47
end_operator
begin_operator
goto p124 p74
1
0 1
1
0 1 6 122
42
end_operator
begin_operator
goto p124 p98
1
0 1
1
0 1 6 129
30
end_operator
begin_operator
goto p124 p99
1
0 1
1
0 1 6 130
21
end_operator
begin_operator
goto p13 p0
1
0 1
1
0 1 7 0
272
end_operator
begin_operator
goto p13 p11
1
0 1
1
0 1 7 3
42
end_operator
begin_operator
goto p13 p12
1
0 1
1
0 1 7 4
21
end_operator
begin_operator
goto p13 p14
1
0 1
1
0 1 7 8
21
end_operator
begin_operator
goto p13 p15
1
0 1
1
0 1 7 11
42
end_operator
begin_operator
goto p13 p36
1
0 1
1
0 1 7 57
47
end_operator
begin_operator
goto p13 p37
1
0 1
1
0 1 7 58
30
end_operator
begin_operator
goto p13 p38
1
0 1
1
0 1 7 67
21
end_operator
begin_operator
goto p13 p39
1
0 1
1
0 1 7 71
30
end_operator
begin_operator
goto p14 p0
1
0 1
1
0 1 8 0
293
end_operator
begin_operator
goto p14 p12
1
0 1
1
0 1 8 4
42
end_operator
begin_operator
goto p14 p13
1
0 1
1
0 1 8 7
21
end_operator
begin_operator
goto p14 p15
1
0 1
1
0 1 8 11
21
end_operator
begin_operator
goto p14 p16
1
0 1
1
0 1 8 13
42
end_operator
begin_operator
goto p14 p37
1
0 1
1
0 1 8 58
47
end_operator
begin_operator
goto p14 p38
1
0 1
1
0 1 8 67
30
end_operator
begin_operator
goto p14 p39
1
0 1
1
0 1 8 71
21
end_operator
begin_operator
goto p14 p40
1
0 1
1
0 1 8 80
30
end_operator
begin_operator
goto p148 p0
1
0 1
1
0 1 9 0
499
end_operator
begin_operator
goto p148 p123
1
0 1
1
0 1 9 5
21
end_operator
begin_operator
goto p148 p124
1
0 1
1
0 1 9 6
30
end_operator
begin_operator
goto p148 p149
1
0 1
1
0 1 9 10
21
end_operator
begin_operator
goto p148 p173
1
0 1
1
0 1 9 15
21
end_operator
begin_operator
goto p148 p174
1
0 1
1
0 1 9 16
30
end_operator
begin_operator
goto p148 p198
1
0 1
1
0 1 9 20
42
end_operator
begin_operator
goto p148 p199
1
0 1
1
0 1 9 21
47
end_operator
begin_operator
goto p148 p98
1
0 1
1
0 1 9 129
42
end_operator
begin_operator
goto p149 p0
1
0 1
1
0 1 10 0
520
end_operator
begin_operator
goto p149 p123
1
0 1
1
0 1 10 5
30
end_operator
begin_operator
goto p149 p124
1
0 1
1
0 1 10 6
21
end_operator
begin_operator
goto p149 p148
1
0 1
1
0 1 10 9
21
end_operator
begin_operator
goto p149 p173
1
0 1
1
0 1 10 15
30
end_operator
begin_operator
goto p149 p174
1
0 1
1
0 1 10 16
21
end_operator
begin_operator
goto p149 p199
1
0 1
1
0 1 10 21
42
end_operator
begin_operator
goto p149 p98
1
0 1
1
0 1 10 129
47
end_operator
begin_operator
goto p149 p99
1
0 1
1
0 1 10 130
42
end_operator
begin_operator
goto p15 p0
1
0 1
1
0 1 11 0
314
end_operator
begin_operator
goto p15 p13
1
0 1
1
0 1 11 7
42
end_operator
begin_operator
goto p15 p14
1
0 1
1
0 1 11 8
21
end_operator
begin_operator
goto p15 p16
1
0 1
1
0 1 11 13
21
end_operator
begin_operator
goto p15 p17
1
0 1
1
0 1 11 14
42
end_operator
begin_operator
goto p15 p38
1
0 1
1
0 1 11 67
47
end_operator
begin_operator
goto p15 p39
1
0 1
1
0 1 11 71
30
end_operator
begin_operator
goto p15 p40
1
0 1
1
0 1 11 80
21
end_operator
begin_operator
goto p15 p42
1
0 1
1
0 1 11 101
47
end_operator
begin_operator
goto p150 p0
1
0 1
1
0 1 12 0
126
end_operator
begin_operator
goto p150 p175
1
0 1
1
0 1 12 17
21
end_operator
begin_operator
goto p150 p200
1
0 1
1
0 1 12 23
42
end_operator
begin_operator
goto p150 p225
1
0 1
1
0 1 12 28
63
end_operator
begin_operator
goto p150 p250
1
0 1
1
0 1 12 33
84
end_operator
begin_operator
goto p150 p251
1
0 1
1
0 1 12 34
87
end_operator
begin_operator
goto p150 p275
1
0 1
1
0 1 12 37
105
end_operator
begin_operator
goto p150 p276
1
0 1
1
0 1 12 38
108
end_operator
begin_operator
goto p150 p79
1
0 1
1
0 1 12 123
106
end_operator
begin_operator
goto p16 p0
1
0 1
1
0 1 13 0
335
end_operator
begin_operator
goto p16 p14
1
0 1
1
0 1 13 8
42
end_operator
begin_operator
goto p16 p15
1
0 1
1
0 1 13 11
21
end_operator
begin_operator
goto p16 p17
1
0 1
1
0 1 13 14
21
end_operator
begin_operator
goto p16 p18
1
0 1
1
0 1 13 18
42
end_operator
begin_operator
goto p16 p39
1
0 1
1
0 1 13 71
47
end_operator
begin_operator
goto p16 p40
1
0 1
1
0 1 13 80
30
end_operator
begin_operator
goto p16 p42
1
0 1
1
0 1 13 101
30
end_operator
begin_operator
goto p16 p43
1
0 1
1
0 1 13 107
47
end_operator
begin_operator
goto p17 p0
1
0 1
1
0 1 14 0
356
end_operator
begin_operator
goto p17 p15
1
0 1
1
0 1 14 11
42
end_operator
begin_operator
goto p17 p16
1
0 1
1
0 1 14 13
21
end_operator
begin_operator
goto p17 p18
1
0 1
1
0 1 14 18
21
end_operator
begin_operator
goto p17 p19
1
0 1
1
0 1 14 19
42
end_operator
begin_operator
goto p17 p40
1
0 1
1
0 1 14 80
47
end_operator
begin_operator
goto p17 p42
1
0 1
1
0 1 14 101
21
end_operator
begin_operator
goto p17 p43
1
0 1
1
0 1 14 107
30
end_operator
begin_operator
goto p17 p44
1
0 1
1
0 1 14 108
47
end_operator
begin_operator
goto p173 p0
1
0 1
1
0 1 15 0
502
end_operator
begin_operator
goto p173 p123
1
0 1
1
0 1 15 5
42
end_operator
begin_operator
goto p173 p148
1
0 1
1
0 1 15 9
21
end_operator
begin_operator
goto p173 p149
1
0 1
1
0 1 15 10
30
end_operator
begin_operator
goto p173 p174
1
0 1
1
0 1 15 16
21
end_operator
begin_operator
goto p173 p198
1
0 1
1
0 1 15 20
21
end_operator
begin_operator
goto p173 p199
1
0 1
1
0 1 15 21
30
end_operator
begin_operator
goto p173 p223
1
0 1
1
0 1 15 26
42
end_operator
begin_operator
goto p173 p224
1
0 1
1
0 1 15 27
47
end_operator
begin_operator
goto p174 p0
1
0 1
1
0 1 16 0
523
end_operator
begin_operator
goto p174 p123
1
0 1
1
0 1 16 5
47
end_operator
begin_operator
goto p174 p124
1
0 1
1
0 1 16 6
42
end_operator
begin_operator
goto p174 p148
1
0 1
1
0 1 16 9
30
end_operator
begin_operator
goto p174 p149
1
0 1
1
0 1 16 10
21
end_operator
begin_operator
goto p174 p173
1
0 1
1
0 1 16 15
21
end_operator
begin_operator
goto p174 p198
1
0 1
1
0 1 16 20
30
end_operator
begin_operator
goto p174 p199
1
0 1
1
0 1 16 21
21
end_operator
begin_operator
goto p174 p224
1
0 1
1
0 1 16 27
42
end_operator
begin_operator
goto p175 p0
1
0 1
1
0 1 17 0
147
end_operator
begin_operator
goto p175 p150
1
0 1
1
0 1 17 12
21
end_operator
begin_operator
goto p175 p200
1
0 1
1
0 1 17 23
21
end_operator
begin_operator
goto p175 p225
1
0 1
1
0 1 17 28
42
end_operator
begin_operator
goto p175 p250
1
0 1
1
0 1 17 33
63
end_operator
begin_operator
goto p175 p251
1
0 1
1
0 1 17 34
66
end_operator
begin_operator
goto p175 p275
1
0 1
1
0 1 17 37
84
end_operator
begin_operator
goto p175 p276
1
0 1
1
0 1 17 38
87
end_operator
begin_operator
goto p175 p300
1
0 1
1
0 1 17 42
105
end_operator
begin_operator
goto p18 p0
1
0 1
1
0 1 18 0
377
end_operator
begin_operator
goto p18 p16
1
0 1
1
0 1 18 13
42
end_operator
begin_operator
goto p18 p17
1
0 1
1
0 1 18 14
21
end_operator
begin_operator
goto p18 p19
1
0 1
1
0 1 18 19
21
end_operator
begin_operator
goto p18 p20
1
0 1
1
0 1 18 22
42
end_operator
begin_operator
goto p18 p42
1
0 1
1
0 1 18 101
30
end_operator
begin_operator
goto p18 p43
1
0 1
1
0 1 18 107
21
end_operator
begin_operator
goto p18 p44
1
0 1
1
0 1 18 108
30
end_operator
begin_operator
goto p18 p45
1
0 1
1
0 1 18 109
47
end_operator
begin_operator
goto p19 p0
1
0 1
1
0 1 19 0
398
end_operator
begin_operator
goto p19 p17
1
0 1
1
0 1 19 14
42
end_operator
begin_operator
goto p19 p18
1
0 1
1
0 1 19 18
21
end_operator
begin_operator
goto p19 p20
1
0 1
1
0 1 19 22
21
end_operator
begin_operator
goto p19 p21
1
0 1
1
0 1 19 24
42
end_operator
begin_operator
goto p19 p43
1
0 1
1
0 1 19 107
30
end_operator
begin_operator
goto p19 p44
1
0 1
1
0 1 19 108
21
end_operator
begin_operator
goto p19 p45
1
0 1
1
0 1 19 109
30
end_operator
begin_operator
goto p19 p46
1
0 1
1
0 1 19 110
47
end_operator
begin_operator
goto p198 p0
1
0 1
1
0 1 20 0
506
end_operator
begin_operator
goto p198 p148
1
0 1
1
0 1 20 9
42
end_operator
begin_operator
goto p198 p173
1
0 1
1
0 1 20 15
21
end_operator
begin_operator
goto p198 p174
1
0 1
1
0 1 20 16
30
end_operator
begin_operator
goto p198 p199
1
0 1
1
0 1 20 21
21
end_operator
begin_operator
goto p198 p223
1
0 1
1
0 1 20 26
21
end_operator
begin_operator
goto p198 p224
1
0 1
1
0 1 20 27
30
end_operator
begin_operator
goto p198 p248
1
0 1
1
0 1 20 31
42
end_operator
begin_operator
goto p198 p249
1
0 1
1
0 1 20 32
47
end_operator
begin_operator
goto p199 p0
1
0 1
1
0 1 21 0
527
end_operator
begin_operator
goto p199 p148
1
0 1
1
0 1 21 9
47
end_operator
begin_operator
goto p199 p149
1
0 1
1
0 1 21 10
42
end_operator
begin_operator
goto p199 p173
1
0 1
1
0 1 21 15
30
end_operator
begin_operator
goto p199 p174
1
0 1
1
0 1 21 16
21
end_operator
begin_operator
goto p199 p198
1
0 1
1
0 1 21 20
21
end_operator
begin_operator
goto p199 p223
1
0 1
1
0 1 21 26
30
end_operator
begin_operator
goto p199 p224
1
0 1
1
0 1 21 27
21
end_operator
begin_operator
goto p199 p249
1
0 1
1
0 1 21 32
42
end_operator
begin_operator
goto p20 p0
1
0 1
1
0 1 22 0
419
end_operator
begin_operator
goto p20 p18
1
0 1
1
0 1 22 18
42
end_operator
begin_operator
goto p20 p19
1
0 1
1
0 1 22 19
21
end_operator
begin_operator
goto p20 p21
1
0 1
1
0 1 22 24
21
end_operator
begin_operator
goto p20 p22
1
0 1
1
0 1 22 25
42
end_operator
begin_operator
goto p20 p44
1
0 1
1
0 1 22 108
30
end_operator
begin_operator
goto p20 p45
1
0 1
1
0 1 22 109
21
end_operator
begin_operator
goto p20 p46
1
0 1
1
0 1 22 110
30
end_operator
begin_operator
goto p20 p47
1
0 1
1
0 1 22 111
47
end_operator
begin_operator
goto p200 p0
1
0 1
1
0 1 23 0
168
end_operator
begin_operator
goto p200 p150
1
0 1
1
0 1 23 12
42
end_operator
begin_operator
goto p200 p175
1
0 1
1
0 1 23 17
21
end_operator
begin_operator
goto p200 p225
1
0 1
1
0 1 23 28
21
end_operator
begin_operator
goto p200 p250
1
0 1
1
0 1 23 33
42
end_operator
begin_operator
goto p200 p251
1
0 1
1
0 1 23 34
47
end_operator
begin_operator
goto p200 p275
1
0 1
1
0 1 23 37
63
end_operator
begin_operator
goto p200 p276
1
0 1
1
0 1 23 38
66
end_operator
begin_operator
goto p200 p300
1
0 1
1
0 1 23 42
84
end_operator
begin_operator
goto p21 p0
1
0 1
1
0 1 24 0
440
end_operator
begin_operator
goto p21 p19
1
0 1
1
0 1 24 19
42
end_operator
begin_operator
goto p21 p20
1
0 1
1
0 1 24 22
21
end_operator
begin_operator
goto p21 p22
1
0 1
1
0 1 24 25
21
end_operator
begin_operator
goto p21 p23
1
0 1
1
0 1 24 29
42
end_operator
begin_operator
goto p21 p45
1
0 1
1
0 1 24 109
30
end_operator
begin_operator
goto p21 p46
1
0 1
1
0 1 24 110
21
end_operator
begin_operator
goto p21 p47
1
0 1
1
0 1 24 111
30
end_operator
begin_operator
goto p21 p72
1
0 1
1
0 1 24 120
47
end_operator
begin_operator
goto p22 p0
1
0 1
1
0 1 25 0
461
end_operator
begin_operator
goto p22 p20
1
0 1
1
0 1 25 22
42
end_operator
begin_operator
goto p22 p21
1
0 1
1
0 1 25 24
21
end_operator
begin_operator
goto p22 p23
1
0 1
1
0 1 25 29
21
end_operator
begin_operator
goto p22 p24
1
0 1
1
0 1 25 30
42
end_operator
begin_operator
goto p22 p46
1
0 1
1
0 1 25 110
30
end_operator
begin_operator
goto p22 p47
1
0 1
1
0 1 25 111
21
end_operator
begin_operator
goto p22 p48
1
0 1
1
0 1 25 112
30
end_operator
begin_operator
goto p22 p72
1
0 1
1
0 1 25 120
42
end_operator
begin_operator
goto p223 p0
1
0 1
1
0 1 26 0
511
end_operator
begin_operator
goto p223 p173
1
0 1
1
0 1 26 15
42
end_operator
begin_operator
goto p223 p198
1
0 1
1
0 1 26 20
21
end_operator
begin_operator
goto p223 p199
1
0 1
1
0 1 26 21
30
end_operator
begin_operator
goto p223 p224
1
0 1
1
0 1 26 27
21
end_operator
begin_operator
goto p223 p248
1
0 1
1
0 1 26 31
21
end_operator
begin_operator
goto p223 p249
1
0 1
1
0 1 26 32
30
end_operator
begin_operator
goto p223 p273
1
0 1
1
0 1 26 35
42
end_operator
begin_operator
goto p223 p274
1
0 1
1
0 1 26 36
47
end_operator
begin_operator
goto p224 p0
1
0 1
1
0 1 27 0
530
end_operator
begin_operator
goto p224 p174
1
0 1
1
0 1 27 16
42
end_operator
begin_operator
goto p224 p198
1
0 1
1
0 1 27 20
30
end_operator
begin_operator
goto p224 p199
1
0 1
1
0 1 27 21
21
end_operator
begin_operator
goto p224 p223
1
0 1
1
0 1 27 26
21
end_operator
begin_operator
goto p224 p248
1
0 1
1
0 1 27 31
30
end_operator
begin_operator
goto p224 p249
1
0 1
1
0 1 27 32
21
end_operator
begin_operator
goto p224 p273
1
0 1
1
0 1 27 35
47
end_operator
begin_operator
goto p224 p274
1
0 1
1
0 1 27 36
42
end_operator
begin_operator
goto p225 p0
1
0 1
1
0 1 28 0
189
end_operator
begin_operator
goto p225 p150
1
0 1
1
0 1 28 12
63
end_operator
begin_operator
goto p225 p175
1
0 1
1
0 1 28 17
42
end_operator
begin_operator
goto p225 p200
1
0 1
1
0 1 28 23
21
end_operator
begin_operator
goto p225 p250
1
0 1
1
0 1 28 33
21
end_operator
begin_operator
goto p225 p251
1
0 1
1
0 1 28 34
30
end_operator
begin_operator
goto p225 p275
1
0 1
1
0 1 28 37
42
end_operator
begin_operator
goto p225 p276
1
0 1
1
0 1 28 38
47
end_operator
begin_operator
goto p225 p300
1
0 1
1
0 1 28 42
63
end_operator
begin_operator
goto p23 p0
1
0 1
1
0 1 29 0
482
end_operator
begin_operator
goto p23 p21
1
0 1
1
0 1 29 24
42
end_operator
begin_operator
goto p23 p22
1
0 1
1
0 1 29 25
21
end_operator
begin_operator
goto p23 p24
1
0 1
1
0 1 29 30
21
end_operator
begin_operator
goto p23 p47
1
0 1
1
0 1 29 111
30
end_operator
begin_operator
goto p23 p48
1
0 1
1
0 1 29 112
21
end_operator
begin_operator
goto p23 p49
1
0 1
1
0 1 29 113
30
end_operator
begin_operator
goto p23 p72
1
0 1
1
0 1 29 120
47
end_operator
begin_operator
goto p23 p73
1
0 1
1
0 1 29 121
42
end_operator
begin_operator
goto p24 p0
1
0 1
1
0 1 30 0
503
end_operator
begin_operator
goto p24 p22
1
0 1
1
0 1 30 25
42
end_operator
begin_operator
goto p24 p23
1
0 1
1
0 1 30 29
21
end_operator
begin_operator
goto p24 p47
1
0 1
1
0 1 30 111
47
end_operator
begin_operator
goto p24 p48
1
0 1
1
0 1 30 112
30
end_operator
begin_operator
goto p24 p49
1
0 1
1
0 1 30 113
21
end_operator
begin_operator
goto p24 p72
1
0 1
1
0 1 30 120
59
end_operator
begin_operator
goto p24 p73
1
0 1
1
0 1 30 121
47
end_operator
begin_operator
goto p24 p74
1
0 1
1
0 1 30 122
42
end_operator
begin_operator
goto p248 p0
1
0 1
1
0 1 31 0
519
end_operator
begin_operator
goto p248 p198
1
0 1
1
0 1 31 20
42
end_operator
begin_operator
goto p248 p199
1
0 1
1
0 1 31 21
47
end_operator
begin_operator
goto p248 p223
1
0 1
1
0 1 31 26
21
end_operator
begin_operator
goto p248 p224
1
0 1
1
0 1 31 27
30
end_operator
begin_operator
goto p248 p249
1
0 1
1
0 1 31 32
21
end_operator
begin_operator
goto p248 p273
1
0 1
1
0 1 31 35
21
end_operator
begin_operator
goto p248 p274
1
0 1
1
0 1 31 36
30
end_operator
begin_operator
goto p248 p298
1
0 1
1
0 1 31 39
42
end_operator
begin_operator
goto p249 p0
1
0 1
1
0 1 32 0
538
end_operator
begin_operator
goto p249 p199
1
0 1
1
0 1 32 21
42
end_operator
begin_operator
goto p249 p223
1
0 1
1
0 1 32 26
30
end_operator
begin_operator
goto p249 p224
1
0 1
1
0 1 32 27
21
end_operator
begin_operator
goto p249 p248
1
0 1
1
0 1 32 31
21
end_operator
begin_operator
goto p249 p273
1
0 1
1
0 1 32 35
30
end_operator
begin_operator
goto p249 p274
1
0 1
1
0 1 32 36
21
end_operator
begin_operator
goto p249 p298
1
0 1
1
0 1 32 39
47
end_operator
begin_operator
goto p249 p299
1
0 1
1
0 1 32 40
42
end_operator
begin_operator
goto p250 p0
1
0 1
1
0 1 33 0
210
end_operator
begin_operator
goto p250 p175
1
0 1
1
0 1 33 17
63
end_operator
begin_operator
goto p250 p200
1
0 1
1
0 1 33 23
42
end_operator
begin_operator
goto p250 p225
1
0 1
1
0 1 33 28
21
end_operator
begin_operator
goto p250 p251
1
0 1
1
0 1 33 34
21
end_operator
begin_operator
goto p250 p275
1
0 1
1
0 1 33 37
21
end_operator
begin_operator
goto p250 p276
1
0 1
1
0 1 33 38
30
end_operator
begin_operator
goto p250 p300
1
0 1
1
0 1 33 42
42
end_operator
begin_operator
goto p250 p301
1
0 1
1
0 1 33 43
47
end_operator
begin_operator
goto p251 p0
1
0 1
1
0 1 34 0
213
end_operator
begin_operator
goto p251 p200
1
0 1
1
0 1 34 23
47
end_operator
begin_operator
goto p251 p225
1
0 1
1
0 1 34 28
30
end_operator
begin_operator
goto p251 p250
1
0 1
1
0 1 34 33
21
end_operator
begin_operator
goto p251 p275
1
0 1
1
0 1 34 37
30
end_operator
begin_operator
goto p251 p276
1
0 1
1
0 1 34 38
21
end_operator
begin_operator
goto p251 p300
1
0 1
1
0 1 34 42
47
end_operator
begin_operator
goto p251 p301
1
0 1
1
0 1 34 43
42
end_operator
begin_operator
goto p251 p326
1
0 1
1
0 1 34 48
63
end_operator
begin_operator
goto p273 p0
1
0 1
1
0 1 35 0
527
end_operator
begin_operator
goto p273 p223
1
0 1
1
0 1 35 26
42
end_operator
begin_operator
goto p273 p224
1
0 1
1
0 1 35 27
47
end_operator
begin_operator
goto p273 p248
1
0 1
1
0 1 35 31
21
end_operator
begin_operator
goto p273 p249
1
0 1
1
0 1 35 32
30
end_operator
begin_operator
goto p273 p274
1
0 1
1
0 1 35 36
21
end_operator
begin_operator
goto p273 p298
1
0 1
1
0 1 35 39
21
end_operator
begin_operator
goto p273 p299
1
0 1
1
0 1 35 40
30
end_operator
begin_operator
goto p273 p323
1
0 1
1
0 1 35 45
42
end_operator
begin_operator
goto p274 p0
1
0 1
1
0 1 36 0
546
end_operator
begin_operator
goto p274 p224
1
0 1
1
0 1 36 27
42
end_operator
begin_operator
goto p274 p248
1
0 1
1
0 1 36 31
30
end_operator
begin_operator
goto p274 p249
1
0 1
1
0 1 36 32
21
end_operator
begin_operator
goto p274 p273
1
0 1
1
0 1 36 35
21
end_operator
begin_operator
goto p274 p298
1
0 1
1
0 1 36 39
30
end_operator
begin_operator
goto p274 p299
1
0 1
1
0 1 36 40
21
end_operator
begin_operator
goto p274 p323
1
0 1
1
0 1 36 45
47
end_operator
begin_operator
goto p274 p324
1
0 1
1
0 1 36 46
42
end_operator
begin_operator
goto p275 p0
1
0 1
1
0 1 37 0
230
end_operator
begin_operator
goto p275 p225
1
0 1
1
0 1 37 28
42
end_operator
begin_operator
goto p275 p250
1
0 1
1
0 1 37 33
21
end_operator
begin_operator
goto p275 p251
1
0 1
1
0 1 37 34
30
end_operator
begin_operator
goto p275 p276
1
0 1
1
0 1 37 38
21
end_operator
begin_operator
goto p275 p300
1
0 1
1
0 1 37 42
21
end_operator
begin_operator
goto p275 p301
1
0 1
1
0 1 37 43
30
end_operator
begin_operator
goto p275 p325
1
0 1
1
0 1 37 47
42
end_operator
begin_operator
goto p275 p326
1
0 1
1
0 1 37 48
47
end_operator
begin_operator
goto p276 p0
1
0 1
1
0 1 38 0
234
end_operator
begin_operator
goto p276 p225
1
0 1
1
0 1 38 28
47
end_operator
begin_operator
goto p276 p250
1
0 1
1
0 1 38 33
30
end_operator
begin_operator
goto p276 p251
1
0 1
1
0 1 38 34
21
end_operator
begin_operator
goto p276 p275
1
0 1
1
0 1 38 37
21
end_operator
begin_operator
goto p276 p300
1
0 1
1
0 1 38 42
30
end_operator
begin_operator
goto p276 p301
1
0 1
1
0 1 38 43
21
end_operator
begin_operator
goto p276 p325
1
0 1
1
0 1 38 47
47
end_operator
begin_operator
goto p276 p326
1
0 1
1
0 1 38 48
42
end_operator
begin_operator
goto p298 p0
1
0 1
1
0 1 39 0
535
end_operator
begin_operator
goto p298 p248
1
0 1
1
0 1 39 31
42
end_operator
begin_operator
goto p298 p249
1
0 1
1
0 1 39 32
47
end_operator
begin_operator
goto p298 p273
1
0 1
1
0 1 39 35
21
end_operator
begin_operator
goto p298 p274
1
0 1
1
0 1 39 36
30
end_operator
begin_operator
goto p298 p299
1
0 1
1
0 1 39 40
21
end_operator
begin_operator
goto p298 p323
1
0 1
1
0 1 39 45
21
end_operator
begin_operator
goto p298 p324
1
0 1
1
0 1 39 46
30
end_operator
begin_operator
goto p298 p348
1
0 1
1
0 1 39 51
42
end_operator
begin_operator
goto p299 p0
1
0 1
1
0 1 40 0
554
end_operator
begin_operator
goto p299 p249
1
0 1
1
0 1 40 32
42
end_operator
begin_operator
goto p299 p273
1
0 1
1
0 1 40 35
30
end_operator
begin_operator
goto p299 p274
1
0 1
1
0 1 40 36
21
end_operator
begin_operator
goto p299 p298
1
0 1
1
0 1 40 39
21
end_operator
begin_operator
goto p299 p323
1
0 1
1
0 1 40 45
30
end_operator
begin_operator
goto p299 p324
1
0 1
1
0 1 40 46
21
end_operator
begin_operator
goto p299 p348
1
0 1
1
0 1 40 51
47
end_operator
begin_operator
goto p299 p349
1
0 1
1
0 1 40 52
42
end_operator
begin_operator
goto p3 p0
1
0 1
1
0 1 41 0
63
end_operator
begin_operator
goto p3 p105
1
0 1
1
0 1 41 2
94
end_operator
begin_operator
goto p3 p32
1
0 1
1
0 1 41 44
87
end_operator
begin_operator
goto p3 p54
1
0 1
1
0 1 41 114
47
end_operator
begin_operator
goto p3 p56
1
0 1
1
0 1 41 115
76
end_operator
begin_operator
goto p3 p7
1
0 1
1
0 1 41 119
84
end_operator
begin_operator
goto p3 p79
1
0 1
1
0 1 41 123
66
end_operator
begin_operator
goto p3 p81
1
0 1
1
0 1 41 125
89
end_operator
begin_operator
goto p300 p0
1
0 1
1
0 1 42 0
251
end_operator
begin_operator
goto p300 p250
1
0 1
1
0 1 42 33
42
end_operator
begin_operator
goto p300 p275
1
0 1
1
0 1 42 37
21
end_operator
begin_operator
goto p300 p276
1
0 1
1
0 1 42 38
30
end_operator
begin_operator
goto p300 p301
1
0 1
1
0 1 42 43
21
end_operator
begin_operator
goto p300 p325
1
0 1
1
0 1 42 47
21
end_operator
begin_operator
goto p300 p326
1
0 1
1
0 1 42 48
30
end_operator
begin_operator
goto p300 p350
1
0 1
1
0 1 42 54
42
end_operator
begin_operator
goto p300 p351
1
0 1
1
0 1 42 55
47
end_operator
begin_operator
goto p301 p0
1
0 1
1
0 1 43 0
255
end_operator
begin_operator
goto p301 p251
1
0 1
1
0 1 43 34
42
end_operator
begin_operator
goto p301 p275
1
0 1
1
0 1 43 37
30
end_operator
begin_operator
goto p301 p276
1
0 1
1
0 1 43 38
21
end_operator
begin_operator
goto p301 p300
1
0 1
1
0 1 43 42
21
end_operator
begin_operator
goto p301 p325
1
0 1
1
0 1 43 47
30
end_operator
begin_operator
goto p301 p326
1
0 1
1
0 1 43 48
21
end_operator
begin_operator
goto p301 p351
1
0 1
1
0 1 43 55
42
end_operator
begin_operator
goto p301 p352
1
0 1
1
0 1 43 56
47
end_operator
begin_operator
goto p32 p0
1
0 1
1
0 1 44 0
150
end_operator
begin_operator
goto p32 p33
1
0 1
1
0 1 44 49
21
end_operator
begin_operator
goto p32 p34
1
0 1
1
0 1 44 50
42
end_operator
begin_operator
goto p32 p56
1
0 1
1
0 1 44 115
30
end_operator
begin_operator
goto p32 p57
1
0 1
1
0 1 44 116
21
end_operator
begin_operator
goto p32 p58
1
0 1
1
0 1 44 117
30
end_operator
begin_operator
goto p32 p7
1
0 1
1
0 1 44 119
21
end_operator
begin_operator
goto p32 p8
1
0 1
1
0 1 44 124
30
end_operator
begin_operator
goto p32 p82
1
0 1
1
0 1 44 126
42
end_operator
begin_operator
goto p323 p0
1
0 1
1
0 1 45 0
545
end_operator
begin_operator
goto p323 p273
1
0 1
1
0 1 45 35
42
end_operator
begin_operator
goto p323 p274
1
0 1
1
0 1 45 36
47
end_operator
begin_operator
goto p323 p298
1
0 1
1
0 1 45 39
21
end_operator
begin_operator
goto p323 p299
1
0 1
1
0 1 45 40
30
end_operator
begin_operator
goto p323 p324
1
0 1
1
0 1 45 46
21
end_operator
begin_operator
goto p323 p348
1
0 1
1
0 1 45 51
21
end_operator
begin_operator
goto p323 p349
1
0 1
1
0 1 45 52
30
end_operator
begin_operator
goto p323 p373
1
0 1
1
0 1 45 60
42
end_operator
begin_operator
goto p324 p0
1
0 1
1
0 1 46 0
562
end_operator
begin_operator
goto p324 p274
1
0 1
1
0 1 46 36
42
end_operator
begin_operator
goto p324 p298
1
0 1
1
0 1 46 39
30
end_operator
begin_operator
goto p324 p299
1
0 1
1
0 1 46 40
21
end_operator
begin_operator
goto p324 p323
1
0 1
1
0 1 46 45
21
end_operator
begin_operator
goto p324 p348
1
0 1
1
0 1 46 51
30
end_operator
begin_operator
goto p324 p349
1
0 1
1
0 1 46 52
21
end_operator
begin_operator
goto p324 p373
1
0 1
1
0 1 46 60
47
end_operator
begin_operator
goto p324 p374
1
0 1
1
0 1 46 61
42
end_operator
begin_operator
goto p325 p0
1
0 1
1
0 1 47 0
272
end_operator
begin_operator
goto p325 p275
1
0 1
1
0 1 47 37
42
end_operator
begin_operator
goto p325 p300
1
0 1
1
0 1 47 42
21
end_operator
begin_operator
goto p325 p301
1
0 1
1
0 1 47 43
30
end_operator
begin_operator
goto p325 p326
1
0 1
1
0 1 47 48
21
end_operator
begin_operator
goto p325 p350
1
0 1
1
0 1 47 54
21
end_operator
begin_operator
goto p325 p351
1
0 1
1
0 1 47 55
30
end_operator
begin_operator
goto p325 p352
1
0 1
1
0 1 47 56
47
end_operator
begin_operator
goto p325 p375
1
0 1
1
0 1 47 62
42
end_operator
begin_operator
goto p326 p0
1
0 1
1
0 1 48 0
276
end_operator
begin_operator
goto p326 p276
1
0 1
1
0 1 48 38
42
end_operator
begin_operator
goto p326 p300
1
0 1
1
0 1 48 42
30
end_operator
begin_operator
goto p326 p301
1
0 1
1
0 1 48 43
21
end_operator
begin_operator
goto p326 p325
1
0 1
1
0 1 48 47
21
end_operator
begin_operator
goto p326 p350
1
0 1
1
0 1 48 54
30
end_operator
begin_operator
goto p326 p351
1
0 1
1
0 1 48 55
21
end_operator
begin_operator
goto p326 p352
1
0 1
1
0 1 48 56
30
end_operator
begin_operator
goto p326 p376
1
0 1
1
0 1 48 63
42
end_operator
begin_operator
goto p33 p0
1
0 1
1
0 1 49 0
171
end_operator
begin_operator
goto p33 p32
1
0 1
1
0 1 49 44
21
end_operator
begin_operator
goto p33 p34
1
0 1
1
0 1 49 50
21
end_operator
begin_operator
goto p33 p57
1
0 1
1
0 1 49 116
30
end_operator
begin_operator
goto p33 p58
1
0 1
1
0 1 49 117
21
end_operator
begin_operator
goto p33 p59
1
0 1
1
0 1 49 118
30
end_operator
begin_operator
goto p33 p7
1
0 1
1
0 1 49 119
30
end_operator
begin_operator
goto p33 p8
1
0 1
1
0 1 49 124
21
end_operator
begin_operator
goto p33 p9
1
0 1
1
0 1 49 128
30
end_operator
begin_operator
goto p34 p0
1
0 1
1
0 1 50 0
192
end_operator
begin_operator
goto p34 p10
1
0 1
1
0 1 50 1
30
end_operator
begin_operator
goto p34 p33
1
0 1
1
0 1 50 49
21
end_operator
begin_operator
goto p34 p35
1
0 1
1
0 1 50 53
21
end_operator
begin_operator
goto p34 p36
1
0 1
1
0 1 50 57
42
end_operator
begin_operator
goto p34 p58
1
0 1
1
0 1 50 117
30
end_operator
begin_operator
goto p34 p59
1
0 1
1
0 1 50 118
21
end_operator
begin_operator
goto p34 p8
1
0 1
1
0 1 50 124
30
end_operator
begin_operator
goto p34 p9
1
0 1
1
0 1 50 128
21
end_operator
begin_operator
goto p348 p0
1
0 1
1
0 1 51 0
557
end_operator
begin_operator
goto p348 p298
1
0 1
1
0 1 51 39
42
end_operator
begin_operator
goto p348 p323
1
0 1
1
0 1 51 45
21
end_operator
begin_operator
goto p348 p324
1
0 1
1
0 1 51 46
30
end_operator
begin_operator
goto p348 p349
1
0 1
1
0 1 51 52
21
end_operator
begin_operator
goto p348 p372
1
0 1
1
0 1 51 59
30
end_operator
begin_operator
goto p348 p373
1
0 1
1
0 1 51 60
21
end_operator
begin_operator
goto p348 p374
1
0 1
1
0 1 51 61
30
end_operator
begin_operator
goto p348 p398
1
0 1
1
0 1 51 78
42
end_operator
begin_operator
goto p349 p0
1
0 1
1
0 1 52 0
575
end_operator
begin_operator
goto p349 p299
1
0 1
1
0 1 52 40
42
end_operator
begin_operator
goto p349 p323
1
0 1
1
0 1 52 45
30
end_operator
begin_operator
goto p349 p324
1
0 1
1
0 1 52 46
21
end_operator
begin_operator
goto p349 p348
1
0 1
1
0 1 52 51
21
end_operator
begin_operator
goto p349 p372
1
0 1
1
0 1 52 59
47
end_operator
begin_operator
goto p349 p373
1
0 1
1
0 1 52 60
30
end_operator
begin_operator
goto p349 p374
1
0 1
1
0 1 52 61
21
end_operator
begin_operator
goto p349 p399
1
0 1
1
0 1 52 79
42
end_operator
begin_operator
goto p35 p0
1
0 1
1
0 1 53 0
213
end_operator
begin_operator
goto p35 p10
1
0 1
1
0 1 53 1
21
end_operator
begin_operator
goto p35 p11
1
0 1
1
0 1 53 3
30
end_operator
begin_operator
goto p35 p33
1
0 1
1
0 1 53 49
42
end_operator
begin_operator
goto p35 p34
1
0 1
1
0 1 53 50
21
end_operator
begin_operator
goto p35 p36
1
0 1
1
0 1 53 57
21
end_operator
begin_operator
goto p35 p37
1
0 1
1
0 1 53 58
42
end_operator
begin_operator
goto p35 p59
1
0 1
1
0 1 53 118
30
end_operator
begin_operator
goto p35 p9
1
0 1
1
0 1 53 128
30
end_operator
begin_operator
goto p350 p0
1
0 1
1
0 1 54 0
293
end_operator
begin_operator
goto p350 p300
1
0 1
1
0 1 54 42
42
end_operator
begin_operator
goto p350 p325
1
0 1
1
0 1 54 47
21
end_operator
begin_operator
goto p350 p326
1
0 1
1
0 1 54 48
30
end_operator
begin_operator
goto p350 p351
1
0 1
1
0 1 54 55
21
end_operator
begin_operator
goto p350 p352
1
0 1
1
0 1 54 56
42
end_operator
begin_operator
goto p350 p375
1
0 1
1
0 1 54 62
21
end_operator
begin_operator
goto p350 p376
1
0 1
1
0 1 54 63
30
end_operator
begin_operator
goto p350 p400
1
0 1
1
0 1 54 81
42
end_operator
begin_operator
goto p351 p0
1
0 1
1
0 1 55 0
297
end_operator
begin_operator
goto p351 p325
1
0 1
1
0 1 55 47
30
end_operator
begin_operator
goto p351 p326
1
0 1
1
0 1 55 48
21
end_operator
begin_operator
goto p351 p350
1
0 1
1
0 1 55 54
21
end_operator
begin_operator
goto p351 p352
1
0 1
1
0 1 55 56
21
end_operator
begin_operator
goto p351 p375
1
0 1
1
0 1 55 62
30
end_operator
begin_operator
goto p351 p376
1
0 1
1
0 1 55 63
21
end_operator
begin_operator
goto p351 p377
1
0 1
1
0 1 55 64
30
end_operator
begin_operator
goto p351 p401
1
0 1
1
0 1 55 82
42
end_operator
begin_operator
goto p352 p0
1
0 1
1
0 1 56 0
300
end_operator
begin_operator
goto p352 p326
1
0 1
1
0 1 56 48
30
end_operator
begin_operator
goto p352 p350
1
0 1
1
0 1 56 54
42
end_operator
begin_operator
goto p352 p351
1
0 1
1
0 1 56 55
21
end_operator
begin_operator
goto p352 p375
1
0 1
1
0 1 56 62
47
end_operator
begin_operator
goto p352 p376
1
0 1
1
0 1 56 63
30
end_operator
begin_operator
goto p352 p377
1
0 1
1
0 1 56 64
21
end_operator
begin_operator
goto p352 p378
1
0 1
1
0 1 56 65
30
end_operator
begin_operator
goto p352 p402
1
0 1
1
0 1 56 83
42
end_operator
begin_operator
goto p36 p0
1
0 1
1
0 1 57 0
234
end_operator
begin_operator
goto p36 p10
1
0 1
1
0 1 57 1
30
end_operator
begin_operator
goto p36 p11
1
0 1
1
0 1 57 3
21
end_operator
begin_operator
goto p36 p12
1
0 1
1
0 1 57 4
30
end_operator
begin_operator
goto p36 p13
1
0 1
1
0 1 57 7
47
end_operator
begin_operator
goto p36 p34
1
0 1
1
0 1 57 50
42
end_operator
begin_operator
goto p36 p35
1
0 1
1
0 1 57 53
21
end_operator
begin_operator
goto p36 p37
1
0 1
1
0 1 57 58
21
end_operator
begin_operator
goto p36 p38
1
0 1
1
0 1 57 67
42
end_operator
begin_operator
goto p37 p0
1
0 1
1
0 1 58 0
255
end_operator
begin_operator
goto p37 p11
1
0 1
1
0 1 58 3
30
end_operator
begin_operator
goto p37 p12
1
0 1
1
0 1 58 4
21
end_operator
begin_operator
goto p37 p13
1
0 1
1
0 1 58 7
30
end_operator
begin_operator
goto p37 p14
1
0 1
1
0 1 58 8
47
end_operator
begin_operator
goto p37 p35
1
0 1
1
0 1 58 53
42
end_operator
begin_operator
goto p37 p36
1
0 1
1
0 1 58 57
21
end_operator
begin_operator
goto p37 p38
1
0 1
1
0 1 58 67
21
end_operator
begin_operator
goto p37 p39
1
0 1
1
0 1 58 71
42
end_operator
begin_operator
goto p372 p0
1
0 1
1
0 1 59 0
553
end_operator
begin_operator
goto p372 p348
1
0 1
1
0 1 59 51
30
end_operator
begin_operator
goto p372 p373
1
0 1
1
0 1 59 60
21
end_operator
begin_operator
goto p372 p374
1
0 1
1
0 1 59 61
42
end_operator
begin_operator
goto p372 p396
1
0 1
1
0 1 59 76
30
end_operator
begin_operator
goto p372 p397
1
0 1
1
0 1 59 77
21
end_operator
begin_operator
goto p372 p398
1
0 1
1
0 1 59 78
30
end_operator
begin_operator
goto p372 p421
1
0 1
1
0 1 59 103
47
end_operator
begin_operator
goto p372 p422
1
0 1
1
0 1 59 104
42
end_operator
begin_operator
goto p373 p0
1
0 1
1
0 1 60 0
570
end_operator
begin_operator
goto p373 p348
1
0 1
1
0 1 60 51
21
end_operator
begin_operator
goto p373 p349
1
0 1
1
0 1 60 52
30
end_operator
begin_operator
goto p373 p372
1
0 1
1
0 1 60 59
21
end_operator
begin_operator
goto p373 p374
1
0 1
1
0 1 60 61
21
end_operator
begin_operator
goto p373 p397
1
0 1
1
0 1 60 77
30
end_operator
begin_operator
goto p373 p398
1
0 1
1
0 1 60 78
21
end_operator
begin_operator
goto p373 p399
1
0 1
1
0 1 60 79
30
end_operator
begin_operator
goto p373 p423
1
0 1
1
0 1 60 105
42
end_operator
begin_operator
goto p374 p0
1
0 1
1
0 1 61 0
587
end_operator
begin_operator
goto p374 p324
1
0 1
1
0 1 61 46
42
end_operator
begin_operator
goto p374 p348
1
0 1
1
0 1 61 51
30
end_operator
begin_operator
goto p374 p349
1
0 1
1
0 1 61 52
21
end_operator
begin_operator
goto p374 p372
1
0 1
1
0 1 61 59
42
end_operator
begin_operator
goto p374 p373
1
0 1
1
0 1 61 60
21
end_operator
begin_operator
goto p374 p398
1
0 1
1
0 1 61 78
30
end_operator
begin_operator
goto p374 p399
1
0 1
1
0 1 61 79
21
end_operator
begin_operator
goto p374 p424
1
0 1
1
0 1 61 106
42
end_operator
begin_operator
goto p375 p0
1
0 1
1
0 1 62 0
314
end_operator
begin_operator
goto p375 p325
1
0 1
1
0 1 62 47
42
end_operator
begin_operator
goto p375 p350
1
0 1
1
0 1 62 54
21
end_operator
begin_operator
goto p375 p351
1
0 1
1
0 1 62 55
30
end_operator
begin_operator
goto p375 p352
1
0 1
1
0 1 62 56
47
end_operator
begin_operator
goto p375 p376
1
0 1
1
0 1 62 63
21
end_operator
begin_operator
goto p375 p377
1
0 1
1
0 1 62 64
42
end_operator
begin_operator
goto p375 p400
1
0 1
1
0 1 62 81
21
end_operator
begin_operator
goto p375 p401
1
0 1
1
0 1 62 82
30
end_operator
begin_operator
goto p376 p0
1
0 1
1
0 1 63 0
318
end_operator
begin_operator
goto p376 p350
1
0 1
1
0 1 63 54
30
end_operator
begin_operator
goto p376 p351
1
0 1
1
0 1 63 55
21
end_operator
begin_operator
goto p376 p352
1
0 1
1
0 1 63 56
30
end_operator
begin_operator
goto p376 p375
1
0 1
1
0 1 63 62
21
end_operator
begin_operator
goto p376 p377
1
0 1
1
0 1 63 64
21
end_operator
begin_operator
goto p376 p400
1
0 1
1
0 1 63 81
30
end_operator
begin_operator
goto p376 p401
1
0 1
1
0 1 63 82
21
end_operator
begin_operator
goto p376 p402
1
0 1
1
0 1 63 83
30
end_operator
begin_operator
goto p377 p0
1
0 1
1
0 1 64 0
321
end_operator
begin_operator
goto p377 p351
1
0 1
1
0 1 64 55
30
end_operator
begin_operator
goto p377 p352
1
0 1
1
0 1 64 56
21
end_operator
begin_operator
goto p377 p375
1
0 1
1
0 1 64 62
42
end_operator
begin_operator
goto p377 p376
1
0 1
1
0 1 64 63
21
end_operator
begin_operator
goto p377 p378
1
0 1
1
0 1 64 65
21
end_operator
begin_operator
goto p377 p401
1
0 1
1
0 1 64 82
30
end_operator
begin_operator
goto p377 p402
1
0 1
1
0 1 64 83
21
end_operator
begin_operator
goto p377 p403
1
0 1
1
0 1 64 84
30
end_operator
begin_operator
goto p378 p0
1
0 1
1
0 1 65 0
325
end_operator
begin_operator
goto p378 p352
1
0 1
1
0 1 65 56
30
end_operator
begin_operator
goto p378 p376
1
0 1
1
0 1 65 63
42
end_operator
begin_operator
goto p378 p377
1
0 1
1
0 1 65 64
21
end_operator
begin_operator
goto p378 p379
1
0 1
1
0 1 65 66
21
end_operator
begin_operator
goto p378 p380
1
0 1
1
0 1 65 68
42
end_operator
begin_operator
goto p378 p402
1
0 1
1
0 1 65 83
30
end_operator
begin_operator
goto p378 p403
1
0 1
1
0 1 65 84
21
end_operator
begin_operator
goto p378 p404
1
0 1
1
0 1 65 85
30
end_operator
begin_operator
goto p379 p0
1
0 1
1
0 1 66 0
328
end_operator
begin_operator
goto p379 p377
1
0 1
1
0 1 66 64
42
end_operator
begin_operator
goto p379 p378
1
0 1
1
0 1 66 65
21
end_operator
begin_operator
goto p379 p380
1
0 1
1
0 1 66 68
21
end_operator
begin_operator
goto p379 p381
1
0 1
1
0 1 66 69
42
end_operator
begin_operator
goto p379 p403
1
0 1
1
0 1 66 84
30
end_operator
begin_operator
goto p379 p404
1
0 1
1
0 1 66 85
21
end_operator
begin_operator
goto p379 p405
1
0 1
1
0 1 66 86
30
end_operator
begin_operator
goto p379 p406
1
0 1
1
0 1 66 87
47
end_operator
begin_operator
goto p38 p0
1
0 1
1
0 1 67 0
276
end_operator
begin_operator
goto p38 p12
1
0 1
1
0 1 67 4
30
end_operator
begin_operator
goto p38 p13
1
0 1
1
0 1 67 7
21
end_operator
begin_operator
goto p38 p14
1
0 1
1
0 1 67 8
30
end_operator
begin_operator
goto p38 p15
1
0 1
1
0 1 67 11
47
end_operator
begin_operator
goto p38 p36
1
0 1
1
0 1 67 57
42
end_operator
begin_operator
goto p38 p37
1
0 1
1
0 1 67 58
21
end_operator
begin_operator
goto p38 p39
1
0 1
1
0 1 67 71
21
end_operator
begin_operator
goto p38 p40
1
0 1
1
0 1 67 80
42
end_operator
begin_operator
goto p380 p0
1
0 1
1
0 1 68 0
331
end_operator
begin_operator
goto p380 p378
1
0 1
1
0 1 68 65
42
end_operator
begin_operator
goto p380 p379
1
0 1
1
0 1 68 66
21
end_operator
begin_operator
goto p380 p381
1
0 1
1
0 1 68 69
21
end_operator
begin_operator
goto p380 p382
1
0 1
1
0 1 68 70
42
end_operator
begin_operator
goto p380 p404
1
0 1
1
0 1 68 85
30
end_operator
begin_operator
goto p380 p405
1
0 1
1
0 1 68 86
21
end_operator
begin_operator
goto p380 p406
1
0 1
1
0 1 68 87
30
end_operator
begin_operator
goto p380 p407
1
0 1
1
0 1 68 88
47
end_operator
begin_operator
goto p381 p0
1
0 1
1
0 1 69 0
339
end_operator
begin_operator
goto p381 p379
1
0 1
1
0 1 69 66
42
end_operator
begin_operator
goto p381 p380
1
0 1
1
0 1 69 68
21
end_operator
begin_operator
goto p381 p382
1
0 1
1
0 1 69 70
21
end_operator
begin_operator
goto p381 p404
1
0 1
1
0 1 69 85
47
end_operator
begin_operator
goto p381 p405
1
0 1
1
0 1 69 86
30
end_operator
begin_operator
goto p381 p406
1
0 1
1
0 1 69 87
21
end_operator
begin_operator
goto p381 p407
1
0 1
1
0 1 69 88
30
end_operator
begin_operator
goto p381 p408
1
0 1
1
0 1 69 89
47
end_operator
begin_operator
goto p382 p0
1
0 1
1
0 1 70 0
347
end_operator
begin_operator
goto p382 p379
1
0 1
1
0 1 70 66
63
end_operator
begin_operator
goto p382 p380
1
0 1
1
0 1 70 68
42
end_operator
begin_operator
goto p382 p381
1
0 1
1
0 1 70 69
21
end_operator
begin_operator
goto p382 p405
1
0 1
1
0 1 70 86
47
end_operator
begin_operator
goto p382 p406
1
0 1
1
0 1 70 87
30
end_operator
begin_operator
goto p382 p407
1
0 1
1
0 1 70 88
21
end_operator
begin_operator
goto p382 p408
1
0 1
1
0 1 70 89
30
end_operator
begin_operator
goto p382 p409
1
0 1
1
0 1 70 90
47
end_operator
begin_operator
goto p39 p0
1
0 1
1
0 1 71 0
297
end_operator
begin_operator
goto p39 p12
1
0 1
1
0 1 71 4
47
end_operator
begin_operator
goto p39 p13
1
0 1
1
0 1 71 7
30
end_operator
begin_operator
goto p39 p14
1
0 1
1
0 1 71 8
21
end_operator
begin_operator
goto p39 p15
1
0 1
1
0 1 71 11
30
end_operator
begin_operator
goto p39 p16
1
0 1
1
0 1 71 13
47
end_operator
begin_operator
goto p39 p37
1
0 1
1
0 1 71 58
42
end_operator
begin_operator
goto p39 p38
1
0 1
1
0 1 71 67
21
end_operator
begin_operator
goto p39 p40
1
0 1
1
0 1 71 80
21
end_operator
begin_operator
goto p392 p0
1
0 1
1
0 1 72 0
479
end_operator
begin_operator
goto p392 p393
1
0 1
1
0 1 72 73
21
end_operator
begin_operator
goto p392 p394
1
0 1
1
0 1 72 74
42
end_operator
begin_operator
goto p392 p395
1
0 1
1
0 1 72 75
63
end_operator
begin_operator
goto p392 p415
1
0 1
1
0 1 72 96
47
end_operator
begin_operator
goto p392 p416
1
0 1
1
0 1 72 97
30
end_operator
begin_operator
goto p392 p417
1
0 1
1
0 1 72 98
21
end_operator
begin_operator
goto p392 p418
1
0 1
1
0 1 72 99
30
end_operator
begin_operator
goto p392 p419
1
0 1
1
0 1 72 100
47
end_operator
begin_operator
goto p393 p0
1
0 1
1
0 1 73 0
496
end_operator
begin_operator
goto p393 p392
1
0 1
1
0 1 73 72
21
end_operator
begin_operator
goto p393 p394
1
0 1
1
0 1 73 74
21
end_operator
begin_operator
goto p393 p395
1
0 1
1
0 1 73 75
42
end_operator
begin_operator
goto p393 p416
1
0 1
1
0 1 73 97
47
end_operator
begin_operator
goto p393 p417
1
0 1
1
0 1 73 98
30
end_operator
begin_operator
goto p393 p418
1
0 1
1
0 1 73 99
21
end_operator
begin_operator
goto p393 p419
1
0 1
1
0 1 73 100
30
end_operator
begin_operator
goto p393 p420
1
0 1
1
0 1 73 102
47
end_operator
begin_operator
goto p394 p0
1
0 1
1
0 1 74 0
513
end_operator
begin_operator
goto p394 p392
1
0 1
1
0 1 74 72
42
end_operator
begin_operator
goto p394 p393
1
0 1
1
0 1 74 73
21
end_operator
begin_operator
goto p394 p395
1
0 1
1
0 1 74 75
21
end_operator
begin_operator
goto p394 p396
1
0 1
1
0 1 74 76
42
end_operator
begin_operator
goto p394 p417
1
0 1
1
0 1 74 98
47
end_operator
begin_operator
goto p394 p418
1
0 1
1
0 1 74 99
30
end_operator
begin_operator
goto p394 p419
1
0 1
1
0 1 74 100
21
end_operator
begin_operator
goto p394 p420
1
0 1
1
0 1 74 102
30
end_operator
begin_operator
goto p395 p0
1
0 1
1
0 1 75 0
531
end_operator
begin_operator
goto p395 p393
1
0 1
1
0 1 75 73
42
end_operator
begin_operator
goto p395 p394
1
0 1
1
0 1 75 74
21
end_operator
begin_operator
goto p395 p396
1
0 1
1
0 1 75 76
21
end_operator
begin_operator
goto p395 p397
1
0 1
1
0 1 75 77
42
end_operator
begin_operator
goto p395 p418
1
0 1
1
0 1 75 99
47
end_operator
begin_operator
goto p395 p419
1
0 1
1
0 1 75 100
30
end_operator
begin_operator
goto p395 p420
1
0 1
1
0 1 75 102
21
end_operator
begin_operator
goto p395 p421
1
0 1
1
0 1 75 103
30
end_operator
begin_operator
goto p396 p0
1
0 1
1
0 1 76 0
548
end_operator
begin_operator
goto p396 p372
1
0 1
1
0 1 76 59
30
end_operator
begin_operator
goto p396 p394
1
0 1
1
0 1 76 74
42
end_operator
begin_operator
goto p396 p395
1
0 1
1
0 1 76 75
21
end_operator
begin_operator
goto p396 p397
1
0 1
1
0 1 76 77
21
end_operator
begin_operator
goto p396 p398
1
0 1
1
0 1 76 78
42
end_operator
begin_operator
goto p396 p420
1
0 1
1
0 1 76 102
30
end_operator
begin_operator
goto p396 p421
1
0 1
1
0 1 76 103
21
end_operator
begin_operator
goto p396 p422
1
0 1
1
0 1 76 104
30
end_operator
begin_operator
goto p397 p0
1
0 1
1
0 1 77 0
565
end_operator
begin_operator
goto p397 p372
1
0 1
1
0 1 77 59
21
end_operator
begin_operator
goto p397 p373
1
0 1
1
0 1 77 60
30
end_operator
begin_operator
goto p397 p396
1
0 1
1
0 1 77 76
21
end_operator
begin_operator
goto p397 p398
1
0 1
1
0 1 77 78
21
end_operator
begin_operator
goto p397 p399
1
0 1
1
0 1 77 79
42
end_operator
begin_operator
goto p397 p421
1
0 1
1
0 1 77 103
30
end_operator
begin_operator
goto p397 p422
1
0 1
1
0 1 77 104
21
end_operator
begin_operator
goto p397 p423
1
0 1
1
0 1 77 105
30
end_operator
begin_operator
goto p398 p0
1
0 1
1
0 1 78 0
582
end_operator
begin_operator
goto p398 p372
1
0 1
1
0 1 78 59
30
end_operator
begin_operator
goto p398 p373
1
0 1
1
0 1 78 60
21
end_operator
begin_operator
goto p398 p374
1
0 1
1
0 1 78 61
30
end_operator
begin_operator
goto p398 p397
1
0 1
1
0 1 78 77
21
end_operator
begin_operator
goto p398 p399
1
0 1
1
0 1 78 79
21
end_operator
begin_operator
goto p398 p422
1
0 1
1
0 1 78 104
30
end_operator
begin_operator
goto p398 p423
1
0 1
1
0 1 78 105
21
end_operator
begin_operator
goto p398 p424
1
0 1
1
0 1 78 106
30
end_operator
begin_operator
goto p399 p0
1
0 1
1
0 1 79 0
599
end_operator
begin_operator
goto p399 p349
1
0 1
1
0 1 79 52
42
end_operator
begin_operator
goto p399 p372
1
0 1
1
0 1 79 59
47
end_operator
begin_operator
goto p399 p373
1
0 1
1
0 1 79 60
30
end_operator
begin_operator
goto p399 p374
1
0 1
1
0 1 79 61
21
end_operator
begin_operator
goto p399 p397
1
0 1
1
0 1 79 77
42
end_operator
begin_operator
goto p399 p398
1
0 1
1
0 1 79 78
21
end_operator
begin_operator
goto p399 p423
1
0 1
1
0 1 79 105
30
end_operator
begin_operator
goto p399 p424
1
0 1
1
0 1 79 106
21
end_operator
begin_operator
goto p40 p0
1
0 1
1
0 1 80 0
318
end_operator
begin_operator
goto p40 p13
1
0 1
1
0 1 80 7
47
end_operator
begin_operator
goto p40 p14
1
0 1
1
0 1 80 8
30
end_operator
begin_operator
goto p40 p15
1
0 1
1
0 1 80 11
21
end_operator
begin_operator
goto p40 p16
1
0 1
1
0 1 80 13
30
end_operator
begin_operator
goto p40 p17
1
0 1
1
0 1 80 14
47
end_operator
begin_operator
goto p40 p38
1
0 1
1
0 1 80 67
42
end_operator
begin_operator
goto p40 p39
1
0 1
1
0 1 80 71
21
end_operator
begin_operator
goto p40 p42
1
0 1
1
0 1 80 101
42
end_operator
begin_operator
goto p400 p0
1
0 1
1
0 1 81 0
335
end_operator
begin_operator
goto p400 p350
1
0 1
1
0 1 81 54
42
end_operator
begin_operator
goto p400 p351
1
0 1
1
0 1 81 55
47
end_operator
begin_operator
goto p400 p352
1
0 1
1
0 1 81 56
59
end_operator
begin_operator
goto p400 p375
1
0 1
1
0 1 81 62
21
end_operator
begin_operator
goto p400 p376
1
0 1
1
0 1 81 63
30
end_operator
begin_operator
goto p400 p377
1
0 1
1
0 1 81 64
47
end_operator
begin_operator
goto p400 p401
1
0 1
1
0 1 81 82
21
end_operator
begin_operator
goto p400 p402
1
0 1
1
0 1 81 83
42
end_operator
begin_operator
goto p401 p0
1
0 1
1
0 1 82 0
339
end_operator
begin_operator
goto p401 p351
1
0 1
1
0 1 82 55
42
end_operator
begin_operator
goto p401 p352
1
0 1
1
0 1 82 56
47
end_operator
begin_operator
goto p401 p375
1
0 1
1
0 1 82 62
30
end_operator
begin_operator
goto p401 p376
1
0 1
1
0 1 82 63
21
end_operator
begin_operator
goto p401 p377
1
0 1
1
0 1 82 64
30
end_operator
begin_operator
goto p401 p400
1
0 1
1
0 1 82 81
21
end_operator
begin_operator
goto p401 p402
1
0 1
1
0 1 82 83
21
end_operator
begin_operator
goto p401 p403
1
0 1
1
0 1 82 84
42
end_operator
begin_operator
goto p402 p0
1
0 1
1
0 1 83 0
342
end_operator
begin_operator
goto p402 p352
1
0 1
1
0 1 83 56
42
end_operator
begin_operator
goto p402 p376
1
0 1
1
0 1 83 63
30
end_operator
begin_operator
goto p402 p377
1
0 1
1
0 1 83 64
21
end_operator
begin_operator
goto p402 p378
1
0 1
1
0 1 83 65
30
end_operator
begin_operator
goto p402 p400
1
0 1
1
0 1 83 81
42
end_operator
begin_operator
goto p402 p401
1
0 1
1
0 1 83 82
21
end_operator
begin_operator
goto p402 p403
1
0 1
1
0 1 83 84
21
end_operator
begin_operator
goto p402 p404
1
0 1
1
0 1 83 85
42
end_operator
begin_operator
goto p403 p0
1
0 1
1
0 1 84 0
345
end_operator
begin_operator
goto p403 p352
1
0 1
1
0 1 84 56
47
end_operator
begin_operator
goto p403 p377
1
0 1
1
0 1 84 64
30
end_operator
begin_operator
goto p403 p378
1
0 1
1
0 1 84 65
21
end_operator
begin_operator
goto p403 p379
1
0 1
1
0 1 84 66
30
end_operator
begin_operator
goto p403 p401
1
0 1
1
0 1 84 82
42
end_operator
begin_operator
goto p403 p402
1
0 1
1
0 1 84 83
21
end_operator
begin_operator
goto p403 p404
1
0 1
1
0 1 84 85
21
end_operator
begin_operator
goto p403 p405
1
0 1
1
0 1 84 86
42
end_operator
begin_operator
goto p404 p0
1
0 1
1
0 1 85 0
349
end_operator
begin_operator
goto p404 p377
1
0 1
1
0 1 85 64
47
end_operator
begin_operator
goto p404 p378
1
0 1
1
0 1 85 65
30
end_operator
begin_operator
goto p404 p379
1
0 1
1
0 1 85 66
21
end_operator
begin_operator
goto p404 p380
1
0 1
1
0 1 85 68
30
end_operator
begin_operator
goto p404 p402
1
0 1
1
0 1 85 83
42
end_operator
begin_operator
goto p404 p403
1
0 1
1
0 1 85 84
21
end_operator
begin_operator
goto p404 p405
1
0 1
1
0 1 85 86
21
end_operator
begin_operator
goto p404 p406
1
0 1
1
0 1 85 87
42
end_operator
begin_operator
goto p405 p0
1
0 1
1
0 1 86 0
352
end_operator
begin_operator
goto p405 p378
1
0 1
1
0 1 86 65
47
end_operator
begin_operator
goto p405 p379
1
0 1
1
0 1 86 66
30
end_operator
begin_operator
goto p405 p380
1
0 1
1
0 1 86 68
21
end_operator
begin_operator
goto p405 p381
1
0 1
1
0 1 86 69
30
end_operator
begin_operator
goto p405 p403
1
0 1
1
0 1 86 84
42
end_operator
begin_operator
goto p405 p404
1
0 1
1
0 1 86 85
21
end_operator
begin_operator
goto p405 p406
1
0 1
1
0 1 86 87
21
end_operator
begin_operator
goto p405 p407
1
0 1
1
0 1 86 88
42
end_operator
begin_operator
goto p406 p0
1
0 1
1
0 1 87 0
359
end_operator
begin_operator
goto p406 p379
1
0 1
1
0 1 87 66
47
end_operator
begin_operator
goto p406 p380
1
0 1
1
0 1 87 68
30
end_operator
begin_operator
goto p406 p381
1
0 1
1
0 1 87 69
21
end_operator
begin_operator
goto p406 p382
1
0 1
1
0 1 87 70
30
end_operator
begin_operator
goto p406 p404
1
0 1
1
0 1 87 85
42
end_operator
begin_operator
goto p406 p405
1
0 1
1
0 1 87 86
21
end_operator
begin_operator
goto p406 p407
1
0 1
1
0 1 87 88
21
end_operator
begin_operator
goto p406 p408
1
0 1
1
0 1 87 89
42
end_operator
begin_operator
goto p407 p0
1
0 1
1
0 1 88 0
367
end_operator
begin_operator
goto p407 p380
1
0 1
1
0 1 88 68
47
end_operator
begin_operator
goto p407 p381
1
0 1
1
0 1 88 69
30
end_operator
begin_operator
goto p407 p382
1
0 1
1
0 1 88 70
21
end_operator
begin_operator
goto p407 p404
1
0 1
1
0 1 88 85
63
end_operator
begin_operator
goto p407 p405
1
0 1
1
0 1 88 86
42
end_operator
begin_operator
goto p407 p406
1
0 1
1
0 1 88 87
21
end_operator
begin_operator
goto p407 p408
1
0 1
1
0 1 88 89
21
end_operator
begin_operator
goto p407 p409
1
0 1
1
0 1 88 90
42
end_operator
begin_operator
goto p408 p0
1
0 1
1
0 1 89 0
375
end_operator
begin_operator
goto p408 p381
1
0 1
1
0 1 89 69
47
end_operator
begin_operator
goto p408 p382
1
0 1
1
0 1 89 70
30
end_operator
begin_operator
goto p408 p405
1
0 1
1
0 1 89 86
63
end_operator
begin_operator
goto p408 p406
1
0 1
1
0 1 89 87
42
end_operator
begin_operator
goto p408 p407
1
0 1
1
0 1 89 88
21
end_operator
begin_operator
goto p408 p409
1
0 1
1
0 1 89 90
21
end_operator
begin_operator
goto p408 p410
1
0 1
1
0 1 89 91
42
end_operator
begin_operator
goto p408 p411
1
0 1
1
0 1 89 92
63
end_operator
begin_operator
goto p409 p0
1
0 1
1
0 1 90 0
387
end_operator
begin_operator
goto p409 p381
1
0 1
1
0 1 90 69
66
end_operator
begin_operator
goto p409 p382
1
0 1
1
0 1 90 70
47
end_operator
begin_operator
goto p409 p406
1
0 1
1
0 1 90 87
63
end_operator
begin_operator
goto p409 p407
1
0 1
1
0 1 90 88
42
end_operator
begin_operator
goto p409 p408
1
0 1
1
0 1 90 89
21
end_operator
begin_operator
goto p409 p410
1
0 1
1
0 1 90 91
21
end_operator
begin_operator
goto p409 p411
1
0 1
1
0 1 90 92
42
end_operator
begin_operator
goto p409 p412
1
0 1
1
0 1 90 93
63
end_operator
begin_operator
goto p410 p0
1
0 1
1
0 1 91 0
400
end_operator
begin_operator
goto p410 p382
1
0 1
1
0 1 91 70
66
end_operator
begin_operator
goto p410 p406
1
0 1
1
0 1 91 87
84
end_operator
begin_operator
goto p410 p407
1
0 1
1
0 1 91 88
63
end_operator
begin_operator
goto p410 p408
1
0 1
1
0 1 91 89
42
end_operator
begin_operator
goto p410 p409
1
0 1
1
0 1 91 90
21
end_operator
begin_operator
goto p410 p411
1
0 1
1
0 1 91 92
21
end_operator
begin_operator
goto p410 p412
1
0 1
1
0 1 91 93
42
end_operator
begin_operator
goto p410 p413
1
0 1
1
0 1 91 94
63
end_operator
begin_operator
goto p411 p0
1
0 1
1
0 1 92 0
412
end_operator
begin_operator
goto p411 p407
1
0 1
1
0 1 92 88
84
end_operator
begin_operator
goto p411 p408
1
0 1
1
0 1 92 89
63
end_operator
begin_operator
goto p411 p409
1
0 1
1
0 1 92 90
42
end_operator
begin_operator
goto p411 p410
1
0 1
1
0 1 92 91
21
end_operator
begin_operator
goto p411 p412
1
0 1
1
0 1 92 93
21
end_operator
begin_operator
goto p411 p413
1
0 1
1
0 1 92 94
42
end_operator
begin_operator
goto p411 p414
1
0 1
1
0 1 92 95
63
end_operator
begin_operator
goto p411 p415
1
0 1
1
0 1 92 96
84
end_operator
begin_operator
goto p412 p0
1
0 1
1
0 1 93 0
424
end_operator
begin_operator
goto p412 p408
1
0 1
1
0 1 93 89
84
end_operator
begin_operator
goto p412 p409
1
0 1
1
0 1 93 90
63
end_operator
begin_operator
goto p412 p410
1
0 1
1
0 1 93 91
42
end_operator
begin_operator
goto p412 p411
1
0 1
1
0 1 93 92
21
end_operator
begin_operator
goto p412 p413
1
0 1
1
0 1 93 94
21
end_operator
begin_operator
goto p412 p414
1
0 1
1
0 1 93 95
42
end_operator
begin_operator
goto p412 p415
1
0 1
1
0 1 93 96
63
end_operator
begin_operator
goto p412 p416
1
0 1
1
0 1 93 97
84
end_operator
begin_operator
goto p413 p0
1
0 1
1
0 1 94 0
437
end_operator
begin_operator
goto p413 p409
1
0 1
1
0 1 94 90
84
end_operator
begin_operator
goto p413 p410
1
0 1
1
0 1 94 91
63
end_operator
begin_operator
goto p413 p411
1
0 1
1
0 1 94 92
42
end_operator
begin_operator
goto p413 p412
1
0 1
1
0 1 94 93
21
end_operator
begin_operator
goto p413 p414
1
0 1
1
0 1 94 95
21
end_operator
begin_operator
goto p413 p415
1
0 1
1
0 1 94 96
42
end_operator
begin_operator
goto p413 p416
1
0 1
1
0 1 94 97
63
end_operator
begin_operator
goto p413 p417
1
0 1
1
0 1 94 98
84
end_operator
begin_operator
goto p414 p0
1
0 1
1
0 1 95 0
449
end_operator
begin_operator
goto p414 p392
1
0 1
1
0 1 95 72
66
end_operator
begin_operator
goto p414 p410
1
0 1
1
0 1 95 91
84
end_operator
begin_operator
goto p414 p411
1
0 1
1
0 1 95 92
63
end_operator
begin_operator
goto p414 p412
1
0 1
1
0 1 95 93
42
end_operator
begin_operator
goto p414 p413
1
0 1
1
0 1 95 94
21
end_operator
begin_operator
goto p414 p415
1
0 1
1
0 1 95 96
21
end_operator
begin_operator
goto p414 p416
1
0 1
1
0 1 95 97
42
end_operator
begin_operator
goto p414 p417
1
0 1
1
0 1 95 98
63
end_operator
begin_operator
goto p415 p0
1
0 1
1
0 1 96 0
462
end_operator
begin_operator
goto p415 p392
1
0 1
1
0 1 96 72
47
end_operator
begin_operator
goto p415 p393
1
0 1
1
0 1 96 73
66
end_operator
begin_operator
goto p415 p412
1
0 1
1
0 1 96 93
63
end_operator
begin_operator
goto p415 p413
1
0 1
1
0 1 96 94
42
end_operator
begin_operator
goto p415 p414
1
0 1
1
0 1 96 95
21
end_operator
begin_operator
goto p415 p416
1
0 1
1
0 1 96 97
21
end_operator
begin_operator
goto p415 p417
1
0 1
1
0 1 96 98
42
end_operator
begin_operator
goto p415 p418
1
0 1
1
0 1 96 99
63
end_operator
begin_operator
goto p416 p0
1
0 1
1
0 1 97 0
474
end_operator
begin_operator
goto p416 p392
1
0 1
1
0 1 97 72
30
end_operator
begin_operator
goto p416 p393
1
0 1
1
0 1 97 73
47
end_operator
begin_operator
goto p416 p413
1
0 1
1
0 1 97 94
63
end_operator
begin_operator
goto p416 p414
1
0 1
1
0 1 97 95
42
end_operator
begin_operator
goto p416 p415
1
0 1
1
0 1 97 96
21
end_operator
begin_operator
goto p416 p417
1
0 1
1
0 1 97 98
21
end_operator
begin_operator
goto p416 p418
1
0 1
1
0 1 97 99
42
end_operator
begin_operator
goto p416 p419
1
0 1
1
0 1 97 100
63
end_operator
begin_operator
goto p417 p0
1
0 1
1
0 1 98 0
491
end_operator
begin_operator
goto p417 p392
1
0 1
1
0 1 98 72
21
end_operator
begin_operator
goto p417 p393
1
0 1
1
0 1 98 73
30
end_operator
begin_operator
goto p417 p394
1
0 1
1
0 1 98 74
47
end_operator
begin_operator
goto p417 p414
1
0 1
1
0 1 98 95
63
end_operator
begin_operator
goto p417 p415
1
0 1
1
0 1 98 96
42
end_operator
begin_operator
goto p417 p416
1
0 1
1
0 1 98 97
21
end_operator
begin_operator
goto p417 p418
1
0 1
1
0 1 98 99
21
end_operator
begin_operator
goto p417 p419
1
0 1
1
0 1 98 100
42
end_operator
begin_operator
goto p418 p0
1
0 1
1
0 1 99 0
509
end_operator
begin_operator
goto p418 p392
1
0 1
1
0 1 99 72
30
end_operator
begin_operator
goto p418 p393
1
0 1
1
0 1 99 73
21
end_operator
begin_operator
goto p418 p394
1
0 1
1
0 1 99 74
30
end_operator
begin_operator
goto p418 p395
1
0 1
1
0 1 99 75
47
end_operator
begin_operator
goto p418 p416
1
0 1
1
0 1 99 97
42
end_operator
begin_operator
goto p418 p417
1
0 1
1
0 1 99 98
21
end_operator
begin_operator
goto p418 p419
1
0 1
1
0 1 99 100
21
end_operator
begin_operator
goto p418 p420
1
0 1
1
0 1 99 102
42
end_operator
begin_operator
goto p419 p0
1
0 1
1
0 1 100 0
526
end_operator
begin_operator
goto p419 p393
1
0 1
1
0 1 100 73
30
end_operator
begin_operator
goto p419 p394
1
0 1
1
0 1 100 74
21
end_operator
begin_operator
goto p419 p395
1
0 1
1
0 1 100 75
30
end_operator
begin_operator
goto p419 p396
1
0 1
1
0 1 100 76
47
end_operator
begin_operator
goto p419 p417
1
0 1
1
0 1 100 98
42
end_operator
begin_operator
goto p419 p418
1
0 1
1
0 1 100 99
21
end_operator
begin_operator
goto p419 p420
1
0 1
1
0 1 100 102
21
end_operator
begin_operator
goto p419 p421
1
0 1
1
0 1 100 103
42
end_operator
begin_operator
goto p42 p0
1
0 1
1
0 1 101 0
360
end_operator
begin_operator
goto p42 p15
1
0 1
1
0 1 101 11
47
end_operator
begin_operator
goto p42 p16
1
0 1
1
0 1 101 13
30
end_operator
begin_operator
goto p42 p17
1
0 1
1
0 1 101 14
21
end_operator
begin_operator
goto p42 p18
1
0 1
1
0 1 101 18
30
end_operator
begin_operator
goto p42 p19
1
0 1
1
0 1 101 19
47
end_operator
begin_operator
goto p42 p40
1
0 1
1
0 1 101 80
42
end_operator
begin_operator
goto p42 p43
1
0 1
1
0 1 101 107
21
end_operator
begin_operator
goto p42 p44
1
0 1
1
0 1 101 108
42
end_operator
begin_operator
goto p420 p0
1
0 1
1
0 1 102 0
543
end_operator
begin_operator
goto p420 p394
1
0 1
1
0 1 102 74
30
end_operator
begin_operator
goto p420 p395
1
0 1
1
0 1 102 75
21
end_operator
begin_operator
goto p420 p396
1
0 1
1
0 1 102 76
30
end_operator
begin_operator
goto p420 p397
1
0 1
1
0 1 102 77
47
end_operator
begin_operator
goto p420 p418
1
0 1
1
0 1 102 99
42
end_operator
begin_operator
goto p420 p419
1
0 1
1
0 1 102 100
21
end_operator
begin_operator
goto p420 p421
1
0 1
1
0 1 102 103
21
end_operator
begin_operator
goto p420 p422
1
0 1
1
0 1 102 104
42
end_operator
begin_operator
goto p421 p0
1
0 1
1
0 1 103 0
560
end_operator
begin_operator
goto p421 p372
1
0 1
1
0 1 103 59
47
end_operator
begin_operator
goto p421 p395
1
0 1
1
0 1 103 75
30
end_operator
begin_operator
goto p421 p396
1
0 1
1
0 1 103 76
21
end_operator
begin_operator
goto p421 p397
1
0 1
1
0 1 103 77
30
end_operator
begin_operator
goto p421 p419
1
0 1
1
0 1 103 100
42
end_operator
begin_operator
goto p421 p420
1
0 1
1
0 1 103 102
21
end_operator
begin_operator
goto p421 p422
1
0 1
1
0 1 103 104
21
end_operator
begin_operator
goto p421 p423
1
0 1
1
0 1 103 105
42
end_operator
begin_operator
goto p422 p0
1
0 1
1
0 1 104 0
577
end_operator
begin_operator
goto p422 p372
1
0 1
1
0 1 104 59
42
end_operator
begin_operator
goto p422 p396
1
0 1
1
0 1 104 76
30
end_operator
begin_operator
goto p422 p397
1
0 1
1
0 1 104 77
21
end_operator
begin_operator
goto p422 p398
1
0 1
1
0 1 104 78
30
end_operator
begin_operator
goto p422 p420
1
0 1
1
0 1 104 102
42
end_operator
begin_operator
goto p422 p421
1
0 1
1
0 1 104 103
21
end_operator
begin_operator
goto p422 p423
1
0 1
1
0 1 104 105
21
end_operator
begin_operator
goto p422 p424
1
0 1
1
0 1 104 106
42
end_operator
begin_operator
goto p423 p0
1
0 1
1
0 1 105 0
595
end_operator
begin_operator
goto p423 p372
1
0 1
1
0 1 105 59
47
end_operator
begin_operator
goto p423 p373
1
0 1
1
0 1 105 60
42
end_operator
begin_operator
goto p423 p397
1
0 1
1
0 1 105 77
30
end_operator
begin_operator
goto p423 p398
1
0 1
1
0 1 105 78
21
end_operator
begin_operator
goto p423 p399
1
0 1
1
0 1 105 79
30
end_operator
begin_operator
goto p423 p421
1
0 1
1
0 1 105 103
42
end_operator
begin_operator
goto p423 p422
1
0 1
1
0 1 105 104
21
end_operator
begin_operator
goto p423 p424
1
0 1
1
0 1 105 106
21
end_operator
begin_operator
goto p424 p0
1
0 1
1
0 1 106 0
612
end_operator
begin_operator
goto p424 p372
1
0 1
1
0 1 106 59
59
end_operator
begin_operator
goto p424 p373
1
0 1
1
0 1 106 60
47
end_operator
begin_operator
goto p424 p374
1
0 1
1
0 1 106 61
42
end_operator
begin_operator
goto p424 p397
1
0 1
1
0 1 106 77
47
end_operator
begin_operator
goto p424 p398
1
0 1
1
0 1 106 78
30
end_operator
begin_operator
goto p424 p399
1
0 1
1
0 1 106 79
21
end_operator
begin_operator
goto p424 p422
1
0 1
1
0 1 106 104
42
end_operator
begin_operator
goto p424 p423
1
0 1
1
0 1 106 105
21
end_operator
begin_operator
goto p43 p0
1
0 1
1
0 1 107 0
381
end_operator
begin_operator
goto p43 p16
1
0 1
1
0 1 107 13
47
end_operator
begin_operator
goto p43 p17
1
0 1
1
0 1 107 14
30
end_operator
begin_operator
goto p43 p18
1
0 1
1
0 1 107 18
21
end_operator
begin_operator
goto p43 p19
1
0 1
1
0 1 107 19
30
end_operator
begin_operator
goto p43 p20
1
0 1
1
0 1 107 22
47
end_operator
begin_operator
goto p43 p42
1
0 1
1
0 1 107 101
21
end_operator
begin_operator
goto p43 p44
1
0 1
1
0 1 107 108
21
end_operator
begin_operator
goto p43 p45
1
0 1
1
0 1 107 109
42
end_operator
begin_operator
goto p44 p0
1
0 1
1
0 1 108 0
402
end_operator
begin_operator
goto p44 p17
1
0 1
1
0 1 108 14
47
end_operator
begin_operator
goto p44 p18
1
0 1
1
0 1 108 18
30
end_operator
begin_operator
goto p44 p19
1
0 1
1
0 1 108 19
21
end_operator
begin_operator
goto p44 p20
1
0 1
1
0 1 108 22
30
end_operator
begin_operator
goto p44 p42
1
0 1
1
0 1 108 101
42
end_operator
begin_operator
goto p44 p43
1
0 1
1
0 1 108 107
21
end_operator
begin_operator
goto p44 p45
1
0 1
1
0 1 108 109
21
end_operator
begin_operator
goto p44 p46
1
0 1
1
0 1 108 110
42
end_operator
begin_operator
goto p45 p0
1
0 1
1
0 1 109 0
422
end_operator
begin_operator
goto p45 p18
1
0 1
1
0 1 109 18
47
end_operator
begin_operator
goto p45 p19
1
0 1
1
0 1 109 19
30
end_operator
begin_operator
goto p45 p20
1
0 1
1
0 1 109 22
21
end_operator
begin_operator
goto p45 p21
1
0 1
1
0 1 109 24
30
end_operator
begin_operator
goto p45 p43
1
0 1
1
0 1 109 107
42
end_operator
begin_operator
goto p45 p44
1
0 1
1
0 1 109 108
21
end_operator
begin_operator
goto p45 p46
1
0 1
1
0 1 109 110
21
end_operator
begin_operator
goto p45 p47
1
0 1
1
0 1 109 111
42
end_operator
begin_operator
goto p46 p0
1
0 1
1
0 1 110 0
443
end_operator
begin_operator
goto p46 p20
1
0 1
1
0 1 110 22
30
end_operator
begin_operator
goto p46 p21
1
0 1
1
0 1 110 24
21
end_operator
begin_operator
goto p46 p22
1
0 1
1
0 1 110 25
30
end_operator
begin_operator
goto p46 p44
1
0 1
1
0 1 110 108
42
end_operator
begin_operator
goto p46 p45
1
0 1
1
0 1 110 109
21
end_operator
begin_operator
goto p46 p47
1
0 1
1
0 1 110 111
21
end_operator
begin_operator
goto p46 p48
1
0 1
1
0 1 110 112
42
end_operator
begin_operator
goto p46 p72
1
0 1
1
0 1 110 120
30
end_operator
begin_operator
goto p47 p0
1
0 1
1
0 1 111 0
464
end_operator
begin_operator
goto p47 p21
1
0 1
1
0 1 111 24
30
end_operator
begin_operator
goto p47 p22
1
0 1
1
0 1 111 25
21
end_operator
begin_operator
goto p47 p23
1
0 1
1
0 1 111 29
30
end_operator
begin_operator
goto p47 p46
1
0 1
1
0 1 111 110
21
end_operator
begin_operator
goto p47 p48
1
0 1
1
0 1 111 112
21
end_operator
begin_operator
goto p47 p49
1
0 1
1
0 1 111 113
42
end_operator
begin_operator
goto p47 p72
1
0 1
1
0 1 111 120
21
end_operator
begin_operator
goto p47 p73
1
0 1
1
0 1 111 121
30
end_operator
begin_operator
goto p48 p0
1
0 1
1
0 1 112 0
485
end_operator
begin_operator
goto p48 p22
1
0 1
1
0 1 112 25
30
end_operator
begin_operator
goto p48 p23
1
0 1
1
0 1 112 29
21
end_operator
begin_operator
goto p48 p24
1
0 1
1
0 1 112 30
30
end_operator
begin_operator
goto p48 p47
1
0 1
1
0 1 112 111
21
end_operator
begin_operator
goto p48 p49
1
0 1
1
0 1 112 113
21
end_operator
begin_operator
goto p48 p72
1
0 1
1
0 1 112 120
30
end_operator
begin_operator
goto p48 p73
1
0 1
1
0 1 112 121
21
end_operator
begin_operator
goto p48 p74
1
0 1
1
0 1 112 122
30
end_operator
begin_operator
goto p49 p0
1
0 1
1
0 1 113 0
506
end_operator
begin_operator
goto p49 p23
1
0 1
1
0 1 113 29
30
end_operator
begin_operator
goto p49 p24
1
0 1
1
0 1 113 30
21
end_operator
begin_operator
goto p49 p47
1
0 1
1
0 1 113 111
42
end_operator
begin_operator
goto p49 p48
1
0 1
1
0 1 113 112
21
end_operator
begin_operator
goto p49 p72
1
0 1
1
0 1 113 120
47
end_operator
begin_operator
goto p49 p73
1
0 1
1
0 1 113 121
30
end_operator
begin_operator
goto p49 p74
1
0 1
1
0 1 113 122
21
end_operator
begin_operator
goto p49 p99
1
0 1
1
0 1 113 130
42
end_operator
begin_operator
goto p54 p0
1
0 1
1
0 1 114 0
94
end_operator
begin_operator
goto p54 p105
1
0 1
1
0 1 114 2
47
end_operator
begin_operator
goto p54 p3
1
0 1
1
0 1 114 41
47
end_operator
begin_operator
goto p54 p32
1
0 1
1
0 1 114 44
66
end_operator
begin_operator
goto p54 p56
1
0 1
1
0 1 114 115
42
end_operator
begin_operator
goto p54 p57
1
0 1
1
0 1 114 116
63
end_operator
begin_operator
goto p54 p79
1
0 1
1
0 1 114 123
21
end_operator
begin_operator
goto p54 p81
1
0 1
1
0 1 114 125
47
end_operator
begin_operator
goto p54 p82
1
0 1
1
0 1 114 126
66
end_operator
begin_operator
goto p56 p0
1
0 1
1
0 1 115 0
133
end_operator
begin_operator
goto p56 p32
1
0 1
1
0 1 115 44
30
end_operator
begin_operator
goto p56 p33
1
0 1
1
0 1 115 49
47
end_operator
begin_operator
goto p56 p54
1
0 1
1
0 1 115 114
42
end_operator
begin_operator
goto p56 p57
1
0 1
1
0 1 115 116
21
end_operator
begin_operator
goto p56 p58
1
0 1
1
0 1 115 117
42
end_operator
begin_operator
goto p56 p79
1
0 1
1
0 1 115 123
47
end_operator
begin_operator
goto p56 p81
1
0 1
1
0 1 115 125
21
end_operator
begin_operator
goto p56 p82
1
0 1
1
0 1 115 126
30
end_operator
begin_operator
goto p57 p0
1
0 1
1
0 1 116 0
153
end_operator
begin_operator
goto p57 p32
1
0 1
1
0 1 116 44
21
end_operator
begin_operator
goto p57 p33
1
0 1
1
0 1 116 49
30
end_operator
begin_operator
goto p57 p56
1
0 1
1
0 1 116 115
21
end_operator
begin_operator
goto p57 p58
1
0 1
1
0 1 116 117
21
end_operator
begin_operator
goto p57 p59
1
0 1
1
0 1 116 118
42
end_operator
begin_operator
goto p57 p81
1
0 1
1
0 1 116 125
30
end_operator
begin_operator
goto p57 p82
1
0 1
1
0 1 116 126
21
end_operator
begin_operator
goto p57 p83
1
0 1
1
0 1 116 127
30
end_operator
begin_operator
goto p58 p0
1
0 1
1
0 1 117 0
174
end_operator
begin_operator
goto p58 p32
1
0 1
1
0 1 117 44
30
end_operator
begin_operator
goto p58 p33
1
0 1
1
0 1 117 49
21
end_operator
begin_operator
goto p58 p34
1
0 1
1
0 1 117 50
30
end_operator
begin_operator
goto p58 p56
1
0 1
1
0 1 117 115
42
end_operator
begin_operator
goto p58 p57
1
0 1
1
0 1 117 116
21
end_operator
begin_operator
goto p58 p59
1
0 1
1
0 1 117 118
21
end_operator
begin_operator
goto p58 p82
1
0 1
1
0 1 117 126
30
end_operator
begin_operator
goto p58 p83
1
0 1
1
0 1 117 127
21
end_operator
begin_operator
goto p59 p0
1
0 1
1
0 1 118 0
195
end_operator
begin_operator
goto p59 p10
1
0 1
1
0 1 118 1
47
end_operator
begin_operator
goto p59 p33
1
0 1
1
0 1 118 49
30
end_operator
begin_operator
goto p59 p34
1
0 1
1
0 1 118 50
21
end_operator
begin_operator
goto p59 p35
1
0 1
1
0 1 118 53
30
end_operator
begin_operator
goto p59 p57
1
0 1
1
0 1 118 116
42
end_operator
begin_operator
goto p59 p58
1
0 1
1
0 1 118 117
21
end_operator
begin_operator
goto p59 p83
1
0 1
1
0 1 118 127
30
end_operator
begin_operator
goto p59 p9
1
0 1
1
0 1 118 128
42
end_operator
begin_operator
goto p7 p0
1
0 1
1
0 1 119 0
147
end_operator
begin_operator
goto p7 p32
1
0 1
1
0 1 119 44
21
end_operator
begin_operator
goto p7 p33
1
0 1
1
0 1 119 49
30
end_operator
begin_operator
goto p7 p34
1
0 1
1
0 1 119 50
47
end_operator
begin_operator
goto p7 p56
1
0 1
1
0 1 119 115
47
end_operator
begin_operator
goto p7 p57
1
0 1
1
0 1 119 116
42
end_operator
begin_operator
goto p7 p58
1
0 1
1
0 1 119 117
47
end_operator
begin_operator
goto p7 p8
1
0 1
1
0 1 119 124
21
end_operator
begin_operator
goto p7 p9
1
0 1
1
0 1 119 128
42
end_operator
begin_operator
goto p72 p0
1
0 1
1
0 1 120 0
468
end_operator
begin_operator
goto p72 p21
1
0 1
1
0 1 120 24
47
end_operator
begin_operator
goto p72 p22
1
0 1
1
0 1 120 25
42
end_operator
begin_operator
goto p72 p46
1
0 1
1
0 1 120 110
30
end_operator
begin_operator
goto p72 p47
1
0 1
1
0 1 120 111
21
end_operator
begin_operator
goto p72 p48
1
0 1
1
0 1 120 112
30
end_operator
begin_operator
goto p72 p73
1
0 1
1
0 1 120 121
21
end_operator
begin_operator
goto p72 p74
1
0 1
1
0 1 120 122
42
end_operator
begin_operator
goto p72 p98
1
0 1
1
0 1 120 129
30
end_operator
begin_operator
goto p73 p0
1
0 1
1
0 1 121 0
489
end_operator
begin_operator
goto p73 p23
1
0 1
1
0 1 121 29
42
end_operator
begin_operator
goto p73 p47
1
0 1
1
0 1 121 111
30
end_operator
begin_operator
goto p73 p48
1
0 1
1
0 1 121 112
21
end_operator
begin_operator
goto p73 p49
1
0 1
1
0 1 121 113
30
end_operator
begin_operator
goto p73 p72
1
0 1
1
0 1 121 120
21
end_operator
begin_operator
goto p73 p74
1
0 1
1
0 1 121 122
21
end_operator
begin_operator
goto p73 p98
1
0 1
1
0 1 121 129
21
end_operator
begin_operator
goto p73 p99
1
0 1
1
0 1 121 130
30
end_operator
begin_operator
goto p74 p0
1
0 1
1
0 1 122 0
510
end_operator
begin_operator
goto p74 p124
1
0 1
1
0 1 122 6
42
end_operator
begin_operator
goto p74 p24
1
0 1
1
0 1 122 30
42
end_operator
begin_operator
goto p74 p48
1
0 1
1
0 1 122 112
30
end_operator
begin_operator
goto p74 p49
1
0 1
1
0 1 122 113
21
end_operator
begin_operator
goto p74 p72
1
0 1
1
0 1 122 120
42
end_operator
begin_operator
goto p74 p73
1
0 1
1
0 1 122 121
21
end_operator
begin_operator
goto p74 p98
1
0 1
1
0 1 122 129
30
end_operator
begin_operator
goto p74 p99
1
0 1
1
0 1 122 130
21
end_operator
begin_operator
goto p79 p0
1
0 1
1
0 1 123 0
106
end_operator
begin_operator
goto p79 p105
1
0 1
1
0 1 123 2
30
end_operator
begin_operator
goto p79 p3
1
0 1
1
0 1 123 41
66
end_operator
begin_operator
goto p79 p32
1
0 1
1
0 1 123 44
76
end_operator
begin_operator
goto p79 p54
1
0 1
1
0 1 123 114
21
end_operator
begin_operator
goto p79 p56
1
0 1
1
0 1 123 115
47
end_operator
begin_operator
goto p79 p57
1
0 1
1
0 1 123 116
66
end_operator
begin_operator
goto p79 p81
1
0 1
1
0 1 123 125
42
end_operator
begin_operator
goto p79 p82
1
0 1
1
0 1 123 126
63
end_operator
begin_operator
goto p8 p0
1
0 1
1
0 1 124 0
168
end_operator
begin_operator
goto p8 p10
1
0 1
1
0 1 124 1
42
end_operator
begin_operator
goto p8 p32
1
0 1
1
0 1 124 44
30
end_operator
begin_operator
goto p8 p33
1
0 1
1
0 1 124 49
21
end_operator
begin_operator
goto p8 p34
1
0 1
1
0 1 124 50
30
end_operator
begin_operator
goto p8 p35
1
0 1
1
0 1 124 53
47
end_operator
begin_operator
goto p8 p58
1
0 1
1
0 1 124 117
42
end_operator
begin_operator
goto p8 p7
1
0 1
1
0 1 124 119
21
end_operator
begin_operator
goto p8 p9
1
0 1
1
0 1 124 128
21
end_operator
begin_operator
goto p81 p0
1
0 1
1
0 1 125 0
141
end_operator
begin_operator
goto p81 p105
1
0 1
1
0 1 125 2
30
end_operator
begin_operator
goto p81 p54
1
0 1
1
0 1 125 114
47
end_operator
begin_operator
goto p81 p56
1
0 1
1
0 1 125 115
21
end_operator
begin_operator
goto p81 p57
1
0 1
1
0 1 125 116
30
end_operator
begin_operator
goto p81 p58
1
0 1
1
0 1 125 117
47
end_operator
begin_operator
goto p81 p79
1
0 1
1
0 1 125 123
42
end_operator
begin_operator
goto p81 p82
1
0 1
1
0 1 125 126
21
end_operator
begin_operator
goto p81 p83
1
0 1
1
0 1 125 127
42
end_operator
begin_operator
goto p82 p0
1
0 1
1
0 1 126 0
160
end_operator
begin_operator
goto p82 p32
1
0 1
1
0 1 126 44
42
end_operator
begin_operator
goto p82 p33
1
0 1
1
0 1 126 49
47
end_operator
begin_operator
goto p82 p56
1
0 1
1
0 1 126 115
30
end_operator
begin_operator
goto p82 p57
1
0 1
1
0 1 126 116
21
end_operator
begin_operator
goto p82 p58
1
0 1
1
0 1 126 117
30
end_operator
begin_operator
goto p82 p59
1
0 1
1
0 1 126 118
47
end_operator
begin_operator
goto p82 p81
1
0 1
1
0 1 126 125
21
end_operator
begin_operator
goto p82 p83
1
0 1
1
0 1 126 127
21
end_operator
begin_operator
goto p83 p0
1
0 1
1
0 1 127 0
179
end_operator
begin_operator
goto p83 p32
1
0 1
1
0 1 127 44
47
end_operator
begin_operator
goto p83 p33
1
0 1
1
0 1 127 49
42
end_operator
begin_operator
goto p83 p56
1
0 1
1
0 1 127 115
47
end_operator
begin_operator
goto p83 p57
1
0 1
1
0 1 127 116
30
end_operator
begin_operator
goto p83 p58
1
0 1
1
0 1 127 117
21
end_operator
begin_operator
goto p83 p59
1
0 1
1
0 1 127 118
30
end_operator
begin_operator
goto p83 p81
1
0 1
1
0 1 127 125
42
end_operator
begin_operator
goto p83 p82
1
0 1
1
0 1 127 126
21
end_operator
begin_operator
goto p9 p0
1
0 1
1
0 1 128 0
189
end_operator
begin_operator
goto p9 p10
1
0 1
1
0 1 128 1
21
end_operator
begin_operator
goto p9 p11
1
0 1
1
0 1 128 3
42
end_operator
begin_operator
goto p9 p33
1
0 1
1
0 1 128 49
30
end_operator
begin_operator
goto p9 p34
1
0 1
1
0 1 128 50
21
end_operator
begin_operator
goto p9 p35
1
0 1
1
0 1 128 53
30
end_operator
begin_operator
goto p9 p59
1
0 1
1
0 1 128 118
42
end_operator
begin_operator
goto p9 p7
1
0 1
1
0 1 128 119
42
end_operator
begin_operator
goto p9 p8
1
0 1
1
0 1 128 124
21
end_operator
begin_operator
goto p98 p0
1
0 1
1
0 1 129 0
492
end_operator
begin_operator
goto p98 p123
1
0 1
1
0 1 129 5
21
end_operator
begin_operator
goto p98 p124
1
0 1
1
0 1 129 6
30
end_operator
begin_operator
goto p98 p148
1
0 1
1
0 1 129 9
42
end_operator
begin_operator
goto p98 p48
1
0 1
1
0 1 129 112
42
end_operator
begin_operator
goto p98 p72
1
0 1
1
0 1 129 120
30
end_operator
begin_operator
goto p98 p73
1
0 1
1
0 1 129 121
21
end_operator
begin_operator
goto p98 p74
1
0 1
1
0 1 129 122
30
end_operator
begin_operator
goto p98 p99
1
0 1
1
0 1 129 130
21
end_operator
begin_operator
goto p99 p0
1
0 1
1
0 1 130 0
513
end_operator
begin_operator
goto p99 p123
1
0 1
1
0 1 130 5
30
end_operator
begin_operator
goto p99 p124
1
0 1
1
0 1 130 6
21
end_operator
begin_operator
goto p99 p149
1
0 1
1
0 1 130 10
42
end_operator
begin_operator
goto p99 p49
1
0 1
1
0 1 130 113
42
end_operator
begin_operator
goto p99 p72
1
0 1
1
0 1 130 120
47
end_operator
begin_operator
goto p99 p73
1
0 1
1
0 1 130 121
30
end_operator
begin_operator
goto p99 p74
1
0 1
1
0 1 130 122
21
end_operator
begin_operator
goto p99 p98
1
0 1
1
0 1 130 129
21
end_operator
begin_operator
observe p10
2
1 1
0 1
1
0 2 -1 0
140
end_operator
begin_operator
observe p11
2
1 3
0 1
1
0 4 -1 0
140
end_operator
begin_operator
observe p12
2
1 4
0 1
1
0 6 -1 0
140
end_operator
begin_operator
observe p123
2
1 5
0 1
1
0 8 -1 0
140
end_operator
begin_operator
observe p124
2
1 6
0 1
1
0 10 -1 0
140
end_operator
begin_operator
observe p13
2
1 7
0 1
1
0 12 -1 0
140
end_operator
begin_operator
observe p14
2
1 8
0 1
1
0 14 -1 0
140
end_operator
begin_operator
observe p148
2
1 9
0 1
1
0 16 -1 0
140
end_operator
begin_operator
observe p149
2
1 10
0 1
1
0 18 -1 0
140
end_operator
begin_operator
observe p15
2
1 11
0 1
1
0 20 -1 0
140
end_operator
begin_operator
observe p150
2
1 12
0 1
1
0 22 -1 0
140
end_operator
begin_operator
observe p16
2
1 13
0 1
1
0 24 -1 0
140
end_operator
begin_operator
observe p17
2
1 14
0 1
1
0 26 -1 0
140
end_operator
begin_operator
observe p173
2
1 15
0 1
1
0 28 -1 0
140
end_operator
begin_operator
observe p174
2
1 16
0 1
1
0 30 -1 0
140
end_operator
begin_operator
observe p175
2
1 17
0 1
1
0 32 -1 0
140
end_operator
begin_operator
observe p18
2
1 18
0 1
1
0 34 -1 0
140
end_operator
begin_operator
observe p19
2
1 19
0 1
1
0 36 -1 0
140
end_operator
begin_operator
observe p198
2
1 20
0 1
1
0 38 -1 0
140
end_operator
begin_operator
observe p199
2
1 21
0 1
1
0 40 -1 0
140
end_operator
begin_operator
observe p20
2
1 22
0 1
1
0 42 -1 0
140
end_operator
begin_operator
observe p200
2
1 23
0 1
1
0 44 -1 0
140
end_operator
begin_operator
observe p21
2
1 24
0 1
1
0 46 -1 0
140
end_operator
begin_operator
observe p22
2
1 25
0 1
1
0 48 -1 0
140
end_operator
begin_operator
observe p223
2
1 26
0 1
1
0 50 -1 0
140
end_operator
begin_operator
observe p224
2
1 27
0 1
1
0 52 -1 0
140
end_operator
begin_operator
observe p225
2
1 28
0 1
1
0 54 -1 0
140
end_operator
begin_operator
observe p23
2
1 29
0 1
1
0 56 -1 0
140
end_operator
begin_operator
observe p24
2
1 30
0 1
1
0 58 -1 0
140
end_operator
begin_operator
observe p248
2
1 31
0 1
1
0 60 -1 0
140
end_operator
begin_operator
observe p249
2
1 32
0 1
1
0 62 -1 0
140
end_operator
begin_operator
observe p250
2
1 33
0 1
1
0 64 -1 0
140
end_operator
begin_operator
observe p251
2
1 34
0 1
1
0 66 -1 0
140
end_operator
begin_operator
observe p273
2
1 35
0 1
1
0 68 -1 0
140
end_operator
begin_operator
observe p274
2
1 36
0 1
1
0 70 -1 0
140
end_operator
begin_operator
observe p275
2
1 37
0 1
1
0 72 -1 0
140
end_operator
begin_operator
observe p276
2
1 38
0 1
1
0 74 -1 0
140
end_operator
begin_operator
observe p298
2
1 39
0 1
1
0 76 -1 0
140
end_operator
begin_operator
observe p299
2
1 40
0 1
1
0 78 -1 0
140
end_operator
begin_operator
observe p3
2
1 41
0 1
1
0 80 -1 0
140
end_operator
begin_operator
observe p300
2
1 42
0 1
1
0 82 -1 0
140
end_operator
begin_operator
observe p301
2
1 43
0 1
1
0 84 -1 0
140
end_operator
begin_operator
observe p32
2
1 44
0 1
1
0 86 -1 0
140
end_operator
begin_operator
observe p323
2
1 45
0 1
1
0 88 -1 0
140
end_operator
begin_operator
observe p324
2
1 46
0 1
1
0 90 -1 0
140
end_operator
begin_operator
observe p325
2
1 47
0 1
1
0 92 -1 0
140
end_operator
begin_operator
observe p326
2
1 48
0 1
1
0 94 -1 0
140
end_operator
begin_operator
observe p33
2
1 49
0 1
1
0 96 -1 0
140
end_operator
begin_operator
observe p34
2
1 50
0 1
1
0 98 -1 0
140
end_operator
begin_operator
observe p348
2
1 51
0 1
1
0 100 -1 0
140
end_operator
begin_operator
observe p349
2
1 52
0 1
1
0 102 -1 0
140
end_operator
begin_operator
observe p35
2
1 53
0 1
1
0 104 -1 0
140
end_operator
begin_operator
observe p350
2
1 54
0 1
1
0 106 -1 0
140
end_operator
begin_operator
observe p351
2
1 55
0 1
1
0 108 -1 0
140
end_operator
begin_operator
observe p352
2
1 56
0 1
1
0 110 -1 0
140
end_operator
begin_operator
observe p36
2
1 57
0 1
1
0 112 -1 0
140
end_operator
begin_operator
observe p37
2
1 58
0 1
1
0 114 -1 0
140
end_operator
begin_operator
observe p372
2
1 59
0 1
1
0 116 -1 0
140
end_operator
begin_operator
observe p373
2
1 60
0 1
1
0 118 -1 0
140
end_operator
begin_operator
observe p374
2
1 61
0 1
1
0 120 -1 0
140
end_operator
begin_operator
observe p375
2
1 62
0 1
1
0 122 -1 0
140
end_operator
begin_operator
observe p376
2
1 63
0 1
1
0 124 -1 0
140
end_operator
begin_operator
observe p377
2
1 64
0 1
1
0 126 -1 0
140
end_operator
begin_operator
observe p378
2
1 65
0 1
1
0 128 -1 0
140
end_operator
begin_operator
observe p379
2
1 66
0 1
1
0 130 -1 0
140
end_operator
begin_operator
observe p38
2
1 67
0 1
1
0 132 -1 0
140
end_operator
begin_operator
observe p380
2
1 68
0 1
1
0 134 -1 0
140
end_operator
begin_operator
observe p381
2
1 69
0 1
1
0 136 -1 0
140
end_operator
begin_operator
observe p382
2
1 70
0 1
1
0 138 -1 0
140
end_operator
begin_operator
observe p39
2
1 71
0 1
1
0 140 -1 0
140
end_operator
begin_operator
observe p392
2
1 72
0 1
1
0 142 -1 0
140
end_operator
begin_operator
observe p393
2
1 73
0 1
1
0 144 -1 0
140
end_operator
begin_operator
observe p394
2
1 74
0 1
1
0 146 -1 0
140
end_operator
begin_operator
observe p395
2
1 75
0 1
1
0 148 -1 0
140
end_operator
begin_operator
observe p396
2
1 76
0 1
1
0 150 -1 0
140
end_operator
begin_operator
observe p397
2
1 77
0 1
1
0 152 -1 0
140
end_operator
begin_operator
observe p398
2
1 78
0 1
1
0 154 -1 0
140
end_operator
begin_operator
observe p399
2
1 79
0 1
1
0 156 -1 0
140
end_operator
begin_operator
observe p40
2
1 80
0 1
1
0 158 -1 0
140
end_operator
begin_operator
observe p400
2
1 81
0 1
1
0 160 -1 0
140
end_operator
begin_operator
observe p401
2
1 82
0 1
1
0 162 -1 0
140
end_operator
begin_operator
observe p402
2
1 83
0 1
1
0 164 -1 0
140
end_operator
begin_operator
observe p403
2
1 84
0 1
1
0 166 -1 0
140
end_operator
begin_operator
observe p404
2
1 85
0 1
1
0 168 -1 0
140
end_operator
begin_operator
observe p405
2
1 86
0 1
1
0 170 -1 0
140
end_operator
begin_operator
observe p406
2
1 87
0 1
1
0 172 -1 0
140
end_operator
begin_operator
observe p407
2
1 88
0 1
1
0 174 -1 0
140
end_operator
begin_operator
observe p408
2
1 89
0 1
1
0 176 -1 0
140
end_operator
begin_operator
observe p409
2
1 90
0 1
1
0 178 -1 0
140
end_operator
begin_operator
observe p410
2
1 91
0 1
1
0 180 -1 0
140
end_operator
begin_operator
observe p411
2
1 92
0 1
1
0 182 -1 0
140
end_operator
begin_operator
observe p412
2
1 93
0 1
1
0 184 -1 0
140
end_operator
begin_operator
observe p413
2
1 94
0 1
1
0 186 -1 0
140
end_operator
begin_operator
observe p414
2
1 95
0 1
1
0 188 -1 0
140
end_operator
begin_operator
observe p415
2
1 96
0 1
1
0 190 -1 0
140
end_operator
begin_operator
observe p416
2
1 97
0 1
1
0 192 -1 0
140
end_operator
begin_operator
observe p417
2
1 98
0 1
1
0 194 -1 0
140
end_operator
begin_operator
observe p418
2
1 99
0 1
1
0 196 -1 0
140
end_operator
begin_operator
observe p419
2
1 100
0 1
1
0 198 -1 0
140
end_operator
begin_operator
observe p42
2
1 101
0 1
1
0 200 -1 0
140
end_operator
begin_operator
observe p420
2
1 102
0 1
1
0 202 -1 0
140
end_operator
begin_operator
observe p421
2
1 103
0 1
1
0 204 -1 0
140
end_operator
begin_operator
observe p422
2
1 104
0 1
1
0 206 -1 0
140
end_operator
begin_operator
observe p423
2
1 105
0 1
1
0 208 -1 0
140
end_operator
begin_operator
observe p424
2
1 106
0 1
1
0 210 -1 0
140
end_operator
begin_operator
observe p43
2
1 107
0 1
1
0 212 -1 0
140
end_operator
begin_operator
observe p44
2
1 108
0 1
1
0 214 -1 0
140
end_operator
begin_operator
observe p45
2
1 109
0 1
1
0 216 -1 0
140
end_operator
begin_operator
observe p46
2
1 110
0 1
1
0 218 -1 0
140
end_operator
begin_operator
observe p47
2
1 111
0 1
1
0 220 -1 0
140
end_operator
begin_operator
observe p48
2
1 112
0 1
1
0 222 -1 0
140
end_operator
begin_operator
observe p49
2
1 113
0 1
1
0 224 -1 0
140
end_operator
begin_operator
observe p54
2
1 114
0 1
1
0 226 -1 0
140
end_operator
begin_operator
observe p56
2
1 115
0 1
1
0 228 -1 0
140
end_operator
begin_operator
observe p57
2
1 116
0 1
1
0 230 -1 0
140
end_operator
begin_operator
observe p58
2
1 117
0 1
1
0 232 -1 0
140
end_operator
begin_operator
observe p59
2
1 118
0 1
1
0 234 -1 0
140
end_operator
begin_operator
observe p7
2
1 119
0 1
1
0 236 -1 0
140
end_operator
begin_operator
observe p72
2
1 120
0 1
1
0 238 -1 0
140
end_operator
begin_operator
observe p73
2
1 121
0 1
1
0 240 -1 0
140
end_operator
begin_operator
observe p74
2
1 122
0 1
1
0 242 -1 0
140
end_operator
begin_operator
observe p79
2
1 123
0 1
1
0 244 -1 0
140
end_operator
begin_operator
observe p8
2
1 124
0 1
1
0 246 -1 0
140
end_operator
begin_operator
observe p81
2
1 125
0 1
1
0 248 -1 0
140
end_operator
begin_operator
observe p82
2
1 126
0 1
1
0 250 -1 0
140
end_operator
begin_operator
observe p83
2
1 127
0 1
1
0 252 -1 0
140
end_operator
begin_operator
observe p9
2
1 128
0 1
1
0 254 -1 0
140
end_operator
begin_operator
observe p98
2
1 129
0 1
1
0 256 -1 0
140
end_operator
begin_operator
observe p99
2
1 130
0 1
1
0 258 -1 0
140
end_operator
0
